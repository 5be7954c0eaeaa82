"""Federate log interchange: the table every federate's output becomes (LOG_SCHEMA.md).

One :class:`FederateLog` holds the columns (float64 arrays, SI units in every name) and the
metadata. :func:`write_log` stores it as Parquet (metadata JSON under the key ``dyncomp`` in
the file's key-value metadata) or as CSV with a sidecar ``<stem>.meta.json``; :func:`read_log`
reads either back and validates everything, raising :class:`dyncomp.DyncompInputError` with
the file, the row (1-based data row, and its time when known) and the column at fault.

The schema (column names, groups, units, frames) is data: :data:`SCHEMA_GROUPS` below.
"""

from __future__ import annotations

import csv
import hashlib
import json
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from dyncomp import DyncompInputError
from dyncomp.catalogue.io import atomic_path, write_bytes_atomic, write_text_atomic

SCHEMA_VERSION = 1

# --------------------------------------------------------------------------------------
# Schema as data: (group, column names, unit, frame / convention).  LOG_SCHEMA.md "Columns".
# --------------------------------------------------------------------------------------


def _vec(stem: str, unit: str) -> list[str]:
    return [f"{stem}_{c}_{unit}" for c in "xyz"]


def _mat(stem: str) -> list[str]:
    return [f"{stem}_{i}{j}" for i in range(3) for j in range(3)]


SCHEMA_GROUPS: list[tuple[str, list[str], str, str]] = [
    ("time", ["t_s"], "s", "seconds since epoch_utc on the simulation clock (TAI-uniform)"),
    ("position", _vec("r_j2000", "m"), "m", "Earth-centred J2000, vehicle CM"),
    ("velocity", _vec("v_j2000", "mps"), "m/s", "Earth-centred J2000"),
    ("acceleration", _vec("a_j2000", "mps2"), "m/s^2", "J2000, total"),
    ("acceleration", _vec("a_nongrav_j2000", "mps2"), "m/s^2", "J2000, non-gravitational"),
    ("planet-fixed position", _vec("r_ecef", "m"), "m", "T_j2000_to_ecef = R N P"),
    (
        "attitude quaternion",
        ["q_j2000_body_s", "q_j2000_body_x", "q_j2000_body_y", "q_j2000_body_z"],
        "1",
        "scalar first, left transformation: q = [cos(θ/2), -sin(θ/2) u]",
    ),
    ("attitude matrix", _mat("T_j2000_body"), "1", "v_body = T v_j2000"),
    (
        "Euler angles",
        [f"euler_lvlh_{k}_rad" for k in (1, 2, 3)],
        "rad",
        "LVLH->body, sequence of euler_sequences.lvlh, in sequence order",
    ),
    (
        "Euler angles",
        [f"euler_j2000_{k}_rad" for k in (1, 2, 3)],
        "rad",
        "J2000->body, sequence of euler_sequences.j2000, in sequence order",
    ),
    ("angular velocity", _vec("w_body", "radps"), "rad/s", "body w.r.t. inertial, body axes"),
    ("angular acceleration", _vec("wdot_body", "radps2"), "rad/s^2", "body axes"),
    ("geodetic", ["alt_geodetic_m"], "m", "scenario ellipsoid"),
    ("geodetic", ["lat_geodetic_rad", "lon_rad"], "rad", "scenario ellipsoid"),
    ("atmosphere", ["rho_kgpm3"], "kg/m^3", "at the vehicle"),
    ("atmosphere", ["temp_K"], "K", "at the vehicle"),
    ("Sun, Moon", _vec("r_sun_j2000", "m"), "m", "geocentric J2000"),
    ("Sun, Moon", _vec("r_moon_j2000", "m"), "m", "geocentric J2000"),
    ("gravity", _vec("a_grav_earth_j2000", "mps2"), "m/s^2", "J2000, Earth part"),
    ("gravity", _vec("a_grav_3body_j2000", "mps2"), "m/s^2", "J2000, third-body part"),
    ("gravity-gradient torque", _vec("tau_gg_struct", "Nm"), "N m", "structural frame"),
    ("aerodynamics", _vec("f_aero_struct", "N"), "N", "structural frame"),
    ("aerodynamics", _vec("tau_aero_struct", "Nm"), "N m", "structural frame"),
    ("external", _vec("f_ext_struct", "N"), "N", "structural frame, all non-grav external"),
    ("external", _vec("tau_ext_struct", "Nm"), "N m", "structural frame"),
    ("orbit", ["sma_m"], "m", "osculating, about Earth, scenario mu"),
    ("orbit", ["ecc"], "1", "osculating"),
    ("orbit", ["inc_rad", "raan_rad", "argp_rad", "ta_rad"], "rad", "osculating, J2000"),
    ("Earth orientation", _mat("P"), "1", "J2000 -> mean of date (conventional)"),
    ("Earth orientation", _mat("N"), "1", "mean -> true of date (conventional)"),
    ("Earth orientation", _mat("R"), "1", "R3(GAST): true of date -> Earth-fixed"),
    ("Earth orientation", _mat("T_j2000_to_ecef"), "1", "R N P (and polar motion)"),
    ("Earth orientation", ["dpsi_rad", "deps_rad", "eqeq_rad", "gast_rad"], "rad", "IAU-1980"),
]

#: column name -> (group, unit, frame)
COLUMNS: dict[str, tuple[str, str, str]] = {
    name: (group, unit, frame) for group, names, unit, frame in SCHEMA_GROUPS for name in names
}

#: unit suffix used in column names -> human unit
_UNIT_SUFFIXES = {
    "s": "s",
    "m": "m",
    "mps": "m/s",
    "mps2": "m/s^2",
    "rad": "rad",
    "radps": "rad/s",
    "radps2": "rad/s^2",
    "kgpm3": "kg/m^3",
    "K": "K",
    "Nm": "N m",
    "N": "N",
}

# stem (name without the unit suffix) -> schema name, for the "wrong unit" diagnosis
_STEMS: dict[str, str] = {}
for _name, (_g, _u, _f) in COLUMNS.items():
    if _u != "1":
        _STEMS[_name.rsplit("_", 1)[0]] = _name

_COMPOUND = re.compile(r"_[xyz]_|_\d\d$|^q_j2000_body_|^euler_")

#: extras: any column starting with this prefix is carried through unvalidated by name
EXTRA_PREFIX = "x_"

REQUIRED_META = (
    "schema_version",
    "federate",
    "federate_version",
    "scenario",
    "epoch_utc",
    "tai_minus_utc_s",
    "ut1_minus_utc_s",
    "models",
    "euler_sequences",
    "constants",
)
#: ``peer``: a peer adapter's tool, version, settings and substitutions (dyncomp.peers.base)
OPTIONAL_META = ("scenario_sha256", "constants_end", "import", "notes", "run_stats", "peer")
CONSTANT_KEYS = (
    "mu_earth_m3ps2",
    "r_eq_earth_m",
    "flattening_inv_earth",
    "omega_earth_radps",
    "mu_sun_m3ps2",
    "mu_moon_m3ps2",
    "r_ref_gravity_m",
)
EULER_SEQUENCES = ("roll_pitch_yaw", "pitch_yaw_roll", "yaw_pitch_roll")
_META_TYPES: dict[str, type | tuple[type, ...]] = {
    "schema_version": int,
    "federate": str,
    "federate_version": str,
    "scenario": str,
    "epoch_utc": str,
    "tai_minus_utc_s": (int, float),
    "ut1_minus_utc_s": (int, float),
    "models": dict,
    "euler_sequences": dict,
    "constants": dict,
    "scenario_sha256": str,
    "constants_end": dict,
    "import": dict,
    "notes": str,
    "run_stats": dict,
    "peer": dict,
}
_EPOCH_RE = re.compile(r"^\d{4}-\d{2}-\d{2}T\d{2}:\d{2}:\d{2}(\.\d+)?Z$")


@dataclass
class FederateLog:
    """One federate run: columns by schema name (float64 arrays, same length) and metadata."""

    columns: dict[str, np.ndarray]
    meta: dict[str, Any] = field(default_factory=dict)
    source: str = ""

    @property
    def t(self) -> np.ndarray:
        """Time column ``t_s`` [s since epoch_utc]."""
        return self.columns["t_s"]

    def __len__(self) -> int:
        return len(self.columns["t_s"]) if "t_s" in self.columns else 0

    def has(self, *names: str) -> bool:
        return all(n in self.columns for n in names)

    def vec(self, stem: str, unit: str) -> np.ndarray:
        """(n, 3) array of the vector columns ``{stem}_{x,y,z}_{unit}``."""
        return np.column_stack([self.columns[n] for n in _vec(stem, unit)])

    def mat(self, stem: str) -> np.ndarray:
        """(n, 3, 3) array of the matrix columns ``{stem}_{ij}``."""
        return np.stack([self.columns[n] for n in _mat(stem)], axis=1).reshape(-1, 3, 3)

    @classmethod
    def from_arrays(cls, scenario: str, federate: str, **kwargs: Any) -> FederateLog:
        """A validated log from arrays: :func:`dyncomp.importers.builder.from_arrays`."""
        from dyncomp.importers.builder import from_arrays

        return from_arrays(scenario, federate, **kwargs)

    @property
    def label(self) -> str:
        fed = self.meta.get("federate", "?")
        return f"{fed} ({self.source})" if self.source else str(fed)


def vec_columns(stem: str, unit: str) -> list[str]:
    """Schema names of a vector group, e.g. ``vec_columns("r_j2000", "m")``."""
    return _vec(stem, unit)


def mat_columns(stem: str) -> list[str]:
    """Schema names of a 3x3 matrix group in row-major order."""
    return _mat(stem)


# --------------------------------------------------------------------------------------
# validation
# --------------------------------------------------------------------------------------


def _err(path: str | Path, msg: str) -> DyncompInputError:
    return DyncompInputError(f"{path}: {msg}")


def check_column_name(name: str, path: str | Path = "<log>") -> None:
    """Raise unless ``name`` is a schema column or an ``x_`` extra; diagnoses wrong units."""
    if name in COLUMNS or (name.startswith(EXTRA_PREFIX) and len(name) > len(EXTRA_PREFIX)):
        return
    stem, _, unit = name.rpartition("_")
    if stem in _STEMS:
        want = _STEMS[stem]
        want_unit = COLUMNS[want][1]
        raise _err(
            path,
            f"column {name!r}: wrong unit {unit!r}; the schema wants {want!r} "
            f"(unit {want_unit}, SI). Convert the values and rename the column.",
        )
    if name in _STEMS:
        want = _STEMS[name]
        raise _err(
            path,
            f"column {name!r}: unit suffix missing; the schema wants {want!r} "
            f"(unit {COLUMNS[want][1]}).",
        )
    raise _err(
        path,
        f"column {name!r}: not a column of the log schema (see docs/log_schema.md); "
        f"prefix it with {EXTRA_PREFIX!r} to carry it as an extra",
    )


def _non_finite(value: Any, where: str) -> str | None:
    """Dotted key path of the first non-finite number (NaN, inf) inside ``value``."""
    if isinstance(value, float) and not math.isfinite(value):
        return where
    if isinstance(value, dict):
        for k, v in value.items():
            hit = _non_finite(v, f"{where}.{k}" if where else str(k))
            if hit is not None:
                return hit
    if isinstance(value, (list, tuple)):
        for i, v in enumerate(value):
            hit = _non_finite(v, f"{where}[{i}]")
            if hit is not None:
                return hit
    return None


def _lookup(meta: dict, dotted: str) -> Any:
    v: Any = meta
    for part in re.split(r"\.|(?=\[)", dotted):
        v = v[int(part[1:-1])] if part.startswith("[") else v[part]
    return v


def validate_meta(meta: Any, path: str | Path = "<log>") -> None:
    """Check the metadata keys, their types, that every number in it is finite, and the euler
    sequences / constants objects."""
    if not isinstance(meta, dict):
        raise _err(path, "metadata: expected a JSON object")
    bad = _non_finite(meta, "")
    if bad is not None:
        raise _err(
            path,
            f"metadata key {bad!r}: value {_lookup(meta, bad)!r} is not a finite number "
            "(NaN/inf not allowed in the metadata)",
        )
    missing = [k for k in REQUIRED_META if k not in meta]
    if missing:
        raise _err(path, f"metadata: missing required key(s) {', '.join(missing)}")
    known = set(REQUIRED_META) | set(OPTIONAL_META)
    unknown = [k for k in meta if k not in known and not str(k).startswith(EXTRA_PREFIX)]
    if unknown:
        raise _err(
            path,
            f"metadata: unknown key(s) {', '.join(map(str, unknown))}; allowed: "
            f"{', '.join(sorted(known))} (or an {EXTRA_PREFIX!r} prefix for extras)",
        )
    for k, v in meta.items():
        want = _META_TYPES.get(k)
        if want is None:
            continue
        if isinstance(v, bool) or not isinstance(v, want):
            raise _err(path, f"metadata key {k!r}: expected {want}, got {type(v).__name__}")
    if meta["schema_version"] != SCHEMA_VERSION:
        raise _err(
            path,
            f"metadata key 'schema_version': {meta['schema_version']} is not supported "
            f"(this reader knows {SCHEMA_VERSION})",
        )
    if not _EPOCH_RE.match(meta["epoch_utc"]):
        raise _err(
            path,
            f"metadata key 'epoch_utc': {meta['epoch_utc']!r} is not ISO 8601 UTC like "
            "2007-11-20T00:00:00Z",
        )
    for frame, seq in meta["euler_sequences"].items():
        if frame not in ("lvlh", "j2000"):
            raise _err(path, f"metadata euler_sequences: unknown frame {frame!r} (lvlh, j2000)")
        if seq not in EULER_SEQUENCES:
            raise _err(
                path,
                f"metadata euler_sequences.{frame}: {seq!r} is not one of "
                f"{', '.join(EULER_SEQUENCES)}",
            )
    for key in ("constants", "constants_end"):
        if key not in meta:
            continue
        # the CONSTANT_KEYS are the ones LOG_SCHEMA.md names; a federate may log more
        # (derived ellipsoid values, ...): they are compared too, so only the values are checked
        for ck, cv in meta[key].items():
            if isinstance(cv, bool) or not isinstance(cv, (int, float)) or not math.isfinite(cv):
                raise _err(path, f"metadata {key}.{ck}: expected a finite number, got {cv!r}")


def validate_columns(columns: dict[str, np.ndarray], path: str | Path = "<log>") -> None:
    """Names, lengths, finiteness, strictly increasing time."""
    if "t_s" not in columns:
        bad_t = [c for c in columns if c == "t" or c.startswith("t_")]
        hint = f" (found {bad_t[0]!r}: the time column must be 't_s', seconds)" if bad_t else ""
        if bad_t:
            check_column_name(bad_t[0], path)
        raise _err(path, f"column 't_s': missing (time column required){hint}")
    for name in columns:
        check_column_name(name, path)
    for name, arr in columns.items():
        if np.ndim(arr) != 1:
            raise _err(
                path,
                f"column {name!r}: a {np.ndim(arr)}-d array of shape {np.shape(arr)}; a column "
                "must be a 1-d array with one value per row",
            )
    t = columns["t_s"]
    n = len(t)
    if n == 0:
        raise _err(path, "no data rows")
    for name, arr in columns.items():
        if arr.shape != (n,):
            raise _err(path, f"column {name!r}: {arr.shape[0]} values, expected {n} (as t_s)")
        bad = np.flatnonzero(~np.isfinite(arr))
        if bad.size:
            i = int(bad[0])
            where = f"t = {float(t[i])!r} s" if name != "t_s" else "time"
            raise _err(
                path,
                f"row {i + 1} ({where}), column {name!r}: value {float(arr[i])!r} is not finite "
                "(NaN/inf not allowed: leave the column out instead)",
            )
    dt = np.diff(t)
    bad = np.flatnonzero(dt <= 0)
    if bad.size:
        i = int(bad[0]) + 1
        kind = "duplicate" if dt[i - 1] == 0 else "decreasing"
        raise _err(
            path,
            f"row {i + 1}, column 't_s': {kind} time {float(t[i])!r} s after {float(t[i - 1])!r} s "
            "(rows must be strictly increasing in time)",
        )
    # completeness: a vector, matrix, quaternion or Euler triple is all or nothing (scalar
    # lists such as the orbital elements may be logged in part)
    for group, names, _unit, _frame in SCHEMA_GROUPS:
        if not all(_COMPOUND.search(n) for n in names):
            continue
        present = [c for c in names if c in columns]
        if present and len(present) != len(names):
            miss = [c for c in names if c not in columns]
            raise _err(
                path,
                f"column {miss[0]!r}: missing; group {group!r} has {', '.join(present)} "
                f"but needs all of {', '.join(names)}",
            )


def validate_log(log: FederateLog, path: str | Path = "<log>") -> None:
    validate_meta(log.meta, path)
    validate_columns(log.columns, path)


# --------------------------------------------------------------------------------------
# writing (atomic)
# --------------------------------------------------------------------------------------


def sidecar_path(csv_path: str | Path) -> Path:
    """``run.csv`` -> ``run.meta.json`` (beside it)."""
    p = Path(csv_path)
    return p.with_name(p.stem + ".meta.json")


#: atomic writes of whole files (one implementation: dyncomp.catalogue.io)
atomic_write_bytes = write_bytes_atomic
atomic_write_text = write_text_atomic

#: key of the CSV sidecar holding the SHA-256 of the CSV it describes (not log metadata)
SIDECAR_HASH_KEY = "csv_sha256"


def _ordered(columns: dict[str, np.ndarray]) -> list[str]:
    order = {name: i for i, name in enumerate(COLUMNS)}
    return sorted(columns, key=lambda c: (order.get(c, len(order)), c))


def write_log(log: FederateLog, path: str | Path) -> None:
    """Validate and write ``log``: ``.parquet`` or ``.csv`` (+ ``<stem>.meta.json``); atomic."""
    path = Path(path)
    validate_log(log, path)
    names = _ordered(log.columns)
    suffix = path.suffix.lower()
    meta_json = json.dumps(log.meta, indent=1, sort_keys=True, allow_nan=False)
    if suffix == ".parquet":
        import pyarrow as pa
        import pyarrow.parquet as pq

        table = pa.table({n: np.asarray(log.columns[n], dtype=np.float64) for n in names})
        table = table.replace_schema_metadata({b"dyncomp": meta_json.encode("utf-8")})
        with atomic_path(path) as tmp:
            pq.write_table(table, tmp)
    elif suffix == ".csv":
        # the pair is written CSV first, sidecar last; the sidecar names the CSV's SHA-256, so
        # a CSV replaced without its sidecar (or an interrupted write) is refused on reading
        cols = [np.asarray(log.columns[n], dtype=np.float64) for n in names]
        lines = [",".join(names)]
        for row in zip(*cols, strict=True):
            lines.append(",".join(repr(float(v)) for v in row))
        data = ("\n".join(lines) + "\n").encode("utf-8")
        side_doc = dict(log.meta)
        side_doc[SIDECAR_HASH_KEY] = hashlib.sha256(data).hexdigest()
        side_json = json.dumps(side_doc, indent=1, sort_keys=True, allow_nan=False) + "\n"
        write_bytes_atomic(path, data)
        write_text_atomic(sidecar_path(path), side_json)
    else:
        raise _err(path, f"unknown log format {path.suffix!r}: use .parquet or .csv")


# --------------------------------------------------------------------------------------
# reading (validated)
# --------------------------------------------------------------------------------------


def _read_parquet(path: Path) -> tuple[dict[str, np.ndarray], Any]:
    import pyarrow as pa
    import pyarrow.parquet as pq

    try:
        table = pq.read_table(path)
    except (pa.ArrowException, OSError) as e:
        try:
            names = pq.ParquetFile(path).schema_arrow.names
        except (pa.ArrowException, OSError):
            names = []
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            raise _err(
                path,
                f"duplicate column {dup[0]!r} (it appears {names.count(dup[0])} times; "
                "every column name must be unique)",
            ) from None
        raise _err(path, f"not a readable Parquet file (truncated or garbled?): {e}") from None
    raw = (table.schema.metadata or {}).get(b"dyncomp")
    if raw is None:
        raise _err(path, "Parquet key-value metadata has no 'dyncomp' entry (the log metadata)")
    try:
        meta = json.loads(raw.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as e:
        raise _err(path, f"metadata 'dyncomp': not valid JSON ({e})") from None
    columns: dict[str, np.ndarray] = {}
    for name in table.column_names:
        col = table.column(name)
        if not (pa.types.is_floating(col.type) or pa.types.is_integer(col.type)):
            check_column_name(name, path)
            raise _err(
                path,
                f"column {name!r}: type {col.type} is not numeric (store float64 values)",
            )
        if col.null_count:
            arr = col.to_numpy(zero_copy_only=False)
            i = int(np.flatnonzero(col.is_null().to_numpy(zero_copy_only=False))[0])
            del arr
            raise _err(path, f"row {i + 1}, column {name!r}: empty (null) cell")
        columns[name] = np.asarray(col.to_numpy(zero_copy_only=False), dtype=np.float64)
    return columns, meta


def _read_csv(path: Path) -> tuple[dict[str, np.ndarray], Any]:
    side = sidecar_path(path)
    if not side.is_file():
        raise _err(path, f"metadata sidecar {side.name} not found beside the CSV")
    try:
        meta = json.loads(side.read_text(encoding="utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as e:
        raise _err(side, f"not valid JSON ({e})") from None
    raw = path.read_bytes()
    if isinstance(meta, dict) and SIDECAR_HASH_KEY in meta:
        # written by write_log: the sidecar must describe this very CSV (optional for
        # hand-made pairs)
        want = meta.pop(SIDECAR_HASH_KEY)
        got = hashlib.sha256(raw).hexdigest()
        if want != got:
            raise _err(
                path,
                f"the CSV's SHA-256 is {got} but its sidecar {side} was written for a CSV "
                f"with SHA-256 {want}: the pair is inconsistent (one file replaced without "
                "the other, or an interrupted write); write both again",
            )
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise _err(path, f"not UTF-8 text (garbled or binary file?): {e}") from None
    if "\x00" in text:
        line = text[: text.index("\x00")].count("\n")
        where = "header line" if line == 0 else f"row {line}"
        raise _err(path, f"{where}: contains NUL bytes (garbled or binary file)")
    rows = list(csv.reader(text.splitlines()))
    if not rows or not rows[0]:
        raise _err(path, "empty file (no header line)")
    header = [h.strip() for h in rows[0]]
    seen: set[str] = set()
    for j, h in enumerate(header):
        if not h:
            raise _err(path, f"header: column {j + 1} has no name")
        if h in seen:
            raise _err(path, f"header: column {h!r} appears twice")
        seen.add(h)
    for h in header:
        check_column_name(h, path)
    data = rows[1:]
    while data and not any(c.strip() for c in data[-1]):
        data.pop()
    ncol = len(header)
    values = np.empty((len(data), ncol), dtype=np.float64)
    for i, row in enumerate(data):
        if len(row) != ncol:
            last = "; the file looks truncated" if i == len(data) - 1 else ""
            col = header[min(len(row), ncol - 1)]
            raise _err(
                path,
                f"row {i + 1}, column {col!r}: {len(row)} cells, expected {ncol}{last}",
            )
        for j, cell in enumerate(row):
            s = cell.strip()
            try:
                if "_" in s:  # float() reads "1_0" as 10.0: not a CSV number
                    raise ValueError(s)
                v = float(s)
            except ValueError:
                raise _err(
                    path, f"row {i + 1}, column {header[j]!r}: {cell!r} is not a number"
                ) from None
            values[i, j] = v
    columns = {h: values[:, j].copy() for j, h in enumerate(header)}
    return columns, meta


def read_log(path: str | Path) -> FederateLog:
    """Read and fully validate a federate log (.parquet, or .csv + sidecar)."""
    path = Path(path)
    if not path.is_file():
        raise _err(path, "file not found")
    suffix = path.suffix.lower()
    if suffix == ".parquet":
        columns, meta = _read_parquet(path)
    elif suffix == ".csv":
        columns, meta = _read_csv(path)
    else:
        raise _err(path, f"unknown log format {path.suffix!r}: use .parquet or .csv")
    validate_meta(meta, path)
    validate_columns(columns, path)
    return FederateLog(columns=columns, meta=meta, source=str(path))


__all__ = [
    "COLUMNS",
    "CONSTANT_KEYS",
    "SCHEMA_GROUPS",
    "FederateLog",
    "atomic_write_bytes",
    "atomic_write_text",
    "check_column_name",
    "mat_columns",
    "read_log",
    "sidecar_path",
    "validate_log",
    "vec_columns",
    "write_log",
]
