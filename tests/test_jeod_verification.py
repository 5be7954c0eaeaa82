"""The reference federate, both modes, against the rows JEOD logged (python/dyncomp/data/jeod).

Closes the JEOD parts of the issues "translational environment" (RUN_3B, 5C, 6B, 7A) and
"rotation and full 6-DOF" (RUN_6C_VAL, 8A, 9A, 9C, 10A). Every run goes through the public
path (catalogue -> ``run_federate`` -> ``compare_logs`` against ``import_jeod_csv`` +
``merge_logs``), so the criteria are those of CRITERIA.md as the comparison engine applies them.

Asserted: every pass criterion of the scenario's test case with a 10x margin (value <= tol / 10);
the parity mode, which reproduces JEOD's integrator and update schedule, additionally to 1e-4 m
and 1e-8 deg (it reproduces JEOD to ~1e-6 m and ~1e-10 deg). Results: docs/verification.md.
"""

from __future__ import annotations

import json
import tempfile
from pathlib import Path

import numpy as np
import pytest

from dyncomp import _core
from dyncomp.catalogue import load_scenario
from dyncomp.compare import compare_logs
from dyncomp.federates import run_federate
from dyncomp.importers.jeod import import_jeod_csv, merge_logs

# tier 2: against an independent reference
pytestmark = pytest.mark.tier2

MODES = ("reference-parity", "reference")
#: catalogue scenario -> JEOD file stem (RUN_6C's rows are the 48-s-burn validation variant)
JEOD_STEM = {
    "RUN_3B": "RUN_3B",
    "RUN_5C": "RUN_5C",
    "RUN_6B": "RUN_6B",
    "RUN_7A": "RUN_7A",
    "RUN_6C_VAL": "RUN_6C",
    "RUN_8A": "RUN_8A",
    "RUN_9A": "RUN_9A",
    "RUN_9C": "RUN_9C",
    "RUN_10A": "RUN_10A",
}
TRANSLATIONAL = ["RUN_3B", "RUN_5C", "RUN_6B", "RUN_7A"]
ROTATIONAL = ["RUN_6C_VAL", "RUN_8A", "RUN_9A", "RUN_9C", "RUN_10A"]
#: parity-mode guards (JEOD's own scheme: agreement far inside the paper's criteria)
PARITY_POS_M = 1e-4
PARITY_ATT_DEG = 1e-8


def jeod_dir(data: Path) -> Path:
    d = data / "jeod"
    if not d.is_dir():
        pytest.fail(f"JEOD reference rows missing: {d} not found (see conftest.data_dir)")
    return d


def jeod_log(data: Path, scenario: str):
    """JEOD's state rows + the Earth RNP rows (time only: they serve every run of the epoch)
    (+ the aero rows for RUN_6B)."""
    d = jeod_dir(data)
    log = import_jeod_csv(d / f"{JEOD_STEM[scenario]}_log_state_ASCII.csv", scenario)
    log = merge_logs(log, import_jeod_csv(d / "RUN_6B_log_Earth_RNP_ascii.csv", scenario))
    if scenario == "RUN_6B":
        log = merge_logs(log, import_jeod_csv(d / "RUN_6B_log_aero.csv", scenario))
    return log


@pytest.fixture(scope="module")
def runs() -> dict:
    return {(sc, m): run_federate(sc, m) for sc in JEOD_STEM for m in MODES}


@pytest.fixture(scope="module")
def jeod(data) -> dict:
    return {sc: jeod_log(data, sc) for sc in JEOD_STEM}


def _check(res, mode: str, scenario: str) -> None:
    print(f"\n{res.summary_line()} ({mode})")
    for r in res.results:
        val = "n/a: " + r.reason if r.value is None else f"{r.value:.3e} {r.unit}"
        tol = "" if r.margin is None else f" tol {r.tolerance:g}, margin {r.margin:.3g}"
        print(f"  {scenario} {mode} {r.id}: {val}{tol} at t = {r.t_of_max_s}")
    assert res.pass_results, "no pass criterion evaluated"
    for r in res.pass_results:
        if r.criterion.quantity == "density" and scenario != "RUN_6B":
            # JEOD's state file has no density (only RUN_6B's aero rows do, tested below):
            # the criterion must say so, never pass or fail silently.
            assert r.status == "NOT_COMPARABLE" and "rho_kgpm3" in r.reason, (r.status, r.reason)
            continue
        assert r.value is not None, f"{r.id}: not comparable ({r.reason})"
        assert r.value <= r.tolerance / 10.0, (
            f"{scenario} {mode} {r.id}: margin {r.margin:.3g} < 10"
        )


def _compare_checked(runs, jeod, scenario: str, mode: str):
    """The run of `scenario` in `mode` against JEOD's rows, through `_check`; the result and
    its criteria by id."""
    res = compare_logs(runs[(scenario, mode)], jeod[scenario])
    _check(res, mode, scenario)
    return res, {r.id: r for r in res.results}


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("scenario", TRANSLATIONAL)
def test_translational_vs_jeod(runs, jeod, scenario, mode):
    _, by_id = _compare_checked(runs, jeod, scenario, mode)
    if scenario == "RUN_3B":  # TC3 has the planet-fixed criterion as a pass criterion
        assert by_id["pos_ecef"].status == "PASS"
    if mode == "reference-parity":
        for q in ("pos_j2000", "pos_ecef"):
            assert by_id[q].value <= PARITY_POS_M, f"parity {q} {by_id[q].value:.3e} m"


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("scenario", ROTATIONAL)
def test_rotation_vs_jeod(runs, jeod, scenario, mode):
    res, by_id = _compare_checked(runs, jeod, scenario, mode)
    if scenario != "RUN_6C_VAL":
        att = [r for r in res.pass_results if r.criterion.quantity.startswith("attitude")]
        assert len(att) == 1, "one per-axis attitude criterion expected"
        ang = by_id["rotation_angle"].value
        print(f"  {scenario} {mode}: per-axis {att[0].value:.3e} deg, rotation angle {ang:.3e} deg")
        assert ang <= att[0].tolerance / 10.0
        if mode == "reference-parity":
            assert att[0].value <= PARITY_ATT_DEG and ang <= PARITY_ATT_DEG
    pos = by_id["pos_j2000"].value
    assert pos <= (PARITY_POS_M if mode == "reference-parity" else 1e-3), f"{pos:.3e} m"


def test_run6b_density_vs_jeod_aero_rows(runs, jeod):
    """Density of the federate at JEOD's aero rows (the 40 rows common with the state file,
    332-440 km): TC5's 1e-13 kg/m^3 with a 10x margin; parity also to 1e-10 relative."""
    j = jeod["RUN_6B"]
    rho_j = j.columns["rho_kgpm3"]
    for mode in MODES:
        log = runs[("RUN_6B", mode)]
        idx = np.searchsorted(log.t, j.t)
        assert np.array_equal(log.t[idx], j.t)
        rho = log.columns["rho_kgpm3"][idx]
        d_abs = np.max(np.abs(rho - rho_j))
        d_rel = np.max(np.abs(rho / rho_j - 1.0))
        print(
            f"RUN_6B {mode}: density max |d| = {d_abs:.3e} kg/m^3, rel {d_rel:.3e}, {len(j.t)} rows"
        )
        assert d_abs <= 1e-14
        if mode == "reference-parity":
            assert d_rel <= 1e-10


def test_run6b_aero_force_is_that_of_the_last_stage(runs, jeod):
    """JEOD's logged aero_force at t is the drag of the step that ENDS at t: density and wind
    held at t - h (the step start), velocity and attitude of t. The federate logs the force of
    the step starting at t. Rebuilt from a parity run logged at every step (first window,
    0-300 s), the JEOD rows are reproduced to 1e-12 relative; the raw difference is the
    density change over one step (~4e-5 relative)."""
    j = jeod["RUN_6B"]
    sc = load_scenario("RUN_6B")
    cfg = sc.to_engine_config("reference-parity")
    h = cfg["integrator"]["step_s"]
    cfg["duration_s"], cfg["log_interval_s"] = 300.0, h
    c = {k: np.asarray(v) for k, v in _core.run_scenario(json.dumps(cfg))["columns"].items()}

    def vec(stem, unit):
        return np.column_stack([c[f"{stem}_{a}_{unit}"] for a in "xyz"])

    r, v, f_log = vec("r_j2000", "m"), vec("v_j2000", "mps"), vec("f_aero_struct", "N")
    T = np.stack([c[f"T_j2000_body_{i}{k}"] for i in range(3) for k in range(3)], 1).reshape(
        -1, 3, 3
    )
    assert np.allclose(cfg["mass"]["t_struct_to_body"], np.eye(3))
    dr = cfg["drag"]
    w = np.array([0.0, 0.0, dr["wind_omega_radps"]])

    def drag_struct(rho, r_wind, v_now, t_body):
        """F = -1/2 rho Cd A |v_rel| v_rel, v_rel = v - omega x r (SCENARIOS.md drag law)."""
        v_rel = v_now - np.cross(w, r_wind)
        return t_body @ (-0.5 * rho * dr["cd"] * dr["area_m2"] * np.linalg.norm(v_rel) * v_rel)

    fj = j.vec("f_aero_struct", "N")
    worst_held = worst_raw = 0.0
    n = 0
    for i, t in enumerate(j.t):
        if t <= 0.0 or t > 300.0:
            continue
        k = round(float(t) / h)
        assert abs(c["t_s"][k] - t) < 1e-9
        held = drag_struct(c["rho_kgpm3"][k - 1], r[k - 1], v[k], T[k])
        nf = np.linalg.norm(fj[i])
        worst_held = max(worst_held, np.linalg.norm(held - fj[i]) / nf)
        worst_raw = max(worst_raw, np.linalg.norm(f_log[k] - fj[i]) / nf)
        n += 1
    print(
        f"RUN_6B aero force, {n} rows: held rho and wind of t - h: {worst_held:.3e} relative; "
        f"federate's step-start force: {worst_raw:.3e} relative"
    )
    assert n >= 5
    assert worst_held <= 1e-12
    assert 1e-5 <= worst_raw <= 1e-4  # one step of density change, not a model difference
    # every common row of the 8 h: the step-start force against JEOD's force, relative
    for mode in MODES:
        log = runs[("RUN_6B", mode)]
        idx = np.searchsorted(log.t, j.t)
        assert np.array_equal(log.t[idx], j.t)
        fa = log.vec("f_aero_struct", "N")[idx]
        ok = j.t > 0
        rel = np.linalg.norm(fa - fj, axis=1)[ok] / np.linalg.norm(fj, axis=1)[ok]
        print(
            f"RUN_6B {mode}: |F_aero - F_jeod| / |F_jeod| max {rel.max():.3e} over {ok.sum()} rows"
        )
        assert rel.max() <= 1e-4


def test_gravity_field_of_jeods_logs_is_ggm05c(runs, jeod):
    """RUN_3B (8x8): GGM05C reproduces JEOD's rows to ~1e-6 m; GEM-T1 (the field the paper and
    SIM_dyncomp's S_define intend) misses them by metres, both through its mu/radius and through
    its coefficients (GEM-T1 coefficients under GGM05C's mu and radius)."""
    j = jeod["RUN_3B"]
    ggm = compare_logs(runs[("RUN_3B", "reference-parity")], j)
    gem_log = run_federate("RUN_3B", "reference-parity", gravity_field="GEMT1")
    gem = compare_logs(gem_log, j)
    d_ggm = {r.id: r.value for r in ggm.results}
    d_gem = {r.id: r.value for r in gem.results}
    # coefficients only: GEM-T1 file with GGM05C's mu and reference radius in its header
    sc = load_scenario("RUN_3B")
    base = sc.to_engine_config("reference-parity")
    cfg = sc.to_engine_config("reference-parity", gravity_field="GEMT1")
    mu, rref = base["gravity"]["mu_earth_m3ps2"], base["gravity"]["r_ref_m"]
    cfg["gravity"]["mu_earth_m3ps2"], cfg["gravity"]["r_ref_m"] = mu, rref
    src = Path(cfg["gravity"]["field"]["path"])
    with tempfile.TemporaryDirectory() as tmp:
        lines = []
        for line in src.read_text().splitlines():
            key = (line.split() or [""])[0]
            if key == "earth_gravity_constant":
                line = f"earth_gravity_constant {mu!r}"
            elif key == "radius":
                line = f"radius {rref!r}"
            lines.append(line)
        p = Path(tmp) / "GEMT1_coeffs.gfc"
        p.write_text("\n".join(lines) + "\n")
        cfg["gravity"]["field"]["path"] = str(p)
        c = {k: np.asarray(v) for k, v in _core.run_scenario(json.dumps(cfg))["columns"].items()}
    r = np.column_stack([c[f"r_j2000_{a}_m"] for a in "xyz"])
    idx = np.searchsorted(c["t_s"], j.t)
    assert np.array_equal(c["t_s"][idx], j.t)
    d_coef = float(np.max(np.linalg.norm(r[idx] - j.vec("r_j2000", "m"), axis=1)))
    print(
        f"RUN_3B vs JEOD, J2000 / planet-fixed: GGM05C {d_ggm['pos_j2000']:.3e} / "
        f"{d_ggm['pos_ecef']:.3e} m; GEM-T1 {d_gem['pos_j2000']:.3e} / {d_gem['pos_ecef']:.3e} m; "
        f"GEM-T1 coefficients with GGM05C mu and radius {d_coef:.3e} m"
    )
    assert d_ggm["pos_j2000"] <= 1e-5
    assert d_gem["pos_j2000"] >= 1.0 and d_coef >= 1.0
    assert d_gem["pos_j2000"] >= 1e5 * d_ggm["pos_j2000"]


def test_point_mass_mu_of_jeods_logs(runs, jeod):
    """RUN_8A (point mass): GGM05C's mu (3.986004415e14) reproduces JEOD's positions to
    ~1e-9 m in parity mode; the position difference a GEM-T1 mu would make is metres."""
    log = runs[("RUN_8A", "reference-parity")]
    j = jeod["RUN_8A"]
    d = compare_logs(log, j)
    pos = {r.id: r.value for r in d.results}["pos_j2000"]
    mu = log.meta["constants"]["mu_earth_m3ps2"]
    sc = load_scenario("RUN_8A")
    cfg = sc.to_engine_config("reference")
    cfg["gravity"]["mu_earth_m3ps2"] = 3.98600436e14  # GEM-T1's mu (data/gravity/README.md)
    c = {k: np.asarray(v) for k, v in _core.run_scenario(json.dumps(cfg))["columns"].items()}
    r = np.column_stack([c[f"r_j2000_{a}_m"] for a in "xyz"])
    idx = np.searchsorted(c["t_s"], j.t)
    assert np.array_equal(c["t_s"][idx], j.t)
    d_gem = float(np.max(np.linalg.norm(r[idx] - j.vec("r_j2000", "m"), axis=1)))
    print(f"RUN_8A vs JEOD: mu {mu!r}: {pos:.3e} m; mu 3.98600436e14: {d_gem:.3e} m")
    assert mu == 3.986004415e14
    assert pos <= 1e-6 and d_gem >= 1.0


def test_rnp_update_interval_of_jeods_logs(runs, jeod):
    """RUN_3B in parity mode with P, N and EqEq refreshed every 1 s, 60 s (JEOD's LOW_RATE_ENV,
    the catalogue's setting) and 600 s: JEOD's rows single out 60 s."""
    j = jeod["RUN_3B"]
    sc = load_scenario("RUN_3B")
    d = {}
    for interval in (1.0, 60.0, 600.0):
        if interval == 60.0:
            log = runs[("RUN_3B", "reference-parity")]
            assert sc.to_engine_config("reference-parity")["earth"]["rnp_update_interval_s"] == 60.0
            r, t = log.vec("r_j2000", "m"), log.t
        else:
            cfg = sc.to_engine_config("reference-parity")
            cfg["earth"]["rnp_update_interval_s"] = interval
            out = _core.run_scenario(json.dumps(cfg))["columns"]
            r = np.column_stack([np.asarray(out[f"r_j2000_{a}_m"]) for a in "xyz"])
            t = np.asarray(out["t_s"])
        idx = np.searchsorted(t, j.t)
        assert np.array_equal(t[idx], j.t)
        d[interval] = float(np.max(np.linalg.norm(r[idx] - j.vec("r_j2000", "m"), axis=1)))
    print(
        "RUN_3B parity vs JEOD by RNP refresh interval: "
        + ", ".join(f"{k:g} s: {v:.3e} m" for k, v in d.items())
    )
    assert d[60.0] <= 1e-5
    assert d[60.0] * 3 <= d[1.0] and d[60.0] * 100 <= d[600.0]
