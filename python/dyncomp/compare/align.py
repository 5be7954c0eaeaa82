"""Putting two logs on common times.

* exact: times equal within 1e-9 s in both logs are used as they are;
* otherwise (no common time at all) the denser log is interpolated onto the other's times
  inside the overlap: position/velocity by Hermite interpolation through up to four
  neighbouring rows using the logged derivatives (velocity, and acceleration when present:
  degree 7, or 11 with acceleration), the attitude by SLERP between the two neighbouring
  quaternions (sign continuity), every other column by 4-point Lagrange interpolation.
  Rows are never interpolated across a gap longer than 1.5 log steps.
"""

from __future__ import annotations

from math import factorial

import numpy as np

from dyncomp.logio import FederateLog, mat_columns, vec_columns
from dyncomp.rotations import mat_to_quat, quat_to_mat, quiet, slerp
from dyncomp.timegrid import TIME_TOL_S, common_time_indices

_R = vec_columns("r_j2000", "m")
_V = vec_columns("v_j2000", "mps")
_A = vec_columns("a_j2000", "mps2")
_Q = ["q_j2000_body_s", "q_j2000_body_x", "q_j2000_body_y", "q_j2000_body_z"]
_T = mat_columns("T_j2000_body")


def hermite_eval(tn: np.ndarray, derivs: list[np.ndarray], tau: float) -> tuple[np.ndarray, ...]:
    """Value and first derivative at ``tau`` of the Hermite polynomial through nodes ``tn``
    matching ``derivs[d][i]`` = d-th derivative at node i (each (m, dim)); confluent divided
    differences (Newton form). Time is scaled internally for conditioning."""
    k = len(derivs)
    h = max(float(tn[-1] - tn[0]), 1e-300) if len(tn) > 1 else 1.0
    t0 = float(tn[0])
    z = np.repeat((np.asarray(tn, float) - t0) / h, k)
    nz = len(z)
    dim = derivs[0].shape[1]
    Q = np.zeros((nz, nz, dim))
    for i in range(nz):
        Q[i, 0] = derivs[0][i // k]
    for j in range(1, nz):
        for i in range(j, nz):
            if z[i] == z[i - j]:
                Q[i, j] = derivs[j][i // k] * (h**j) / factorial(j)
            else:
                Q[i, j] = (Q[i, j - 1] - Q[i - 1, j - 1]) / (z[i] - z[i - j])
    s = (tau - t0) / h
    p = Q[nz - 1, nz - 1].copy()
    dp = np.zeros(dim)
    for i in range(nz - 2, -1, -1):
        dp = dp * (s - z[i]) + p
        p = p * (s - z[i]) + Q[i, i]
    return p, dp / h


def _segments_ok(t: np.ndarray) -> tuple[np.ndarray, float]:
    """Boolean per interval: gap small enough to interpolate across; the max gap used."""
    dt = np.diff(t)
    max_gap = 1.5 * float(np.median(dt)) if dt.size else 0.0
    return dt <= max_gap, max_gap


_ROT_GROUPS = ("P", "N", "R", "T_j2000_to_ecef")
_RE = vec_columns("r_ecef", "m")


def _nodes(k: int, n: int, ok: np.ndarray, want: int = 4) -> np.ndarray:
    """Up to ``want`` neighbouring row indices around interval [k, k+1], never across a gap."""
    lo, hi = k, k + 1
    while hi - lo + 1 < want:
        grew = False
        if lo - 1 >= 0 and ok[lo - 1] and (hi - lo) % 2 == 1:
            lo -= 1
            grew = True
        elif hi + 1 < n and ok[hi]:
            hi += 1
            grew = True
        elif lo - 1 >= 0 and ok[lo - 1]:
            lo -= 1
            grew = True
        if not grew:
            break
    return np.arange(lo, hi + 1)


@quiet
def interpolate_log(log: FederateLog, tau: np.ndarray, skip_cols: set[str] | None = None):
    """Interpolate ``log`` onto times ``tau`` (inside its span); returns (columns, kept_mask,
    notes). Columns in ``skip_cols`` (e.g. flagged unset at t = 0) are not used as derivatives.

    Rotation matrices (attitude, P, N, R, T_j2000_to_ecef) are interpolated as rotations
    (SLERP of their quaternions); r_ecef is recomputed from the interpolated
    T_j2000_to_ecef and r_j2000 when the log has both."""
    skip_cols = skip_cols or set()
    t = log.t
    ok, _gap = _segments_ok(t)
    cols = log.columns
    have_rv = all(c in cols for c in _R + _V)
    have_a = have_rv and all(c in cols for c in _A) and not (set(_A) & skip_cols)
    have_q = all(c in cols for c in _Q)
    have_T = all(c in cols for c in _T)
    handled = {"t_s"}
    notes = []
    if have_rv:
        handled |= set(_R) | set(_V)
        notes.append(
            "position/velocity: Hermite through up to 4 rows using velocity"
            + (" and acceleration" if have_a else "")
        )
    rot_q: dict[str, np.ndarray] = {}
    if have_q or have_T:
        handled |= set(_Q) | set(_T)
        if have_q:
            q_att = np.column_stack([cols[c] for c in _Q])
            q_att = q_att / np.linalg.norm(q_att, axis=1)[:, None]
        else:
            q_att = mat_to_quat(log.mat("T_j2000_body"))
        notes.append("attitude: SLERP between neighbouring rows (sign continuity)")
    for g in _ROT_GROUPS:
        names = mat_columns(g)
        if all(c in cols for c in names):
            handled |= set(names)
            rot_q[g] = mat_to_quat(log.mat(g))
    if rot_q:
        notes.append(f"{', '.join(rot_q)}: SLERP of the rotation")
    ecef_from_T = have_rv and "T_j2000_to_ecef" in rot_q and all(c in cols for c in _RE)
    if ecef_from_T:
        handled |= set(_RE)
        notes.append("r_ecef: T_j2000_to_ecef r_j2000 of the interpolated values")
    other = [c for c in cols if c not in handled]
    if other:
        notes.append(f"{len(other)} other column(s): 4-point Lagrange")
        X = np.column_stack([cols[c] for c in other])
    r = np.column_stack([cols[c] for c in _R]) if have_rv else None
    v = np.column_stack([cols[c] for c in _V]) if have_rv else None
    a = np.column_stack([cols[c] for c in _A]) if have_a else None

    out: dict[str, list] = {c: [] for c in cols}
    kept = np.zeros(len(tau), dtype=bool)
    n = len(t)
    for m, tm in enumerate(tau):
        if tm < t[0] - TIME_TOL_S or tm > t[-1] + TIME_TOL_S:
            continue
        k = int(np.clip(np.searchsorted(t, tm) - 1, 0, n - 2))
        if not ok[k]:
            continue
        idx = _nodes(k, n, ok)
        tn = t[idx]
        kept[m] = True
        out["t_s"].append(tm)
        u = float((tm - t[k]) / (t[k + 1] - t[k]))
        p = None
        if have_rv:
            dr = [r[idx], v[idx]] + ([a[idx]] if have_a else [])
            p, _ = hermite_eval(tn, dr, tm)
            if have_a:
                pv, _ = hermite_eval(tn, [v[idx], a[idx]], tm)
            else:
                _, pv = hermite_eval(tn, dr, tm)
            for j in range(3):
                out[_R[j]].append(p[j])
                out[_V[j]].append(pv[j])
        if have_q or have_T:
            qi = slerp(q_att[k], q_att[k + 1], u)
            if have_q:
                for j, c in enumerate(_Q):
                    out[c].append(qi[j])
            if have_T:
                Ti = quat_to_mat(qi[None, :])[0]
                for j, c in enumerate(_T):
                    out[c].append(Ti[j // 3, j % 3])
        for g, qg in rot_q.items():
            Mi = quat_to_mat(slerp(qg[k], qg[k + 1], u)[None, :])[0]
            for j, c in enumerate(mat_columns(g)):
                out[c].append(Mi[j // 3, j % 3])
            if g == "T_j2000_to_ecef" and ecef_from_T:
                re = Mi @ p
                for j, c in enumerate(_RE):
                    out[c].append(re[j])
        if other:
            px, _ = hermite_eval(tn, [X[idx]], tm)
            for j, c in enumerate(other):
                out[c].append(px[j])
    columns = {c: np.asarray(vals, dtype=float) for c, vals in out.items()}
    return columns, kept, notes


def _common_rows(ta: np.ndarray, tb: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """:func:`common_time_indices`, with the shortcut for two logs of the same time grid: equal
    time columns whose steps all exceed the tolerance pair row i with row i (the nearest below
    is then never within the tolerance), which common_time_indices finds too."""
    n = len(ta)
    if n == len(tb) and (n < 2 or float(np.min(ta[1:] - ta[:-1])) > TIME_TOL_S):
        if np.array_equal(ta, tb):
            idx = np.arange(n)
            return idx, idx
    return common_time_indices(ta, tb)


def _take(columns: dict[str, np.ndarray], idx: np.ndarray) -> dict[str, np.ndarray]:
    """The rows ``idx`` (increasing) of every column: views when they are one contiguous run
    (two logs on the same grid), else copies; the same values either way."""
    if idx.size and int(idx[-1]) - int(idx[0]) + 1 == idx.size:
        lo, hi = int(idx[0]), int(idx[-1]) + 1
        return {c: v[lo:hi] for c, v in columns.items()}
    return {c: v[idx] for c, v in columns.items()}


def _median_step(t: np.ndarray) -> float:
    return float(np.median(np.diff(t))) if len(t) > 1 else np.inf


@quiet
def align(a: FederateLog, b: FederateLog, unset_a: set[str], unset_b: set[str]):
    """Both logs on common times: returns (cols_a, cols_b, info dict)."""
    ia, ib = _common_rows(a.t, b.t)
    if ia.size:
        info = {
            "method": "exact",
            "n_common": int(ia.size),
            "n_a": len(a),
            "n_b": len(b),
            "interpolated": None,
            "tolerance_s": TIME_TOL_S,
        }
        ca, cb = _take(a.columns, ia), _take(b.columns, ib)
        cb["t_s"] = ca["t_s"].copy()
        return ca, cb, info
    # no common time: interpolate the denser log onto the sparser log's times
    if len(a) < 2 and len(b) < 2:
        return None, None, {"method": "none", "reason": "no common times (single rows)"}
    interp_b = _median_step(b.t) <= _median_step(a.t)
    src, dst = (b, a) if interp_b else (a, b)
    unset = unset_b if interp_b else unset_a
    cols, kept, notes = interpolate_log(src, dst.t, unset)
    info = {
        "method": "interpolated",
        "interpolated": "B" if interp_b else "A",
        "n_common": int(kept.sum()),
        "n_a": len(a),
        "n_b": len(b),
        "notes": notes,
    }
    if not kept.any():
        info["reason"] = "no common times and no overlap to interpolate in"
        return None, None, info
    fixed = {c: v[kept] for c, v in dst.columns.items()}
    if interp_b:
        return fixed, cols, info
    return cols, fixed, info
