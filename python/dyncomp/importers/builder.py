"""Build a federate log from arrays, and the pieces every importer shares.

:func:`from_arrays` (attached as ``dyncomp.FederateLog.from_arrays``) is for teams that write logs
from a notebook: arrays by schema name (or vector / matrix / quaternion stacks by stem), the
conventions of the source, and the scenario id; the metadata (epoch, time offsets, Euler
sequences) comes from the catalogue, every conversion is recorded in ``meta["import"]``, and the
result is validated like a log read from disk.

The time helpers turn a calendar label of a time scale (UTC, TAI, TT, GPS, UT1, TDB) into the
scenario's elapsed seconds ``t_s`` with the catalogue's fixed offsets (TAI-UTC, UT1-UTC, TT-TAI),
in exact rational arithmetic: a label printed with n decimals gives the float nearest to its
decimal value, so a log exported and imported again keeps its times bit for bit.
"""

from __future__ import annotations

import datetime as _dt
import math
import re
from fractions import Fraction
from typing import Any

import numpy as np

from dyncomp import DyncompInputError
from dyncomp.logio import COLUMNS, SCHEMA_VERSION, FederateLog, mat_columns, validate_log

#: GPS time = TAI - 19 s (constant by definition)
GPS_MINUS_TAI_S = Fraction(-19)
TIME_SCALES = ("UTC", "TAI", "TT", "GPS", "UT1", "TDB")
QUATERNION_ORDERS = ("scalar_first", "scalar_last")
ROTATION_MAPS = ("j2000_to_body", "body_to_j2000")

_CAL = re.compile(
    r"^\s*(\d{4})-(\d{2})-(\d{2})[T ](\d{2}):(\d{2}):(\d{2}(?:\.\d*)?)\s*Z?\s*$", re.IGNORECASE
)
_DOY = re.compile(r"^\s*(\d{4})-(\d{3})T(\d{2}):(\d{2}):(\d{2}(?:\.\d*)?)\s*Z?\s*$", re.IGNORECASE)


# --------------------------------------------------------------------------------------
# scenario and time
# --------------------------------------------------------------------------------------


def scenario_info(scenario: str, where: str = "<input>") -> dict[str, Any]:
    """The catalogue's time settings, logging grid and Euler sequences of ``scenario``; an
    unknown id is refused (naming ``where``)."""
    from dyncomp.catalogue import list_scenarios, load_scenario

    if not scenario or not isinstance(scenario, str):
        raise DyncompInputError(f"{where}: a scenario id is required (e.g. RUN_2)")
    known = [info.id for info in list_scenarios()]
    if scenario not in known:
        hint = next((k for k in known if k.upper() == scenario.strip().upper()), None)
        raise DyncompInputError(
            f"{where}: scenario {scenario!r} is not in the catalogue"
            + (f" (did you mean {hint!r}?)" if hint else "")
            + f"; known ids: {', '.join(known)}"
        )
    s = load_scenario(scenario).settings
    t = s["time"]
    return {
        "id": scenario,
        "epoch_utc": t["epoch_utc"],
        "tai_minus_utc_s": t["tai_minus_utc_s"],
        "ut1_minus_utc_s": t["ut1_minus_utc_s"],
        "tt_minus_tai_s": t["tt_minus_tai_s"],
        "euler_sequences": dict(s["logging"]["euler_sequences"]),
        "duration_s": s["logging"]["duration_s"],
        "log_interval_s": s["logging"]["log_interval_s"],
    }


def _dec(x: float | int | str) -> Fraction:
    """Exact rational of a number as printed (``32.184`` -> 32184/1000, not the binary
    double)."""
    return Fraction(repr(x) if isinstance(x, float) else str(x))


def parse_calendar(text: str) -> tuple[int, Fraction]:
    """``YYYY-MM-DDThh:mm:ss[.f][Z]`` or ``YYYY-DDDThh:mm:ss[.f]`` -> (proleptic Gregorian day
    ordinal, seconds of day as an exact fraction). ValueError on anything else."""
    m = _CAL.match(text)
    if m:
        y, mo, d, hh, mi, ss = m.groups()
        day = _dt.date(int(y), int(mo), int(d)).toordinal()
    else:
        m = _DOY.match(text)
        if not m:
            raise ValueError(f"{text!r} is not a calendar time like 2007-11-20T00:01:00.000")
        y, doy, hh, mi, ss = m.groups()
        if not 1 <= int(doy) <= 366:
            raise ValueError(f"{text!r}: day of year {doy} out of range")
        day = _dt.date(int(y), 1, 1).toordinal() + int(doy) - 1
    h, mn, sec = int(hh), int(mi), Fraction(ss)
    if h > 23 or mn > 59 or sec >= 61:
        raise ValueError(f"{text!r}: time of day out of range")
    return day, Fraction(3600 * h + 60 * mn) + sec


def label_minus_epoch_s(text: str, epoch_utc: str) -> Fraction:
    """Calendar difference ``text - epoch_utc`` in seconds (86400 s a day: no leap second is
    inserted between the two, as in the catalogue's fixed TAI-UTC)."""
    d1, s1 = parse_calendar(text)
    d0, s0 = parse_calendar(epoch_utc)
    return Fraction(86400 * (d1 - d0)) + s1 - s0


def scale_offset_s(scale: str, info: dict[str, Any]) -> Fraction:
    """``scale - UTC`` in seconds with the catalogue's offsets (TDB: its TT part; the
    periodic TDB-TT term is applied by :func:`elapsed_s`)."""
    tai = _dec(info["tai_minus_utc_s"])
    tt = tai + _dec(info["tt_minus_tai_s"])
    return {
        "UTC": Fraction(0),
        "TAI": tai,
        "TT": tt,
        "TDB": tt,
        "GPS": tai + GPS_MINUS_TAI_S,
        "UT1": _dec(info["ut1_minus_utc_s"]),
    }[scale]


def elapsed_s(text: str, scale: str, info: dict[str, Any]) -> float:
    """Scenario elapsed seconds ``t_s`` of the calendar label ``text`` of time scale ``scale``:
    t_s = (label - epoch_utc) - (scale - UTC). ValueError for a bad label."""
    dt = label_minus_epoch_s(text, info["epoch_utc"]) - scale_offset_s(scale, info)
    if scale == "TDB":
        # TDB - TT at the geocentre (erfa.dtdb, Fairhead & Bretagnon), |.| < 1.7 ms; evaluated
        # at the TT of the label (the TDB-TT difference changes by < 1e-12 s over 2 ms)
        import erfa

        jd_tt = 2451545.0 + (float(dt) + _j2000_offset_tt(info)) / 86400.0
        dt -= Fraction(float(erfa.dtdb(jd_tt, 0.0, 0.0, 0.0, 0.0, 0.0)))
    return float(dt)


def _j2000_offset_tt(info: dict[str, Any]) -> float:
    """TT seconds from J2000.0 (2000-01-01T12:00:00 TT) to the scenario's t = 0."""
    base = label_minus_epoch_s(info["epoch_utc"], "2000-01-01T12:00:00")
    return float(base + scale_offset_s("TT", info))


def label_of(t_s: float, scale: str, info: dict[str, Any], decimals: int | None = None) -> str:
    """Inverse of :func:`elapsed_s` (UTC, TAI, TT, GPS, UT1): the calendar label of ``t_s``
    with every digit of its shortest decimal form (or ``decimals`` digits)."""
    if scale == "TDB":
        raise ValueError("labels in TDB are not written (use TT or TAI)")
    d0, s0 = parse_calendar(info["epoch_utc"])
    total = s0 + _dec(float(t_s)) + scale_offset_s(scale, info)
    days = math.floor(total / 86400)
    sod = total - 86400 * days
    date = _dt.date.fromordinal(d0 + days)
    h = int(sod // 3600)
    mi = int((sod - 3600 * h) // 60)
    sec = sod - 3600 * h - 60 * mi
    whole = int(sec)
    frac = sec - whole
    if decimals is None:
        digits = _fraction_digits(frac)
    else:
        digits = f"{round(frac * 10**decimals):0{decimals}d}" if decimals else ""
    tail = f".{digits}" if digits else ".0"
    return f"{date.isoformat()}T{h:02d}:{mi:02d}:{whole:02d}{tail}"


def _fraction_digits(frac: Fraction) -> str:
    """Decimal digits of a fraction with a terminating expansion (``Fraction('0.125')`` ->
    ``'125'``)."""
    k = 0
    while (frac * 10**k).denominator != 1:
        k += 1
        if k > 60:
            raise ValueError(f"{frac} has no short decimal form")
    return f"{int(frac * 10**k):0{k}d}".rstrip("0") if k else ""


_DECIMAL = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE]([+-]?\d{1,12}))?")


def decimal_scaled(text: str, factor_pow10: int) -> float:
    """``float(text) * 10**factor_pow10`` in exact decimal arithmetic (km -> m is exact on
    the printed digits). ValueError for a bad number."""
    s = text.strip()
    m = _DECIMAL.fullmatch(s)
    if m is None:
        raise ValueError(text)
    if m.group(1) and abs(int(m.group(1))) > 400:
        # beyond the float range: no 10**1e11 fraction (a hang); inf or 0 like float()
        return float(s) * 10.0**factor_pow10
    return float(Fraction(s) * Fraction(10) ** factor_pow10)


def scaled_text(x: float, factor_pow10: int) -> str:
    """Shortest text of ``x * 10**factor_pow10`` that :func:`decimal_scaled` with the opposite
    power maps back to ``x`` exactly (the decimal point moved)."""
    from decimal import Decimal

    d = Decimal(repr(float(x))).scaleb(factor_pow10)
    s = format(d.normalize(), "f") if abs(d.adjusted()) < 20 else format(d.normalize(), "E")
    return "0.0" if s in ("0", "-0") and x == 0 else s


# --------------------------------------------------------------------------------------
# attitude conventions
# --------------------------------------------------------------------------------------


def quaternion_to_schema(
    q: np.ndarray, order: str, maps: str, where: str = "<input>"
) -> tuple[np.ndarray, list[str]]:
    """(n, 4) quaternions of the source -> the schema's (scalar first, J2000 -> body left
    transformation). ``maps = "body_to_j2000"`` is the inverse rotation: conjugated."""
    if order not in QUATERNION_ORDERS:
        raise DyncompInputError(
            f"{where}: quaternion_order {order!r} is not one of {', '.join(QUATERNION_ORDERS)}"
        )
    if maps not in ROTATION_MAPS:
        raise DyncompInputError(
            f"{where}: quaternion_maps {maps!r} is not one of {', '.join(ROTATION_MAPS)}"
        )
    q = np.asarray(q, dtype=float)
    conv = []
    if order == "scalar_last":
        q = q[:, [3, 0, 1, 2]]
        conv.append("quaternion reordered scalar-last -> scalar-first")
    if maps == "body_to_j2000":
        q = q * np.array([1.0, -1.0, -1.0, -1.0])
        conv.append("quaternion body->J2000 conjugated to J2000->body (vector part negated)")
    return q, conv


def matrix_to_schema(T: np.ndarray, maps: str, where: str = "<input>") -> tuple[np.ndarray, list]:
    """(n, 3, 3) attitude matrices -> v_body = T v_j2000 (``body_to_j2000`` is transposed)."""
    if maps not in ROTATION_MAPS:
        raise DyncompInputError(
            f"{where}: matrix_maps {maps!r} is not one of {', '.join(ROTATION_MAPS)}"
        )
    T = np.asarray(T, dtype=float)
    if maps == "body_to_j2000":
        return np.transpose(T, (0, 2, 1)).copy(), ["attitude matrix body->J2000 transposed"]
    return T, []


def sign_continuity(q: np.ndarray) -> tuple[np.ndarray, int]:
    """First row with s >= 0, then q -> -q wherever the dot product with the previous row is
    negative (q and -q are one attitude); returns the rows and how many were flipped."""
    q = np.array(q, dtype=float, copy=True)
    flips = 0
    if len(q) and q[0, 0] < 0:
        q[0] = -q[0]
        flips += 1
    for i in range(1, len(q)):
        if float(np.dot(q[i], q[i - 1])) < 0.0:
            q[i] = -q[i]
            flips += 1
    return q, flips


# --------------------------------------------------------------------------------------
# metadata and the builder
# --------------------------------------------------------------------------------------


def base_meta(
    info: dict[str, Any],
    federate: str,
    federate_version: str,
    source_format: str,
    file: str,
    models: dict | None = None,
    constants: dict | None = None,
) -> dict[str, Any]:
    """Log metadata from the catalogue's settings of the scenario; ``import`` holds the source
    format, the file and an empty list of conversions to fill."""
    return {
        "schema_version": SCHEMA_VERSION,
        "federate": federate,
        "federate_version": federate_version,
        "scenario": info["id"],
        "epoch_utc": info["epoch_utc"],
        "tai_minus_utc_s": info["tai_minus_utc_s"],
        "ut1_minus_utc_s": info["ut1_minus_utc_s"],
        "models": dict(models or {"source": f"{source_format} (models not stated in the file)"}),
        "euler_sequences": dict(info["euler_sequences"]),
        "constants": dict(constants or {}),
        "import": {
            "source_format": source_format,
            "file": file,
            "conversions": [],
            "time": (
                f"t_s = label - epoch_utc ({info['epoch_utc']}) - (scale - UTC), with the "
                f"catalogue's TAI-UTC = {info['tai_minus_utc_s']!r} s, UT1-UTC = "
                f"{info['ut1_minus_utc_s']!r} s, TT-TAI = {info['tt_minus_tai_s']!r} s"
            ),
        },
    }


def _stack_columns(columns: dict[str, Any], where: str) -> dict[str, np.ndarray]:
    """Schema names stay; stems with stacked arrays are split: ``r_j2000_m`` (n, 3),
    ``T_j2000_body`` (n, 3, 3), ``q_j2000_body`` (n, 4) in scalar-first order."""
    out: dict[str, np.ndarray] = {}
    for name, value in columns.items():
        arr = np.asarray(value, dtype=float)
        if name in COLUMNS or name.startswith("x_"):
            out[name] = arr
            continue
        if arr.ndim == 2 and arr.shape[1] == 3:
            stem, _, unit = name.rpartition("_")
            names = [f"{stem}_{c}_{unit}" for c in "xyz"]
            if all(n in COLUMNS for n in names):
                out.update({n: arr[:, k] for k, n in enumerate(names)})
                continue
        if arr.ndim == 3 and arr.shape[1:] == (3, 3) and f"{name}_00" in COLUMNS:
            out.update({n: arr.reshape(-1, 9)[:, k] for k, n in enumerate(mat_columns(name))})
            continue
        if arr.ndim == 2 and arr.shape[1] == 4 and name == "q_j2000_body":
            out.update({f"q_j2000_body_{c}": arr[:, k] for k, c in enumerate("sxyz")})
            continue
        out[name] = arr  # validate_log names it (unknown column / wrong unit / bad shape)
    return out


def from_arrays(
    scenario: str,
    federate: str,
    *,
    t_s: Any,
    conventions: dict[str, Any] | None = None,
    federate_version: str = "unknown",
    models: dict | None = None,
    constants: dict | None = None,
    notes: str | None = None,
    source: str = "<arrays>",
    **columns: Any,
) -> FederateLog:
    """A validated :class:`FederateLog` of ``scenario`` from arrays.

    ``columns`` are schema names (``r_j2000_x_m=...``) or stacks by stem (``r_j2000_m`` of shape
    (n, 3), ``T_j2000_body`` (n, 3, 3), ``q_j2000_body`` (n, 4)); extras start with ``x_``.
    ``conventions``: ``quaternion_order`` (``scalar_first`` | ``scalar_last``), ``quaternion_maps``
    and ``matrix_maps`` (``j2000_to_body`` | ``body_to_j2000``), ``euler_sequences`` (dict, default
    the scenario's). The defaults are the schema's own conventions; whatever is converted is
    recorded in ``meta["import"]["conversions"]``.
    """
    info = scenario_info(scenario, source)
    conv_in = dict(conventions or {})
    allowed = {"quaternion_order", "quaternion_maps", "matrix_maps", "euler_sequences"}
    unknown = sorted(set(conv_in) - allowed)
    if unknown:
        raise DyncompInputError(
            f"{source}: unknown convention(s) {', '.join(unknown)}; allowed: "
            f"{', '.join(sorted(allowed))}"
        )
    meta = base_meta(
        info,
        federate,
        federate_version,
        "Python arrays (FederateLog.from_arrays)",
        source,
        models,
        constants,
    )
    if "euler_sequences" in conv_in:
        meta["euler_sequences"] = dict(conv_in["euler_sequences"])
    if notes is not None:
        meta["notes"] = notes
    conv: list[str] = meta["import"]["conversions"]
    stacked_q = "q_j2000_body" in columns
    cols = _stack_columns({"t_s": t_s, **columns}, source)
    qn = [f"q_j2000_body_{c}" for c in "sxyz"]
    if all(n in cols for n in qn):
        # quaternion_order applies to a stacked q_j2000_body (n, 4) in the source's order;
        # named columns are taken by their names
        order = conv_in.get("quaternion_order", "scalar_first") if stacked_q else "scalar_first"
        q = np.column_stack([cols[n] for n in qn])
        q, c = quaternion_to_schema(
            q, order, conv_in.get("quaternion_maps", "j2000_to_body"), source
        )
        conv.extend(c)
        cols.update({n: q[:, k] for k, n in enumerate(qn)})
    Tn = mat_columns("T_j2000_body")
    if all(n in cols for n in Tn):
        T = np.stack([cols[n] for n in Tn], axis=1).reshape(-1, 3, 3)
        T, c = matrix_to_schema(T, conv_in.get("matrix_maps", "j2000_to_body"), source)
        conv.extend(c)
        cols.update({n: T.reshape(-1, 9)[:, k] for k, n in enumerate(Tn)})
    if not conv:
        conv.append("none: arrays already in the schema's names, units and conventions")
    log = FederateLog(columns=cols, meta=meta, source=source)
    validate_log(log, source)
    return log


__all__ = [
    "TIME_SCALES",
    "base_meta",
    "decimal_scaled",
    "elapsed_s",
    "from_arrays",
    "label_of",
    "matrix_to_schema",
    "parse_calendar",
    "quaternion_to_schema",
    "scaled_text",
    "scenario_info",
    "sign_continuity",
]
