"""The reference federate's simulation loop against independent references.

* an analytic Kepler propagation (written here, evaluated in mpmath) of a RUN_2-like
  scenario: point-mass Earth, typical orbit, 8 h;
* torque-free rigid-body motion (the asymmetric ISS spinning about a principal axis: steady
  rate, closed-form attitude);
* JEOD's logged rows of RUN_8A, RUN_9A and RUN_10A (python/dyncomp/data/jeod).
"""

from __future__ import annotations

import copy
import csv
import json
import math
from pathlib import Path

import mpmath as mp
import numpy as np
import pytest

from dyncomp import _core

MU = 3.986004415e14
D2R = math.pi / 180.0


def typical(duration_s: float = 28800.0, method: str = "rk4_parity") -> dict:
    """A RUN_2-like resolved scenario (contract JSON of dyncomp_sim::config)."""
    return {
        "id": "TEST_RUN_2_LIKE",
        "time": {
            "epoch_utc_ymdhm": [2007, 11, 20, 0, 0],
            "epoch_utc_sec": 0.0,
            "tai_minus_utc_s": 32.0,
            "ut1_minus_tai_s": -32.469,
            "tt_minus_tai_s": 32.184,
        },
        "duration_s": duration_s,
        "log_interval_s": 60.0,
        "earth": {
            "r_eq_m": 6378137.0,
            "flattening_inv": 298.257223563,
            "omega_radps": 7.292115146706388e-5,
            "polar_motion_rad": None,
            "rnp_update_interval_s": 60.0,
        },
        "gravity": {
            "mu_earth_m3ps2": MU,
            "r_ref_m": 6378136.3,
            "field": None,
            "gradient": True,
            "sun": {"enabled": False, "mu_m3ps2": 1.32712440e20},
            "moon": {"enabled": False, "mu_m3ps2": 4.902801076e12},
        },
        "ephemeris_dir": None,
        "atmosphere": {"model": "none", "f107": 128.8, "f107_avg": 128.8, "ap": 15.7},
        "drag": {
            "enabled": False,
            "cd": 0.02,
            "area_m2": 1.0,
            "constant_density_kgpm3": None,
            "wind_omega_radps": 7.292115146706388e-5,
        },
        "mass": {
            "name": "iss",
            "mass_kg": 400000.0,
            "cm_struct_m": [-3.0, -1.5, 4.0],
            "inertia_body_kgm2": [
                [1.02e8, -6.96e6, -5.48e6],
                [-6.96e6, 0.91e8, 5.90e5],
                [-5.48e6, 5.90e5, 1.64e8],
            ],
            "t_struct_to_body": [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        },
        "initial_state": {
            "r_j2000_m": [-4292653.41, 955168.47, 5139356.57],
            "v_j2000_mps": [109.649663, -7527.726490, 1484.521489],
            "attitude_reference": "lvlh",
            "attitude_sequence": "yaw_pitch_roll",
            "attitude_angles_rad": [0.0, -11.6 * D2R, 0.0],
            "rate_reference": "lvlh",
            "rate_body_radps": [0.0, 0.0, 0.0],
        },
        "rotation": True,
        "gravity_gradient_torque": False,
        "wrenches": [],
        # dop853: rtol 3e-15 / atol 1e-9 m keeps the 8-h Kepler error below 1e-6 m (rtol 1e-13
        # gives ~1e-5 m); rtol/atol are ignored by rk4_parity.
        "integrator": {"method": method, "step_s": 0.03125, "rtol": 3e-15, "atol": 1e-9},
        "euler_sequences": {"lvlh": "pitch_yaw_roll", "j2000": "roll_pitch_yaw"},
    }


SPHERE = {
    "name": "sphere",
    "mass_kg": 1.0,
    "cm_struct_m": [0.0, 0.0, 0.0],
    "inertia_body_kgm2": [[0.4, 0.0, 0.0], [0.0, 0.4, 0.0], [0.0, 0.0, 0.4]],
    "t_struct_to_body": [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
}
CYLINDER = {
    "name": "cylinder",
    "mass_kg": 1000.0,
    "cm_struct_m": [6.0, 0.0, 0.0],
    "inertia_body_kgm2": [[500.0, 0.0, 0.0], [0.0, 12250.0, 0.0], [0.0, 0.0, 12250.0]],
    "t_struct_to_body": [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
}


def run(cfg: dict) -> dict:
    return _core.run_scenario(json.dumps(cfg))


def col3(out: dict, prefix: str, suffix: str) -> np.ndarray:
    c = out["columns"]
    return np.array([c[f"{prefix}_{a}{suffix}"] for a in "xyz"]).T


def tmat(out: dict) -> np.ndarray:
    c = out["columns"]
    n = len(c["t_s"])
    return (
        np.array([[c[f"T_j2000_body_{i}{j}"] for j in range(3)] for i in range(3)])
        .transpose(2, 0, 1)
        .reshape(n, 3, 3)
    )


def kepler(r0, v0, mu, times):
    """Analytic two-body position and velocity (Lagrange f, g with Kepler's equation), mpmath."""
    mp.mp.dps = 40
    r0 = [mp.mpf(x) for x in r0]
    v0 = [mp.mpf(x) for x in v0]
    mu = mp.mpf(mu)
    dot = lambda a, b: sum(x * y for x, y in zip(a, b, strict=True))  # noqa: E731
    rm0 = mp.sqrt(dot(r0, r0))
    a = 1 / (2 / rm0 - dot(v0, v0) / mu)
    n = mp.sqrt(mu / a**3)
    ecos = 1 - rm0 / a
    esin = dot(r0, v0) / mp.sqrt(mu * a)
    e = mp.sqrt(ecos**2 + esin**2)
    e0 = mp.atan2(esin, ecos)
    m0 = e0 - esin
    out_r, out_v = [], []
    for t in times:
        t = mp.mpf(t)
        m = m0 + n * t
        ea = m
        for _ in range(60):
            ea = ea - (ea - e * mp.sin(ea) - m) / (1 - e * mp.cos(ea))
        de = ea - e0
        f = 1 - a / rm0 * (1 - mp.cos(de))
        g = t - (de - mp.sin(de)) / n
        r = [f * x + g * y for x, y in zip(r0, v0, strict=True)]
        rm = mp.sqrt(dot(r, r))
        fd = -mp.sqrt(mu * a) * mp.sin(de) / (rm * rm0)
        gd = 1 - a / rm * (1 - mp.cos(de))
        v = [fd * x + gd * y for x, y in zip(r0, v0, strict=True)]
        out_r.append([float(x) for x in r])
        out_v.append([float(x) for x in v])
    return np.array(out_r), np.array(out_v), float(a)


@pytest.fixture(scope="module")
def kepler_ref():
    cfg = typical()
    t = np.arange(0, 28800.0 + 1, 60.0)
    return kepler(cfg["initial_state"]["r_j2000_m"], cfg["initial_state"]["v_j2000_mps"], MU, t)


@pytest.mark.parametrize("method,tol", [("dop853", 1e-6), ("rk4_parity", 1e-5)])
def test_kepler_run2_like(kepler_ref, method, tol):
    r_ref, v_ref, a_ref = kepler_ref
    out = run(typical(method=method))
    r = col3(out, "r_j2000", "_m")
    assert r.shape == r_ref.shape
    err = np.max(np.linalg.norm(r - r_ref, axis=1))
    verr = np.max(np.linalg.norm(col3(out, "v_j2000", "_mps") - v_ref, axis=1))
    sma = np.array(out["columns"]["sma_m"])
    drift = np.max(np.abs(sma - a_ref))
    print(
        f"{method}: max |r - r_kepler| = {err:.3e} m, max |v - v_kepler| = {verr:.3e} m/s, "
        f"max |sma - a0| = {drift:.3e} m, stats {out['stats']}"
    )
    assert err <= tol
    assert drift <= 1e-6


def attitude_angle_deg(t_a: np.ndarray, t_b: np.ndarray) -> np.ndarray:
    """Rotation angle [deg] between two stacks of J2000->body matrices (small-angle safe)."""
    m = t_a @ np.transpose(t_b, (0, 2, 1))
    ax = np.stack(
        [m[:, 2, 1] - m[:, 1, 2], m[:, 0, 2] - m[:, 2, 0], m[:, 1, 0] - m[:, 0, 1]], axis=1
    )
    s = np.linalg.norm(ax, axis=1) / 2.0
    c = (np.trace(m, axis1=1, axis2=2) - 1.0) / 2.0
    return np.degrees(np.arctan2(s, c))


def test_torque_free_iss_spin_about_a_principal_axis_is_steady():
    """The asymmetric ISS body (products of inertia, gravity-gradient torque off) spinning at
    1e-3 rad/s about its major principal axis (numpy's eigenvector, not a body axis): w x I w
    = 0, so the rate stays constant and the attitude is the closed form T(t) = M(e, |w| t) T0
    (passive rotation about the spin axis). A wrong product-of-inertia term, or a kinematics
    sign, makes the rate wander out of the principal axis. Bounds: 1e-10 rad on the attitude
    (TC8's constant-attitude tolerance) and 1e-12 rad/s on the rate."""
    cfg = typical()
    inertia = np.array(cfg["mass"]["inertia_body_kgm2"])
    evals, evecs = np.linalg.eigh(inertia)
    e = evecs[:, 2]  # major axis: the stable spin of a rigid body
    assert np.max(np.abs(inertia - np.diag(np.diag(inertia)))) > 1e6  # really asymmetric
    w0 = 1e-3 * e
    cfg["initial_state"]["rate_reference"] = "j2000"
    cfg["initial_state"]["rate_body_radps"] = w0.tolist()
    out = run(cfg)
    t = tmat(out)
    ts = np.array(out["columns"]["t_s"])
    # T' = -[w]x T with constant w: T(t) = R(t) T0, R = I - sin(a) [e]x + (1 - cos(a)) [e]x^2
    ex = np.array([[0.0, -e[2], e[1]], [e[2], 0.0, -e[0]], [-e[1], e[0], 0.0]])
    a = 1e-3 * ts
    rot = (
        np.eye(3)[None]
        - np.sin(a)[:, None, None] * ex[None]
        + (1.0 - np.cos(a))[:, None, None] * (ex @ ex)[None]
    )
    ang = np.radians(attitude_angle_deg(t, rot @ t[0]))
    werr = np.max(np.abs(col3(out, "w_body", "_radps") - w0))
    print(
        f"ISS spin about the major axis (I = {evals[2]:.4e} kg m^2), 8 h rk4_parity: max "
        f"attitude error vs closed form {ang.max():.3e} rad, max |w - w0| {werr:.3e} rad/s"
    )
    assert ang.max() <= 1e-10
    assert werr <= 1e-12


def jeod_rows(data, run_id: str) -> dict[str, np.ndarray]:
    path = data / "jeod" / f"{run_id}_log_state_ASCII.csv"
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def row_index(t_sim: np.ndarray, t_ref: np.ndarray) -> np.ndarray:
    """Indices of the engine's rows at the reference times (every one must have been logged)."""
    idx = np.searchsorted(t_sim, t_ref)
    assert np.all(t_sim[idx] == t_ref)
    return idx


def ref3(rows: dict[str, np.ndarray], prefix: str) -> np.ndarray:
    """N x 3 array of the reference columns <prefix>_x, _y, _z."""
    return np.stack([rows[f"{prefix}_x"], rows[f"{prefix}_y"], rows[f"{prefix}_z"]], axis=1)


def wrench(name: str, force_struct_n, torque_struct_nm, t_on_s: float, t_off_s: float) -> dict:
    """One constant body-fixed wrench of the engine config, on over [t_on_s, t_off_s)."""
    return {
        "name": name,
        "force_struct_n": force_struct_n,
        "torque_struct_nm": torque_struct_nm,
        "t_on_s": t_on_s,
        "t_off_s": t_off_s,
    }


def jeod_case(run_id: str) -> dict:
    cfg = typical()
    cfg["id"] = run_id
    if run_id == "RUN_8A":
        cfg["mass"] = copy.deepcopy(SPHERE)
        cfg["initial_state"]["rate_reference"] = "j2000"
    elif run_id == "RUN_9A":
        cfg["initial_state"]["rate_reference"] = "j2000"
        cfg["wrenches"] = [wrench("torque", [0.0, 0.0, 0.0], [10.0, 0.0, 0.0], 1000.0, 2000.0)]
    elif run_id == "RUN_9C":
        cfg["initial_state"]["rate_reference"] = "j2000"
        cfg["wrenches"] = [wrench("push", [10.0, 0.0, 0.0], [10.0, 0.0, 0.0], 1000.0, 2000.0)]
    elif run_id == "RUN_6C":
        # JEOD's validation rows were made with the burn ending at 1048 s (reference README).
        cfg["mass"] = copy.deepcopy(CYLINDER)
        cfg["initial_state"]["attitude_angles_rad"] = [0.0, 0.0, 0.0]
        cfg["wrenches"] = [wrench("burn", [0.0, -29000.0, 0.0], [0.0, 0.0, 0.0], 1000.0, 1048.0)]
    elif run_id == "RUN_5C":
        cfg["initial_state"]["r_j2000_m"] = [-4315967.74, 960356.20, 5167269.53]
        cfg["initial_state"]["v_j2000_mps"] = [129.091037, -7491.513855, 1452.515654]
    elif run_id == "RUN_10A":
        cfg["mass"] = copy.deepcopy(CYLINDER)
        cfg["gravity_gradient_torque"] = True
        cfg["initial_state"]["attitude_sequence"] = "roll_pitch_yaw"
        cfg["initial_state"]["attitude_angles_rad"] = [0.0, 85.0 * D2R, 1.0 * D2R]
    return cfg


# Attitude bound [deg]: 1e-6 deg (the brief's target; achieved in every case).
JEOD_CASES = [
    ("RUN_8A", 1e-6),
    ("RUN_9A", 1e-6),
    ("RUN_10A", 1e-6),
    ("RUN_9C", 1e-6),
    ("RUN_6C", 1e-6),
    ("RUN_5C", 1e-6),
]


@pytest.mark.parametrize("method", ["rk4_parity", "dop853"])
@pytest.mark.parametrize("run_id,att_tol_deg", JEOD_CASES)
def test_jeod_rows(data, run_id, att_tol_deg, method):
    """Positions within 1e-3 m and attitude within att_tol_deg of JEOD's logged rows."""
    ref = jeod_rows(data, run_id)
    cfg = jeod_case(run_id)
    cfg["integrator"]["method"] = method
    out = run(cfg)
    t_sim = np.array(out["columns"]["t_s"])
    idx = row_index(t_sim, ref["t"])
    r = col3(out, "r_j2000", "_m")[idx]
    r_ref = ref3(ref, "r")
    perr = np.linalg.norm(r - r_ref, axis=1).max()
    t_ref = np.stack([ref[f"T{i}{j}"] for i in range(3) for j in range(3)], axis=1).reshape(
        -1, 3, 3
    )
    aerr = attitude_angle_deg(tmat(out)[idx], t_ref).max()
    w = col3(out, "w_body", "_radps")[idx]
    w_ref = ref3(ref, "w")
    werr = np.abs(w - w_ref).max()
    print(
        f"{run_id} {method}: max |dr| = {perr:.3e} m, max attitude error = {aerr:.3e} deg, max |dw| = {werr:.3e} rad/s"
    )
    assert perr <= 1e-3
    assert aerr <= att_tol_deg
    # a constant rate error dw turns into an attitude error dw * t: over the 28800 s the
    # attitude bound allows dw <= att_tol / 28800 s (6e-13 rad/s; measured <= 6e-16 rad/s)
    assert werr <= math.radians(att_tol_deg) / 28800.0


def test_available_models_and_output_keys():
    models = _core.available_models()
    print("available models:", models)
    assert "point_mass_gravity" in models and "rotation" in models
    out = run(typical(duration_s=120.0))
    assert set(out) == {"columns", "constants_start", "constants_end", "models", "stats"}
    assert out["columns"]["t_s"].tolist() == [0.0, 60.0, 120.0]
    for v in out["columns"].values():  # float64 arrays (tests/test_stepping.py: same bits)
        assert isinstance(v, np.ndarray) and v.dtype == np.float64 and v.shape == (3,)
    c = out["constants_start"]
    assert c["mu_earth_m3ps2"] == MU and out["constants_end"] == c
    # r_pol and e^2 from the ellipsoid (SCENARIOS.md sec. 4 values).
    print(
        f"r_pol error {abs(c['r_pol_earth_m'] - 6356752.314245179):.3e} m, e2 error {abs(c['e2_earth'] - 0.0066943799901413165):.3e}"
    )
    assert abs(c["r_pol_earth_m"] - 6356752.314245179) < 1e-8
    assert abs(c["e2_earth"] - 0.0066943799901413165) < 1e-17
    # YPR [0, -11.6, 0] deg wrt LVLH is a pure pitch: pitch_yaw_roll [-11.6, 0, 0] deg.
    e = [out["columns"][f"euler_lvlh_{k}_rad"][0] for k in (1, 2, 3)]
    eerr = max(abs(e[0] + 11.6 * D2R), abs(e[1]), abs(e[2]))
    print(f"t=0 LVLH Euler (pitch_yaw_roll) error {eerr:.3e} rad")
    assert eerr <= 1e-14
    assert out["stats"]["steps"] == 120 * 32
    assert out["stats"]["derivative_evaluations"] == 4 * 120 * 32


def test_config_errors_name_the_key():
    cfg = typical(duration_s=60.0)
    del cfg["mass"]["mass_kg"]
    with pytest.raises(_core.DyncompError, match="mass_kg"):
        run(cfg)
    cfg = typical(duration_s=60.0)
    cfg["integrator"]["step_s"] = "fast"
    with pytest.raises(_core.DyncompError, match="step_s"):
        run(cfg)
    cfg = typical(duration_s=60.0)
    cfg["integrator"]["method"] = "euler"
    with pytest.raises(_core.DyncompError, match=r"integrator\.method"):
        run(cfg)


def read_csv(path) -> dict[str, np.ndarray]:
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


@pytest.mark.parametrize("method", ["rk4_parity", "dop853"])
def test_earth_orientation_columns_vs_jeod_run6b(data, method):
    """P, N, R, T_j2000_to_ecef, dpsi, deps, EqEq, GAST against JEOD's RUN_6B RNP log."""
    ref = read_csv(data / "jeod" / "RUN_6B_log_Earth_RNP_ascii.csv")
    cfg = typical(method=method)
    cfg["rotation"] = False
    out = run(cfg)
    c = out["columns"]
    t_sim = np.array(c["t_s"])
    idx = row_index(t_sim, ref["t"])
    errs = {}
    for name, jeod, transposed in [
        ("P", "P", True),
        ("N", "N", True),
        ("R", "R", True),
        ("T_j2000_to_ecef", "Tpfix", False),
    ]:
        e = 0.0
        for i in range(3):
            for j in range(3):
                ours = np.array(c[f"{name}_{i}{j}"])[idx]
                theirs = ref[f"{jeod}{j}{i}"] if transposed else ref[f"{jeod}{i}{j}"]
                e = max(e, np.abs(ours - theirs).max())
        errs[name] = e
    errs["dpsi"] = np.abs(np.array(c["dpsi_rad"])[idx] - ref["nut_lon"]).max()
    errs["deps"] = np.abs(np.array(c["deps_rad"])[idx] - ref["nut_obl"]).max()
    # JEOD logs the equation of the equinoxes in seconds of time: rad = s * 15 arcsec.
    eqeq_ref = ref["eq_equi"] * 15.0 * math.pi / (180.0 * 3600.0)
    errs["eqeq"] = np.abs(np.array(c["eqeq_rad"])[idx] - eqeq_ref).max()
    dg = np.array(c["gast_rad"])[idx] - ref["theta_gast"]
    errs["gast"] = np.abs((dg + math.pi) % (2 * math.pi) - math.pi).max()
    print(f"{method} RNP vs JEOD RUN_6B: " + ", ".join(f"{k} {v:.3e}" for k, v in errs.items()))
    # Paper's RNP criterion 1e-9. Parity mode: P, N, EqEq held 60 s as JEOD, GAST from JEOD's
    # single-double GMST and logged arithmetic (measured 4.4e-16); exact mode: GAST at the instant
    # (2.4e-10).
    for k in ("P", "N", "dpsi", "deps", "eqeq"):
        assert errs[k] <= 1e-12, k
    for k in ("R", "T_j2000_to_ecef", "gast"):
        assert errs[k] <= (1e-14 if method == "rk4_parity" else 1e-9), k


def geodetic_consistency(out) -> float:
    """Largest |ecef(lat, lon, alt) - r_ecef| [m] (the geodetic columns re-projected, WGS-84)."""
    c = out["columns"]
    a, f = 6378137.0, 1.0 / 298.257223563
    e2 = f * (2 - f)
    lat, lon, h = (np.array(c[k]) for k in ("lat_geodetic_rad", "lon_rad", "alt_geodetic_m"))
    n = a / np.sqrt(1 - e2 * np.sin(lat) ** 2)
    x = np.stack(
        [
            (n + h) * np.cos(lat) * np.cos(lon),
            (n + h) * np.cos(lat) * np.sin(lon),
            (n * (1 - e2) + h) * np.sin(lat),
        ],
        axis=1,
    )
    return np.linalg.norm(x - col3(out, "r_ecef", "_m"), axis=1).max()


def field_case(data, run_id: str, method: str) -> dict:
    cfg = typical(method=method)
    cfg["id"] = run_id
    cfg["gravity"]["gradient"] = False
    deg = 8 if run_id == "RUN_3B" else 4
    cfg["gravity"]["field"] = {
        "name": "GGM05C",
        "path": str(data / "gravity" / "GGM05C_8x8_truncated.gfc"),
        "degree": deg,
        "order": deg,
    }
    if run_id == "RUN_7A":
        import de405

        cfg["ephemeris_dir"] = str(Path(de405.__file__).parent)
        cfg["gravity"]["sun"]["enabled"] = True
        cfg["gravity"]["moon"]["enabled"] = True
        cfg["mass"] = copy.deepcopy(SPHERE)
        cfg["initial_state"]["r_j2000_m"] = [-4315967.74, 960356.20, 5167269.53]
        cfg["initial_state"]["v_j2000_mps"] = [129.091037, -7491.513855, 1452.515654]
    return cfg


@pytest.mark.parametrize("method", ["rk4_parity", "dop853"])
@pytest.mark.parametrize("run_id", ["RUN_3B", "RUN_7A"])
def test_field_and_third_body_vs_jeod(data, run_id, method):
    """GGM05C 8x8 (RUN_3B) and 4x4 + DE405 Sun/Moon (RUN_7A) against JEOD's rows: 1e-3 m."""
    ref = jeod_rows(data, run_id)
    out = run(field_case(data, run_id, method))
    t_sim = np.array(out["columns"]["t_s"])
    idx = row_index(t_sim, ref["t"])
    r = col3(out, "r_j2000", "_m")[idx]
    r_ref = ref3(ref, "r")
    perr = np.linalg.norm(r - r_ref, axis=1).max()
    a = col3(out, "a_j2000", "_mps2")[idx][1:]
    a_ref = ref3(ref, "a")[1:]
    aerr = np.linalg.norm(a - a_ref, axis=1).max()
    geo = geodetic_consistency(out)
    print(
        f"{run_id} {method}: max |dr| = {perr:.3e} m, max |da| (t > 0) = {aerr:.3e} m/s^2, "
        f"geodetic re-projection {geo:.3e} m, stats {out['stats']}"
    )
    # Paper criterion 0.1 m; the brief's 1e-3 m. rk4_parity reproduces JEOD's schedule and
    # arithmetic (measured 1.5e-6 m / 8.4e-6 m): 2e-5 m guards that parity.
    pos_tol = 2e-5 if method == "rk4_parity" else 1e-3
    assert perr <= pos_tol
    assert geo <= 1e-6
    # Accelerations at the same time differ by the gravity gradient times the position
    # difference (norm 2 mu / r^3 for the point mass; 3 mu / r^3 leaves room for the field and
    # for JEOD logging the last RK4 stage, whose position is within ~1e-6 m of the step end):
    # the position bound implies 7e-11 m/s^2 (parity), 3.6e-9 m/s^2 (dop853); measured
    # <= 1.2e-11 and 4.3e-11 m/s^2.
    r_min = np.linalg.norm(r_ref, axis=1).min()
    a_tol = 3.0 * MU / r_min**3 * pos_tol
    print(f"  acceleration bound from the position bound: {a_tol:.2e} m/s^2")
    assert aerr <= a_tol


def drag_case(run_id: str, method: str) -> dict:
    """RUN_6B (MET density drag) / RUN_6A (constant density): 1-kg sphere, elliptical orbit."""
    cfg = typical(method=method)
    cfg["id"] = run_id
    cfg["mass"] = copy.deepcopy(SPHERE)
    cfg["atmosphere"]["model"] = "met2"
    cfg["drag"]["enabled"] = True
    if run_id == "RUN_6A":
        cfg["drag"]["constant_density_kgpm3"] = 1.4e-12
    cfg["initial_state"]["r_j2000_m"] = [-4315967.74, 960356.20, 5167269.53]
    cfg["initial_state"]["v_j2000_mps"] = [129.091037, -7491.513855, 1452.515654]
    return cfg


@pytest.mark.parametrize("method", ["rk4_parity", "dop853"])
def test_met_drag_vs_jeod_run6b(data, method):
    """MET density at the vehicle and the drag-perturbed trajectory against JEOD's RUN_6B."""
    aero = read_csv(data / "jeod" / "RUN_6B_log_aero.csv")
    state = jeod_rows(data, "RUN_6B")
    out = run(drag_case("RUN_6B", method))
    c = out["columns"]
    t_sim = np.array(c["t_s"])
    ia = row_index(t_sim, aero["t"])
    rho = np.array(c["rho_kgpm3"])[ia]
    rho_rel = np.abs(rho / aero["rho"] - 1).max()
    fa = col3(out, "f_aero_struct", "_N")[ia]
    fa_ref = ref3(aero, "Faero")
    fmag_rel = np.abs(np.linalg.norm(fa, axis=1) / np.linalg.norm(fa_ref, axis=1) - 1).max()
    iss = row_index(t_sim, state["t"])
    r = col3(out, "r_j2000", "_m")[iss]
    r_ref = ref3(state, "r")
    perr = np.linalg.norm(r - r_ref, axis=1).max()
    ng = col3(out, "a_nongrav_j2000", "_mps2")[iss][1:]
    ng_ref = ref3(state, "ng")[1:]
    ng_rel = (np.linalg.norm(ng - ng_ref, axis=1) / np.linalg.norm(ng_ref, axis=1)).max()
    print(
        f"RUN_6B {method}: max |rho/rho_jeod - 1| = {rho_rel:.3e}, max ||F_aero|/|F_jeod| - 1| = {fmag_rel:.3e}, "
        f"max |dr| = {perr:.3e} m, max |d a_nongrav|/|a_nongrav| = {ng_rel:.3e}"
    )
    assert rho_rel <= 1e-6
    # rk4_parity holds MET density and wind for the step as JEOD does. dop853 evaluates MET at every
    # evaluation (continuous-time drag), which departs from JEOD's step-held density by ~6e-3 m
    # over 8 h: bound by the paper's test-6 criterion, 0.1 m (tests/data/spec/CRITERIA.md).
    # The aero force differs by ~5e-5 because JEOD logs the force of the last RK4 stage of the
    # step ending at t (density of t - dt), dyncomp the force of the step starting at t.
    # rk4_parity also holds the wind of the step start (JEOD): measured 1e-9 m.
    assert perr <= (1e-6 if method == "rk4_parity" else 0.1)
    # JEOD's logged aero force (and a_nongrav = F/m) is that of the last RK4 stage of the step
    # ending at t, with the density of t - dt (dt = 1/32 s); dyncomp's is at t. The expected
    # relative difference is |d ln|F| / dt| dt, measured here from JEOD's own aero rows
    # (consecutive 60-s rows). The force must agree to that, and the difference must be there
    # (at least half of it), else the explanation is wrong.
    ta, fa_j = aero["t"], np.linalg.norm(fa_ref, axis=1)
    step = np.diff(ta) == 60.0
    lag = float(np.max(np.abs(np.diff(np.log(fa_j)))[step] / 60.0)) * 0.03125
    print(f"  expected last-stage lag |dln F/dt| dt = {lag:.3e} (from JEOD's aero rows)")
    for name, val in (("aero force", fmag_rel), ("a_nongrav", ng_rel)):
        assert 0.5 * lag <= val <= 1.2 * lag, (name, val, lag)


def test_constant_density_drag_matches_hand_formula():
    """RUN_6A-like: at every log row, a_nongrav = -1/2 rho |v_rel| v_rel Cd A / m (rho 1.4e-12)."""
    out = run(drag_case("RUN_6A", "rk4_parity") | {"duration_s": 600.0})
    r = col3(out, "r_j2000", "_m")
    v = col3(out, "v_j2000", "_mps")
    w = 7.292115146706388e-5
    v_rel = v - np.stack([-w * r[:, 1], w * r[:, 0], np.zeros(len(r))], axis=1)
    a = -0.5 * 1.4e-12 * np.linalg.norm(v_rel, axis=1)[:, None] * v_rel * 0.02 * 1.0 / 1.0
    err = np.abs(col3(out, "a_nongrav_j2000", "_mps2") - a).max() / np.abs(a).max()
    print(f"constant-density drag: max relative error of a_nongrav {err:.3e}")
    assert err <= 1e-14


def test_inconsistent_settings_are_refused():
    cfg = typical(duration_s=60.0)
    cfg["gravity_gradient_torque"] = True
    cfg["gravity"]["gradient"] = False
    with pytest.raises(_core.DyncompError, match=r"gravity\.gradient"):
        run(cfg)
    cfg = typical(duration_s=60.0)
    cfg["euler_sequences"]["lvlh"] = "pitch_pitch_roll"
    with pytest.raises(_core.DyncompError, match=r"euler_sequences\.lvlh"):
        run(cfg)
    cfg = typical(duration_s=60.0)
    cfg["wrenches"] = [wrench("odd", [1.0, 0, 0], [0, 0, 0], 10.01, 20.0)]
    with pytest.raises(_core.DyncompError, match=r"t_on_s"):
        run(cfg)
    cfg = typical(duration_s=60.0)
    cfg["gravity"]["sun"]["enabled"] = True
    with pytest.raises(_core.DyncompError, match="ephemeris_dir"):
        run(cfg)


@pytest.mark.parametrize("method", ["rk4_parity", "dop853"])
def test_zero_duration_and_wrench_rows(method):
    """duration 0 logs the t = 0 row; a wrench on [60, 90) shows at the 60-s row, not at 120 s."""
    out = run(typical(duration_s=0.0, method=method))
    assert out["columns"]["t_s"].tolist() == [0.0]
    cfg = typical(duration_s=120.0, method=method)
    cfg["wrenches"] = [wrench("a", [100.0, 0, 0], [0, 0, 1.0], 60.0, 90.0)]
    c = run(cfg)["columns"]
    print(method, "f_ext_x rows", c["f_ext_struct_x_N"], "tau_ext_z rows", c["tau_ext_struct_z_Nm"])
    assert c["f_ext_struct_x_N"].tolist() == [0.0, 100.0, 0.0]
    assert c["tau_ext_struct_z_Nm"].tolist() == [0.0, 1.0, 0.0]
    # a_nongrav at 60 s: 100 N / 4e5 kg.
    ng = np.linalg.norm(col3({"columns": c}, "a_nongrav_j2000", "_mps2")[1])
    assert abs(ng - 100.0 / 400000.0) <= 1e-18
