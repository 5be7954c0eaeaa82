"""TC10 libration: the period/amplitude estimator on synthetic signals and on a pendulum solved
with scipy, the theory against the paper's and SCENARIOS.md's numbers, and PAPER_10A, RUN_10A-D
on the reference federate against the theory (periods 0.2 %, amplitudes 2 %) and the
independent integration (1e-9 relative, attitude 1e-7 deg)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from dyncomp.analytic import libration as lib
from dyncomp.analytic.checks import TC10_ATTITUDE_DEG, TC10_INTEGRATION_REL
from dyncomp.catalogue import load_scenario
from dyncomp.federates import run_federate

T_LOG = np.arange(481) * 60.0  # the scenarios' 60-s log over 28800 s
K_CYL = (12250.0 - 500.0) / 12250.0


def test_fit_recovers_a_synthetic_sinusoid():
    period, amp, off = 3259.8, math.radians(5.0), math.radians(0.01)
    y = off + amp * np.cos(2 * math.pi * T_LOG / period + 0.7)
    fit = lib.fit_oscillation(T_LOG, y)
    e_p = abs(fit.period_s / period - 1)
    e_a = abs(fit.amplitude / amp - 1)
    print(
        f"synthetic: period rel err {e_p:.2e}, amplitude rel err {e_a:.2e}, offset err "
        f"{abs(fit.offset - off):.2e} rad; zero-crossing period {fit.zero_crossing_period_s:.3f} s"
    )
    assert e_p < 1e-8 and e_a < 1e-9 and abs(fit.offset - off) < 1e-10
    assert abs(fit.zero_crossing_period_s / period - 1) < 2e-3


def test_fit_separates_a_forced_term_at_a_known_period():
    period, t_orb = 3266.0, 5530.2
    y = 0.09 * np.sin(2 * math.pi * T_LOG / period + 0.3) + 0.008 * np.sin(
        2 * math.pi * T_LOG / t_orb + 1.1
    )
    plain = lib.fit_oscillation(T_LOG, y, 3260.0)
    fit = lib.fit_oscillation(T_LOG, y, 3260.0, (t_orb, 0.5 * t_orb))
    e_p = abs(fit.period_s / period - 1)
    e_a = abs(fit.amplitude / 0.09 - 1)
    print(
        f"forced: with the known term period err {e_p:.2e}, amplitude err {e_a:.2e}; "
        f"without it period err {abs(plain.period_s / period - 1):.2e}"
    )
    assert e_p < 1e-9 and e_a < 1e-9


def test_fit_of_a_noisy_signal_is_unbiased():
    rng = np.random.default_rng(1)
    period = 2809.6
    y = 0.0172 * np.cos(2 * math.pi * T_LOG / period) + rng.normal(0, 1e-4, T_LOG.size)
    fit = lib.fit_oscillation(T_LOG, y)
    e_p = abs(fit.period_s / period - 1)
    print(
        f"noise 1e-4 rad: period rel err {e_p:.2e}, amplitude rel err "
        f"{abs(fit.amplitude / 0.0172 - 1):.2e}"
    )
    assert e_p < 2e-4 and abs(fit.amplitude / 0.0172 - 1) < 5e-3


@pytest.mark.parametrize(
    "theta0_deg, rate_degps, tol",
    [(5.0, 0.0, 1e-7), (-5.0, 0.0, 1e-7), (5.0, 0.01, 1e-7), (30.0, 0.0, 2e-5)],
)
def test_pendulum_elliptic_integral_vs_scipy_solution(theta0_deg, rate_degps, tol):
    n = 2 * math.pi / 5529.707
    th0, thd0 = math.radians(theta0_deg), math.radians(rate_degps)

    def rhs(_t, y):
        return [y[1], -1.5 * n * n * K_CYL * math.sin(2 * y[0])]

    t = np.arange(0.0, 28800.0 + 1.0, 20.0)
    sol = solve_ivp(rhs, (0, t[-1]), [th0, thd0], t_eval=t, method="DOP853", rtol=1e-12, atol=1e-15)
    fit = lib.fit_oscillation(t, sol.y[0])
    p_exact, a_exact = lib.pendulum_pitch(n, K_CYL, th0, thd0)
    peak = np.max(np.abs(sol.y[0]))
    e_p = abs(fit.period_s / p_exact - 1)
    e_a = abs(peak / a_exact - 1)
    lin = lib.linear_periods(2 * math.pi / n, K_CYL)["pitch_s"]
    print(
        f"pendulum {theta0_deg} deg, {rate_degps} deg/s: ellipk period {p_exact:.4f} s "
        f"(linear {lin:.4f} s, +{100 * (p_exact / lin - 1):.3f} %), fitted {fit.period_s:.4f} "
        f"s, rel err {e_p:.2e}; amplitude {math.degrees(a_exact):.5f} deg, sampled peak err "
        f"{e_a:.2e}"
    )
    # the harmonics of the anharmonic pendulum (3 omega, ...) bias a one-sinusoid fit over a
    # non-integer number of cycles only slightly: 1e-7 at 5 deg, ~1e-5 at 30 deg
    assert e_p < tol
    assert e_a < 1e-4  # 20-s samples miss the peak by at most ~1e-4 of it


def test_linear_theory_reproduces_the_published_periods():
    paper = lib.linear_periods(6000.0, K_CYL)
    typ = lib.linear_periods(5529.707, K_CYL)
    print(
        f"6000 s: {paper['pitch_s']:.2f} / {paper['out_of_plane_uncoupled_s']:.2f} s (paper "
        f"3537 / 3063); typical {typ['pitch_s']:.2f} / {typ['out_of_plane_uncoupled_s']:.2f} s"
    )
    assert abs(paper["pitch_s"] - 3537.04) < 0.01
    assert abs(paper["out_of_plane_uncoupled_s"] - 3063.16) < 0.01
    assert abs(typ["pitch_s"] - 3259.80) < 0.01
    assert abs(typ["out_of_plane_uncoupled_s"] - 2823.07) < 0.01


@pytest.mark.parametrize("yaw_deg", [1.0, -2.0])
def test_coupled_linear_out_of_plane_theory_vs_integration(yaw_deg):
    """Pitch at its equilibrium, only an out-of-plane tilt, circular orbit: the roll-yaw
    coupled linear theory (period T/sqrt(1+3k), mean and amplitude from the conserved spin)
    against the independent integration; the uncoupled T/(2 sqrt k) is 0.5 % off."""
    cfg = load_scenario("PAPER_10A").to_engine_config("reference")
    cfg["initial_state"]["attitude_angles_rad"] = [0.0, 0.5 * math.pi, math.radians(yaw_deg)]
    t_orb, n, ecc = lib.orbit_period(cfg)
    lin = lib.linear_out_of_plane(cfg, K_CYL, n)
    periods = lib.linear_periods(t_orb, K_CYL)
    ref = lib.integrate_libration(cfg, T_LOG)
    _, oop = lib.libration_angles(ref["r"], ref["v"], ref["T"])
    fit = lib.fit_oscillation(T_LOG, oop, periods["out_of_plane_coupled_s"])
    e_p = fit.period_s / periods["out_of_plane_coupled_s"] - 1
    e_a = fit.amplitude / lin["amplitude_rad"] - 1
    e_m = fit.offset / lin["mean_rad"] - 1
    e_u = fit.period_s / periods["out_of_plane_uncoupled_s"] - 1
    print(
        f"yaw {yaw_deg} deg (e {ecc:.1e}): period {fit.period_s:.3f} s vs coupled "
        f"{periods['out_of_plane_coupled_s']:.3f} ({e_p:+.1e}), uncoupled "
        f"{periods['out_of_plane_uncoupled_s']:.3f} ({e_u:+.1e}); amplitude "
        f"{math.degrees(fit.amplitude):.6f} vs {math.degrees(lin['amplitude_rad']):.6f} deg "
        f"({e_a:+.1e}); mean {math.degrees(fit.offset):.6f} vs "
        f"{math.degrees(lin['mean_rad']):.6f} deg ({e_m:+.1e})"
    )
    assert abs(e_p) < 2e-4 * max(1.0, yaw_deg**2)
    assert abs(e_a) < 1e-3 and abs(e_m) < 1e-2
    assert abs(e_u) > 4e-3


TC10 = ("PAPER_10A", "RUN_10A", "RUN_10B", "RUN_10C", "RUN_10D")


@pytest.fixture(scope="module")
def analyses():
    out = {}
    for sid in TC10:
        log = run_federate(sid, "reference")
        out[sid] = (
            log,
            lib.analyse_libration(log, load_scenario(sid).to_engine_config("reference")),
        )
    return out


def test_angles_match_the_logged_pyr_euler_angles(analyses):
    for sid, (log, an) in analyses.items():
        assert log.meta["euler_sequences"]["lvlh"] == "pitch_yaw_roll"
        dp = np.max(np.abs(an.pitch_rad + math.pi / 2 - log.columns["euler_lvlh_1_rad"]))
        do = np.max(np.abs(an.oop_rad - log.columns["euler_lvlh_2_rad"]))
        print(f"{sid}: |pitch - (PYR1 - 90 deg)| {dp:.1e} rad, |oop - PYR2| {do:.1e} rad")
        assert dp < 1e-9 and do < 1e-9


@pytest.mark.parametrize("sid", TC10)
def test_libration_periods_and_amplitudes(analyses, sid):
    _, an = analyses[sid]
    s = an.summary()
    print(
        f"{sid} (T_orb {an.t_orb_s:.3f} s, e {an.ecc:.5f}):\n"
        f"  pitch period: measured {s['pitch_period_measured_s']:.3f} s | pendulum "
        f"{s['pitch_period_pendulum_s']:.3f} | integration {s['pitch_period_exact_integration_s']:.3f}"
        f" | linear {s['pitch_period_linear_s']:.3f}\n"
        f"  pitch amplitude: measured {s['pitch_amplitude_measured_deg']:.5f} deg | pendulum "
        f"{s['pitch_amplitude_pendulum_deg']:.5f} | integration "
        f"{s['pitch_amplitude_exact_integration_deg']:.5f} | linear "
        f"{s['pitch_amplitude_linear_deg']:.5f} | forced (2e/(3k-1)) "
        f"{s['pitch_forced_amplitude_estimate_deg']:.4f}\n"
        f"  out-of-plane period: measured {s['oop_period_measured_s']:.3f} s | integration "
        f"{s['oop_period_exact_integration_s']:.3f} | linear coupled "
        f"{s['oop_period_linear_coupled_s']:.3f} | linear T/(2 sqrt k) "
        f"{s['oop_period_linear_uncoupled_s']:.3f}\n"
        f"  out-of-plane amplitude: measured {s['oop_amplitude_measured_deg']:.5f} deg | "
        f"integration {s['oop_amplitude_exact_integration_deg']:.5f} | linear coupled "
        f"{s['oop_amplitude_linear_coupled_deg']:.5f} | initial offset "
        f"{s['oop_amplitude_linear_deg']:.5f}"
    )
    rel = {
        "pitch period vs integration": s["pitch_period_measured_s"]
        / s["pitch_period_exact_integration_s"],
        "pitch amplitude vs integration": s["pitch_amplitude_measured_deg"]
        / s["pitch_amplitude_exact_integration_deg"],
        "oop period vs integration": s["oop_period_measured_s"]
        / s["oop_period_exact_integration_s"],
        "oop amplitude vs integration": s["oop_amplitude_measured_deg"]
        / s["oop_amplitude_exact_integration_deg"],
        "pitch period vs pendulum": s["pitch_period_measured_s"] / s["pitch_period_pendulum_s"],
        "pitch amplitude vs pendulum": s["pitch_amplitude_measured_deg"]
        / s["pitch_amplitude_pendulum_deg"],
        "oop period vs linear coupled": s["oop_period_measured_s"]
        / s["oop_period_linear_coupled_s"],
    }
    for k, v in rel.items():
        print(f"  {k}: {v - 1:+.2e}")
    # the exact expectations: the two integrations agree far inside the theory criteria, to
    # the checks' integration tolerances (1e-9 relative; attitude 1e-7 deg row by row)
    for k in ("pitch period", "oop period", "pitch amplitude", "oop amplitude"):
        assert abs(rel[f"{k} vs integration"] - 1) < TC10_INTEGRATION_REL, k
    att = s["attitude_vs_integration_max_deg"]
    print(f"  attitude vs integration: max {att:.2e} deg over {an.times_s.size} rows")
    assert an.attitude_error_rad.shape == an.times_s.shape
    assert att < TC10_ATTITUDE_DEG
    # the pendulum: periods within 0.2 % always; amplitude within 2 % plus the orbit-rate
    # forced amplitude in an eccentric orbit
    assert abs(rel["pitch period vs pendulum"] - 1) < 2e-3
    forced = s["pitch_forced_amplitude_estimate_deg"] / s["pitch_amplitude_pendulum_deg"]
    assert abs(rel["pitch amplitude vs pendulum"] - 1) < 2e-2 + forced
    # the coupled linear out-of-plane period holds to 0.2 %; the uncoupled one does not
    assert abs(rel["oop period vs linear coupled"] - 1) < 2e-3
    if sid == "PAPER_10A":  # circular: the pendulum is exact for the pitch
        assert abs(rel["pitch period vs pendulum"] - 1) < 1e-4
        assert abs(rel["pitch amplitude vs pendulum"] - 1) < 1e-3
