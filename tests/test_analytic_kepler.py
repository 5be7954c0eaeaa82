"""The analytic Kepler federate against independent references: JEOD's point-mass runs, a
tight scipy integration, and the constants of the motion."""

from __future__ import annotations

import csv

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from dyncomp.analytic.kepler import KeplerOrbit, osculating_elements, propagate

# tier 2: against an independent reference
pytestmark = pytest.mark.tier2

MU_GGM05C = 3.986004415e14
TYPICAL = ([-4292653.41, 955168.47, 5139356.57], [109.649663, -7527.726490, 1484.521489])
ELLIPTICAL = ([-4315967.74, 960356.20, 5167269.53], [129.091037, -7491.513855, 1452.515654])


def _jeod_positions(path):
    rows = list(csv.DictReader(open(path)))
    t = np.array([float(r["t"]) for r in rows])
    r = np.array([[float(x[k]) for k in ("r_x", "r_y", "r_z")] for x in rows])
    return t, r


def test_kepler_reproduces_jeod_point_mass_runs(data):
    """RUN_8A/9A/10A (typical orbit, no force on the CM) and RUN_5C (elliptical) are two-body
    orbits in JEOD: Kepler with GGM05C's mu must reproduce them far inside the paper's 1e-3 m."""
    for run, (r0, v0), tol in (
        ("RUN_8A", TYPICAL, 1e-5),
        ("RUN_9A", TYPICAL, 1e-5),
        ("RUN_10A", TYPICAL, 1e-5),
        ("RUN_5C", ELLIPTICAL, 5e-5),
    ):
        t, r_jeod = _jeod_positions(data / "jeod" / f"{run}_log_state_ASCII.csv")
        cols = propagate(MU_GGM05C, np.array(r0), np.array(v0), t)
        r = np.stack([cols[f"r_j2000_{a}_m"] for a in "xyz"], axis=1)
        err = np.linalg.norm(r - r_jeod, axis=1).max()
        print(f"{run}: max |Kepler - JEOD| = {err:.3e} m over {t[-1]:.0f} s (bound {tol:g} m)")
        assert err < tol


def test_kepler_against_tight_numerical_integration():
    """An independent DOP853 integration at rtol 1e-13 agrees with the closed form."""
    r0, v0 = (np.array(x) for x in TYPICAL)
    t = np.arange(0.0, 28800.1, 60.0)

    def rhs(_t, y):
        r = y[:3]
        return np.concatenate([y[3:], -MU_GGM05C * r / np.linalg.norm(r) ** 3])

    sol = solve_ivp(
        rhs,
        (0, t[-1]),
        np.concatenate([r0, v0]),
        method="DOP853",
        rtol=1e-13,
        atol=1e-9,
        t_eval=t,
    )
    cols = propagate(MU_GGM05C, r0, v0, t)
    r = np.stack([cols[f"r_j2000_{a}_m"] for a in "xyz"], axis=1)
    err = np.linalg.norm(r - sol.y[:3].T, axis=1).max()
    print(f"Kepler vs scipy DOP853 (rtol 1e-13): max position difference {err:.3e} m")
    assert err < 1e-4


def test_constants_of_motion_and_kepler_equation():
    r0, v0 = (np.array(x) for x in ELLIPTICAL)
    orbit = KeplerOrbit(MU_GGM05C, r0, v0)
    h0 = np.cross(r0, v0)
    e0 = 0.5 * v0 @ v0 - MU_GGM05C / np.linalg.norm(r0)
    worst_h = worst_e = 0.0
    for dt in np.linspace(0.0, 28800.0, 97):
        r, v = orbit.state_at(dt)
        worst_h = max(worst_h, np.linalg.norm(np.cross(r, v) - h0) / np.linalg.norm(h0))
        worst_e = max(worst_e, abs((0.5 * v @ v - MU_GGM05C / np.linalg.norm(r)) / e0 - 1.0))
    print(f"relative drift: angular momentum {worst_h:.2e}, energy {worst_e:.2e}")
    assert worst_h < 1e-13 and worst_e < 1e-13
    # a full period returns to the start
    period = 2 * np.pi / orbit.mean_motion_radps
    r, v = orbit.state_at(period)
    print(f"one period ({period:.6f} s): |dr| = {np.linalg.norm(r - r0):.2e} m")
    assert np.linalg.norm(r - r0) < 1e-6


def test_elements_of_the_reference_orbits():
    """SCENARIOS.md 10.1 derived values (with mu 3.98600436e14)."""
    for (r0, v0), a, e, i_deg, period in (
        (TYPICAL, 6758662.117, 0.001000, 51.6433, 5529.707),
        (ELLIPTICAL, 6759053.076, 0.007784, 51.6433, 5530.186),
    ):
        el = osculating_elements(np.array([r0]), np.array([v0]), 3.98600436e14)
        p = 2 * np.pi * np.sqrt(el["sma_m"][0] ** 3 / 3.98600436e14)
        print(f"a={el['sma_m'][0]:.3f} e={el['ecc'][0]:.6f} i={np.degrees(el['inc_rad'][0]):.4f}")
        assert abs(el["sma_m"][0] - a) < 1e-3
        assert abs(el["ecc"][0] - e) < 1e-6
        assert abs(np.degrees(el["inc_rad"][0]) - i_deg) < 1e-4
        assert abs(p - period) < 1e-3
