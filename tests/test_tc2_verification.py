"""Test cases 1 and 2 end to end through the catalogue: the reference federate in both
integrator modes against the analytic Kepler federate (independent: closed-form two-body and
pyerfa Earth orientation)."""

from __future__ import annotations

import numpy as np
import pytest

from dyncomp.federates import run_federate


@pytest.fixture(scope="module")
def run2_logs():
    return {f: run_federate("RUN_2", f) for f in ("reference", "reference-parity", "analytic")}


def _pos(log):
    return np.stack([log.columns[f"r_j2000_{a}_m"] for a in "xyz"], axis=1)


@pytest.mark.parametrize(("federate", "bound_m"), [("reference", 1e-6), ("reference-parity", 1e-5)])
def test_run2_position_vs_kepler(run2_logs, federate, bound_m):
    ref, ana = run2_logs[federate], run2_logs["analytic"]
    assert np.array_equal(ref.t, ana.t) and ref.t[-1] == 28800.0 and len(ref.t) == 481
    err = np.linalg.norm(_pos(ref) - _pos(ana), axis=1)
    print(f"RUN_2 {federate} vs Kepler: max position error {err.max():.3e} m (bound {bound_m:g} m)")
    assert err.max() <= bound_m


@pytest.mark.parametrize("federate", ["reference", "reference-parity"])
def test_run2_semi_major_axis_drift(run2_logs, federate):
    sma = run2_logs[federate].columns["sma_m"]
    exact = run2_logs["analytic"].columns["sma_m"][0]
    drift = np.abs(sma - exact).max()
    print(f"RUN_2 {federate}: max |a - a_Kepler| = {drift:.3e} m (bound 1e-6 m)")
    assert drift <= 1e-6


@pytest.mark.parametrize("federate", ["reference"])
def test_run2_rnp_and_ecef_vs_pyerfa(run2_logs, federate):
    """Exact-mode Earth orientation equals pyerfa's IAU-76/80 chain to 1e-12 per element, and the
    planet-fixed position to well inside the paper's 1e-2 m."""
    ref, ana = run2_logs[federate], run2_logs["analytic"]
    worst = 0.0
    for m in ("P", "N", "R", "T_j2000_to_ecef"):
        for i in range(3):
            for j in range(3):
                k = f"{m}_{i}{j}"
                worst = max(worst, np.abs(ref.columns[k] - ana.columns[k]).max())
    r_ecef = np.stack([ref.columns[f"r_ecef_{a}_m"] for a in "xyz"], axis=1)
    a_ecef = np.stack([ana.columns[f"r_ecef_{a}_m"] for a in "xyz"], axis=1)
    d_ecef = np.linalg.norm(r_ecef - a_ecef, axis=1).max()
    print(f"RUN_2 {federate}: RNP max element difference {worst:.2e}; ECEF {d_ecef:.2e} m")
    assert worst <= 1e-12
    assert d_ecef <= 1e-5


def test_run1_constants():
    """Test case 1: the constants logged at start and end equal the scenario's values."""
    log = run_federate("RUN_1", "reference")
    c0, c1 = log.meta["constants"], log.meta["constants_end"]
    print({k: c0[k] for k in sorted(c0)})
    assert c0 == c1
    assert c0["mu_earth_m3ps2"] == 3.986004415e14
    assert c0["r_eq_earth_m"] == 6378137.0
    assert c0["flattening_inv_earth"] == 298.257223563
    assert c0["omega_earth_radps"] == 7.292115146706388e-5
    assert c0["mu_sun_m3ps2"] == 1.32712440e20
    assert c0["mu_moon_m3ps2"] == 4.902801076e12
    f = 1 / 298.257223563
    assert abs(c0["r_pol_earth_m"] - 6356752.314245179) < 1e-8
    assert abs(c0["e2_earth"] - f * (2 - f)) < 1e-17
