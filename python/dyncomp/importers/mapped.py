"""Any CSV or Parquet table -> a federate log, through a map (TOML) that says what each column
is: ``dyncomp import csv FILE --map MAP.toml --out LOG.parquet``.

The map::

    scenario = "RUN_2"
    federate = "my-tool"
    federate_version = "1.4"          # optional
    notes = "..."                      # optional

    [time]
    column = "time"
    unit = "min"                       # elapsed from the scenario's epoch, or:
    # format = "iso"; scale = "UTC"    # calendar labels of UTC, TAI, TT, GPS, UT1 or TDB

    [columns]
    r_j2000_x_m = { column = "x", unit = "km" }
    q_j2000_body_s = { column = "q4" }            # unit defaults to the schema's

    [attitude]
    quaternion_columns = ["q1", "q2", "q3", "q4"]   # the four columns in the file's order
    quaternion_order = "scalar_last"   # ... with the scalar last (or scalar_first)
    quaternion_maps = "body_to_j2000"  # or j2000_to_body (the schema's)
    matrix_maps = "j2000_to_body"

    [euler_sequences]                  # optional; default the scenario's
    j2000 = "roll_pitch_yaw"

Units go through pint (any unit pint reads: km, deg, ft/s, ...); each conversion is recorded
in ``meta["import"]["conversions"]``. Refusals name the file, the line (CSV) or row and the
column or map key.
"""

from __future__ import annotations

import csv
import re
import tomllib
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from dyncomp import DyncompInputError
from dyncomp.importers.builder import (
    TIME_SCALES,
    base_meta,
    elapsed_s,
    matrix_to_schema,
    quaternion_to_schema,
    scenario_info,
    sign_continuity,
)
from dyncomp.logio import COLUMNS, FederateLog, mat_columns, validate_log

#: schema unit text -> pint expression
_SCHEMA_PINT = {
    "1": "dimensionless",
    "m/s^2": "m/s**2",
    "rad/s^2": "rad/s**2",
    "kg/m^3": "kg/m**3",
    "N m": "N*m",
}


@lru_cache(maxsize=1)
def _ureg():
    import pint

    return pint.UnitRegistry()


def unit_factor(unit: str, schema_unit: str, where: str) -> tuple[float, float]:
    """(scale, offset) with value_schema = value * scale + offset (pint; offsets for
    temperatures). Refuses incompatible dimensions, naming ``where``."""
    import pint

    ureg = _ureg()
    to = _SCHEMA_PINT.get(schema_unit, schema_unit)
    frm = "dimensionless" if unit.strip() in ("", "1", "--") else unit
    try:
        q0 = ureg.Quantity(0.0, frm).to(to).magnitude
        q1 = ureg.Quantity(1.0, frm).to(to).magnitude
    except pint.errors.DimensionalityError:
        raise DyncompInputError(
            f"{where}: unit {unit!r} cannot be converted to {schema_unit!r}"
        ) from None
    except (
        pint.errors.UndefinedUnitError,
        pint.errors.DefinitionSyntaxError,
        AssertionError,
        ValueError,
        TypeError,
        AttributeError,
    ):
        raise DyncompInputError(f"{where}: unit {unit!r} is not a unit pint knows") from None
    return float(q1 - q0), float(q0)


def convert(
    values: np.ndarray, unit: str, schema_unit: str, where: str
) -> tuple[np.ndarray, str | None]:
    """Values in the schema's unit and the conversion text (None when none was needed)."""
    scale, offset = unit_factor(unit, schema_unit, where)
    if scale == 1.0 and offset == 0.0:
        return values, None
    text = f"{unit} -> {schema_unit} (x {scale!r}" + (f", + {offset!r})" if offset else ")")
    return values * scale + offset, text


# --------------------------------------------------------------------------------------
# the map
# --------------------------------------------------------------------------------------

_TOP = {
    "scenario",
    "federate",
    "federate_version",
    "notes",
    "time",
    "columns",
    "attitude",
    "euler_sequences",
}


def load_map(path: str | Path, scenario_given: bool = False) -> dict[str, Any]:
    """Read and check a map TOML (keys, types, schema names); ``scenario`` may be left out
    when the command line gives it (``scenario_given``)."""
    path = Path(path)
    try:
        doc = tomllib.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise DyncompInputError(f"{path}: map file not found") from None
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as e:
        raise DyncompInputError(f"{path}: not valid TOML ({e})") from None
    bad = sorted(set(doc) - _TOP)
    if bad:
        raise DyncompInputError(
            f"{path}: unknown key {bad[0]!r}; allowed: {', '.join(sorted(_TOP))}"
        )
    for key in (
        ("federate",)
        if scenario_given and "scenario" not in doc
        else (
            "scenario",
            "federate",
        )
    ):
        if not isinstance(doc.get(key), str) or not doc[key]:
            raise DyncompInputError(f"{path}: key {key!r}: a non-empty string is required")
    t = doc.get("time")
    if not isinstance(t, dict) or not isinstance(t.get("column"), str):
        raise DyncompInputError(f'{path}: [time] column = "..." is required')
    bad = sorted(set(t) - {"column", "unit", "format", "scale"})
    if bad:
        raise DyncompInputError(f"{path}: [time] unknown key {bad[0]!r}")
    if "format" in t:
        if t["format"] != "iso":
            raise DyncompInputError(f'{path}: [time] format {t["format"]!r}: only "iso"')
        if t.get("scale") not in TIME_SCALES:
            raise DyncompInputError(
                f"{path}: [time] scale {t.get('scale')!r}: one of {', '.join(TIME_SCALES)}"
            )
        if "unit" in t:
            raise DyncompInputError(f'{path}: [time] give unit or format = "iso", not both')
    elif not isinstance(t.get("unit"), str):
        raise DyncompInputError(
            f'{path}: [time] unit = "s" (elapsed from the epoch) or format = "iso" + scale'
        )
    cols = doc.get("columns")
    if not isinstance(cols, dict) or not cols:
        raise DyncompInputError(
            f"{path}: [columns] mapping schema names to source columns is required"
        )
    for name, spec in cols.items():
        if name not in COLUMNS and not name.startswith("x_"):
            raise DyncompInputError(
                f"{path}: [columns] {name!r} is not a schema column "
                "(docs/log_schema.md; x_ for extras)"
            )
        if name == "t_s":
            raise DyncompInputError(f"{path}: [columns] t_s: give the time in [time]")
        if isinstance(spec, str):
            cols[name] = spec = {"column": spec}
        if not isinstance(spec, dict) or not isinstance(spec.get("column"), str):
            raise DyncompInputError(f'{path}: [columns] {name}: {{ column = "..." }} required')
        bad = sorted(set(spec) - {"column", "unit"})
        if bad:
            raise DyncompInputError(f"{path}: [columns] {name}: unknown key {bad[0]!r}")
    att = doc.get("attitude", {})
    bad = sorted(
        set(att) - {"quaternion_order", "quaternion_maps", "matrix_maps", "quaternion_columns"}
    )
    if bad:
        raise DyncompInputError(f"{path}: [attitude] unknown key {bad[0]!r}")
    qc = att.get("quaternion_columns")
    if qc is not None:
        if not (isinstance(qc, list) and len(qc) == 4 and all(isinstance(x, str) for x in qc)):
            raise DyncompInputError(
                f"{path}: [attitude] quaternion_columns: a list of the four "
                "source columns in the file's order"
            )
        if any(f"q_j2000_body_{c}" in cols for c in "sxyz"):
            raise DyncompInputError(
                f"{path}: [attitude] quaternion_columns and [columns] "
                "q_j2000_body_*: give one of the two"
            )
    return doc


# --------------------------------------------------------------------------------------
# tables
# --------------------------------------------------------------------------------------


def read_table(
    path: str | Path,
) -> tuple[dict[str, list[str] | np.ndarray], dict[str, str], dict[str, int]]:
    """(columns, units, first data line) of a CSV (header ``name`` or ``name {unit}``; cells
    kept as text) or a Parquet file (units from the field metadata key ``units``)."""
    path = Path(path)
    if not path.is_file():
        raise DyncompInputError(f"{path}: file not found")
    if path.suffix.lower() == ".parquet":
        import pyarrow as pa
        import pyarrow.parquet as pq

        try:
            table = pq.read_table(path)
        except (pa.ArrowException, OSError) as e:
            raise DyncompInputError(f"{path}: not a readable Parquet file ({e})") from None
        cols: dict[str, Any] = {}
        units: dict[str, str] = {}
        for f in table.schema:
            col = table.column(f.name)
            if pa.types.is_string(f.type) or pa.types.is_large_string(f.type):
                cols[f.name] = [str(x) for x in col.to_pylist()]
            else:
                cols[f.name] = np.asarray(col.to_numpy(zero_copy_only=False), dtype=float)
            md = f.metadata or {}
            if b"units" in md:
                units[f.name] = md[b"units"].decode()
        return cols, units, {"first_line": 1, "parquet": 1}
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as e:
        raise DyncompInputError(f"{path}: not UTF-8 text ({e})") from None
    rows = [
        (no, r)
        for no, r in enumerate(csv.reader(text.splitlines()), start=1)
        if any(c.strip() for c in r)
    ]
    if not rows:
        raise DyncompInputError(f"{path}: empty file")
    head_line, head = rows[0]
    names, units = [], {}
    for h in head:
        h = h.strip()
        name, _, unit = h.partition(" {")
        name = name.strip()
        if name in names:
            raise DyncompInputError(f"{path}: line {head_line}: column {name!r} appears twice")
        names.append(name)
        if unit:
            units[name] = unit.rstrip("}").strip()
    data = rows[1:]
    cols = {n: [] for n in names}
    for no, r in data:
        if len(r) != len(names):
            raise DyncompInputError(
                f"{path}: line {no}, column "
                f"{names[min(len(r), len(names) - 1)]!r}: {len(r)} cells, "
                f"expected {len(names)} (truncated line?)"
            )
        for n, c in zip(names, r, strict=True):
            cols[n].append(c.strip())
    return cols, units, {"first_line": data[0][0] if data else head_line + 1}


def _numbers(path: Path, cells: Any, column: str, first_line: int, parquet: bool) -> np.ndarray:
    if isinstance(cells, np.ndarray):
        return cells
    out = np.empty(len(cells))
    for i, c in enumerate(cells):
        try:
            if "_" in c:
                raise ValueError(c)
            v = float(c)
        except ValueError:
            if len(c) == 1 and not c.isdigit():
                v = float(ord(c))  # a Trick char cell
            else:
                where = f"row {i + 1}" if parquet else f"line {first_line + i}"
                raise DyncompInputError(
                    f"{path}: {where}, column {column!r}: {c!r} is not a number"
                ) from None
        out[i] = v
    return out


def build_log(
    path: Path,
    cols: dict[str, Any],
    units: dict[str, str],
    where: dict[str, int],
    spec: dict[str, Any],
    source_format: str,
    scenario: str | None = None,
) -> FederateLog:
    """Apply a map to source columns (text or numbers) and return the validated log."""
    parquet = "parquet" in where
    first = where["first_line"]
    sc = scenario or spec["scenario"]
    info = scenario_info(sc, str(path))
    meta = base_meta(
        info,
        spec["federate"],
        str(spec.get("federate_version", "unknown")),
        source_format,
        path.name,
    )
    if spec.get("notes"):
        meta["notes"] = str(spec["notes"])
    if "euler_sequences" in spec:
        meta["euler_sequences"] = dict(spec["euler_sequences"])
    conv: list[str] = meta["import"]["conversions"]

    def col(name: str, key: str) -> Any:
        if name not in cols:
            raise DyncompInputError(
                f"{path}: map {key}: column {name!r} not in the file "
                f"(columns: {', '.join(list(cols)[:12])}" + (" ..." if len(cols) > 12 else "") + ")"
            )
        return cols[name]

    tspec = spec["time"]
    tc = col(tspec["column"], "[time] column")
    if tspec.get("format") == "iso":
        scale = tspec["scale"]
        t = np.empty(len(tc))
        for i, c in enumerate(tc):
            try:
                t[i] = elapsed_s(str(c), scale, info)
            except ValueError as e:
                w = f"row {i + 1}" if parquet else f"line {first + i}"
                raise DyncompInputError(f"{path}: {w}, column {tspec['column']!r}: {e}") from None
        conv.append(
            f"time {tspec['column']!r}: ISO labels of {scale} -> t_s ({meta['import']['time']})"
        )
    else:
        t = _numbers(path, tc, tspec["column"], first, parquet)
        t, c = convert(t, tspec["unit"], "s", f"{path}: [time] unit")
        conv.append(f"time {tspec['column']!r} -> t_s" + (f": {c}" if c else " (s, elapsed)"))
    out: dict[str, np.ndarray] = {"t_s": t}
    for name, cs in spec["columns"].items():
        vals = _numbers(path, col(cs["column"], f"[columns] {name}"), cs["column"], first, parquet)
        schema_unit = _column_unit(name)
        if schema_unit is None:  # an extra without a unit suffix: carried as it is
            out[name] = vals
            unit = cs.get("unit", units.get(cs["column"], ""))
            conv.append(
                f"{cs['column']!r} -> {name} (extra, unconverted"
                + (f", unit {unit})" if unit else ")")
            )
            continue
        unit = cs.get("unit", units.get(cs["column"], schema_unit))
        unit = trick_unit_to_pint(unit) if unit in _TRICK_ONLY or _looks_trick(unit) else unit
        vals, c = convert(
            vals, unit, schema_unit, f"{path}: [columns] {name} (column {cs['column']!r})"
        )
        out[name] = vals
        conv.append(f"{cs['column']!r} -> {name}" + (f": {c}" if c else ""))
    att = spec.get("attitude", {})
    qn = [f"q_j2000_body_{c}" for c in "sxyz"]
    order = att.get("quaternion_order", "scalar_first")
    if "quaternion_columns" in att:
        # four source columns in the file's order; quaternion_order says where the scalar is
        q = np.column_stack(
            [
                _numbers(path, col(c, "[attitude] quaternion_columns"), c, first, parquet)
                for c in att["quaternion_columns"]
            ]
        )
        q, c = quaternion_to_schema(
            q, order, att.get("quaternion_maps", "j2000_to_body"), str(path)
        )
        conv.append(f"quaternion from columns {att['quaternion_columns']} ({order})")
        conv.extend(c)
        out.update({n: q[:, k] for k, n in enumerate(qn)})
    elif all(n in out for n in qn):
        # mapped by meaning in [columns]: only the direction can still differ
        q = np.column_stack([out[n] for n in qn])
        q, c = quaternion_to_schema(
            q, "scalar_first", att.get("quaternion_maps", "j2000_to_body"), str(path)
        )
        conv.append("quaternion components mapped by name in [columns]")
        conv.extend(c)
        out.update({n: q[:, k] for k, n in enumerate(qn)})
    if all(n in out for n in qn):
        q = np.column_stack([out[n] for n in qn])
        q, flips = sign_continuity(q)
        conv.append(f"quaternion sign continuity: {flips} row(s) negated")
        out.update({n: q[:, k] for k, n in enumerate(qn)})
    Tn = mat_columns("T_j2000_body")
    if all(n in out for n in Tn):
        T = np.stack([out[n] for n in Tn], axis=1).reshape(-1, 3, 3)
        T, c = matrix_to_schema(T, att.get("matrix_maps", "j2000_to_body"), str(path))
        conv.extend(c)
        out.update({n: T.reshape(-1, 9)[:, k] for k, n in enumerate(Tn)})
    log = FederateLog(columns=out, meta=meta, source=str(path))
    validate_log(log, path)
    return log


def _column_unit(name: str) -> str | None:
    """Unit of a schema column, or of an ``x_`` extra from its unit suffix (``x_v_mps`` ->
    m/s); None for an extra without a known suffix."""
    from dyncomp.logio import _UNIT_SUFFIXES

    if name in COLUMNS:
        return COLUMNS[name][1]
    return _UNIT_SUFFIXES.get(name.rsplit("_", 1)[-1])


#: Trick unit strings that pint reads otherwise (or not at all)
_TRICK_ONLY = {
    "r": "rad",
    "d": "deg",
    "--": "dimensionless",
    "1": "dimensionless",
    "r/s": "rad/s",
    "d/s": "deg/s",
    "r/s2": "rad/s**2",
    "d/s2": "deg/s**2",
    "as": "arcsecond",
    "am": "arcminute",
    "rev": "revolution",
}


def _looks_trick(unit: str) -> bool:
    return bool(re.search(r"[a-zA-Z]\d", unit)) or unit.startswith("r/") or unit.startswith("d/")


def trick_unit_to_pint(unit: str) -> str:
    """Trick unit text -> pint text: ``r`` rad, ``d`` deg, ``m/s2`` m/s**2, ``N*m``, ``--``."""
    u = unit.strip()
    if u in _TRICK_ONLY:
        return _TRICK_ONLY[u]
    u = re.sub(r"(?<![a-zA-Z])r(?![a-zA-Z])", "rad", u)
    u = re.sub(r"(?<![a-zA-Z])d(?![a-zA-Z])", "deg", u)
    return re.sub(r"([a-zA-Z])(\d+)", r"\1**\2", u)


def import_mapped(path: str | Path, map_path: str | Path) -> FederateLog:
    """``dyncomp import csv FILE --map MAP.toml``."""
    path = Path(path)
    spec = load_map(map_path)
    cols, units, where = read_table(path)
    fmt = "mapped Parquet" if "parquet" in where else "mapped CSV"
    log = build_log(path, cols, units, where, spec, f"{fmt} (map {Path(map_path).name})")
    return log


__all__ = [
    "build_log",
    "convert",
    "import_mapped",
    "load_map",
    "read_table",
    "trick_unit_to_pint",
    "unit_factor",
]
