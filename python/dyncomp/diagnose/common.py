"""Paired rows, column groups and small rotation helpers shared by the diagnosis modules.

A *group* is one physical quantity compared between the logs A (the reference) and B as a
time series of vectors in SI units: a position difference [m], a rotation vector [rad] of the
small (or large) rotation taking A's attitude or Earth orientation to B's, a body-rate
difference [rad/s]. Each group has a tolerance (the paper's criterion for the quantity where
there is one) used to rank causes, and a floor below which two logs count as equal.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dyncomp import DyncompInputError
from dyncomp.compare.rotations import SEQUENCE_AXES, euler_to_mat, mat_to_quat, quat_to_mat
from dyncomp.conventions import ECEF, POS, QUAT, _get_m, _get_v, _vcols
from dyncomp.logio import FederateLog

VEL = _vcols("v_j2000", "mps")
ACC = _vcols("a_j2000", "mps2")
W_BODY = _vcols("w_body", "radps")
SUN = _vcols("r_sun_j2000", "m")
MOON = _vcols("r_moon_j2000", "m")
EULER = ("euler_j2000_1_rad", "euler_j2000_2_rad", "euler_j2000_3_rad")

#: group -> (unit, tolerance used for ranking, floor of "no difference")
GROUPS: dict[str, tuple[str, float, float]] = {
    "r_j2000": ("m", 1e-3, 1e-6),
    "r_ecef": ("m", 1e-2, 1e-5),
    "T_j2000_to_ecef": ("rad", 1e-9, 1e-12),
    "P": ("rad", 1e-9, 1e-12),
    "N": ("rad", 1e-9, 1e-12),
    "R": ("rad", 1e-9, 1e-12),
    "att_T": ("rad", 1.7453292519943295e-3, 1e-9),
    "att_q": ("rad", 1.7453292519943295e-3, 1e-9),
    "att_euler": ("rad", 1.7453292519943295e-3, 1e-9),
    "w_body": ("rad/s", 1e-6, 1e-12),
    "r_sun": ("m", 1.0, 1e-3),
    "r_moon": ("m", 1.0, 1e-3),
}
_T_TOL_S = 1e-9


def cross_matrix(v: np.ndarray) -> np.ndarray:
    """[v]ₓ for a stack of vectors (n, 3) -> (n, 3, 3): [v]ₓ w = v × w."""
    v = np.atleast_2d(v)
    K = np.zeros((len(v), 3, 3))
    K[:, 0, 1], K[:, 0, 2] = -v[:, 2], v[:, 1]
    K[:, 1, 0], K[:, 1, 2] = v[:, 2], -v[:, 0]
    K[:, 2, 0], K[:, 2, 1] = -v[:, 1], v[:, 0]
    return K


def rotvec(D: np.ndarray) -> np.ndarray:
    """Rotation vector θu [rad] of passive rotations D (n, 3, 3) = M_u(θ): D ≈ I − [θ]ₓ for a
    small angle (the frame turned by θ about u); exact for any angle (from the quaternion)."""
    q = mat_to_quat(D)  # [cos(θ/2), −sin(θ/2) u], s >= 0
    nv = np.linalg.norm(q[:, 1:], axis=1)
    ang = 2.0 * np.arctan2(nv, q[:, 0])
    with np.errstate(invalid="ignore", divide="ignore"):
        f = np.where(nv > 1e-300, -ang / np.where(nv > 0, nv, 1.0), -2.0)
    return q[:, 1:] * f[:, None]


def rot_from_vec(theta: np.ndarray) -> np.ndarray:
    """Passive rotation matrices of rotation vectors (n, 3) (inverse of :func:`rotvec`)."""
    theta = np.atleast_2d(theta)
    ang = np.linalg.norm(theta, axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        u = np.where(ang[:, None] > 0, theta / np.where(ang > 0, ang, 1.0)[:, None], 0.0)
    q = np.column_stack([np.cos(ang / 2), -np.sin(ang / 2)[:, None] * u])
    return quat_to_mat(q)


def ric_matrix(r: np.ndarray, v: np.ndarray) -> np.ndarray:
    """T_j2000_to_ric (rows radial, in-track, cross-track) for stacks of r, v."""
    x = r / np.linalg.norm(r, axis=1)[:, None]
    h = np.cross(r, v)
    z = h / np.linalg.norm(h, axis=1)[:, None]
    y = np.cross(z, x)
    return np.stack([x, y, z], axis=1)


def apply(M: np.ndarray, v: np.ndarray) -> np.ndarray:
    return np.einsum("nij,nj->ni", M, v)


def attitude_T(log: FederateLog) -> np.ndarray | None:
    return _get_m(log, "T_j2000_body")


def attitude_q(log: FederateLog) -> np.ndarray | None:
    q = _get_v(log, QUAT)
    if q is None:
        return None
    return quat_to_mat(q / np.linalg.norm(q, axis=1)[:, None])


def attitude_euler(log: FederateLog, seq: str | None = None) -> np.ndarray | None:
    e = _get_v(log, EULER)
    seq = seq or (log.meta.get("euler_sequences") or {}).get("j2000")
    if e is None or seq not in SEQUENCE_AXES:
        return None
    return euler_to_mat(e, seq)


@dataclass
class Pair:
    """A and B on their common log times (rows paired to 1e-9 s)."""

    a: FederateLog
    b: FederateLog
    t: np.ndarray

    @classmethod
    def of(cls, a: FederateLog, b: FederateLog) -> Pair:
        ta, tb = np.asarray(a.t, float), np.asarray(b.t, float)
        j = np.searchsorted(tb, ta)
        j = np.clip(j, 0, len(tb) - 1)
        jm = np.clip(j - 1, 0, len(tb) - 1)
        best = np.where(np.abs(tb[jm] - ta) < np.abs(tb[j] - ta), jm, j)
        ok = np.abs(tb[best] - ta) <= _T_TOL_S
        if not np.any(ok):
            raise DyncompInputError(
                f"{a.label} and {b.label} have no common log time (A {ta[0]:g}–{ta[-1]:g} s, "
                f"B {tb[0]:g}–{tb[-1]:g} s): nothing to explain"
            )
        ia, ib = np.nonzero(ok)[0], best[ok]
        return cls(_rows(a, ia), _rows(b, ib), ta[ia])


def _rows(log: FederateLog, idx: np.ndarray) -> FederateLog:
    cols = {k: np.asarray(v)[idx] for k, v in log.columns.items()}
    return FederateLog(columns=cols, meta=log.meta, source=log.source)


def group_series(a: FederateLog, b: FederateLog) -> dict[str, np.ndarray]:
    """Difference series (n, 3) of every group present in both (rows already paired)."""
    out: dict[str, np.ndarray] = {}
    for name, cols in (("r_j2000", POS), ("r_ecef", ECEF), ("r_sun", SUN), ("r_moon", MOON)):
        va, vb = _get_v(a, cols), _get_v(b, cols)
        if va is not None and vb is not None:
            out[name] = vb - va
    for stem in ("T_j2000_to_ecef", "P", "N", "R"):
        ma, mb = _get_m(a, stem), _get_m(b, stem)
        if ma is not None and mb is not None:
            out[stem] = rotvec(mb @ np.swapaxes(ma, 1, 2))
    Ta = attitude_T(a)
    if Ta is None:
        Ta = attitude_q(a)
    if Ta is not None:
        for name, f in (
            ("att_T", attitude_T),
            ("att_q", attitude_q),
            ("att_euler", attitude_euler),
        ):
            Tb = f(b)
            if Tb is not None:
                out[name] = rotvec(Tb @ np.swapaxes(Ta, 1, 2))
    wa, wb = _get_v(a, W_BODY), _get_v(b, W_BODY)
    if wa is not None and wb is not None:
        out["w_body"] = wb - wa
    return out


def group_max(series: dict[str, np.ndarray]) -> dict[str, float]:
    return {k: float(np.max(np.linalg.norm(v, axis=1))) for k, v in series.items()}


def score(series: dict[str, np.ndarray]) -> float:
    """max over groups of max |difference| / tolerance (≤ 1: within every tolerance)."""
    m = group_max(series)
    return max((v / GROUPS[k][1] for k, v in m.items()), default=0.0)


def significant(series: dict[str, np.ndarray]) -> dict[str, float]:
    """The groups whose difference is above their floor."""
    return {k: v for k, v in group_max(series).items() if v > GROUPS[k][2]}


def with_columns(log: FederateLog, cols: dict[str, np.ndarray], drop=()) -> FederateLog:
    c = {k: v for k, v in log.columns.items() if k not in drop}
    c.update(cols)
    return FederateLog(columns=c, meta=log.meta, source=log.source)
