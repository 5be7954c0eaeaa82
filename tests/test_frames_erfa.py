"""IAU-76/80 Earth orientation of dyncomp._core vs pyerfa over 1990-2030 (200 random dates).

pyerfa is an independent implementation of the same standards (SOFA/ERFA): pmat76, nut80,
obl80, numat, gmst82, eqeq94 (minus its complementary terms), pom00. Tolerance 1e-12 per
matrix element / radian.
"""

from __future__ import annotations

import erfa
import numpy as np
import pytest

from dyncomp import _core

# tier 2: against an independent reference
pytestmark = pytest.mark.tier2

TOL = 1e-12
RNG = np.random.default_rng(20071120)
# Two-part dates: day at 0h (x.5) + fraction, 1990-01-01 .. 2030-01-01.
JD_1990, JD_2030 = 2447892.5, 2462502.5
DAYS = JD_1990 + np.floor(RNG.uniform(0, JD_2030 - JD_1990, 200))
FRACS = RNG.uniform(0, 1, 200)
UT1_MINUS_TT_D = -64.653 / 86400.0


def _maxdiff(a, b) -> float:
    return float(np.max(np.abs(np.asarray(a, float) - np.asarray(b, float))))


def _rz(a: float) -> np.ndarray:
    return erfa.rz(a, np.eye(3))


def test_precession_vs_pmat76() -> None:
    err = max(
        _maxdiff(_core.pmat76(d, f), erfa.pmat76(d, f)) for d, f in zip(DAYS, FRACS, strict=True)
    )
    print(f"P vs erfa.pmat76: max element error {err:.2e}")
    assert err <= TOL


def test_nutation_obliquity_and_matrix() -> None:
    e_nut = e_obl = e_mat = 0.0
    for d, f in zip(DAYS, FRACS, strict=True):
        dpsi, deps = _core.nut80(d, f)
        rdpsi, rdeps = erfa.nut80(d, f)
        e_nut = max(e_nut, abs(dpsi - rdpsi), abs(deps - rdeps))
        eps = _core.obl80(d, f)
        e_obl = max(e_obl, abs(eps - erfa.obl80(d, f)))
        e_mat = max(e_mat, _maxdiff(_core.numat(eps, dpsi, deps), erfa.numat(eps, dpsi, deps)))
        e_mat = max(e_mat, _maxdiff(_core.earth_orientation(d, f, d, f)["n"], erfa.nutm80(d, f)))
    print(f"nut80 dpsi/deps max error {e_nut:.2e} rad; obl80 {e_obl:.2e} rad; N {e_mat:.2e}")
    # 1e-13 rad is finer than the smallest term of the series (1e-5" T ~ 5e-12 rad), so a
    # wrong coefficient anywhere in the 106-term table would fail here.
    assert e_nut <= 1e-13
    assert e_obl <= TOL and e_mat <= TOL


def test_gmst_eqeq_r_and_full_matrix() -> None:
    e_gmst = e_eqeq = e_r = e_t = e_w = 0.0
    for d, f in zip(DAYS, FRACS, strict=True):
        ut2 = f + UT1_MINUS_TT_D
        eo = _core.earth_orientation(d, f, d, ut2)
        g_ref = erfa.gmst82(d, ut2)
        e_gmst = max(e_gmst, abs(_core.gmst82(d, ut2) - g_ref), abs(eo["gmst"] - g_ref))
        # JEOD's EqEq uses the true obliquity: dpsi cos(eps_bar + deps) from erfa's pieces.
        dpsi, deps = erfa.nut80(d, f)
        eps_bar = erfa.obl80(d, f)
        eq_ref2 = dpsi * np.cos(eps_bar + deps)
        e_eqeq = max(e_eqeq, abs(eo["eqeq"] - eq_ref2))
        # erfa.eqeq94 = dpsi cos(eps_bar) + 0.00264" sin(Om) + 0.000063" sin(2 Om): with the
        # complementary terms removed and the mean -> true obliquity difference applied it
        # must agree too (Omega from erfa.faom03, the same IAU 1980 polynomial).
        t = ((d - 2451545.0) + f) / 36525.0
        om = erfa.faom03(t)
        comp = (0.00264 * np.sin(om) + 0.000063 * np.sin(2 * om)) * np.pi / 648000.0
        eq94 = erfa.eqeq94(d, f) - comp + dpsi * (np.cos(eps_bar + deps) - np.cos(eps_bar))
        e_eqeq = max(e_eqeq, abs(eo["eqeq"] - eq94))
        gast_ref = g_ref + eq_ref2
        r_ref = _rz(gast_ref)
        e_r = max(e_r, _maxdiff(eo["r"], r_ref))
        t_ref = r_ref @ erfa.nutm80(d, f) @ erfa.pmat76(d, f)
        e_t = max(e_t, _maxdiff(eo["t_j2000_to_ecef"], t_ref))
        xp, yp = 1e-6 * (f - 0.5), 2e-6 * f
        w_ref = erfa.pom00(xp, yp, 0.0)
        e_w = max(e_w, _maxdiff(_core.polar_motion(xp, yp), w_ref))
        eop = _core.earth_orientation(d, f, d, ut2, [xp, yp])
        e_w = max(e_w, _maxdiff(eop["t_j2000_to_ecef"], w_ref @ t_ref))
    print(
        f"GMST82 {e_gmst:.2e} rad, EqEq {e_eqeq:.2e} rad, R {e_r:.2e}, "
        f"T=RNP {e_t:.2e}, polar motion / W R N P {e_w:.2e}"
    )
    assert e_gmst <= TOL and e_eqeq <= TOL and e_r <= TOL and e_t <= TOL and e_w <= TOL


def test_eqeq_classical_kernel() -> None:
    dpsi, eps = 3.1e-5, 0.4090926
    got = _core.eqeq_classical(dpsi, eps)
    err = abs(got - dpsi * np.cos(eps))
    print(f"eqeq_classical vs dpsi cos(eps): {err:.2e}")
    assert err <= 1e-20
