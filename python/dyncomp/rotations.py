"""Attitude helpers (importers, references, comparison): quaternion <-> matrix, Euler angles, LVLH, SLERP.

Conventions of LOG_SCHEMA.md / SCENARIOS.md sec. 10.3: the quaternion is JEOD's
left-transformation quaternion, scalar first, q = [cos(θ/2), -sin(θ/2) u]; the matrix is the
passive transformation v_body = T v_ref; an Euler sequence (a1, a2, a3) about axes (i, j, k)
means T = M_k(a3) M_j(a2) M_i(a1) with M the passive (frame) rotations.
All functions work on stacks: q (n, 4), T (n, 3, 3).
"""

from __future__ import annotations

import functools
import warnings
from collections.abc import Callable
from typing import Any

import numpy as np


def quiet(fn: Callable[..., Any]) -> Callable[..., Any]:
    """Run ``fn`` with numpy's floating-point warnings (overflow, invalid, divide by zero,
    all-NaN slices) silenced: a degenerate input shows as NaN/inf in the result, which the
    engine reports, never as a RuntimeWarning on stderr."""

    @functools.wraps(fn)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        with np.errstate(all="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            return fn(*args, **kwargs)

    return wrapper


#: sequence name -> axes (0 = x/roll, 1 = y/pitch, 2 = z/yaw), in sequence order
SEQUENCE_AXES = {
    "roll_pitch_yaw": (0, 1, 2),
    "pitch_yaw_roll": (1, 2, 0),
    "yaw_pitch_roll": (2, 1, 0),
}
#: short names used in criteria quantities
SHORT_SEQUENCES = {"rpy": "roll_pitch_yaw", "pyr": "pitch_yaw_roll", "ypr": "yaw_pitch_roll"}
AXIS_NAMES = ("roll", "pitch", "yaw")


@quiet
def quat_to_mat(q: np.ndarray) -> np.ndarray:
    """T = (s² − v·v) I + 2 v vᵀ + 2 s [v]ₓ for q = [s, v] (left transformation; COLUMNS.md),
    [v]ₓ the cross-product matrix ([v]ₓ w = v × w)."""
    q = np.asarray(q, dtype=float)
    s, x, y, z = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    vv = x * x + y * y + z * z
    d = s * s - vv
    T = np.empty((len(q), 3, 3))
    T[:, 0, 0] = d + 2 * x * x
    T[:, 1, 1] = d + 2 * y * y
    T[:, 2, 2] = d + 2 * z * z
    T[:, 0, 1] = 2 * (x * y - s * z)
    T[:, 1, 0] = 2 * (x * y + s * z)
    T[:, 0, 2] = 2 * (x * z + s * y)
    T[:, 2, 0] = 2 * (x * z - s * y)
    T[:, 1, 2] = 2 * (y * z - s * x)
    T[:, 2, 1] = 2 * (y * z + s * x)
    return T


@quiet
def mat_to_quat(T: np.ndarray) -> np.ndarray:
    """Inverse of :func:`quat_to_mat` (Shepperd's choice of the largest component), s >= 0.

    Vectorised over the stack: each row is computed by the same floating-point operations
    in the same order as a row-by-row evaluation would use (the results are bit-identical)."""
    T = np.asarray(T, dtype=float)
    n = len(T)
    q = np.empty((n, 4))
    t00, t11, t22 = T[:, 0, 0], T[:, 1, 1], T[:, 2, 2]
    tr = t00 + t11 + t22
    cand = np.stack([1 + tr, 1 + 2 * t00 - tr, 1 + 2 * t11 - tr, 1 + 2 * t22 - tr], axis=1)
    big = np.argmax(cand, axis=1)
    r = 0.5 * np.sqrt(cand[np.arange(n), big])  # |component k|
    with np.errstate(divide="ignore"):
        f = 0.25 / r
    d21, d02, d10 = T[:, 2, 1] - T[:, 1, 2], T[:, 0, 2] - T[:, 2, 0], T[:, 1, 0] - T[:, 0, 1]
    s01, s02, s12 = T[:, 0, 1] + T[:, 1, 0], T[:, 0, 2] + T[:, 2, 0], T[:, 1, 2] + T[:, 2, 1]
    # (component k, then the other three as (index, numerator)) for k = s, x, y, z
    cases = (
        ((1, d21), (2, d02), (3, d10)),
        ((0, d21), (2, s01), (3, s02)),
        ((0, d02), (1, s01), (3, s12)),
        ((0, d10), (1, s02), (2, s12)),
    )
    for k, others in enumerate(cases):
        m = big == k
        if not m.any():
            continue
        q[m, k] = r[m]
        for j, num in others:
            q[m, j] = num[m] * f[m]
    neg = q[:, 0] < 0
    q[neg] = -q[neg]
    return q


def passive_rot(axis: int, angle: np.ndarray) -> np.ndarray:
    """Passive (frame) rotation M_axis(angle), e.g. about x: [[1,0,0],[0,c,s],[0,-s,c]]."""
    a = np.atleast_1d(np.asarray(angle, dtype=float))
    c, s = np.cos(a), np.sin(a)
    M = np.zeros((len(a), 3, 3))
    i, j = (axis + 1) % 3, (axis + 2) % 3
    M[:, axis, axis] = 1.0
    M[:, i, i] = c
    M[:, j, j] = c
    M[:, i, j] = s
    M[:, j, i] = -s
    return M


def euler_to_mat(angles: np.ndarray, sequence: str) -> np.ndarray:
    """T = M_k(a3) M_j(a2) M_i(a1) for the named sequence; ``angles`` (n, 3) in sequence order."""
    ax = SEQUENCE_AXES[sequence]
    a = np.atleast_2d(angles)
    return passive_rot(ax[2], a[:, 2]) @ passive_rot(ax[1], a[:, 1]) @ passive_rot(ax[0], a[:, 0])


@quiet
def mat_to_euler(T: np.ndarray, sequence: str) -> np.ndarray:
    """Euler angles (n, 3), in sequence order, of T = M_k(a3) M_j(a2) M_i(a1).

    With ε = +1 for a cyclic axis order (and −1 otherwise): T[k,i] = ε sin a2,
    T[k,j] = −ε sin a1 cos a2, T[k,k] = cos a1 cos a2, T[j,i] = −ε cos a2 sin a3,
    T[i,i] = cos a2 cos a3 (product of the three passive rotations, expanded).
    """
    i, j, k = SEQUENCE_AXES[sequence]
    eps = 1.0 if (i, j, k) in ((0, 1, 2), (1, 2, 0), (2, 0, 1)) else -1.0
    T = np.asarray(T)
    a1 = np.arctan2(-eps * T[:, k, j], T[:, k, k])
    a2 = np.arcsin(np.clip(eps * T[:, k, i], -1.0, 1.0))
    a3 = np.arctan2(-eps * T[:, j, i], T[:, i, i])
    return np.column_stack([a1, a2, a3])


@quiet
def lvlh_matrix(r: np.ndarray, v: np.ndarray) -> np.ndarray:
    """T_ref_to_lvlh (rows x, y, z): z = −r/|r|, y = −h/|h|, x = y × z (SCENARIOS.md 10.2)."""
    z = -r / np.linalg.norm(r, axis=1)[:, None]
    h = np.cross(r, v)
    y = -h / np.linalg.norm(h, axis=1)[:, None]
    x = np.cross(y, z)
    return np.stack([x, y, z], axis=1)


def wrap_pi(a: np.ndarray) -> np.ndarray:
    """Wrap angles to [−π, π)."""
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi


@quiet
def rotation_angle(Ta: np.ndarray, Tb: np.ndarray) -> np.ndarray:
    """Angle [rad] of the single rotation taking attitude B to attitude A (from Ta Tbᵀ)."""
    q = mat_to_quat(Ta @ np.swapaxes(Tb, 1, 2))
    return 2.0 * np.arctan2(np.linalg.norm(q[:, 1:], axis=1), np.abs(q[:, 0]))


@quiet
def slerp(q0: np.ndarray, q1: np.ndarray, u: float) -> np.ndarray:
    """Spherical linear interpolation between unit quaternions, with sign continuity."""
    d = float(np.dot(q0, q1))
    if d < 0.0:
        q1 = -q1
        d = -d
    if d > 1.0 - 1e-12:
        q = q0 + u * (q1 - q0)
        return q / np.linalg.norm(q)
    th = np.arccos(min(d, 1.0))
    s = np.sin(th)
    return (np.sin((1 - u) * th) * q0 + np.sin(u * th) * q1) / s
