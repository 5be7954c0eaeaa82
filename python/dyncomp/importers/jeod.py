"""JEOD / Trick ASCII logs of SIM_dyncomp -> federate logs (LOG_SCHEMA.md).

Three kinds (dyncomp/data/jeod/COLUMNS.md):

* ``state`` (``*_log_state_ASCII.csv``): composite-body state, J2000; quaternion and
  T_parent_this are already the schema's conventions (left-transformation, scalar first;
  v_body = T v_inertial).
* ``earth_rnp`` (``*_log_Earth_RNP_ascii.csv``): JEOD stores P, N, R **transposed**; they
  are transposed back. ``Tpfix`` (J2000 -> Earth-fixed) is conventional already.
  ``eq_equi`` is in seconds of time and becomes radians (x 2π / 86400).
* ``aero`` (``*_log_aero.csv``): drag force/torque (structural frame) and density.

Every conversion is recorded in ``meta["import"]["conversions"]``. A file that keeps only
windows of rows of the full log (the shipped reference files, dyncomp/data/jeod: ~41 of 481 rows in five windows,
first and last rows of the run included) is marked ``meta["import"]["sampling"]``; the
comparison then accepts that the common rows do not cover every log time of the run.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np

from dyncomp import DyncompInputError
from dyncomp.logio import (
    COLUMN_INFO,
    SCHEMA_VERSION,
    ColumnError,
    FederateLog,
    _decode_text,
    check_input_file,
    csv_rows,
    mat_columns,
    parse_number,
    validate_columns,
    validate_log,
    vec_columns,
)
from dyncomp.timegrid import common_time_indices

JEOD_FEDERATE = "jeod"
JEOD_VERSION = "5.x (as built, GGM05C)"
JEOD_EPOCH_UTC = "2007-11-20T00:00:00Z"  # SCENARIOS.md sec. 2
JEOD_TAI_MINUS_UTC_S = 32.0  # SCENARIOS.md sec. 2 (override value)
JEOD_UT1_MINUS_UTC_S = -0.469  # SCENARIOS.md sec. 2: UT1 = TAI - 32.469 s
JEOD_EULER_SEQUENCES = {"lvlh": "pitch_yaw_roll", "j2000": "roll_pitch_yaw"}  # sec. 11
# SCENARIOS.md sec. 4 (JEOD data files, GGM05C as built); these are the documented values of
# the build, not numbers read from the imported file.
JEOD_CONSTANTS = {
    "mu_earth_m3ps2": 3.986004415e14,
    "r_ref_gravity_m": 6378136.3,
    "r_eq_earth_m": 6378137.0,
    "flattening_inv_earth": 298.257223563,
    "omega_earth_radps": 7.292115146706388e-5,
    "mu_sun_m3ps2": 1.32712440e20,
    "mu_moon_m3ps2": 4.902801076e12,
}

#: seconds of time -> radians (24 h of time = 2π)
SEC_OF_TIME_TO_RAD = 2.0 * math.pi / 86400.0

_STATE_MAP = {
    "t": "t_s",
    **dict(zip(("r_x", "r_y", "r_z"), vec_columns("r_j2000", "m"), strict=True)),
    **dict(zip(("v_x", "v_y", "v_z"), vec_columns("v_j2000", "mps"), strict=True)),
    "q_s": "q_j2000_body_s",
    "q_x": "q_j2000_body_x",
    "q_y": "q_j2000_body_y",
    "q_z": "q_j2000_body_z",
    **{f"T{i}{j}": f"T_j2000_body_{i}{j}" for i in range(3) for j in range(3)},
    **dict(zip(("w_x", "w_y", "w_z"), vec_columns("w_body", "radps"), strict=True)),
    **dict(zip(("a_x", "a_y", "a_z"), vec_columns("a_j2000", "mps2"), strict=True)),
    **dict(zip(("ng_x", "ng_y", "ng_z"), vec_columns("a_nongrav_j2000", "mps2"), strict=True)),
    **dict(zip(("ang_x", "ang_y", "ang_z"), vec_columns("wdot_body", "radps2"), strict=True)),
}
_AERO_MAP = {
    "t": "t_s",
    **dict(zip(("r_x", "r_y", "r_z"), vec_columns("r_j2000", "m"), strict=True)),
    **dict(zip(("v_x", "v_y", "v_z"), vec_columns("v_j2000", "mps"), strict=True)),
    **dict(zip(("Faero_x", "Faero_y", "Faero_z"), vec_columns("f_aero_struct", "N"), strict=True)),
    **dict(
        zip(("Taero_x", "Taero_y", "Taero_z"), vec_columns("tau_aero_struct", "Nm"), strict=True)
    ),
    "rho": "rho_kgpm3",
}
_RNP_SCALARS = {
    "t": "t_s",
    "nut_lon": "dpsi_rad",
    "nut_obl": "deps_rad",
    "eq_equi": "eqeq_rad",
    "theta_gast": "gast_rad",
}
_RNP_HEADER = set(_RNP_SCALARS) | {
    f"{m}{i}{j}" for m in ("Tpfix", "R", "N", "P") for i in range(3) for j in range(3)
}
_KINDS = {"state": set(_STATE_MAP), "earth_rnp": _RNP_HEADER, "aero": set(_AERO_MAP)}

# derivative groups JEOD may log at t = 0 before computing them (COLUMNS.md)
_DERIV_GROUPS = {
    "trans_accel": vec_columns("a_j2000", "mps2"),
    "non_grav_accel": vec_columns("a_nongrav_j2000", "mps2"),
    "rot_accel": vec_columns("wdot_body", "radps2"),
}


#: Trick's unit spellings (``name {unit}`` in the header of a DRAscii CSV; older Trick wrote
#: "M" for metres, "d" for degrees, "r" for radians, "--" for no unit; Trick 17+ writes
#: udunits names) -> the same unit for pint. A unit not listed is refused, never guessed.
TRICK_UNITS: dict[str, str] = {
    "--": "dimensionless",
    "1": "dimensionless",
    "s": "second",
    "sec": "second",
    "ms": "millisecond",
    "min": "minute",
    "hr": "hour",
    "day": "day",
    "m": "meter",
    "M": "meter",
    "km": "kilometer",
    "ft": "foot",
    "m/s": "meter/second",
    "M/s": "meter/second",
    "km/s": "kilometer/second",
    "ft/s": "foot/second",
    "m/s2": "meter/second**2",
    "M/s2": "meter/second**2",
    "m/s^2": "meter/second**2",
    "km/s2": "kilometer/second**2",
    "ft/s2": "foot/second**2",
    "r": "radian",
    "rad": "radian",
    "d": "degree",
    "deg": "degree",
    "degree": "degree",
    "r/s": "radian/second",
    "rad/s": "radian/second",
    "d/s": "degree/second",
    "deg/s": "degree/second",
    "degree/s": "degree/second",
    "r/s2": "radian/second**2",
    "rad/s2": "radian/second**2",
    "d/s2": "degree/second**2",
    "deg/s2": "degree/second**2",
    "degree/s2": "degree/second**2",
    "N": "newton",
    "kN": "kilonewton",
    "lbf": "pound_force",
    "N*m": "newton*meter",
    "N.m": "newton*meter",
    "N-m": "newton*meter",
    "kg/m3": "kilogram/meter**3",
    "kg/m^3": "kilogram/meter**3",
    "K": "kelvin",
}

_UNIT_RE = re.compile(r"^(.*?)\s*\{([^{}]*)\}\s*$")
_UREG = None


def _ureg():
    global _UREG
    if _UREG is None:
        import pint

        _UREG = pint.UnitRegistry()
    return _UREG


def _split_unit(cell: str) -> tuple[str, str | None]:
    """``"r_x {km}"`` -> ("r_x", "km"); a name without braces has no unit."""
    m = _UNIT_RE.match(cell.strip())
    if m is None:
        return cell.strip(), None
    return m.group(1).strip(), m.group(2).strip()


def _read_trick_csv(
    path: Path,
) -> tuple[list[str], list[str | None], np.ndarray, list[int], int]:
    """Header names, their ``{unit}`` annotations (None where absent), the data and the
    file's line number of every data row and of the header; blank lines are skipped, a UTF-8 byte-order mark
    is accepted, and every message names the file's own line number and column."""
    check_input_file(path)
    text = _decode_text(path.read_bytes(), path)
    numbered = [(ln, row) for ln, row in csv_rows(text, path) if any(c.strip() for c in row)]
    if not numbered:
        raise DyncompInputError(f"{path}: empty file")
    head_line, head_row = numbered[0]
    split = [_split_unit(h) for h in head_row]
    header = [h for h, _ in split]
    units = [u for _, u in split]
    first: dict[str, int] = {}
    for j, h in enumerate(header):
        if h in first:
            raise DyncompInputError(
                f"{path}: header (line {head_line}): column {h!r} appears twice (columns "
                f"{first[h] + 1} and {j + 1}); every column name must be unique"
            )
        first[h] = j
    if len(numbered) == 1:
        raise DyncompInputError(
            f"{path}: header (line {head_line}) but no data rows: the log is empty (the run "
            "wrote no row, or the file was cut after its header)"
        )
    data = np.empty((len(numbered) - 1, len(header)))
    lines = []
    for i, (line_no, row) in enumerate(numbered[1:]):
        where = f"line {line_no} (data row {i + 1})"
        lines.append(line_no)
        if len(row) != len(header):
            raise DyncompInputError(
                f"{path}: {where}, column {header[min(len(row), len(header) - 1)]!r}: "
                f"{len(row)} cells, expected {len(header)} (truncated line?)"
            )
        for j, c in enumerate(row):
            try:
                data[i, j] = parse_number(c)
            except ValueError:
                raise DyncompInputError(
                    f"{path}: {where}, column {header[j]!r}: {c[:40]!r} is not a number"
                ) from None
            if abs(data[i, j]) > IMPLAUSIBLE_ABS:
                raise DyncompInputError(
                    f"{path}: {where}, column {header[j]!r}: {c[:40]!r} is not a plausible "
                    f"value of an Earth-orbit run (|x| > {IMPLAUSIBLE_ABS:g}: the Sun is at "
                    "1.5e11 m; a damaged or mis-scaled file?)"
                )
    return header, units, data, lines, head_line


#: no logged quantity of a SIM_dyncomp run comes near this magnitude in any unit JEOD logs
#: (the Sun's distance is 1.5e11 m); a larger number is damage, not data
IMPLAUSIBLE_ABS = 1e15


def _convert_units(
    path: Path,
    header: list[str],
    units: list[str | None],
    data: np.ndarray,
    targets: dict,
    head_line: int = 1,
) -> list[dict]:
    """Convert every annotated column to the unit its schema column wants (in place);
    returns one record per column whose unit changed. ``targets``: JEOD name -> pint unit of
    the schema column. Unknown units and units of the wrong dimension are refused."""
    records = []
    for j, (name, unit) in enumerate(zip(header, units, strict=True)):
        if unit is None or name not in targets:
            continue
        pint_unit = TRICK_UNITS.get(unit)
        if pint_unit is None:
            raise DyncompInputError(
                f"{path}: header (line {head_line}), column {j + 1} {name!r}: unit {unit!r} is "
                f"not one dyncomp knows (known Trick units: {', '.join(TRICK_UNITS)}); convert the column or ask "
                "for the unit to be added to TRICK_UNITS"
            )
        want = targets[name]
        if pint_unit == want:
            continue
        ureg = _ureg()
        try:
            factor = float(ureg.Quantity(1.0, pint_unit).to(want).magnitude)
            offset = float(ureg.Quantity(0.0, pint_unit).to(want).magnitude)
            if factor == 1.0 and offset == 0.0:
                continue  # the same unit spelled differently
            data[:, j] = ureg.Quantity(data[:, j], pint_unit).to(want).magnitude
        except Exception as e:  # pint.DimensionalityError and friends
            raise DyncompInputError(
                f"{path}: header (line {head_line}), column {j + 1} {name!r}: unit {unit!r} "
                f"({pint_unit}) cannot be converted to {want} ({type(e).__name__}); wrong unit for this column"
            ) from None
        records.append(
            {
                "column": name,
                "from_unit": unit,
                "pint_unit": pint_unit,
                "to_unit": want,
                "factor": factor,
            }
        )
    return records


def _check_scenario(scenario: str, path: Path) -> dict:
    """The catalogue's logging settings of ``scenario``; unknown ids are refused."""
    from dyncomp.catalogue import list_scenarios, load_scenario

    known = [info.id for info in list_scenarios()]
    if scenario not in known:
        hint = next((k for k in known if k.upper() == scenario.strip().upper()), None)
        raise DyncompInputError(
            f"{path}: scenario {scenario!r} is not in the catalogue"
            + (f" (did you mean {hint!r}?)" if hint else "")
            + f"; known ids: {', '.join(known)}"
        )
    return dict(load_scenario(scenario).settings["logging"])


def _sampling(t: np.ndarray, logging: dict) -> dict | None:
    """Describe a log that keeps windows of the rows of the full log of the run: every row on
    the run's log grid, the first and last rows of the run present, rows missing in between.
    None for a complete log and for one that does not reach the end of the run (truncated:
    that one the comparison must report as incomplete)."""
    duration, step = float(logging["duration_s"]), float(logging["log_interval_s"])
    n_full = round(duration / step) + 1
    k = t / step
    on_grid = bool(np.all(np.abs(k - np.round(k)) <= 1e-9 * np.maximum(1.0, np.abs(k))))
    if not on_grid or len(t) >= n_full or abs(t[0]) > 1e-9 or abs(t[-1] - duration) > 1e-9:
        return None
    breaks = np.flatnonzero(np.diff(t) > 1.5 * step)
    starts = np.concatenate([[0], breaks + 1])
    ends = np.concatenate([breaks, [len(t) - 1]])
    windows = [[float(t[a]), float(t[b])] for a, b in zip(starts, ends, strict=True)]
    return {
        "description": f"windows of the full {step:g}-s log",
        "rows": len(t),
        "rows_full": int(n_full),
        "log_interval_s": step,
        "windows_s": windows,
    }


def detect_kind(header: list[str], path: str | Path = "<file>") -> str:
    """Kind of a JEOD ASCII log from its header: 'state', 'earth_rnp' or 'aero'."""
    hs = set(header)
    for kind, want in _KINDS.items():
        if hs == want:
            return kind
    best = min(_KINDS, key=lambda k: len(_KINDS[k] ^ hs))
    miss = sorted(_KINDS[best] - hs)
    extra = sorted(hs - _KINDS[best])
    raise DyncompInputError(
        f"{path}: header is not a known JEOD SIM_dyncomp log (closest: {best!r}; "
        f"missing columns {miss or 'none'}, unexpected columns {extra or 'none'})"
    )


def _base_meta(scenario: str, path: Path, kind: str) -> dict:
    return {
        "schema_version": SCHEMA_VERSION,
        "federate": JEOD_FEDERATE,
        "federate_version": JEOD_VERSION,
        "scenario": scenario,
        "epoch_utc": JEOD_EPOCH_UTC,
        "tai_minus_utc_s": JEOD_TAI_MINUS_UTC_S,
        "ut1_minus_utc_s": JEOD_UT1_MINUS_UTC_S,
        "models": {
            "source": "JEOD 5.x verif/SIM_dyncomp as built (settings: SCENARIOS.md sec. 12)",
            "earth_gravity_field": "GGM05C",
        },
        "euler_sequences": dict(JEOD_EULER_SEQUENCES),
        "constants": dict(JEOD_CONSTANTS),
        "import": {
            "source_format": f"JEOD/Trick ASCII CSV ({kind})",
            "kind": kind,
            "file": path.name,
            "conversions": [],
            "constants_source": "SCENARIOS.md sec. 4 (values of the JEOD build, not logged "
            "in this file); constants_end not available",
        },
    }


def _quat_continuity(t: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, list[int]]:
    """Flip rows so that consecutive quaternions of one contiguous stretch of the log (rows at
    most 1.5 median steps apart) have a non-negative dot product; across gaps (the reference
    files keep windows of rows) the sign is left as logged."""
    q = q.copy()
    flipped: list[int] = []
    if len(t) < 2:
        return q, flipped
    max_gap = 1.5 * float(np.median(np.diff(t)))
    for i in range(1, len(q)):
        if t[i] - t[i - 1] <= max_gap and float(np.dot(q[i], q[i - 1])) < 0.0:
            q[i] = -q[i]
            flipped.append(i + 1)
    return q, flipped


_SOURCE_MAPS: dict[str, dict[str, str]] = {
    "state": _STATE_MAP,
    "aero": _AERO_MAP,
    "earth_rnp": {
        **_RNP_SCALARS,
        **{f"Tpfix{i}{j}": f"T_j2000_to_ecef_{i}{j}" for i in range(3) for j in range(3)},
        # P, N, R are stored transposed: JEOD's M{j}{i} is the schema's M_{i}{j}
        **{f"{m}{j}{i}": f"{m}_{i}{j}" for m in "PNR" for i in range(3) for j in range(3)},
    },
}


def _units_note(units: list[str | None], records: list[dict]) -> str:
    if all(u is None for u in units):
        return (
            "units: no {unit} annotations in the header; JEOD's documented units assumed (SI, "
            "eq_equi in seconds of time)"
        )
    if not records:
        return "units: every {unit} annotation is already the schema's unit; nothing converted"
    return "units converted (pint): " + ", ".join(
        f"{r['column']} {r['from_unit']} -> {r['to_unit']} (x {r['factor']!r})" for r in records
    )


def _source_error(
    e: ColumnError, path: Path, lines: list[int], src_to_dst: dict[str, str]
) -> DyncompInputError:
    """A value error of the imported columns, worded with the file's line and JEOD column."""
    src = next((k for k, v in src_to_dst.items() if v == e.column), e.column)
    if e.row is None or e.row >= len(lines):
        return DyncompInputError(f"{path}: column {src!r} ({e.column}): {e.problem}")
    return DyncompInputError(
        f"{path}: line {lines[e.row]} (data row {e.row + 1}), column {src!r} (schema "
        f"{e.column}): {e.problem}"
    )


def _validate_source(
    cols: dict[str, np.ndarray], path: Path, lines: list[int], src_to_dst: dict[str, str]
) -> None:
    try:
        validate_columns(cols, path)
    except ColumnError as e:
        raise _source_error(e, path, lines, src_to_dst) from None


def import_jeod_csv(path: str | Path, scenario: str, kind: str | None = None) -> FederateLog:
    """Import one JEOD SIM_dyncomp ASCII log; ``kind`` None = detect from the header."""
    path = Path(path)
    if not scenario or not isinstance(scenario, str):
        raise DyncompInputError(f"{path}: a scenario id is required (e.g. RUN_3B)")
    logging = _check_scenario(scenario, path)
    header, units, data, lines, head_line = _read_trick_csv(path)
    detected = detect_kind(header, path)
    if kind is not None and kind != detected:
        raise DyncompInputError(
            f"{path}: kind {kind!r} requested but the header is that of a {detected!r} log"
        )
    kind = detected
    src_to_dst = _SOURCE_MAPS[kind]
    targets = {src: COLUMN_INFO[dst].pint_unit for src, dst in src_to_dst.items()}
    eq_unit = units[header.index("eq_equi")] if "eq_equi" in header else None
    eq_as_angle = eq_unit in ("r", "rad", "d", "deg", "degree")
    if "eq_equi" in targets:
        # JEOD logs the equation of the equinoxes in seconds of time: a time unit converts to
        # seconds (then x 2 pi / 86400 below), an angle unit straight to radians
        targets["eq_equi"] = "radian" if eq_as_angle else "second"
    unit_records = _convert_units(path, header, units, data, targets, head_line)
    raw = {h: data[:, j] for j, h in enumerate(header)}
    meta = _base_meta(scenario, path, kind)
    conv: list[str] = meta["import"]["conversions"]
    conv.append(_units_note(units, unit_records))
    meta["import"]["unit_conversions"] = unit_records
    cols: dict[str, np.ndarray] = {}
    if kind == "state":
        for src, dst in _STATE_MAP.items():
            cols[dst] = raw[src].copy()
        conv.append("column renames to schema names")
        _validate_source(cols, path, lines, src_to_dst)
        q = np.column_stack([cols[f"q_j2000_body_{c}"] for c in "sxyz"])
        q, flipped = _quat_continuity(cols["t_s"], q)
        for k, c in enumerate("sxyz"):
            cols[f"q_j2000_body_{c}"] = q[:, k]
        conv.append(
            "quaternion Q_parent_this kept (already left-transformation, scalar first); sign "
            "continuity enforced within contiguous stretches (q -> -q where the dot product "
            "with the previous row, at most 1.5 log steps earlier, is negative; across gaps "
            f"the logged sign is kept): {len(flipped)} row(s) flipped"
            + (f" (data rows {flipped})" if flipped else "")
        )
        meta["import"]["quaternion_rows_flipped"] = flipped
        conv.append("T_parent_this kept as T_j2000_body (v_body = T v_inertial)")
        t0_zero = []
        if len(cols["t_s"]) > 1 and cols["t_s"][0] == 0.0:
            # a derivative component that is exactly 0 at t = 0 but not at the next row was
            # logged before JEOD computed it (COLUMNS.md); a group all zero at t = 0 is
            # flagged whole
            for jeod_name, names in _DERIV_GROUPS.items():
                at0 = np.array([cols[n][0] for n in names])
                nxt = np.array([cols[n][1] for n in names])
                if np.all(at0 == 0.0) and np.any(nxt != 0.0):
                    bad = list(names)
                else:
                    bad = [n for n, a0, a1 in zip(names, at0, nxt, strict=True) if a0 == 0 != a1]
                if bad:
                    t0_zero.extend(bad)
                    conv.append(
                        f"{jeod_name}: {', '.join(bad)} zero at t = 0 but not at the next row "
                        "(JEOD logs derivatives before computing them): row kept, cells "
                        "flagged in import.unset_at_t0 (the comparison skips them)"
                    )
            if not t0_zero:
                conv.append(
                    "t = 0 derivative row checked (trans_accel, non_grav_accel, rot_accel): no "
                    "component is zero at t = 0 while non-zero at the next row; nothing flagged"
                )
        meta["import"]["unset_at_t0"] = {"time_s": 0.0, "columns": t0_zero}
    elif kind == "aero":
        for src, dst in _AERO_MAP.items():
            cols[dst] = raw[src].copy()
        conv.append(
            "column renames: Faero -> f_aero_struct_N, Taero -> tau_aero_struct_Nm (structural "
            "frame, as JEOD's aero_drag.aero_force), rho -> rho_kgpm3"
        )
    else:  # earth_rnp
        for src, dst in _RNP_SCALARS.items():
            cols[dst] = raw[src].copy()
        if not eq_as_angle:
            cols["eqeq_rad"] = cols["eqeq_rad"] * SEC_OF_TIME_TO_RAD
            conv.append("eq_equi: seconds of time -> rad (x 2*pi/86400)")
        for i in range(3):
            for j in range(3):
                cols[f"T_j2000_to_ecef_{i}{j}"] = raw[f"Tpfix{i}{j}"].copy()
                for m in ("P", "N", "R"):
                    # JEOD's earth.rnp.{P,N,R}J2000.rotation is the transpose
                    cols[f"{m}_{i}{j}"] = raw[f"{m}{j}{i}"].copy()
        conv.append("P, N, R: JEOD stores them transposed -> transposed back to conventional")
        conv.append("Tpfix -> T_j2000_to_ecef unchanged (already conventional, J2000 -> ECEF)")
        conv.append("nut_lon -> dpsi_rad, nut_obl -> deps_rad, theta_gast -> gast_rad")
    if kind != "state":
        _validate_source(cols, path, lines, src_to_dst)
    sampling = _sampling(cols["t_s"], logging)
    if sampling is not None:
        meta["import"]["sampling"] = sampling
        conv.append(
            f"sampled file: {sampling['rows']} of the {sampling['rows_full']} rows of the full "
            f"log, {sampling['description']} "
            + ", ".join(f"{a:g}-{b:g} s" for a, b in sampling["windows_s"])
        )
    log = FederateLog(columns=cols, meta=meta, source=str(path))
    try:
        validate_log(log, path)
    except ColumnError as e:
        raise _source_error(e, path, lines, src_to_dst) from None
    return log


def merge_logs(a: FederateLog, b: FederateLog, rtol: float = 1e-12) -> FederateLog:
    """Join two logs of the same run on their common times (inner join, |Δt| ≤ 1e-9 s).

    Columns present in both must agree to ``rtol`` (relative, absolute for zeros) on every
    common row, else the merge is refused naming the column and time.
    """
    sa, sb = a.meta.get("scenario"), b.meta.get("scenario")
    if sa != sb:
        raise DyncompInputError(
            f"{a.source} / {b.source}: cannot merge logs of different scenarios ({sa} vs {sb})"
        )
    ia, ib = common_time_indices(a.t, b.t)
    if ia.size == 0:
        raise DyncompInputError(f"{a.source} / {b.source}: no common times to merge on")
    cols = {n: v[ia].copy() for n, v in a.columns.items()}
    for n, v in b.columns.items():
        vb = v[ib]
        if n in cols:
            if n == "t_s":
                continue
            va = cols[n]
            bad = np.flatnonzero(np.abs(va - vb) > rtol * np.maximum(np.abs(va), np.abs(vb)))
            if bad.size:
                k = int(bad[0])
                raise DyncompInputError(
                    f"{a.source} / {b.source}: column {n!r} differs at t = {cols['t_s'][k]} s "
                    f"({va[k]!r} vs {vb[k]!r}); not logs of the same run?"
                )
        else:
            cols[n] = vb.copy()
    meta = {k: v for k, v in a.meta.items() if k != "import"}
    imports = []
    for m in (a.meta, b.meta):
        imp = m.get("import")
        if imp is None:
            continue
        imports.extend(imp.get("parts", [imp]))
    meta["import"] = {
        "source_format": "merge of " + " + ".join(p.get("source_format", "?") for p in imports),
        "file": " + ".join(p.get("file", "?") for p in imports),
        "conversions": [
            f"inner join on common times (|dt| <= 1e-9 s): {ia.size} rows "
            f"({len(a)} in {Path(a.source).name or 'A'}, {len(b)} in {Path(b.source).name or 'B'})"
        ]
        + [f"{p.get('file', '?')}: {c}" for p in imports for c in p.get("conversions", [])],
        "parts": imports,
        "unset_at_t0": {
            "time_s": 0.0,
            "columns": sorted(
                {c for p in imports for c in p.get("unset_at_t0", {}).get("columns", [])}
            ),
        },
    }
    sampled = [p["sampling"] for p in imports if p.get("sampling")]
    if sampled:
        step = float(sampled[0]["log_interval_s"])
        duration = step * (int(sampled[0]["rows_full"]) - 1)
        merged = _sampling(cols["t_s"], {"duration_s": duration, "log_interval_s": step})
        if merged is not None:
            meta["import"]["sampling"] = merged
    log = FederateLog(columns=cols, meta=meta, source=f"{a.source}+{b.source}")
    validate_log(log, log.source)
    return log


__all__ = ["SEC_OF_TIME_TO_RAD", "detect_kind", "import_jeod_csv", "mat_columns", "merge_logs"]
