"""Time-grid helpers shared by the importers and the comparison (no dependency on either).

:data:`TIME_TOL_S` is the tolerance under which two log times are the same time.
"""

from __future__ import annotations

import numpy as np

#: two log times closer than this are the same time [s]
TIME_TOL_S = 1e-9


def common_time_indices(ta: np.ndarray, tb: np.ndarray, tol: float = TIME_TOL_S):
    """Index arrays (ia, ib) of the times present in both (|Δt| ≤ tol): for each time of A,
    the neighbour of B below its insertion point if it is close enough, else the one above."""
    ta, tb = np.asarray(ta, dtype=float), np.asarray(tb, dtype=float)
    nb = len(tb)
    j = np.clip(np.searchsorted(tb, ta), 1, max(nb - 1, 1))
    if nb == 0:
        return np.array([], dtype=int), np.array([], dtype=int)
    lo, hi = j - 1, j
    in_hi = hi < nb
    m_lo = np.abs(tb[lo] - ta) <= tol
    m_hi = ~m_lo & in_hi & (np.abs(tb[np.minimum(hi, nb - 1)] - ta) <= tol)
    ia = np.flatnonzero(m_lo | m_hi)
    ib = np.where(m_lo, lo, hi)[ia]
    return ia.astype(int), ib.astype(int)
