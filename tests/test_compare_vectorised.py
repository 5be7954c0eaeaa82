"""The vectorised comparison kernels give bit for bit what a row-by-row evaluation gives.

The row-by-row versions below are written from the definitions (Shepperd's largest-component
rule; the nearest neighbour below, else above, within 1e-9 s) and are slow on purpose: they are
the reference the stacked numpy versions must reproduce exactly, on random rotations, on the
four branches of Shepperd's rule and on 180-degree rotations.
"""

from __future__ import annotations

import numpy as np

from dyncomp.compare.align import TIME_TOL_S, common_time_indices
from dyncomp.compare.rotations import mat_to_quat, quat_to_mat


def _mat_to_quat_rows(T: np.ndarray) -> np.ndarray:
    out = np.empty((len(T), 4))
    for i, t in enumerate(T):
        tr = t[0, 0] + t[1, 1] + t[2, 2]
        cand = [1 + tr, 1 + 2 * t[0, 0] - tr, 1 + 2 * t[1, 1] - tr, 1 + 2 * t[2, 2] - tr]
        k = int(np.argmax(cand))
        r = 0.5 * np.sqrt(cand[k])
        f = 0.25 / r
        d21, d02, d10 = t[2, 1] - t[1, 2], t[0, 2] - t[2, 0], t[1, 0] - t[0, 1]
        s01, s02, s12 = t[0, 1] + t[1, 0], t[0, 2] + t[2, 0], t[1, 2] + t[2, 1]
        q = {
            0: [r, d21 * f, d02 * f, d10 * f],
            1: [d21 * f, r, s01 * f, s02 * f],
            2: [d02 * f, s01 * f, r, s12 * f],
            3: [d10 * f, s02 * f, s12 * f, r],
        }[k]
        out[i] = -np.array(q) if q[0] < 0 else np.array(q)
    return out


def _common_rows(ta, tb, tol=TIME_TOL_S):
    ia, ib = [], []
    for i, x in enumerate(ta):
        k = int(np.searchsorted(tb, x))
        for kk in (k - 1, k, k + 1):
            if 0 <= kk < len(tb) and abs(tb[kk] - x) <= tol:
                ia.append(i)
                ib.append(kk)
                break
    return np.array(ia, dtype=int), np.array(ib, dtype=int)


def test_mat_to_quat_bit_identical_to_rows():
    rng = np.random.default_rng(13)
    q = rng.normal(size=(4000, 4))
    q /= np.linalg.norm(q, axis=1)[:, None]
    # each of the four largest components, and 180-degree turns (s = 0)
    q[:4] = np.eye(4)
    q[4:7] = np.array([[0.0, 1.0, 1.0, 0.0], [0.0, 0.0, 1.0, 1.0], [0.0, 1.0, 0.0, 1.0]]) / np.sqrt(
        2
    )
    T = quat_to_mat(q)
    got, ref = mat_to_quat(T), _mat_to_quat_rows(T)
    n_diff = int(np.sum(got != ref))
    err = float(np.max(np.abs(np.abs(np.sum(got * q, axis=1)) - 1.0)))
    print(f"mat_to_quat: {n_diff} bits differ of {got.size}; round trip |q.q0| - 1 max {err:.2e}")
    assert n_diff == 0
    assert err < 1e-14
    branches = np.bincount(np.argmax(np.abs(ref), axis=1), minlength=4)
    print(f"rows per largest component: {branches.tolist()}")
    assert branches.min() > 0


def test_common_time_indices_as_rows():
    rng = np.random.default_rng(9)
    tb = np.arange(0.0, 600.0, 0.03125)
    ta = np.sort(
        np.concatenate(
            [tb[::7] + rng.uniform(-5e-10, 5e-10, tb[::7].size), rng.uniform(0.0, 600.0, 300)]
        )
    )
    for x, y in ((ta, tb), (tb, ta), (ta, tb[:1]), (ta[:0], tb), (ta, tb[:0])):
        got, ref = common_time_indices(x, y), _common_rows(x, y)
        print(f"common rows: {got[0].size} (rows {ref[0].size})")
        assert np.array_equal(got[0], ref[0]) and np.array_equal(got[1], ref[1])
