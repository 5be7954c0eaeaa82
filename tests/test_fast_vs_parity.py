"""Fast mode ("reference": gauss_jackson, automatic step, exact Earth orientation, all evaluated
continuously) against parity mode ("reference-parity": JEOD's RK4 at 0.03125 s and JEOD's
update schedule) on every scenario of the issue "translational environment".

Bound: 1e-3 m in J2000 position (the issue's), asserted with a 10x margin (1e-4 m) where the
two modes model the same physics. With drag from the MET atmosphere (RUN_6B, 7C, 7D) they do
not: JEOD, and so the parity mode, holds density and wind at the start of each RK4 step; the
fast mode evaluates them continuously. The difference, ~7e-3 m on RUN_6B, is first order in
the step (halving h halves it) and vanishes when the parity runs are extrapolated to h -> 0
(Richardson), and an independent linear-perturbation estimate of the hold predicts it to 1 %:
both are asserted. The raw 1e-3 m comparison of those scenarios is kept as a strict expected
failure (a finding, docs/verification.md), not loosened.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from dyncomp import _core
from dyncomp.analytic.drag_hold import hold_perturbations, propagate_linearised
from dyncomp.catalogue import load_scenario
from dyncomp.compare import compare_logs
from dyncomp.federates import run_federate

BOUND_M = 1e-3
SAME_PHYSICS = [
    "RUN_3A",
    "RUN_3B",
    "RUN_4",
    "RUN_5A",
    "RUN_5B",
    "RUN_5C",
    "RUN_6A",
    "RUN_7A",
    "RUN_7B",
]
HELD_DRAG = ["RUN_6B", "RUN_7C", "RUN_7D"]

_cache: dict = {}


def logs(scenario: str):
    if scenario not in _cache:
        _cache[scenario] = (
            run_federate(scenario, "reference"),
            run_federate(scenario, "reference-parity"),
        )
    return _cache[scenario]


def max_pos_diff(a, b) -> tuple[float, float]:
    assert np.array_equal(a.t, b.t)
    d = np.linalg.norm(a.vec("r_j2000", "m") - b.vec("r_j2000", "m"), axis=1)
    k = int(np.argmax(d))
    return float(d[k]), float(a.t[k])


@pytest.mark.parametrize("scenario", SAME_PHYSICS)
def test_fast_vs_parity_position(scenario):
    fast, parity = logs(scenario)
    d, t = max_pos_diff(fast, parity)
    res = compare_logs(fast, parity)
    by_id = {r.id: r for r in res.results}
    print(
        f"{scenario} fast vs parity: max |dr| = {d:.3e} m at t = {t:g} s (bound {BOUND_M:g} m, "
        f"margin {BOUND_M / d:.3g}); engine {res.criteria_set} pos_j2000 {by_id['pos_j2000'].value:.3e} m, "
        f"status {res.status}"
    )
    assert abs(by_id["pos_j2000"].value - d) <= 1e-12 * max(d, 1.0)
    assert d <= BOUND_M / 10.0


@pytest.mark.parametrize("scenario", HELD_DRAG)
@pytest.mark.xfail(
    strict=True,
    reason="finding (docs/verification.md): JEOD's density/wind hold over each 0.03125-s RK4 "
    "step, reproduced by the parity mode and not by the fast mode, moves RUN_6B/7C/7D by ~7e-3 m",
)
def test_fast_vs_parity_position_with_met_drag(scenario):
    fast, parity = logs(scenario)
    d, t = max_pos_diff(fast, parity)
    print(f"{scenario} fast vs parity: max |dr| = {d:.3e} m at t = {t:g} s (bound {BOUND_M:g} m)")
    assert d <= BOUND_M


def _parity_at_step(step_s: float) -> dict[str, np.ndarray]:
    cfg = load_scenario("RUN_6B").to_engine_config("reference-parity")
    cfg["integrator"]["step_s"] = step_s
    out = _core.run_scenario(json.dumps(cfg))
    c = out["columns"]
    return np.column_stack([np.asarray(c[f"r_j2000_{a}_m"]) for a in "xyz"])


def test_run6b_difference_is_the_step_hold():
    """RUN_6B: |parity(h) - fast| is proportional to h (first order: the zero-order hold of
    density and wind; RK4's own error is O(h^4), a few 1e-6 m here) and the Richardson
    extrapolation 2 r(h/2) - r(h) meets the fast mode within 1e-4 m."""
    fast, parity = logs("RUN_6B")
    h = load_scenario("RUN_6B").to_engine_config("reference-parity")["integrator"]["step_s"]
    assert h == 0.03125
    r_fast = fast.vec("r_j2000", "m")
    r_h = parity.vec("r_j2000", "m")
    r_half = _parity_at_step(h / 2)
    r_double = _parity_at_step(2 * h)
    d = {
        2 * h: np.linalg.norm(r_double - r_fast, axis=1).max(),
        h: np.linalg.norm(r_h - r_fast, axis=1).max(),
        h / 2: np.linalg.norm(r_half - r_fast, axis=1).max(),
    }
    extrap = np.linalg.norm(2.0 * r_half - r_h - r_fast, axis=1).max()
    for k, v in d.items():
        print(f"RUN_6B parity at h = {k:g} s vs fast: max |dr| = {v:.4e} m")
    ratios = (d[2 * h] / d[h], d[h] / d[h / 2])
    print(f"RUN_6B ratios 2h/h, h/(h/2) = {ratios[0]:.4f}, {ratios[1]:.4f} (first order: 2)")
    print(
        f"RUN_6B Richardson 2 r(h/2) - r(h) vs fast: max |dr| = {extrap:.3e} m (raw {d[h]:.3e} m)"
    )
    assert all(abs(q - 2.0) <= 0.02 for q in ratios)
    assert d[h] > BOUND_M  # the finding: the raw difference exceeds the bound
    assert extrap <= BOUND_M / 10.0
    assert extrap <= 0.01 * d[h]


def test_run6b_difference_predicted_by_the_hold_analytically():
    """Independent estimate of parity - fast on RUN_6B: the mean perturbation a step hold makes
    (RK4 stage weights 1/6, 2/3, 1/6 at tau = 0, h/2, h give a mean lag of h/2) is
        da = -k [(rho_n - rho) |u| u + rho tau (|u| e + u (u.e) / |u|)],  rho_n - rho = -tau rho',
    u = v - w x r, e = w x v (d/dtau of the held wind), k = Cd A / (2 m), tau = h/2;
    propagated by the linearised two-body equation dr'' = G(r(t)) dr + da with
    G = mu / r^3 (3 r^ r^T - I) along the fast trajectory (logged every 5 s). It predicts the
    parity - fast position difference to 1e-4 m (~1 %), the density part alone to 1e-3 m."""
    sc = load_scenario("RUN_6B")
    cfg = sc.to_engine_config("reference")
    cfg["log_interval_s"] = 5.0
    out = _core.run_scenario(json.dumps(cfg))["columns"]
    c = {k: np.asarray(v, dtype=float) for k, v in out.items()}
    t = c["t_s"]
    r = np.column_stack([c[f"r_j2000_{a}_m"] for a in "xyz"])
    v = np.column_stack([c[f"v_j2000_{a}_mps"] for a in "xyz"])
    rho = c["rho_kgpm3"]
    mu = cfg["gravity"]["mu_earth_m3ps2"]
    drag = cfg["drag"]
    assert drag["enabled"] and drag["constant_density_kgpm3"] is None
    assert cfg["gravity"]["field"] is None  # point-mass Earth: G below is the whole gradient
    k = 0.5 * drag["cd"] * drag["area_m2"] / cfg["mass"]["mass_kg"]
    tau = sc.to_engine_config("reference-parity")["integrator"]["step_s"] / 2.0
    da_rho, da_wind = hold_perturbations(t, r, v, rho, k, drag["wind_omega_radps"], tau)

    def propagate(da: np.ndarray) -> np.ndarray:
        return propagate_linearised(t, r, mu, da, t[::12])

    fast, parity = logs("RUN_6B")
    assert np.allclose(fast.t, t[::12])
    actual = parity.vec("r_j2000", "m") - fast.vec("r_j2000", "m")
    est = propagate(da_rho + da_wind)
    est_rho = propagate(da_rho)
    n_act = np.linalg.norm(actual, axis=1).max()
    res = np.linalg.norm(actual - est, axis=1).max()
    res_rho = np.linalg.norm(actual - est_rho, axis=1).max()
    print(
        f"RUN_6B parity - fast: actual max {n_act:.4e} m; predicted by the hold "
        f"{np.linalg.norm(est, axis=1).max():.4e} m (residual {res:.3e} m); density hold alone "
        f"{np.linalg.norm(est_rho, axis=1).max():.4e} m (residual {res_rho:.3e} m)"
    )
    assert res <= 1e-4 and res <= 0.02 * n_act
    assert res_rho <= 1e-3
