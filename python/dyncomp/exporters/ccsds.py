"""Our logs as CCSDS OEM 3.0 and AEM 2.0 files, KVN or XML (read back by
:mod:`dyncomp.importers.ccsds`).

* REF_FRAME GCRF: the log's J2000 (IAU-76/80 mean equator and equinox of J2000, no frame bias)
  is the frame of GCRF-attached chains; a tool that reads the file into its EME2000 would add
  the frame bias (a COMMENT says so).
* TIME_SYSTEM TAI by default, the label of t = 0 being epoch_utc + the log's TAI-UTC: a tool
  with its own leap-second table then starts at the same instant as the log (in UTC it would
  shift by its TAI-UTC minus the log's). UTC, TT, GPS and UT1 can be chosen.
* Numbers: metres printed as kilometres by moving the decimal point of the shortest repr, so
  the importer's exact decimal scaling gives the log's doubles back bit for bit; quaternions
  (Q1, Q2, Q3, QC) = (-q_x, -q_y, -q_z, q_s) exactly; angular velocity in deg/s to 17 digits.
"""

from __future__ import annotations

import datetime as _dt
from pathlib import Path
from typing import Any
from xml.sax.saxutils import escape

import numpy as np

from dyncomp import DyncompInputError, __version__
from dyncomp.importers.builder import label_of, scaled_text
from dyncomp.logio import FederateLog, atomic_write_text, vec_columns

TT_MINUS_TAI_S = 32.184  # by definition
TIME_SYSTEMS = ("TAI", "UTC", "TT", "GPS", "UT1")


def _info(log: FederateLog) -> dict[str, Any]:
    """The log's time settings; offsets that differ from the catalogue's by binary noise only
    (the reference writes UT1-UTC = -0.4690000000000012 for -0.469) take the catalogue's
    printed value, so that the importer (which reads the catalogue) lands on the same t_s."""
    m = log.meta
    info = {
        "id": m["scenario"],
        "epoch_utc": m["epoch_utc"],
        "tai_minus_utc_s": m["tai_minus_utc_s"],
        "ut1_minus_utc_s": m["ut1_minus_utc_s"],
        "tt_minus_tai_s": TT_MINUS_TAI_S,
    }
    try:
        from dyncomp.importers.builder import scenario_info

        cat = scenario_info(m["scenario"])
    except DyncompInputError:
        return info
    for key in ("tai_minus_utc_s", "ut1_minus_utc_s", "tt_minus_tai_s"):
        if abs(float(cat[key]) - float(info[key])) <= 1e-9:
            info[key] = cat[key]
    return info


def _fmt(path: Path, fmt: str | None) -> str:
    if fmt is None:
        fmt = "xml" if path.suffix.lower() == ".xml" else "kvn"
    if fmt not in ("kvn", "xml"):
        raise DyncompInputError(f"{path}: format {fmt!r}: kvn or xml")
    return fmt


def _num(x: float) -> str:
    return repr(float(x))


def _comments(log: FederateLog, time_system: str, kind: str) -> list[str]:
    m = _info(log)
    m.update({k: log.meta[k] for k in ("federate", "federate_version", "scenario")})
    out = [
        f"{kind} of dyncomp log {Path(log.source).name or '<log>'}: federate {m['federate']} "
        f"{m['federate_version']}, scenario {m['scenario']}",
        "REF_FRAME GCRF: the log's J2000 is the IAU-76/80 mean equator and equinox of J2000 "
        "without frame bias (GCRF-attached); reading it as EME2000 adds the frame bias (~23 mas)",
        f"t = 0 is {m['epoch_utc']} UTC with TAI-UTC = {m['tai_minus_utc_s']!r} s, UT1-UTC = "
        f"{m['ut1_minus_utc_s']!r} s; labels in {time_system} with these offsets",
    ]
    return out


def _check(log: FederateLog, names: list[str], what: str) -> None:
    miss = [n for n in names if n not in log.columns]
    if miss:
        raise DyncompInputError(
            f"{log.source or '<log>'}: cannot write an {what}: column {miss[0]!r} missing"
        )


def _kvn_header(kind: str, version: str, comments: list[str]) -> list[str]:
    now = _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%dT%H:%M:%S")
    return (
        [f"CCSDS_{kind}_VERS = {version}"]
        + [f"COMMENT {c}" for c in comments]
        + [f"CREATION_DATE = {now}", f"ORIGINATOR = dyncomp {__version__}", ""]
    )


def _xml_header(kind: str, version: str, comments: list[str]) -> list[str]:
    now = _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%dT%H:%M:%S")
    return [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<{kind.lower()} id="CCSDS_{kind}_VERS" version="{version}">',
        "  <header>",
        *[f"    <COMMENT>{escape(c)}</COMMENT>" for c in comments],
        f"    <CREATION_DATE>{now}</CREATION_DATE>",
        f"    <ORIGINATOR>dyncomp {escape(__version__)}</ORIGINATOR>",
        "  </header>",
        "  <body>",
        "    <segment>",
        "      <metadata>",
    ]


def _meta_items(
    log: FederateLog, time_system: str, labels: list[str]
) -> tuple[list[tuple[str, str]], list[tuple[str, str]]]:
    """(object keywords, time keywords) of the metadata block."""
    sc = log.meta["scenario"]
    return [("OBJECT_NAME", sc), ("OBJECT_ID", sc)], [
        ("TIME_SYSTEM", time_system),
        ("START_TIME", labels[0]),
        ("STOP_TIME", labels[-1]),
    ]


def _labels(log: FederateLog, time_system: str) -> list[str]:
    if time_system not in TIME_SYSTEMS:
        raise DyncompInputError(f"time system {time_system!r}: one of {', '.join(TIME_SYSTEMS)}")
    info = _info(log)
    return [label_of(float(t), time_system, info) for t in log.t]


def _write(path: Path, lines: list[str]) -> None:
    atomic_write_text(path, "\n".join(lines) + "\n")


def export_oem(
    log: FederateLog, path: str | Path, fmt: str | None = None, time_system: str = "TAI"
) -> Path:
    """Write the translational state (r, v and, when logged, a) of ``log`` as an OEM."""
    path = Path(path)
    fmt = _fmt(path, fmt)
    r, v, a = (
        vec_columns(s, u) for s, u in (("r_j2000", "m"), ("v_j2000", "mps"), ("a_j2000", "mps2"))
    )
    _check(log, r + v, "OEM")
    names = r + v + (a if all(n in log.columns for n in a) else [])
    labels = _labels(log, time_system)
    cols = [np.asarray(log.columns[n], dtype=float) for n in names]
    first, second = _meta_items(log, time_system, labels)
    meta = [*first, ("CENTER_NAME", "EARTH"), ("REF_FRAME", "GCRF"), *second]
    comments = _comments(log, time_system, "OEM")
    rows = [[scaled_text(c[i], -3) for c in cols] for i in range(len(labels))]
    if fmt == "kvn":
        lines = [*_kvn_header("OEM", "3.0", comments), "META_START"]
        lines += [f"{k} = {val}" for k, val in meta] + ["META_STOP", ""]
        lines += [" ".join([lab, *row]) for lab, row in zip(labels, rows, strict=True)]
    else:
        tags = ["X", "Y", "Z", "X_DOT", "Y_DOT", "Z_DOT", "X_DDOT", "Y_DDOT", "Z_DDOT"]
        units = ["km"] * 3 + ["km/s"] * 3 + ["km/s**2"] * 3
        lines = _xml_header("OEM", "3.0", comments)
        lines += [f"        <{k}>{escape(val)}</{k}>" for k, val in meta]
        lines += ["      </metadata>", "      <data>"]
        for lab, row in zip(labels, rows, strict=True):
            lines.append("        <stateVector>")
            lines.append(f"          <EPOCH>{lab}</EPOCH>")
            lines += [
                f'          <{t} units="{u}">{x}</{t}>'
                for t, u, x in zip(tags, units, row, strict=False)
            ]
            lines.append("        </stateVector>")
        lines += ["      </data>", "    </segment>", "  </body>", "</oem>"]
    _write(path, lines)
    return path


def export_aem(
    log: FederateLog, path: str | Path, fmt: str | None = None, time_system: str = "TAI"
) -> Path:
    """Write the attitude of ``log`` (quaternion, and the body rate when logged) as an AEM:
    REF_FRAME_A GCRF, REF_FRAME_B SC_BODY_1, rotation A -> B."""
    path = Path(path)
    fmt = _fmt(path, fmt)
    qn = [f"q_j2000_body_{c}" for c in "sxyz"]
    if all(n in log.columns for n in qn):
        q = np.column_stack([log.columns[n] for n in qn])
    else:
        from dyncomp.rotations import mat_to_quat

        _check(log, [f"T_j2000_body_{i}{j}" for i in range(3) for j in range(3)], "AEM")
        q = mat_to_quat(log.mat("T_j2000_body"))
    wn = vec_columns("w_body", "radps")
    has_w = all(n in log.columns for n in wn)
    labels = _labels(log, time_system)
    first, second = _meta_items(log, time_system, labels)
    atype = "QUATERNION/ANGVEL" if has_w else "QUATERNION"
    meta = [*first, ("REF_FRAME_A", "GCRF"), ("REF_FRAME_B", "SC_BODY_1"), *second]
    meta.append(("ATTITUDE_TYPE", atype))
    if has_w:
        meta.append(("ANGVEL_FRAME", "SC_BODY_1"))
    comments = [
        *_comments(log, time_system, "AEM"),
        "quaternion (Q1, Q2, Q3, QC) = (-q_x, -q_y, -q_z, q_s) of the log's left-transformation "
        "quaternion: v_body = M(Q) v_GCRF",
    ]
    w_deg = np.rad2deg(np.column_stack([log.columns[n] for n in wn])) if has_w else None
    rows = []
    for i in range(len(labels)):
        row = [_num(-q[i, 1]), _num(-q[i, 2]), _num(-q[i, 3]), _num(q[i, 0])]
        if w_deg is not None:
            row += [_num(x) for x in w_deg[i]]
        rows.append(row)
    if fmt == "kvn":
        lines = [*_kvn_header("AEM", "2.0", comments), "META_START"]
        lines += [f"{k} = {val}" for k, val in meta] + ["META_STOP", "", "DATA_START"]
        lines += [" ".join([lab, *row]) for lab, row in zip(labels, rows, strict=True)]
        lines += ["DATA_STOP"]
    else:
        rec = "quaternionAngVel" if has_w else "quaternionEphemeris"
        lines = _xml_header("AEM", "2.0", comments)
        lines += [f"        <{k}>{escape(val)}</{k}>" for k, val in meta]
        lines += ["      </metadata>", "      <data>"]
        for lab, row in zip(labels, rows, strict=True):
            lines += [
                "        <attitudeState>",
                f"          <{rec}>",
                f"            <EPOCH>{lab}</EPOCH>",
                "            <quaternion>",
            ]
            lines += [
                f"              <{t}>{x}</{t}>"
                for t, x in zip(("Q1", "Q2", "Q3", "QC"), row[:4], strict=True)
            ]
            lines.append("            </quaternion>")
            if has_w:
                lines.append("            <angVel>")
                lines += [
                    f'              <{t} units="deg/s">{x}</{t}>'
                    for t, x in zip(("ANGVEL_X", "ANGVEL_Y", "ANGVEL_Z"), row[4:], strict=True)
                ]
                lines.append("            </angVel>")
            lines += [f"          </{rec}>", "        </attitudeState>"]
        lines += ["      </data>", "    </segment>", "  </body>", "</aem>"]
    _write(path, lines)
    return path


__all__ = ["export_aem", "export_oem"]
