"""Rotational dynamics of the reference federate (issue "rotation and full 6-DOF"), both modes.

* RUN_8A (zero inertial rate, no torque): the J2000 -> body attitude stays constant to 1e-10 rad.
* An asymmetric body (the catalogue's ISS inertia, with products of inertia) tumbling torque-free
  from an inertial rate [0.001, -0.0011, 0.0005] rad/s (RUN_8B's configuration, mass and rate
  edited): against an independent integration written here (scipy DOP853, rtol 1e-13, of
  Euler's equations I w' = -w x I w and the kinematics of a Hamilton body-to-inertial
  quaternion p' = p (x) [0, w] / 2), and conservation of the inertial angular momentum
  T^T I w and of the rotational energy w . I w / 2 to 1e-12 relative.
* Fast mode against parity mode on every rotational scenario, under the scenario's criteria of
  CRITERIA.md with a 10x margin; FULL within 10 m and 1 deg per axis (also with 10x margin).
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from dyncomp import _core
from dyncomp.catalogue import load_scenario
from dyncomp.compare import compare_logs
from dyncomp.federates import run_federate

MODES = ("reference-parity", "reference")
W0_INERTIAL = np.array([0.001, -0.0011, 0.0005])  # rad/s, body axes, relative to J2000
REL_CONSERVATION = 1e-12
ATT_VS_SCIPY_RAD = 1e-9
RATE_VS_SCIPY_RADPS = 1e-12


def columns(cfg: dict) -> dict[str, np.ndarray]:
    out = _core.run_scenario(json.dumps(cfg))
    return {k: np.asarray(v, dtype=float) for k, v in out["columns"].items()}


def t_body(c) -> np.ndarray:
    return np.stack([c[f"T_j2000_body_{i}{j}"] for i in range(3) for j in range(3)], 1).reshape(
        -1, 3, 3
    )


def w_body(c) -> np.ndarray:
    return np.column_stack([c[f"w_body_{a}_radps"] for a in "xyz"])


def angle_between(Ta: np.ndarray, Tb: np.ndarray) -> np.ndarray:
    """Rotation angle of Ta Tb^T [rad], from the chord ||Ta - Tb||_F = 2 sqrt(2) sin(angle/2)
    (well conditioned at small angles)."""
    chord = np.linalg.norm(Ta - Tb, axis=(1, 2))
    return 2.0 * np.arcsin(np.minimum(chord / (2.0 * np.sqrt(2.0)), 1.0))


# --- the independent reference: Euler's equations + Hamilton quaternion, scipy DOP853 ---------


def hamilton_product(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """p (x) q for scalar-first Hamilton quaternions."""
    ps, pv, qs, qv = p[0], p[1:], q[0], q[1:]
    return np.concatenate([[ps * qs - pv @ qv], ps * qv + qs * pv + np.cross(pv, qv)])


def hamilton_to_matrix(p: np.ndarray) -> np.ndarray:
    """Active rotation matrix R(p) of a unit Hamilton quaternion (v_inertial = R v_body)."""
    s, x, y, z = p / np.linalg.norm(p)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - s * z), 2 * (x * z + s * y)],
            [2 * (x * y + s * z), 1 - 2 * (x * x + z * z), 2 * (y * z - s * x)],
            [2 * (x * z - s * y), 2 * (y * z + s * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def matrix_to_hamilton(R: np.ndarray) -> np.ndarray:
    """Unit Hamilton quaternion of an active rotation matrix (largest-component branch)."""
    tr = np.trace(R)
    cands = [1 + tr, 1 + 2 * R[0, 0] - tr, 1 + 2 * R[1, 1] - tr, 1 + 2 * R[2, 2] - tr]
    k = int(np.argmax(cands))
    r = 0.5 * np.sqrt(cands[k])
    f = 0.25 / r
    if k == 0:
        p = [r, (R[2, 1] - R[1, 2]) * f, (R[0, 2] - R[2, 0]) * f, (R[1, 0] - R[0, 1]) * f]
    elif k == 1:
        p = [(R[2, 1] - R[1, 2]) * f, r, (R[0, 1] + R[1, 0]) * f, (R[0, 2] + R[2, 0]) * f]
    elif k == 2:
        p = [(R[0, 2] - R[2, 0]) * f, (R[0, 1] + R[1, 0]) * f, r, (R[1, 2] + R[2, 1]) * f]
    else:
        p = [(R[1, 0] - R[0, 1]) * f, (R[0, 2] + R[2, 0]) * f, (R[1, 2] + R[2, 1]) * f, r]
    return np.array(p)


def scipy_reference(inertia: np.ndarray, T0: np.ndarray, w0: np.ndarray, t: np.ndarray):
    """T_j2000_body(t) and w_body(t) of a torque-free rigid body (Euler's equations in body axes,
    Goldstein, Classical Mechanics, eq. 5.39; quaternion kinematics p' = p (x) [0, w] / 2)."""
    inv = np.linalg.inv(inertia)

    def rhs(_t, y):
        p, w = y[:4], y[4:]
        wdot = inv @ (-np.cross(w, inertia @ w))
        return np.concatenate([0.5 * hamilton_product(p, np.concatenate([[0.0], w])), wdot])

    y0 = np.concatenate([matrix_to_hamilton(T0.T), w0])
    sol = solve_ivp(rhs, (t[0], t[-1]), y0, method="DOP853", rtol=1e-13, atol=1e-16, t_eval=t)
    assert sol.success, sol.message
    T = np.stack([hamilton_to_matrix(sol.y[:4, k]).T for k in range(len(t))])
    return T, sol.y[4:].T


@pytest.fixture(scope="module")
def tumbling() -> dict:
    """RUN_8B's configuration with the ISS inertia and an inertial initial rate, both modes."""
    iss = load_scenario("RUN_9A").to_engine_config("reference")["mass"]
    assert iss["name"] == "iss"
    out = {}
    for mode in MODES:
        cfg = load_scenario("RUN_8B").to_engine_config(mode)
        assert (
            not cfg["gravity_gradient_torque"]
            and not cfg["wrenches"]
            and not cfg["drag"]["enabled"]
        )
        cfg["mass"] = dict(iss)
        cfg["initial_state"]["rate_reference"] = "j2000"
        cfg["initial_state"]["rate_body_radps"] = W0_INERTIAL.tolist()
        out[mode] = (cfg, columns(cfg))
    return out


@pytest.mark.parametrize("mode", MODES)
def test_asymmetric_torque_free_vs_scipy(tumbling, mode):
    cfg, c = tumbling[mode]
    inertia = np.array(cfg["mass"]["inertia_body_kgm2"])
    assert abs(inertia[0, 1]) > 0 and len(set(np.diag(inertia))) == 3  # asymmetric, with products
    T, w = t_body(c), w_body(c)
    assert np.array_equal(w[0], W0_INERTIAL), f"initial rate {w[0]} is not the configured one"
    T_ref, w_ref = scipy_reference(inertia, T[0], w[0], c["t_s"])
    d_att = angle_between(T, T_ref)
    d_w = np.linalg.norm(w - w_ref, axis=1)
    swing = np.degrees(angle_between(T, T[:1].repeat(len(T), 0))).max()
    print(
        f"ISS tumbling {mode}: attitude vs scipy max {d_att.max():.3e} rad at t = "
        f"{c['t_s'][d_att.argmax()]:g} s, rate {d_w.max():.3e} rad/s "
        f"(body turned up to {swing:.1f} deg from its initial attitude)"
    )
    assert swing > 90.0  # a real tumble, not a near-static test
    assert d_att.max() <= ATT_VS_SCIPY_RAD
    assert d_w.max() <= RATE_VS_SCIPY_RADPS


@pytest.mark.parametrize("mode", MODES)
def test_asymmetric_torque_free_conservation(tumbling, mode):
    cfg, c = tumbling[mode]
    inertia = np.array(cfg["mass"]["inertia_body_kgm2"])
    T, w = t_body(c), w_body(c)
    h_body = w @ inertia.T
    h_inertial = np.einsum("nji,nj->ni", T, h_body)  # T^T (I w)
    energy = 0.5 * np.einsum("ni,ni->n", w, h_body)
    dh = np.linalg.norm(h_inertial - h_inertial[0], axis=1).max() / np.linalg.norm(h_inertial[0])
    de = np.abs(energy / energy[0] - 1.0).max()
    print(
        f"ISS tumbling {mode}: |H_inertial| drift {dh:.3e} relative, energy drift {de:.3e} relative"
    )
    assert dh <= REL_CONSERVATION
    assert de <= REL_CONSERVATION


@pytest.mark.parametrize("mode", MODES)
def test_run8a_inertial_attitude_constant(mode):
    log = run_federate("RUN_8A", mode)
    T = log.mat("T_j2000_body")
    d = angle_between(T, T[:1].repeat(len(T), 0))
    w = np.abs(log.vec("w_body", "radps")).max()
    print(
        f"RUN_8A {mode}: max attitude change {d.max():.3e} rad over {log.t[-1]:g} s; max |w| {w:.3e} rad/s"
    )
    assert d.max() <= 1e-10
    assert w <= 1e-15


ROTATIONAL = [
    "RUN_6C",
    "RUN_6C_VAL",
    "RUN_6D",
    "RUN_8A",
    "RUN_8B",
    "RUN_9A",
    "RUN_9B",
    "RUN_9C",
    "RUN_9D",
    "RUN_10A",
    "RUN_10B",
    "RUN_10C",
    "RUN_10D",
    "PAPER_10A",
    "FULL",
]


@pytest.mark.parametrize("scenario", ROTATIONAL)
def test_fast_vs_parity_rotational(scenario):
    """Fast vs parity under the scenario's criteria set (per-axis attitude in the sequence
    CRITERIA.md names, position), every pass criterion with a 10x margin."""
    fast, parity = run_federate(scenario, "reference"), run_federate(scenario, "reference-parity")
    res = compare_logs(fast, parity)
    print(f"\n{res.summary_line()}")
    for r in res.results:
        if r.value is None:
            continue
        tol = "" if r.margin is None else f" (tol {r.tolerance:g}, margin {r.margin:.3g})"
        print(f"  {scenario} fast vs parity {r.id}: {r.value:.3e} {r.unit}{tol}")
    assert res.pass_results
    for r in res.pass_results:
        assert r.value is not None, f"{r.id}: {r.reason}"
        assert r.value <= r.tolerance / 10.0, f"{scenario} {r.id}: {r.value:.3e} > tol/10"
    by_id = {r.id: r for r in res.results}
    if scenario == "FULL":
        assert res.criteria_set == "FULL"
        assert by_id["pos_j2000"].tolerance == 10.0 and by_id["attitude_j2000_pyr"].tolerance == 1.0
    if "rotation_angle" in by_id:
        assert by_id["rotation_angle"].value <= 0.01  # deg
