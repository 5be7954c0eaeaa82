"""Trick data recordings -> pyarrow tables and federate logs.

Formats (Trick's "Data Record" documentation):

* **binary** ``.trk`` (DRBinary): the 10-byte magic ``Trick-<vv>-<e>`` (``vv`` = ``07`` or
  ``10``, ``e`` = ``L`` little- or ``B`` big-endian), a 32-bit count of recorded variables,
  then per variable its name, its unit (each a 32-bit length and the characters), its type
  code and its size in bytes (32-bit each); then fixed-size records, one value per variable in
  that order. Type codes differ between Trick 07 and Trick 10 (tables below); bitfields are
  recorded as the extracted value in an integer of the variable's size.
* **ASCII** ``.csv`` (DRAscii): header ``name {unit},...``, one line per record.
* **HDF5** (DRHDF5, read with h5py): ``/header/param_names``, ``param_units``, ``param_types``
  and one dataset per variable named after it.

:func:`read_trk`, :func:`read_trick_csv`, :func:`read_trick_hdf5` return a ``pyarrow.Table``
with the Trick names as column names and the units (and Trick types) in the field metadata;
:func:`import_trick` maps the variables to schema columns with the ``jeod`` preset (JEOD's
SIM_dyncomp variable names) or a map TOML (:mod:`dyncomp.importers.mapped`).
"""

from __future__ import annotations

import re
import struct
from pathlib import Path
from typing import Any

import numpy as np

from dyncomp import DyncompInputError
from dyncomp.logio import FederateLog, vec_columns

#: Trick 10 type code -> (name, numpy kind: i signed, u unsigned, f float, b bool)
TRICK10_TYPES = {
    1: ("char", "i"),
    2: ("unsigned char", "u"),
    4: ("short", "i"),
    5: ("unsigned short", "u"),
    6: ("int", "i"),
    7: ("unsigned int", "u"),
    8: ("long", "i"),
    9: ("unsigned long", "u"),
    10: ("float", "f"),
    11: ("double", "f"),
    12: ("bitfield", "i"),
    13: ("unsigned bitfield", "u"),
    14: ("long long", "i"),
    15: ("unsigned long long", "u"),
    17: ("bool", "b"),
    21: ("enum", "i"),
}
#: Trick 07 type code -> (name, kind)
TRICK07_TYPES = {
    0: ("char", "i"),
    1: ("unsigned char", "u"),
    3: ("short", "i"),
    4: ("unsigned short", "u"),
    5: ("int", "i"),
    6: ("unsigned int", "u"),
    7: ("long", "i"),
    8: ("unsigned long", "u"),
    9: ("float", "f"),
    10: ("double", "f"),
    11: ("bitfield", "i"),
    12: ("unsigned bitfield", "u"),
    13: ("long long", "i"),
    14: ("unsigned long long", "u"),
    17: ("bool", "b"),
}
_NOT_RECORDABLE = {
    "07": {2: "string (char*)"},
    "10": {
        3: "string (char*)",
        16: "FILE*",
        18: "wchar",
        19: "wstring",
        20: "void*",
        22: "structure",
    },
}
_MAX_PARAMS = 1_000_000
_MAX_TEXT = 65_536


def _field(pa: Any, name: str, typ: Any, unit: str, trick_type: str) -> Any:
    return pa.field(name, typ, metadata={"units": unit, "trick_type": trick_type})


def read_trk(path: str | Path) -> Any:
    """A Trick binary recording as a ``pyarrow.Table`` (one column per variable, Trick names,
    units in the field metadata ``units``); every refusal names the file and the byte offset."""
    import pyarrow as pa

    path = Path(path)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise DyncompInputError(f"{path}: file not found") from None
    m = re.fullmatch(rb"Trick-(\d\d)-([LB])", data[:10])
    if not m:
        raise DyncompInputError(f"{path}: byte 0: magic {data[:10]!r} is not Trick-<07|10>-<L|B>")
    ver, e = m.group(1).decode(), m.group(2).decode()
    if ver not in ("07", "10"):
        raise DyncompInputError(f"{path}: byte 6: Trick version {ver!r}: 07 or 10 are known")
    endian = "<" if e == "L" else ">"
    types = TRICK10_TYPES if ver == "10" else TRICK07_TYPES
    pos = 10

    def int32(what: str) -> int:
        nonlocal pos
        if pos + 4 > len(data):
            raise DyncompInputError(f"{path}: byte {pos}: file ends in the header ({what})")
        (v,) = struct.unpack_from(endian + "i", data, pos)
        pos += 4
        return v

    def text(what: str) -> str:
        nonlocal pos
        at = pos
        n = int32(f"length of {what}")
        if not 0 <= n <= _MAX_TEXT or pos + n > len(data):
            raise DyncompInputError(
                f"{path}: byte {at}: length {n} of {what} is impossible "
                "(wrong endianness or a damaged header?)"
            )
        raw = data[pos : pos + n]
        pos += n
        try:
            return raw.decode("ascii")
        except UnicodeDecodeError:
            raise DyncompInputError(f"{path}: byte {at + 4}: {what} is not ASCII text") from None

    nparams = int32("number of variables")
    if not 1 <= nparams <= _MAX_PARAMS:
        raise DyncompInputError(
            f"{path}: byte 10: {nparams} recorded variables is impossible "
            "(wrong endianness or a damaged header?)"
        )
    params = []
    for k in range(nparams):
        at = pos
        name = text(f"name of variable {k + 1}")
        unit = text(f"unit of {name!r}")
        tat = pos
        code = int32(f"type of {name!r}")
        size = int32(f"size of {name!r}")
        if code in _NOT_RECORDABLE[ver]:
            raise DyncompInputError(
                f"{path}: byte {tat}: variable {name!r}: type "
                f"{_NOT_RECORDABLE[ver][code]} (code {code}) has no fixed-size "
                "numeric value to read"
            )
        if code not in types:
            raise DyncompInputError(
                f"{path}: byte {tat}: variable {name!r}: unknown Trick-{ver} type code {code}"
            )
        tname, kind = types[code]
        ok = {"f": (4, 8), "b": (1,), "i": (1, 2, 4, 8), "u": (1, 2, 4, 8)}[kind]
        if size not in ok:
            raise DyncompInputError(
                f"{path}: byte {tat + 4}: variable {name!r}: size {size} is "
                f"impossible for a {tname}"
            )
        params.append((name, unit, code, tname, kind, size, at))
    names = [p[0] for p in params]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise DyncompInputError(f"{path}: variable {dup[0]!r} recorded twice")
    dtype = np.dtype(
        [
            (f"f{k}", endian + ("u1" if kind == "b" else f"{kind}{size}"))
            for k, (_n, _u, _c, _t, kind, size, _a) in enumerate(params)
        ]
    )
    rec = dtype.itemsize
    nbytes = len(data) - pos
    if nbytes % rec:
        whole = nbytes // rec
        raise DyncompInputError(
            f"{path}: byte {pos + whole * rec}: record {whole + 1} is truncated "
            f"({nbytes % rec} of {rec} bytes): the file ends inside a record"
        )
    arr = np.frombuffer(data, dtype=dtype, offset=pos, count=nbytes // rec)
    fields, columns = [], []
    for k, (name, unit, code, tname, kind, _size, _at) in enumerate(params):
        col = arr[f"f{k}"]
        if kind == "b":
            col = col.astype(bool)
            typ = pa.bool_()
        else:
            col = col.astype(col.dtype.newbyteorder("="))
            typ = pa.from_numpy_dtype(col.dtype)
        fields.append(_field(pa, name, typ, unit, f"{tname} (Trick-{ver} code {code})"))
        columns.append(pa.array(col, type=typ))
    meta = {b"trick_format": f"Trick-{ver}-{e} binary".encode(), b"file": path.name.encode()}
    return pa.Table.from_arrays(columns, schema=pa.schema(fields, metadata=meta))


def read_trick_csv(path: str | Path) -> Any:
    """A Trick ASCII recording (any simulation) as a ``pyarrow.Table`` of float64 columns
    (a single-character cell, Trick's char, becomes its code); units in the field metadata."""
    import pyarrow as pa

    from dyncomp.importers.mapped import _numbers, read_table

    path = Path(path)
    cols, units, where = read_table(path)
    fields, arrays = [], []
    for name, cells in cols.items():
        vals = _numbers(path, cells, name, where["first_line"], False)
        fields.append(_field(pa, name, pa.float64(), units.get(name, ""), "ascii"))
        arrays.append(pa.array(vals, type=pa.float64()))
    meta = {b"trick_format": b"Trick ASCII", b"file": path.name.encode()}
    return pa.Table.from_arrays(arrays, schema=pa.schema(fields, metadata=meta))


def read_trick_hdf5(path: str | Path) -> Any:
    """A Trick DRHDF5 recording (h5py) as a ``pyarrow.Table``."""
    import pyarrow as pa

    try:
        import h5py
    except ImportError:  # pragma: no cover - h5py is a dev dependency
        raise DyncompInputError(
            f"{path}: reading Trick HDF5 needs h5py (pip install h5py)"
        ) from None
    path = Path(path)
    try:
        f = h5py.File(path, "r")
    except (OSError, ValueError) as e:
        raise DyncompInputError(f"{path}: not a readable HDF5 file ({e})") from None
    with f:
        if "header" not in f or "param_names" not in f["header"]:
            raise DyncompInputError(
                f"{path}: no /header/param_names dataset (not a Trick DRHDF5 recording)"
            )

        def strings(key: str) -> list[str]:
            if key not in f["header"]:
                return []
            return [x.decode() if isinstance(x, bytes) else str(x) for x in f["header"][key][()]]

        names, units, types = strings("param_names"), strings("param_units"), strings("param_types")
        fields, arrays, n = [], [], None
        for k, name in enumerate(names):
            if name not in f:
                raise DyncompInputError(f"{path}: dataset {name!r} (parameter {k + 1}) missing")
            vals = np.asarray(f[name][()]).reshape(-1)
            if n is None:
                n = len(vals)
            elif len(vals) != n:
                raise DyncompInputError(
                    f"{path}: dataset {name!r}: {len(vals)} values, the first parameter has {n}"
                )
            vals = vals.astype(vals.dtype.newbyteorder("="))
            typ = pa.from_numpy_dtype(vals.dtype)
            unit = units[k] if k < len(units) else ""
            fields.append(_field(pa, name, typ, unit, types[k] if k < len(types) else "hdf5"))
            arrays.append(pa.array(vals, type=typ))
    meta = {b"trick_format": b"Trick HDF5", b"file": path.name.encode()}
    return pa.Table.from_arrays(arrays, schema=pa.schema(fields, metadata=meta))


def read_trick(path: str | Path) -> Any:
    """Dispatch on the file: ``Trick-`` magic -> binary, HDF5 signature -> HDF5, else ASCII."""
    path = Path(path)
    try:
        with path.open("rb") as fh:
            head = fh.read(8)
    except FileNotFoundError:
        raise DyncompInputError(f"{path}: file not found") from None
    if head.startswith(b"Trick-"):
        return read_trk(path)
    if head == b"\x89HDF\r\n\x1a\n":
        return read_trick_hdf5(path)
    return read_trick_csv(path)


# --------------------------------------------------------------------------------------
# JEOD preset and the import
# --------------------------------------------------------------------------------------

_CB = "vehicle.dyn_body.composite_body.state"
_DERIV = "vehicle.dyn_body.derivs"


def _vec_map(prefix: str, names: list[str]) -> dict[str, str]:
    return {f"{prefix}[{k}]": n for k, n in enumerate(names)}


#: JEOD SIM_dyncomp Trick variable -> schema column (data/jeod/COLUMNS.md). JEOD stores
#: earth.rnp.{P,N,R}J2000.rotation transposed: its element [i][j] is the conventional (j, i).
JEOD_PRESET: dict[str, str] = {
    "sys.exec.out.time": "t_s",
    **_vec_map(f"{_CB}.trans.position", vec_columns("r_j2000", "m")),
    **_vec_map(f"{_CB}.trans.velocity", vec_columns("v_j2000", "mps")),
    f"{_CB}.rot.Q_parent_this.scalar": "q_j2000_body_s",
    **_vec_map(
        f"{_CB}.rot.Q_parent_this.vector", ["q_j2000_body_x", "q_j2000_body_y", "q_j2000_body_z"]
    ),
    **{
        f"{_CB}.rot.T_parent_this[{i}][{j}]": f"T_j2000_body_{i}{j}"
        for i in range(3)
        for j in range(3)
    },
    **_vec_map(f"{_CB}.rot.ang_vel_this", vec_columns("w_body", "radps")),
    **_vec_map(f"{_DERIV}.trans_accel", vec_columns("a_j2000", "mps2")),
    **_vec_map(f"{_DERIV}.non_grav_accel", vec_columns("a_nongrav_j2000", "mps2")),
    **_vec_map(f"{_DERIV}.rot_accel", vec_columns("wdot_body", "radps2")),
    **_vec_map("vehicle.aero_drag.aero_force", vec_columns("f_aero_struct", "N")),
    **_vec_map("vehicle.aero_drag.aero_torque", vec_columns("tau_aero_struct", "Nm")),
    "vehicle.atmos_state.density": "rho_kgpm3",
    **{
        f"earth.planet.pfix.state.rot.T_parent_this[{i}][{j}]": f"T_j2000_to_ecef_{i}{j}"
        for i in range(3)
        for j in range(3)
    },
    **{
        f"earth.rnp.{m}J2000.rotation[{i}][{j}]": f"{m}_{j}{i}"
        for m in "PNR"
        for i in range(3)
        for j in range(3)
    },
}
PRESETS = {"jeod": JEOD_PRESET}


def _table_columns(table: Any) -> tuple[dict[str, np.ndarray], dict[str, str]]:
    cols, units = {}, {}
    for f in table.schema:
        cols[f.name] = np.asarray(table.column(f.name).to_numpy(zero_copy_only=False), dtype=float)
        md = f.metadata or {}
        units[f.name] = md.get(b"units", b"").decode()
    return cols, units


def preset_map(preset: str, names: list[str], path: Path) -> dict[str, Any]:
    """A map spec (as :func:`dyncomp.importers.mapped.load_map` returns) from a preset: the
    preset's variables present in the file, plus every column already named by the schema."""
    from dyncomp.logio import COLUMNS

    if preset not in PRESETS:
        raise DyncompInputError(f"preset {preset!r}: known presets {', '.join(PRESETS)}")
    table = PRESETS[preset]
    cols = {}
    for n in names:
        schema = table.get(n) or (n if n in COLUMNS else None)
        if schema and schema != "t_s":
            cols[schema] = {"column": n}
    time_col = next((n for n in names if table.get(n) == "t_s" or n == "t_s"), None)
    if time_col is None:
        raise DyncompInputError(f"{path}: preset {preset}: no time variable (sys.exec.out.time)")
    if not cols:
        raise DyncompInputError(
            f"{path}: preset {preset}: none of the file's variables is "
            f"one the preset knows ({', '.join(names[:8])} ...)"
        )
    return {
        "federate": "jeod" if preset == "jeod" else preset,
        "time": {"column": time_col, "unit": "s"},
        "columns": cols,
    }


def import_trick(
    path: str | Path,
    scenario: str,
    preset: str | None = None,
    map_path: str | Path | None = None,
    federate: str | None = None,
) -> FederateLog:
    """``dyncomp import trick FILE --scenario RUN_X (--preset jeod | --map MAP.toml)``."""
    from dyncomp.importers.mapped import build_log, load_map

    path = Path(path)
    if (preset is None) == (map_path is None):
        raise DyncompInputError(f"{path}: give one of --preset or --map")
    table = read_trick(path)
    cols, units = _table_columns(table)
    fmt = (table.schema.metadata or {}).get(b"trick_format", b"Trick").decode()
    if preset is not None:
        spec = preset_map(preset, list(cols), path)
        how = f"preset {preset}"
    else:
        spec = load_map(map_path, scenario_given=True)  # type: ignore[arg-type]
        how = f"map {Path(map_path).name}"  # type: ignore[arg-type]
    if federate:
        spec["federate"] = federate
    spec.setdefault("federate_version", "unknown (Trick recording)")
    log = build_log(
        path,
        cols,
        units,
        {"first_line": 2, "parquet": 1},
        spec,
        f"{fmt} ({how})",
        scenario=scenario,
    )
    conv = log.meta["import"]["conversions"]
    if preset == "jeod" and any(k.startswith("earth.rnp.") for k in cols):
        conv.append(
            "earth.rnp.{P,N,R}J2000.rotation: JEOD stores them transposed -> element "
            "[i][j] stored as the conventional (j, i)"
        )
    unused = sorted(
        set(cols) - {c["column"] for c in spec["columns"].values()} - {spec["time"]["column"]}
    )
    if unused:
        log.meta["import"]["unmapped_variables"] = unused
    return log


__all__ = [
    "JEOD_PRESET",
    "PRESETS",
    "import_trick",
    "read_trick",
    "read_trick_csv",
    "read_trick_hdf5",
    "read_trk",
]
