"""Convention detectors: each applies the fix of one logging convention to B (the inverse of
the injections of :mod:`dyncomp.conventions`) and reports the residual of every group after
the fix. A convention is confirmed when its fix makes the difference vanish.
"""

from __future__ import annotations

import copy
from collections.abc import Callable

import numpy as np

from dyncomp.compare.rotations import SEQUENCE_AXES
from dyncomp.conventions import ECEF, POS, QUAT, _get_m, _get_v, _mcols, _set_m, _set_v
from dyncomp.diagnose.cause import Cause
from dyncomp.diagnose.common import EULER, W_BODY, attitude_T, group_max, group_series, score
from dyncomp.diagnose.signatures import Context
from dyncomp.logio import FederateLog

Fix = Callable[[FederateLog], FederateLog | None]


def _fixed(log: FederateLog, edit: Callable[[dict[str, np.ndarray], dict], None]) -> FederateLog:
    cols = {k: np.array(v, copy=True) for k, v in log.columns.items()}
    meta = copy.deepcopy(log.meta)
    edit(cols, meta)
    return FederateLog(columns=cols, meta=meta, source=log.source)


def fix_conjugate(b: FederateLog) -> FederateLog | None:
    if not b.has(*QUAT):
        return None

    def e(c, m):
        for k in QUAT[1:]:
            c[k] = -c[k]

    return _fixed(b, e)


def fix_scalar_last(b: FederateLog) -> FederateLog | None:
    if not b.has(*QUAT):
        return None
    q = _get_v(b, QUAT)
    return _fixed(b, lambda c, m: _set_v(c, QUAT, q[:, [3, 0, 1, 2]]))


def _transpose(stems: tuple[str, ...]) -> Fix:
    def f(b: FederateLog) -> FederateLog | None:
        ms = {s: _get_m(b, s) for s in stems}
        ms = {s: m for s, m in ms.items() if m is not None}
        if not ms:
            return None

        def e(c, m):
            for s, M in ms.items():
                _set_m(c, s, np.swapaxes(M, 1, 2))

        return _fixed(b, e)

    return f


def fix_degrees(b: FederateLog) -> FederateLog | None:
    if not b.has(*EULER):
        return None

    def e(c, m):
        for k in list(c):
            if k.startswith("euler_") and k.endswith("_rad"):
                c[k] = np.radians(c[k])

    return _fixed(b, e)


def fix_km(b: FederateLog) -> FederateLog | None:
    if not b.has(*POS) and not b.has(*ECEF):
        return None

    def e(c, m):
        for g in (POS, ECEF):
            for k in g:
                if k in c:
                    c[k] = c[k] * 1000.0

    return _fixed(b, e)


def fix_body_rate_frame(b: FederateLog) -> FederateLog | None:
    T = attitude_T(b)
    w = _get_v(b, W_BODY)
    if T is None or w is None:
        return None
    return _fixed(b, lambda c, m: _set_v(c, W_BODY, np.einsum("nij,nj->ni", T, w)))


def _euler_as(seq: str) -> Fix:
    def f(b: FederateLog) -> FederateLog | None:
        if not b.has(*EULER):
            return None

        def e(c, m):
            m.setdefault("euler_sequences", {})["j2000"] = seq

        return _fixed(b, e)

    return f


def _factor(a: FederateLog, b: FederateLog) -> float:
    ra, rb = _get_v(a, POS), _get_v(b, POS)
    if ra is None or rb is None:
        ra, rb = _get_v(a, ECEF), _get_v(b, ECEF)
    return float(np.median(np.linalg.norm(ra, axis=1) / np.linalg.norm(rb, axis=1)))


#: kind, fix, the groups the fix can change (the detector runs only when one is off)
DETECTORS: tuple[tuple[str, Fix, tuple[str, ...]], ...] = (
    ("quaternion_conjugate", fix_conjugate, ("att_q",)),
    ("quaternion_scalar_last", fix_scalar_last, ("att_q",)),
    ("attitude_matrix_transposed", _transpose(("T_j2000_body",)), ("att_T",)),
    ("rnp_transposed", _transpose(("P", "N", "R", "T_j2000_to_ecef")), ("P", "N", "R")),
    ("degrees_vs_radians", fix_degrees, ("att_euler",)),
    ("km_vs_m", fix_km, ("r_j2000", "r_ecef")),
    ("body_rate_frame", fix_body_rate_frame, ("w_body",)),
)


def detect(c: Context) -> list[Cause]:
    out: list[Cause] = []
    off = {k for k, v in group_max(c.raw).items() if v > 0}
    cands = list(DETECTORS)
    seq = (c.p.b.meta.get("euler_sequences") or {}).get("j2000")
    for other in SEQUENCE_AXES:
        if other != seq:
            cands.append(("euler_sequence", _euler_as(other), ("att_euler",)))
    for kind, fix, groups in cands:
        if not off.intersection(groups) and not (
            kind == "rnp_transposed" and "T_j2000_to_ecef" in off
        ):
            continue
        fixed = fix(c.p.b)
        if fixed is None:
            continue
        s = group_series(c.p.a, fixed)
        after = {**c.raw, **s}
        before = group_max(c.raw)
        touched = {g: (before.get(g, 0.0), group_max(s).get(g, 0.0)) for g in s if g in before}
        touched = {g: v for g, v in touched.items() if v[0] != v[1]}
        if not any(y < x for x, y in touched.values()) or score(after) >= score(c.raw):
            continue
        if kind == "euler_sequence":
            est: float | str = fixed.meta["euler_sequences"]["j2000"]
            unit = "sequence"
        elif kind == "km_vs_m":
            est, unit = _factor(c.p.a, c.p.b), "A/B"
        elif kind == "degrees_vs_radians":
            est, unit = 180.0 / np.pi, "B/A"
        else:
            est, unit = "yes", ""
        ev = "; ".join(f"{g}: {x:.3g} -> {y:.3g}" for g, (x, y) in touched.items())
        out.append(
            Cause(
                kind,
                est,
                unit,
                group_max(after),
                score(after),
                f"fix applied to B; max difference {ev}",
                nparams=0 if kind != "euler_sequence" else 1,
            )
        )
    return out


__all__ = ["DETECTORS", "_mcols", "detect"]
