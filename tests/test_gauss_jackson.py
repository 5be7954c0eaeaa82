"""The engine's fixed-step multistep method (``integrator.method = "gauss_jackson"``) against
independent references: the closed-form Kepler orbit (mpmath), a converged DOP853 run of
catalogue scenarios with force switches (restarts at the switch times), and its config checks."""

from __future__ import annotations

import copy
import json

import numpy as np
import pytest
from test_sim import MU, col3, kepler, run, typical

from dyncomp import _core
from dyncomp.catalogue import load_scenario
from dyncomp.catalogue.contract import GAUSS_JACKSON

pytestmark = pytest.mark.tier2


def _gj(cfg: dict, **kw) -> dict:
    out = copy.deepcopy(cfg)
    out["integrator"] = dict(GAUSS_JACKSON, **kw)
    return out


def test_kepler_8h_against_the_closed_form():
    cfg = _gj(typical(method="dop853"))
    t = np.arange(0, 28800.0 + 1, 60.0)
    r_ref, v_ref, _ = kepler(
        cfg["initial_state"]["r_j2000_m"], cfg["initial_state"]["v_j2000_mps"], MU, t
    )
    out = run(cfg)
    err = np.max(np.linalg.norm(col3(out, "r_j2000", "_m") - r_ref, axis=1))
    verr = np.max(np.linalg.norm(col3(out, "v_j2000", "_mps") - v_ref, axis=1))
    st = out["stats"]
    print(
        f"gauss_jackson {GAUSS_JACKSON}: max |r - r_kepler| {err:.3e} m, |v - v_kepler| "
        f"{verr:.3e} m/s, {st['steps']} steps, {st['derivative_evaluations']} evaluations"
    )
    assert err < 1e-6 and verr < 1e-9
    # 960 PECE steps (2 evaluations each) plus the DOP853 self-start (8 steps)
    assert st["derivative_evaluations"] < 2200


def _errors(a: dict, b: dict) -> tuple[float, float]:
    dr = np.max(np.linalg.norm(col3(a, "r_j2000", "_m") - col3(b, "r_j2000", "_m"), axis=1))
    qa, qb = (np.array([o["columns"][f"q_j2000_body_{c}"] for c in "sxyz"]).T for o in (a, b))
    return float(dr), float(np.max(np.linalg.norm(qa - qb, axis=1)))


@pytest.mark.parametrize(
    "sid,step,order",
    [("RUN_9A", 30.0, 8), ("RUN_6C", 20.0, 8), ("RUN_3B", 30.0, 8), ("RUN_10A", 30.0, 8)],
)
def test_catalogue_runs_against_converged_dop853(sid, step, order):
    """Burn (RUN_6C, 1000-1093 s) and torque (RUN_9A, 1000-2000 s) switches off the 30-s grid
    restart the method there; 8x8 field (RUN_3B); gravity-gradient libration (RUN_10A)."""
    cfg = load_scenario(sid).to_engine_config("reference")
    tight = copy.deepcopy(cfg)
    tight["integrator"].update(rtol=1e-15, atol=1e-11)
    conv = run(tight)
    out = run(_gj(cfg, step_s=step, order=order))
    dr, dq = _errors(out, conv)
    print(
        f"{sid} gauss_jackson {step} s order {order}: max |dr| {dr:.2e} m, max |dq| {dq:.1e} vs "
        f"dop853 rtol 1e-15 ({out['stats']['derivative_evaluations']} evaluations)"
    )
    assert dr < 2e-6 and dq < 1e-11
    assert out["models"]["integrator"].startswith("gauss_jackson")


def test_config_errors_name_the_key():
    cfg = _gj(typical(method="dop853"), step_s=45.0)
    with pytest.raises(_core.DyncompError, match=r"integrator\.step_s.*divid"):
        run(cfg)
    with pytest.raises(_core.DyncompError, match=r"integrator\.order"):
        run(_gj(typical(method="dop853"), order=40))
    sim = _core.Simulation(json.dumps(_gj(typical(method="dop853"))))
    sim.advance_to(60.0)
    with pytest.raises(_core.DyncompError, match=r"step grid"):
        sim.advance_to(75.0)
