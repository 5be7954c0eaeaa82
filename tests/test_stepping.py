"""The stepping engine (``dyncomp.Simulation`` / ``dyncomp._core.Simulation``) and the explicit
policies of the contract.

- Stepping to the log times reproduces the batch run bit for bit, both integrators, in scenarios
  with a burn (RUN_6C), MET drag (RUN_6B), a torque and force wrench (RUN_9C) and the plain orbit
  of RUN_2.
- The JEOD-parity preset IS a set of policies: RK4 with those policies written out explicitly
  is bit-identical to ``rk4_parity``.
- DOP853 runs with JEOD's 60-s Earth-orientation refresh; the refreshed P, N, EqEq of its log
  rows are those of the parity run (same schedule, exactly), its GAST agrees with the parity
  run's to the rounding of the angle.
- Misuse and failures give actionable errors with their causes.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

import dyncomp
from dyncomp import DyncompInputError, _core
from dyncomp.catalogue import load_scenario
from dyncomp.federates import DyncompRunError


def contract(scenario_id: str, mode: str) -> dict:
    return load_scenario(scenario_id).to_engine_config(mode)


def batch(cfg: dict) -> dict[str, np.ndarray]:
    out = _core.run_scenario(json.dumps(cfg))
    return {k: np.asarray(v) for k, v in out["columns"].items()}


def stepped(cfg: dict) -> dict[str, np.ndarray]:
    sim = dyncomp.Simulation.from_contract(cfg)
    rows = []
    for t in sim.log_times():
        sim.advance_to(t)
        rows.append(sim.log_row())
    return {k: np.array([r[k] for r in rows]) for k in rows[0]}


def differing(a: dict[str, np.ndarray], b: dict[str, np.ndarray]) -> list[str]:
    assert list(a) == list(b)
    return [k for k in a if a[k].tobytes() != b[k].tobytes()]


@pytest.mark.parametrize("mode", ["reference", "reference-parity"])
@pytest.mark.parametrize("scenario_id", ["RUN_2", "RUN_6B", "RUN_6C", "RUN_9C"])
def test_stepping_to_the_log_times_reproduces_the_batch_run(scenario_id, mode):
    cfg = contract(scenario_id, mode)
    a, b = batch(cfg), stepped(cfg)
    bad = differing(a, b)
    print(f"{scenario_id} {mode}: {len(a) - len(bad)} of {len(a)} columns bit-identical")
    assert not bad, f"columns differ between stepping and batch: {bad}"


def test_state_is_the_logged_state_and_time_advances():
    sim = dyncomp.Simulation("RUN_6C", mode="reference")
    assert sim.t == 0.0 and sim.t_end == 28800.0
    sim.advance_to(1800.0)
    row = sim.log_row()
    st = sim.state()
    names = dyncomp.simulation.STATE_NAMES
    worst = max(abs(st[i] - row[n]) for i, n in enumerate(names))
    print(f"state vs log row at 1800 s: max difference {worst}")
    assert worst == 0.0
    assert sim.t == 1800.0 and row["t_s"] == 1800.0
    assert sim.stats()["steps"] > 0
    assert "wrenches" in sim.models()


def test_stepping_misuse_is_an_input_error():
    sim = dyncomp.Simulation("RUN_2", mode="reference-parity")
    sim.advance_to(60.0)
    with pytest.raises(DyncompInputError, match=r"advance_to\(30\).*\[60, 28800\]"):
        sim.advance_to(30.0)
    with pytest.raises(DyncompInputError, match="step grid"):
        sim.advance_to(60.01)
    with pytest.raises(DyncompInputError, match="finite"):
        sim.advance_to(float("nan"))


def test_rk4_with_the_jeod_policies_written_out_is_rk4_parity():
    cfg = contract("RUN_6B", "reference-parity")
    explicit = dict(cfg)
    explicit["integrator"] = dict(cfg["integrator"], method="rk4")
    explicit["policies"] = {
        "earth_orientation": {"refresh": {"interval_s": 60.0}},
        "third_body": "direct_minus_indirect",
        "drag_inputs": "step_start",
        "quaternion_normalisation": "every_step",
        "ephemeris": "exact",
        "atmosphere": "exact",
    }
    explicit["duration_s"] = cfg["duration_s"] = 600.0
    a, b = batch(cfg), batch(explicit)
    bad = differing(a, b)
    print(f"rk4 + explicit JEOD policies vs rk4_parity: {len(a) - len(bad)} of {len(a)} identical")
    assert not bad


def test_dop853_with_jeod_earth_orientation_refresh():
    """Fast integrator, JEOD's schedule: the held P, N, EqEq equal the parity run's exactly at
    every log row (they depend only on the schedule), GAST to ~1e-15 rad."""
    cfg = contract("RUN_3B", "reference")
    cfg["duration_s"] = 1800.0
    cfg["policies"] = {
        "earth_orientation": {"refresh": {"interval_s": 60.0}},
        "third_body": "battin",
        "drag_inputs": "each_evaluation",
        "quaternion_normalisation": "at_restarts",
        "ephemeris": "exact",
        "atmosphere": "exact",
    }
    par = contract("RUN_3B", "reference-parity")
    par["duration_s"] = 1800.0
    a, p = batch(cfg), batch(par)
    for m in ("P", "N"):
        for i in range(3):
            for j in range(3):
                assert a[f"{m}_{i}{j}"].tobytes() == p[f"{m}_{i}{j}"].tobytes(), f"{m}_{i}{j}"
    assert a["eqeq_rad"].tobytes() == p["eqeq_rad"].tobytes()
    gast = float(np.max(np.abs(a["gast_rad"] - p["gast_rad"])))
    dr = float(
        np.max(
            np.linalg.norm(
                np.stack([a[f"r_j2000_{c}_m"] - p[f"r_j2000_{c}_m"] for c in "xyz"]), axis=0
            )
        )
    )
    print(f"dop853 + 60 s refresh vs parity over 1800 s: GAST {gast:.2e} rad, position {dr:.2e} m")
    assert gast <= 1e-14
    assert dr < 1e-3
    models = _core.Simulation(json.dumps(cfg)).models()
    assert "refreshed every 60 s" in models["earth_orientation"]
    assert "refresh every 60 s" in models["policies"]
    assert "Earth-orientation refresh" in models["integrator"]


def test_policies_that_need_fixed_steps_are_refused_with_dop853():
    cfg = contract("RUN_6B", "reference")
    cfg["policies"] = "jeod_parity"
    with pytest.raises(_core.DyncompError, match=r"policies\.drag_inputs.*each_evaluation"):
        batch(cfg)


def test_bad_policy_value_names_the_key():
    cfg = contract("RUN_2", "reference")
    cfg["policies"] = "fastest"
    with pytest.raises(_core.DyncompError, match="policies"):
        batch(cfg)
    cfg = contract("RUN_2", "reference")
    cfg["integrator"]["method"] = "euler"
    with pytest.raises(_core.DyncompError, match=r"integrator\.method.*unknown variant"):
        batch(cfg)


def test_an_engine_failure_keeps_its_cause():
    """MET refuses an altitude above its 2500 km top when drag needs the density: the run fails
    (DyncompRunError) with the failing time, the model and MET's own reason in one message."""
    cfg = contract("RUN_6B", "reference")
    r = np.array(cfg["initial_state"]["r_j2000_m"])
    v = np.array(cfg["initial_state"]["v_j2000_mps"])
    cfg["initial_state"]["r_j2000_m"] = list(r * 1.6)
    cfg["initial_state"]["v_j2000_mps"] = list(v / np.sqrt(1.6))
    sim = dyncomp.Simulation.from_contract(cfg)
    with pytest.raises(DyncompRunError) as exc:
        sim.advance_to(60.0)
    msg = str(exc.value)
    print(msg)
    assert "integration failed at t = 0 s" in msg
    assert "MET V2.0 at t = 0 s" in msg
    assert "outside the model range" in msg
