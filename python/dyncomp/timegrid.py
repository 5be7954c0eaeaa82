"""Time-grid helpers shared by the importers and the comparison (no dependency on either).

:data:`TIME_TOL_S` is the tolerance under which two log times are the same time.
"""

from __future__ import annotations

import numpy as np

#: two log times closer than this are the same time [s]
TIME_TOL_S = 1e-9


def common_time_indices(ta: np.ndarray, tb: np.ndarray, tol: float = TIME_TOL_S):
    """Index arrays (ia, ib) of the times present in both (|Δt| ≤ tol)."""
    j = np.clip(np.searchsorted(tb, ta), 1, max(len(tb) - 1, 1))
    ia, ib = [], []
    for i, k in enumerate(j):
        for kk in (k - 1, k):
            if 0 <= kk < len(tb) and abs(tb[kk] - ta[i]) <= tol:
                ia.append(i)
                ib.append(kk)
                break
    return np.array(ia, dtype=int), np.array(ib, dtype=int)
