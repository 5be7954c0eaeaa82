"""Decompositions of a difference B − A: position and velocity in radial / in-track /
cross-track axes of A's orbit, the Earth orientation split into P, N and R with each one's
rotation vector, and the attitude difference as a rotation vector in body and LVLH axes."""

from __future__ import annotations

from typing import Any

import numpy as np

from dyncomp.compare.rotations import lvlh_matrix
from dyncomp.conventions import POS, _get_m, _get_v
from dyncomp.diagnose.common import VEL, Pair, apply, attitude_q, attitude_T, ric_matrix, rotvec


def _summary(t: np.ndarray, x: np.ndarray, axes: tuple[str, str, str]) -> dict[str, Any]:
    k = int(np.argmax(np.linalg.norm(x, axis=1)))
    return {
        "axes": list(axes),
        "max_abs": np.max(np.abs(x), axis=0).tolist(),
        "at_max": x[k].tolist(),
        "t_of_max_s": float(t[k]),
        "first": x[0].tolist(),
        "last": x[-1].tolist(),
    }


def decompose(p: Pair) -> dict[str, Any]:
    out: dict[str, Any] = {}
    a, b, t = p.a, p.b, p.t
    ra, rb, va, vb = _get_v(a, POS), _get_v(b, POS), _get_v(a, VEL), _get_v(b, VEL)
    if ra is not None and va is not None:
        L = ric_matrix(ra, va)
        ric = ("radial", "in-track", "cross-track")
        if rb is not None:
            out["position_ric_m"] = _summary(t, apply(L, rb - ra), ric)
        if vb is not None:
            out["velocity_ric_mps"] = _summary(t, apply(L, vb - va), ric)
    for stem in ("P", "N", "R", "T_j2000_to_ecef"):
        ma, mb = _get_m(a, stem), _get_m(b, stem)
        if ma is not None and mb is not None:
            out[f"rotation_{stem}_rad"] = _summary(
                t, rotvec(mb @ np.swapaxes(ma, 1, 2)), ("x", "y", "z")
            )
    Ta = attitude_T(a)
    if Ta is None:
        Ta = attitude_q(a)
    Tb = attitude_T(b)
    if Tb is None:
        Tb = attitude_q(b)
    if Ta is not None and Tb is not None:
        th = rotvec(Tb @ np.swapaxes(Ta, 1, 2))
        out["attitude_body_rad"] = _summary(t, th, ("x_body", "y_body", "z_body"))
        if ra is not None and va is not None:
            Ll = lvlh_matrix(ra, va)
            out["attitude_lvlh_rad"] = _summary(
                t, apply(Ll @ np.swapaxes(Ta, 1, 2), th), ("x_lvlh", "y_lvlh", "z_lvlh")
            )
    return out
