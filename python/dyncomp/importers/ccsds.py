"""CCSDS Orbit and Attitude Ephemeris Messages (OEM, CCSDS 502.0-B-3; AEM, 504.0-B-2 and
504.0-B-1) in KVN and XML -> federate logs.

:func:`read_message` parses a file (encoding and message type detected) into segments of
metadata and data lines, each value with the line it came from; :func:`import_ccsds` turns an
OEM and/or an AEM into one log of a catalogue scenario. Conventions (docs/importers.md):

* Frames. dyncomp's ``J2000`` is the IAU-76/80 mean equator and equinox of J2000 with **no**
  frame bias, i.e. the frame of GCRF-attached chains: ``GCRF`` and ``ICRF`` (Earth-centred)
  states are taken as the log's J2000. ``EME2000`` differs from it by the IERS frame bias
  (about 23 mas, 0.7 m at 6700 km) unless the writing tool omitted it: its states are kept as
  written, never rotated, and ``meta["import"]["frame_bias"]`` says so. ``ITRF*`` positions
  become ``r_ecef`` (velocities and accelerations in Earth-fixed axes are carried as ``x_``
  extras). Other frames and centres are refused.
* Times: every label of UTC, TAI, TT, GPS, UT1 or TDB becomes the scenario's elapsed seconds
  with the catalogue's offsets (:mod:`dyncomp.importers.builder`).
* Units: km, km/s, km/s^2 scaled to SI in exact decimal arithmetic (the printed digits kept).
* AEM quaternions (Q1, Q2, Q3 vector part, QC scalar) give v_B = M(Q) v_A with CCSDS's matrix
  (the Shuster attitude matrix), so a rotation J2000 -> body is the schema's quaternion
  (QC, -Q1, -Q2, -Q3); a rotation body -> J2000 (A = body with A2B, or A = J2000 with B2A) is
  its conjugate. Euler angles (EULER_ROT_SEQ) give T = M_k(a3) M_j(a2) M_i(a1).
* Covariance blocks and the interpolation settings are recorded, not used.
"""

from __future__ import annotations

import re
import xml.parsers.expat
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from dyncomp import DyncompInputError
from dyncomp.importers.builder import (
    base_meta,
    decimal_scaled,
    elapsed_s,
    scenario_info,
    sign_continuity,
)
from dyncomp.logio import FederateLog, mat_columns, validate_log, vec_columns

INERTIAL_FRAMES = ("GCRF", "ICRF", "EME2000")
TIME_SYSTEMS = {
    "UTC": "UTC",
    "TAI": "TAI",
    "TT": "TT",
    "TDT": "TT",
    "GPS": "GPS",
    "UT1": "UT1",
    "TDB": "TDB",
}
_ITRF = re.compile(r"^(ITRF.*|ITRF|EFG|GTOD)$")
_BODY = re.compile(r"^SC_BODY(_\d+)?$")
#: IERS frame bias between GCRF and the dynamical mean equator and equinox of J2000 (IERS
#: Conventions 2003, ch. 5: xi0, eta0, d_alpha0)
FRAME_BIAS_MAS = {"xi0": -16.617, "eta0": -6.819, "dalpha0": -14.6}

_OEM_STATE = ("X", "Y", "Z", "X_DOT", "Y_DOT", "Z_DOT")
_OEM_ACC = ("X_DDOT", "Y_DDOT", "Z_DDOT")
_OEM_UNITS = {
    **{c: "km" for c in "XYZ"},
    **{f"{c}_DOT": "km/s" for c in "XYZ"},
    **{f"{c}_DDOT": "km/s**2" for c in "XYZ"},
}

# AEM data-line columns by attitude type (B-2 names; B-1 names are mapped onto them)
_Q = ("Q1", "Q2", "Q3", "QC")
_AEM_COLUMNS = {
    "QUATERNION": _Q,
    "QUATERNION/DERIVATIVE": (*_Q, "Q1_DOT", "Q2_DOT", "Q3_DOT", "QC_DOT"),
    "QUATERNION/ANGVEL": (*_Q, "ANGVEL_X", "ANGVEL_Y", "ANGVEL_Z"),
    "EULER_ANGLE": ("ANGLE_1", "ANGLE_2", "ANGLE_3"),
    "EULER_ANGLE/DERIVATIVE": (
        "ANGLE_1",
        "ANGLE_2",
        "ANGLE_3",
        "ANGLE_1_DOT",
        "ANGLE_2_DOT",
        "ANGLE_3_DOT",
    ),
    "EULER_ANGLE/ANGVEL": ("ANGLE_1", "ANGLE_2", "ANGLE_3", "ANGVEL_X", "ANGVEL_Y", "ANGVEL_Z"),
}
_B1_TYPES = {"QUATERNION/RATE": "QUATERNION/ANGVEL", "EULER_ANGLE/RATE": "EULER_ANGLE/ANGVEL"}
_B1_XML_NAMES = {"X_RATE": "ANGVEL_X", "Y_RATE": "ANGVEL_Y", "Z_RATE": "ANGVEL_Z"}


@dataclass
class Value:
    text: str
    line: int


@dataclass
class Row:
    """One data line: its epoch text and values by column name, and the line number."""

    epoch: str
    values: dict[str, Value]
    line: int


@dataclass
class Segment:
    meta: dict[str, Value] = field(default_factory=dict)
    rows: list[Row] = field(default_factory=list)
    covariance_blocks: int = 0
    comments: list[str] = field(default_factory=list)
    line: int = 0


@dataclass
class Message:
    path: Path
    kind: str  # "OEM" | "AEM"
    encoding: str  # "KVN" | "XML"
    version: str
    header: dict[str, Value]
    segments: list[Segment]


def _err(path: Path, line: int | None, msg: str) -> DyncompInputError:
    where = f"line {line}: " if line else ""
    return DyncompInputError(f"{path}: {where}{msg}")


# --------------------------------------------------------------------------------------
# KVN
# --------------------------------------------------------------------------------------

_KV = re.compile(r"^([A-Z0-9_]+)\s*=\s*(.*?)\s*$")
_UNIT_SUFFIX = re.compile(r"\s*\[[^\]]*\]\s*$")


def _read_kvn(path: Path, text: str) -> Message:
    lines = text.splitlines()
    header: dict[str, Value] = {}
    segments: list[Segment] = []
    kind = version = ""
    state = "header"
    seg: Segment | None = None
    for no, raw in enumerate(lines, start=1):
        line = raw.strip()
        if not line:
            continue
        if line.startswith("COMMENT"):
            if seg is not None:
                seg.comments.append(line[7:].strip())
            continue
        if state == "covariance":
            if line == "COVARIANCE_STOP":
                state = "data"
            continue
        if line == "META_START":
            if state == "meta":
                raise _err(path, no, "META_START inside a metadata block (META_STOP missing)")
            if state == "aem_data":
                raise _err(path, no, "META_START inside DATA_START/DATA_STOP (DATA_STOP missing)")
            seg = Segment(line=no)
            segments.append(seg)
            state = "meta"
            continue
        if line == "META_STOP":
            if state != "meta":
                raise _err(path, no, "META_STOP without META_START")
            state = "data" if kind == "OEM" else "aem_wait"
            continue
        if state in ("header", "meta"):
            m = _KV.match(line)
            if not m:
                hint = " (META_STOP missing?)" if state == "meta" else ""
                raise _err(path, no, f"expected KEYWORD = value, found {line[:60]!r}{hint}")
            key, val = m.group(1), _UNIT_SUFFIX.sub("", m.group(2))
            if state == "header":
                if key in ("CCSDS_OEM_VERS", "CCSDS_AEM_VERS"):
                    kind, version = key[6:9], val
                header[key] = Value(val, no)
            else:
                assert seg is not None
                seg.meta[key] = Value(val, no)
            continue
        if state == "aem_wait":
            if line != "DATA_START":
                raise _err(path, no, f"expected DATA_START after META_STOP, found {line[:40]!r}")
            state = "aem_data"
            continue
        if state == "aem_data" and line == "DATA_STOP":
            state = "aem_wait_meta"
            continue
        if state == "aem_wait_meta":
            raise _err(path, no, f"expected META_START after DATA_STOP, found {line[:40]!r}")
        if line == "COVARIANCE_START" and state == "data":
            assert seg is not None
            seg.covariance_blocks += 1
            state = "covariance"
            continue
        # a data line
        assert seg is not None
        if _KV.match(line):
            key = _KV.match(line).group(1)  # type: ignore[union-attr]
            raise _err(path, no, f"keyword {key} inside the data section")
        toks = line.split()
        seg.rows.append(Row(toks[0], {str(k): Value(t, no) for k, t in enumerate(toks[1:])}, no))
    if not kind:
        raise _err(path, 1, "no CCSDS_OEM_VERS or CCSDS_AEM_VERS keyword in the header")
    if state == "meta":
        raise _err(path, len(lines), "file ends inside a metadata block (META_STOP missing)")
    if state == "covariance":
        raise _err(path, len(lines), "file ends inside COVARIANCE_START (COVARIANCE_STOP missing)")
    if state in ("aem_data", "aem_wait"):
        raise _err(path, len(lines), "file ends before DATA_STOP")
    return Message(path, kind, "KVN", version, header, segments)


# --------------------------------------------------------------------------------------
# XML (expat, keeping line numbers)
# --------------------------------------------------------------------------------------


@dataclass
class _El:
    tag: str
    attrs: dict[str, str]
    line: int
    children: list[_El] = field(default_factory=list)
    text: str = ""

    def find(self, tag: str) -> _El | None:
        return next((c for c in self.children if c.tag == tag), None)


def _parse_xml(path: Path, data: bytes) -> _El:
    p = xml.parsers.expat.ParserCreate()
    stack: list[_El] = []
    root: list[_El] = []

    def start(tag: str, attrs: dict[str, str]) -> None:
        el = _El(
            tag.split(":")[-1], {k.split(":")[-1]: v for k, v in attrs.items()}, p.CurrentLineNumber
        )
        if stack:
            stack[-1].children.append(el)
        else:
            root.append(el)
        stack.append(el)

    def end(tag: str) -> None:
        stack.pop()

    def chars(s: str) -> None:
        if stack:
            stack[-1].text += s

    def no_entities(*_a: Any) -> None:
        raise _err(path, p.CurrentLineNumber, "XML entity declarations are not accepted")

    p.StartElementHandler = start
    p.EndElementHandler = end
    p.CharacterDataHandler = chars
    p.EntityDeclHandler = no_entities
    try:
        p.Parse(data, True)
    except xml.parsers.expat.ExpatError as e:
        raise _err(
            path, e.lineno, f"not well-formed XML ({xml.parsers.expat.errors.messages[e.code]})"
        ) from None
    return root[0]


def _leaves(el: _El, out: dict[str, Value], units: dict[str, str]) -> None:
    for c in el.children:
        if c.children:
            _leaves(c, out, units)
        else:
            out[c.tag] = Value(c.text.strip(), c.line)
            if "units" in c.attrs:
                units[c.tag] = c.attrs["units"]


def _read_xml(path: Path, data: bytes) -> Message:
    root = _parse_xml(path, data)
    kind = root.tag.upper()
    if kind not in ("OEM", "AEM"):
        raise _err(path, root.line, f"root element <{root.tag}> is not <oem> or <aem>")
    version = root.attrs.get("version", "")
    header: dict[str, Value] = {}
    h = root.find("header")
    if h is not None:
        for c in h.children:
            header[c.tag] = Value(c.text.strip(), c.line)
    body = root.find("body")
    if body is None:
        raise _err(path, root.line, "no <body> element")
    segs_el = [c for c in body.children if c.tag == "segment"]
    no_segment = not segs_el
    if no_segment:
        # Orekit's streaming XML writers put <metadata>/<data> directly in <body>
        segs_el = [body]
    segments: list[Segment] = []
    for s_el in segs_el:
        seg: Segment | None = None
        for part in s_el.children:
            if part.tag == "metadata":
                seg = Segment(line=part.line)
                segments.append(seg)
                for c in part.children:
                    if c.tag == "COMMENT":
                        seg.comments.append(c.text.strip())
                    else:
                        seg.meta[c.tag] = Value(c.text.strip(), c.line)
            elif part.tag == "data":
                if seg is None:
                    raise _err(path, part.line, "<data> before any <metadata>")
                for rec in part.children:
                    if rec.tag == "COMMENT":
                        continue
                    if rec.tag == "covarianceMatrix":
                        seg.covariance_blocks += 1
                        continue
                    vals: dict[str, Value] = {}
                    units: dict[str, str] = {}
                    _leaves(rec, vals, units)
                    ep = vals.pop("EPOCH", None)
                    if ep is None:
                        raise _err(path, rec.line, f"<{rec.tag}> without <EPOCH>")
                    for k, u in units.items():
                        vals[k] = Value(vals[k].text, vals[k].line)
                        vals[f"{k}@units"] = Value(u, vals[k].line)
                    for old, new in _B1_XML_NAMES.items():
                        if old in vals:
                            vals[new] = vals.pop(old)
                    seg.rows.append(Row(ep.text, vals, rec.line))
    for seg in segments if no_segment else []:
        seg.comments.append("dyncomp: no <segment> element around <metadata>/<data> (accepted)")
    return Message(path, kind, "XML", version, header, segments)


def read_message(path: str | Path) -> Message:
    """Parse an OEM or AEM file, KVN or XML (detected from its first character)."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise DyncompInputError(f"{path}: file not found") from None
    if b"\x00" in data:
        raise _err(
            path, data[: data.index(b"\x00")].count(b"\n") + 1, "contains NUL bytes (binary file?)"
        )
    head = data.lstrip()[:1]
    if head == b"<":
        msg = _read_xml(path, data)
    else:
        try:
            text = data.decode("utf-8")
        except UnicodeDecodeError as e:
            raise _err(path, data[: e.start].count(b"\n") + 1, f"not UTF-8 text ({e})") from None
        msg = _read_kvn(path, text)
    if not msg.segments:
        raise _err(path, None, f"{msg.kind} without any segment (META_START / <metadata>)")
    for seg in msg.segments:
        if not seg.rows:
            raise _err(path, seg.line, f"{msg.kind} segment without data lines")
    return msg


# --------------------------------------------------------------------------------------
# conversion
# --------------------------------------------------------------------------------------


def _need(path: Path, seg: Segment, key: str) -> Value:
    v = seg.meta.get(key)
    if v is None or not v.text:
        raise _err(path, seg.line, f"metadata: required keyword {key} missing")
    return v


def _time_system(path: Path, seg: Segment) -> str:
    v = _need(path, seg, "TIME_SYSTEM")
    ts = TIME_SYSTEMS.get(v.text.upper())
    if ts is None:
        raise _err(path, v.line, f"TIME_SYSTEM {v.text!r}: not one of {', '.join(TIME_SYSTEMS)}")
    return ts


def _t(path: Path, text: str, line: int, field_: str, scale: str, info: dict) -> float:
    try:
        return elapsed_s(text, scale, info)
    except ValueError as e:
        raise _err(path, line, f"{field_}: {e}") from None


def _num(path: Path, v: Value, name: str, pow10: int = 0) -> float:
    try:
        return decimal_scaled(v.text, pow10)
    except (ValueError, ZeroDivisionError, OverflowError):
        raise _err(path, v.line, f"field {name}: {v.text!r} is not a finite number") from None


def _useable(path: Path, seg: Segment, scale: str, info: dict) -> tuple[float, float]:
    """USEABLE_START_TIME / USEABLE_STOP_TIME as t_s (unbounded where absent)."""
    lo, hi = -np.inf, np.inf
    if "USEABLE_START_TIME" in seg.meta:
        v = seg.meta["USEABLE_START_TIME"]
        lo = _t(path, v.text, v.line, "USEABLE_START_TIME", scale, info)
    if "USEABLE_STOP_TIME" in seg.meta:
        v = seg.meta["USEABLE_STOP_TIME"]
        hi = _t(path, v.text, v.line, "USEABLE_STOP_TIME", scale, info)
    return lo, hi


def _segment_common(path: Path, msg: Message, seg: Segment, info: dict, out: dict) -> str:
    scale = _time_system(path, seg)
    prev = out.setdefault("time_system", scale)
    if prev != scale:
        raise _err(
            path,
            seg.meta["TIME_SYSTEM"].line,
            f"TIME_SYSTEM {scale} differs from the first segment's {prev}: one log has "
            "one time system; convert the file to one",
        )
    interp = {
        k: seg.meta[k].text
        for k in ("INTERPOLATION", "INTERPOLATION_METHOD", "INTERPOLATION_DEGREE")
        if k in seg.meta
    }
    out.setdefault("interpolation", []).append(interp or "not stated")
    return scale


def _oem_frame(path: Path, seg: Segment, out: dict) -> str:
    c = _need(path, seg, "CENTER_NAME")
    if c.text.upper() != "EARTH":
        raise _err(
            path,
            c.line,
            f"CENTER_NAME {c.text!r}: only EARTH-centred states can be "
            "compared with the log schema (Earth-centred J2000)",
        )
    f = _need(path, seg, "REF_FRAME")
    frame = f.text.upper()
    if frame in INERTIAL_FRAMES:
        kind = "inertial"
    elif _ITRF.match(frame):
        kind = "itrf"
    else:
        raise _err(
            path,
            f.line,
            f"REF_FRAME {f.text!r}: not supported (GCRF, ICRF, EME2000, "
            "ITRF*); dyncomp's J2000 is the IAU-76/80 mean equator and equinox of J2000 "
            "without frame bias, i.e. GCRF-attached: export the states in GCRF",
        )
    prev = out.setdefault("frame", frame)
    if prev != frame:
        raise _err(path, f.line, f"REF_FRAME {frame} differs from the first segment's {prev}")
    if "REF_FRAME_EPOCH" in seg.meta:
        out.setdefault("notes", []).append(
            f"REF_FRAME_EPOCH {seg.meta['REF_FRAME_EPOCH'].text} noted (not used by {frame})"
        )
    return kind


def frame_note(frame: str) -> tuple[str, str]:
    """(frame statement, frame-bias statement) recorded for an inertial frame."""
    if frame == "EME2000":
        return (
            "EME2000 states stored as r_j2000/v_j2000 as written (not rotated)",
            "EME2000 is GCRF rotated by the IERS frame bias (xi0 = -16.617 mas, eta0 = -6.819 "
            "mas, dalpha0 = -14.6 mas; about 23 mas, 0.7 m at 6700 km): the log's J2000 (IAU-76/"
            "80 mean equator and equinox of J2000, no frame bias) is GCRF-attached, so these "
            "states differ from it by the frame bias, unless the writing tool's EME2000 omitted "
            "it. Kept as written, not converted.",
        )
    return (
        f"{frame} states stored as r_j2000/v_j2000 (dyncomp's J2000 has no frame bias: it is "
        "GCRF-attached)",
        f"none: {frame} (Earth-centred) and the log's J2000 differ by no frame bias",
    )


def _oem_rows(path: Path, msg: Message, seg: Segment, scale: str, info: dict):
    names = _OEM_STATE + _OEM_ACC
    out_t, out_v, has_acc = [], [], None
    for row in seg.rows:
        t = _t(path, row.epoch, row.line, "EPOCH", scale, info)
        if msg.encoding == "KVN":
            n = len(row.values)
            if n not in (6, 9):
                raise _err(
                    path,
                    row.line,
                    f"OEM data line has {n} values after the epoch, "
                    "expected 6 (X Y Z X_DOT Y_DOT Z_DOT) or 9 (with accelerations)",
                )
            vals = {names[k]: row.values[str(k)] for k in range(n)}
        else:
            vals = {k: v for k, v in row.values.items() if not k.endswith("@units")}
            miss = [k for k in _OEM_STATE if k not in vals]
            if miss:
                raise _err(path, row.line, f"<stateVector> without <{miss[0]}>")
            for k in vals:
                if k not in names:
                    raise _err(path, vals[k].line, f"unexpected element <{k}> in <stateVector>")
            for k in vals:
                u = row.values.get(f"{k}@units")
                want = _OEM_UNITS[k]
                if u is not None and u.text.replace(" ", "") not in (want, want.replace("**", "^")):
                    raise _err(path, u.line, f"field {k}: units {u.text!r}, expected {want!r}")
        acc = all(k in vals for k in _OEM_ACC)
        if has_acc is None:
            has_acc = acc
        elif acc != has_acc:
            raise _err(path, row.line, "accelerations on some data lines of the segment only")
        out_t.append(t)
        out_v.append([_num(path, vals[k], k, 3) for k in names if k in vals])
    return np.array(out_t), np.array(out_v), bool(has_acc)


_EULER_AXES = {"1": 0, "2": 1, "3": 2, "X": 0, "Y": 1, "Z": 2}


def _passive(axis: int, a: np.ndarray) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    M = np.zeros((len(a), 3, 3))
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    M[:, axis, axis] = 1.0
    M[:, i, i] = c
    M[:, j, j] = c
    M[:, i, j] = s
    M[:, j, i] = -s
    return M


def _aem_frames(path: Path, seg: Segment, version: str, out: dict) -> tuple[bool, str]:
    """(rotation maps inertial -> body, inertial frame name)."""
    a, b = _need(path, seg, "REF_FRAME_A"), _need(path, seg, "REF_FRAME_B")
    fa, fb = a.text.upper(), b.text.upper()
    d = seg.meta.get("ATTITUDE_DIR")
    if d is None and version.startswith("1"):
        raise _err(path, seg.line, "metadata: required keyword ATTITUDE_DIR missing (AEM 1.0)")
    direction = d.text.upper() if d is not None else "A2B"
    if direction not in ("A2B", "B2A"):
        raise _err(path, d.line, f"ATTITUDE_DIR {d.text!r}: expected A2B or B2A")  # type: ignore
    if fa in INERTIAL_FRAMES and _BODY.match(fb):
        inertial, to_body = fa, direction == "A2B"
    elif fb in INERTIAL_FRAMES and _BODY.match(fa):
        inertial, to_body = fb, direction == "B2A"
    else:
        raise _err(
            path,
            a.line,
            f"REF_FRAME_A {a.text!r} / REF_FRAME_B {b.text!r}: one must "
            "be an inertial frame (GCRF, ICRF, EME2000) and the other the spacecraft "
            "body (SC_BODY_n)",
        )
    prev = out.setdefault("frame", inertial)
    if prev != inertial:
        raise _err(
            path, a.line, f"inertial frame {inertial} differs from the first segment's {prev}"
        )
    out.setdefault("aem_direction", []).append(
        f"REF_FRAME_A = {fa}, REF_FRAME_B = {fb}, {direction}"
        + (" (ATTITUDE_DIR absent: A2B, AEM 2.0)" if d is None else "")
        + f": the rotation maps {'J2000 -> body' if to_body else 'body -> J2000'}"
    )
    return to_body, inertial


def _aem_rows(path: Path, msg: Message, seg: Segment, scale: str, info: dict, out: dict):
    att = _need(path, seg, "ATTITUDE_TYPE")
    atype = _B1_TYPES.get(att.text.upper(), att.text.upper())
    if atype not in _AEM_COLUMNS:
        raise _err(
            path,
            att.line,
            f"ATTITUDE_TYPE {att.text!r}: supported are "
            f"{', '.join(_AEM_COLUMNS)} (spin types cannot be turned into the schema's "
            "attitude without the spin model)",
        )
    cols = list(_AEM_COLUMNS[atype])
    conv = out.setdefault("conversions_aem", [])
    if msg.encoding == "KVN":
        qt = seg.meta.get("QUATERNION_TYPE")
        if atype.startswith("QUATERNION"):
            if qt is not None:
                if qt.text.upper() not in ("FIRST", "LAST"):
                    raise _err(path, qt.line, f"QUATERNION_TYPE {qt.text!r}: FIRST or LAST")
                if qt.text.upper() == "FIRST":
                    cols = ["QC", "Q1", "Q2", "Q3", *cols[4:]]
                    if atype == "QUATERNION/DERIVATIVE":
                        cols[4:] = ["QC_DOT", "Q1_DOT", "Q2_DOT", "Q3_DOT"]
                conv.append(
                    f"QUATERNION_TYPE = {qt.text.upper()}: scalar "
                    f"{'first' if qt.text.upper() == 'FIRST' else 'last'} on the lines"
                )
            elif msg.version.startswith("1"):
                raise _err(
                    path,
                    seg.line,
                    "metadata: QUATERNION_TYPE missing (AEM 1.0 needs FIRST or LAST)",
                )
            else:
                conv.append("AEM 2.0 quaternion order Q1 Q2 Q3 QC (scalar last) on the lines")
    seq_v = seg.meta.get("EULER_ROT_SEQ")
    if atype.startswith("EULER"):
        if seq_v is None:
            raise _err(path, seg.line, "metadata: EULER_ROT_SEQ missing for Euler angles")
        seq = seq_v.text.upper()
        if len(seq) != 3 or any(c not in _EULER_AXES for c in seq):
            raise _err(
                path, seq_v.line, f"EULER_ROT_SEQ {seq_v.text!r}: three axes, e.g. 321 or ZYX"
            )
        if msg.encoding == "KVN" and msg.version.startswith("1"):
            # AEM 1.0 data lines give the angles about X, Y, Z (in that order), B-2 in the
            # order of the sequence
            conv.append(
                "AEM 1.0 Euler angles read as X_ANGLE Y_ANGLE Z_ANGLE and reordered "
                f"to the sequence {seq}"
            )
    if "ANGVEL_X" in cols:
        af = seg.meta.get("ANGVEL_FRAME") or seg.meta.get("RATE_FRAME")
        if af is None:
            raise _err(path, seg.line, "metadata: ANGVEL_FRAME missing for angular velocities")
    t_out, vals_out = [], []
    for row in seg.rows:
        t_out.append(_t(path, row.epoch, row.line, "EPOCH", scale, info))
        if msg.encoding == "KVN":
            n = len(row.values)
            if n != len(cols):
                raise _err(
                    path,
                    row.line,
                    f"{atype} data line has {n} values after the epoch, "
                    f"expected {len(cols)} ({' '.join(cols)})",
                )
            vals = {cols[k]: row.values[str(k)] for k in range(n)}
        else:
            vals = {k: v for k, v in row.values.items() if not k.endswith("@units")}
            for alt, std in (("X_ANGLE", 0), ("Y_ANGLE", 1), ("Z_ANGLE", 2)):
                if alt in vals:
                    vals[f"ANGLE_{std + 1}"] = vals.pop(alt)
            miss = [c for c in cols if c not in vals]
            if miss:
                raise _err(path, row.line, f"attitude record without <{miss[0]}>")
        vals_out.append([_num(path, vals[c], c) for c in cols])
    return atype, cols, np.array(t_out), np.array(vals_out), seq_v.text.upper() if seq_v else ""


def _aem_to_columns(
    path: Path,
    msg: Message,
    seg: Segment,
    atype: str,
    cols: list[str],
    v: np.ndarray,
    seq: str,
    to_body: bool,
    out: dict,
) -> dict[str, np.ndarray]:
    conv = out.setdefault("conversions_aem", [])
    idx = {c: k for k, c in enumerate(cols)}
    res: dict[str, np.ndarray] = {}
    if atype.startswith("QUATERNION"):
        qc = v[:, idx["QC"]]
        qv = v[:, [idx["Q1"], idx["Q2"], idx["Q3"]]]
        q = np.column_stack([qc, -qv if to_body else qv])
        with np.errstate(over="ignore", invalid="ignore"):  # 1e308 components: inf norm
            norm = np.linalg.norm(q, axis=1)
        bad = np.flatnonzero(~(np.abs(norm - 1.0) <= 1e-6))
        if bad.size:
            r = seg.rows[int(bad[0])]
            raise _err(
                path, r.line, f"quaternion norm {float(norm[bad[0]])!r} is not 1 (|q| - 1 > 1e-6)"
            )
        conv.append(
            "quaternion (Q1, Q2, Q3, QC) with v_B = M(Q) v_A (CCSDS matrix) -> schema "
            + (
                "(QC, -Q1, -Q2, -Q3) (rotation J2000 -> body)"
                if to_body
                else "(QC, Q1, Q2, Q3) (rotation body -> J2000, conjugated)"
            )
        )
        q, flips = sign_continuity(q)
        conv.append(
            f"quaternion sign: first row s >= 0, then continuity: {flips} row(s) "
            "negated (q and -q are one attitude)"
        )
        from dyncomp.rotations import quat_to_mat

        T = quat_to_mat(q)
        conv.append(
            "T_j2000_body computed from the quaternion (T = (s^2 - v.v) I + 2 v v^T + 2 s [v]x)"
        )
    else:
        ang = np.deg2rad(v[:, [idx["ANGLE_1"], idx["ANGLE_2"], idx["ANGLE_3"]]])
        axes = [_EULER_AXES[c] for c in seq]
        if msg.encoding == "KVN" and msg.version.startswith("1"):
            ang = ang[:, axes]  # X, Y, Z order -> sequence order
        T = (
            _passive(axes[2], ang[:, 2])
            @ _passive(axes[1], ang[:, 1])
            @ _passive(axes[0], ang[:, 0])
        )
        if not to_body:
            T = np.transpose(T, (0, 2, 1))
        conv.append(
            f"Euler angles (deg -> rad) of sequence {seq}: T = M_k(a3) M_j(a2) M_i(a1) "
            "(passive rotations)" + ("" if to_body else ", transposed (body -> J2000)")
        )
        from dyncomp.rotations import mat_to_quat

        q, flips = sign_continuity(mat_to_quat(T))
        conv.append(f"quaternion from T (Shepperd), sign continuity: {flips} row(s) negated")
    res.update({f"q_j2000_body_{c}": q[:, k] for k, c in enumerate("sxyz")})
    res.update({n: T.reshape(-1, 9)[:, k] for k, n in enumerate(mat_columns("T_j2000_body"))})
    if "ANGVEL_X" in idx:
        af = seg.meta.get("ANGVEL_FRAME") or seg.meta.get("RATE_FRAME")
        assert af is not None
        w = np.deg2rad(v[:, [idx["ANGVEL_X"], idx["ANGVEL_Y"], idx["ANGVEL_Z"]]])
        fa, fb = seg.meta["REF_FRAME_A"].text.upper(), seg.meta["REF_FRAME_B"].text.upper()
        frame = {"REF_FRAME_A": fa, "REF_FRAME_B": fb}.get(af.text.upper(), af.text.upper())
        # angular velocity of frame B with respect to frame A
        sign = 1.0 if _BODY.match(fb) else -1.0
        if _BODY.match(frame):
            wb = sign * w
        elif frame in INERTIAL_FRAMES:
            wb = sign * np.einsum("nij,nj->ni", T, w)
        else:
            raise _err(path, af.line, f"ANGVEL_FRAME {af.text!r}: body or inertial frame")
        res.update({n: wb[:, k] for k, n in enumerate(vec_columns("w_body", "radps"))})
        conv.append(
            f"angular velocity (of B w.r.t. A, in {frame}) deg/s -> rad/s, as w_body "
            "(body w.r.t. inertial, body axes)" + ("" if sign > 0 else ", negated")
        )
    return res


def _merge_segments(parts: list[tuple[np.ndarray, dict[str, np.ndarray]]], out: dict):
    """Concatenate segments in time order; a boundary epoch repeated by the next segment keeps
    the next segment's row (recorded)."""
    t = np.concatenate([p[0] for p in parts])
    names = list(parts[0][1])
    cols = {n: np.concatenate([p[1][n] for p in parts]) for n in names}
    order = np.argsort(t, kind="stable")
    t = t[order]
    cols = {n: v[order] for n, v in cols.items()}
    keep = np.ones(len(t), dtype=bool)
    dup = np.flatnonzero(np.diff(t) == 0.0)
    keep[dup] = False  # keep the later (next segment's) row of each repeated epoch
    if dup.size:
        out.setdefault("notes", []).append(
            f"{dup.size} epoch(s) repeated at segment boundaries: the later segment's row kept "
            f"(t = {', '.join(repr(float(t[i])) for i in dup[:5])} s)"
        )
    return t[keep], {n: v[keep] for n, v in cols.items()}


def message_to_columns(msg: Message, info: dict) -> tuple[dict[str, np.ndarray], dict]:
    """Columns of one message and what was done (``out``: frame, time system, notes...)."""
    path = msg.path
    out: dict[str, Any] = {"conversions": []}
    parts = []
    dropped = 0
    for seg in msg.segments:
        scale = _segment_common(path, msg, seg, info, out)
        lo, hi = _useable(path, seg, scale, info)
        if msg.kind == "OEM":
            fkind = _oem_frame(path, seg, out)
            t, v, acc = _oem_rows(path, msg, seg, scale, info)
            stem_r, stem_v = (
                ("r_j2000", "v_j2000") if fkind == "inertial" else ("r_ecef", "x_v_ecef")
            )
            cols = {n: v[:, k] for k, n in enumerate(vec_columns(stem_r, "m"))}
            cols.update({n: v[:, 3 + k] for k, n in enumerate(vec_columns(stem_v, "mps"))})
            if acc:
                stem_a = "a_j2000" if fkind == "inertial" else "x_a_ecef"
                cols.update({n: v[:, 6 + k] for k, n in enumerate(vec_columns(stem_a, "mps2"))})
            out["accelerations"] = acc
        else:
            to_body, _inertial = _aem_frames(path, seg, msg.version, out)
            atype, cnames, t, v, seq = _aem_rows(path, msg, seg, scale, info, out)
            cols = _aem_to_columns(path, msg, seg, atype, cnames, v, seq, to_body, out)
        keep = (t >= lo) & (t <= hi)
        dropped += int((~keep).sum())
        if not keep.all():
            t = t[keep]
            cols = {n: c[keep] for n, c in cols.items()}
        if parts and set(cols) != set(parts[0][1]):
            raise _err(
                path,
                seg.line,
                "segments with different data (accelerations, attitude type) cannot form one log",
            )
        parts.append((t, cols))
        if any(c.startswith("dyncomp: no <segment>") for c in seg.comments):
            out.setdefault("notes", []).append(
                f"segment at line {seg.line}: <metadata>/<data> not wrapped in <segment> (as "
                "Orekit's streaming XML writers write them); read all the same"
            )
        if seg.covariance_blocks:
            out.setdefault("notes", []).append(
                f"segment at line {seg.line}: {seg.covariance_blocks} covariance matrices "
                "ignored (the log schema has no covariance)"
            )
    if dropped:
        out.setdefault("notes", []).append(
            f"{dropped} row(s) outside USEABLE_START_TIME/USEABLE_STOP_TIME dropped"
        )
    t, cols = _merge_segments(parts, out)
    cols["t_s"] = t
    return cols, out


def _federate_name(msg: Message) -> str:
    o = msg.header.get("ORIGINATOR")
    return o.text if o is not None and o.text else f"ccsds-{msg.kind.lower()}"


def import_ccsds(
    paths: list[str | Path] | str | Path, scenario: str, federate: str | None = None
) -> FederateLog:
    """Import one OEM and/or one AEM (KVN or XML) of one run of ``scenario``; two files are
    joined on their common times (:func:`dyncomp.importers.jeod.merge_logs`)."""
    from dyncomp.importers.jeod import merge_logs

    if isinstance(paths, (str, Path)):
        paths = [paths]
    if not 1 <= len(paths) <= 2:
        raise DyncompInputError("give one OEM and/or one AEM file (one or two files)")
    logs = []
    kinds = []
    for p in paths:
        path = Path(p)
        info = scenario_info(scenario, str(path))
        msg = read_message(path)
        kinds.append(msg.kind)
        cols, out = message_to_columns(msg, info)
        fmt = f"CCSDS {msg.kind} {msg.version} ({msg.encoding})"
        meta = base_meta(
            info,
            federate or _federate_name(msg),
            f"unknown (CCSDS {msg.kind} {msg.version}; ORIGINATOR {_federate_name(msg)!r})",
            fmt,
            path.name,
        )
        imp = meta["import"]
        conv: list[str] = imp["conversions"]
        conv.append(f"epochs ({out['time_system']}) -> t_s: {imp['time']}")
        if out["time_system"] == "TDB":
            conv.append("TDB -> TT with erfa.dtdb at the geocentre (|TDB - TT| < 1.7 ms)")
        imp["time_system"] = out["time_system"]
        imp["interpolation"] = out["interpolation"]
        imp["frame"] = out["frame"]
        if msg.kind == "OEM":
            conv.append(
                "positions km -> m, velocities km/s -> m/s"
                + (
                    ", accelerations km/s^2 -> m/s^2 (a_j2000: total)"
                    if out.get("accelerations")
                    else ""
                )
                + " (exact decimal scaling of the printed digits)"
            )
            if out["frame"] in INERTIAL_FRAMES:
                stmt, bias = frame_note(out["frame"])
                conv.append(stmt)
                imp["frame_bias"] = bias
            else:
                conv.append(
                    f"{out['frame']} (Earth-fixed): positions as r_ecef (the log's "
                    "T_j2000_to_ecef = R N P frame; no ITRF realisation or polar-motion "
                    "conversion); velocities and accelerations as x_v_ecef / x_a_ecef "
                    "extras"
                )
        else:
            imp["attitude"] = out["aem_direction"]
            conv.extend(out.get("conversions_aem", []))
            if out["frame"] == "EME2000":
                imp["frame_bias"] = frame_note("EME2000")[1]
        if out.get("notes"):
            imp["notes"] = out["notes"]
            conv.extend(out["notes"])
        log = FederateLog(columns=cols, meta=meta, source=str(path))
        validate_log(log, path)
        logs.append(log)
    if len(logs) == 2:
        if kinds[0] == kinds[1]:
            raise DyncompInputError(
                f"{paths[0]} / {paths[1]}: two {kinds[0]} files; give one "
                "OEM and one AEM of the same run"
            )
        if logs[0].meta["import"]["frame"] != logs[1].meta["import"]["frame"]:
            raise DyncompInputError(
                f"{paths[0]} / {paths[1]}: frames differ ({logs[0].meta['import']['frame']} vs "
                f"{logs[1].meta['import']['frame']})"
            )
        merged = merge_logs(logs[0], logs[1])
        merged.meta["federate"] = logs[0].meta["federate"]
        return merged
    return logs[0]


__all__ = ["FRAME_BIAS_MAS", "Message", "import_ccsds", "message_to_columns", "read_message"]
