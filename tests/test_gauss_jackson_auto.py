"""The fast mode's default integrator (gauss_jackson with the automatic step per segment) on the
eccentric (RUN_6D: departure burn to a hyperbolic orbit) and attitude-heavy (FULL, RUN_10A)
scenarios, against a converged DOP853 run (rtol 1e-15, atol 1e-11 m) of the same scenario."""

from __future__ import annotations

import copy
import json

import numpy as np
import pytest

from dyncomp import _core
from dyncomp.catalogue import load_scenario

pytestmark = pytest.mark.tier2

R = [f"r_j2000_{a}_m" for a in "xyz"]
Q = [f"q_j2000_body_{c}" for c in "sxyz"]


def _cols(out: dict, names: list[str]) -> np.ndarray:
    return np.column_stack([np.asarray(out["columns"][n]) for n in names])


@pytest.mark.parametrize("sid", ["RUN_6D", "FULL", "RUN_10A"])
def test_default_reference_mode_within_converged(sid):
    cfg = load_scenario(sid).to_engine_config("reference")
    assert cfg["integrator"]["method"] == "gauss_jackson"
    assert cfg["integrator"].get("step_angle_rad", 0) > 0
    conv = copy.deepcopy(cfg)
    conv["integrator"] = {"method": "dop853", "step_s": 60.0, "rtol": 1e-15, "atol": 1e-11}
    out = _core.run_scenario(json.dumps(cfg))
    ref = _core.run_scenario(json.dumps(conv))
    assert np.array_equal(out["columns"]["t_s"], ref["columns"]["t_s"])
    dr = float(np.max(np.linalg.norm(_cols(out, R) - _cols(ref, R), axis=1)))
    qa, qb = _cols(out, Q), _cols(ref, Q)
    dq = float(np.max(np.minimum(np.linalg.norm(qa - qb, axis=1), np.linalg.norm(qa + qb, axis=1))))
    print(
        f"{sid}: gauss_jackson auto step, {out['stats']['derivative_evaluations']} evaluations "
        f"(converged dop853 {ref['stats']['derivative_evaluations']}): max |dr| {dr:.3e} m, "
        f"max |dq| {dq:.3e}"
    )
    # the converged run itself sits ~5e-7 m from the exact solution (docs/models/integrators.md)
    assert dr <= 1.5e-6
    assert dq <= 1e-9
