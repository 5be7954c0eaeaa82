"""Comparison engine: verdicts, alignment accuracy, metrics, criteria data, CLI exit codes.

Synthetic federates are exact Keplerian orbits (f and g functions with Kepler's equation in
ΔE solved by Newton to machine precision, written here independently of the engine).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from dyncomp import DyncompInputError
from dyncomp.compare import FAIL, INFO, NOT_COMPARABLE, PASS, compare_logs
from dyncomp.compare.cli import main_compare
from dyncomp.compare.criteria import load_criteria_sets
from dyncomp.compare.metrics import META_METRICS, METRICS
from dyncomp.compare.rotations import euler_to_mat, lvlh_matrix, mat_to_quat, passive_rot
from dyncomp.importers import import_jeod_csv
from dyncomp.logio import FederateLog, write_log

MU = 3.986004415e14
R0 = np.array([-4315967.74, 960356.20, 5167269.53])  # SCENARIOS.md 10.1 "elliptical"
V0 = np.array([129.091037, -7491.513855, 1452.515654])
OMEGA = 7.292115146706388e-5


def kepler(t: np.ndarray):
    """Exact two-body r, v, a at times t (f and g functions, Kepler's equation in ΔE)."""
    r0n = np.linalg.norm(R0)
    a = 1.0 / (2.0 / r0n - V0 @ V0 / MU)
    n = np.sqrt(MU / a**3)
    s0 = R0 @ V0 / np.sqrt(MU * a)
    rs, vs = [], []
    for dt in np.atleast_1d(t):
        M = n * dt
        E = M
        for _ in range(50):
            f = E - (1 - r0n / a) * np.sin(E) + s0 * (1 - np.cos(E)) - M
            fp = 1 - (1 - r0n / a) * np.cos(E) + s0 * np.sin(E)
            dE = f / fp
            E -= dE
            if abs(dE) < 1e-15:
                break
        F = 1 - a / r0n * (1 - np.cos(E))
        G = dt - (E - np.sin(E)) / n
        r = F * R0 + G * V0
        rn = np.linalg.norm(r)
        Fd = -np.sqrt(MU * a) / (rn * r0n) * np.sin(E)
        Gd = 1 - a / rn * (1 - np.cos(E))
        rs.append(r)
        vs.append(Fd * R0 + Gd * V0)
    r, v = np.array(rs), np.array(vs)
    acc = -MU * r / np.linalg.norm(r, axis=1)[:, None] ** 3
    return r, v, acc, a


def _meta(scenario="RUN_2"):
    c = {"mu_earth_m3ps2": MU, "r_eq_earth_m": 6378137.0, "omega_earth_radps": OMEGA}
    return {
        "schema_version": 1,
        "federate": "kepler-test",
        "federate_version": "1",
        "scenario": scenario,
        "epoch_utc": "2007-11-20T00:00:00Z",
        "tai_minus_utc_s": 32.0,
        "ut1_minus_utc_s": -0.469,
        "models": {"gravity": "two-body"},
        "euler_sequences": {"lvlh": "pitch_yaw_roll", "j2000": "roll_pitch_yaw"},
        "constants": dict(c),
        "constants_end": dict(c),
    }


def kepler_log(t, scenario="RUN_2", accel=True, attitude=True, rnp=True) -> FederateLog:
    r, v, acc, a = kepler(t)
    cols = {"t_s": np.asarray(t, dtype=float)}
    for j, ax in enumerate("xyz"):
        cols[f"r_j2000_{ax}_m"] = r[:, j]
        cols[f"v_j2000_{ax}_mps"] = v[:, j]
        if accel:
            cols[f"a_j2000_{ax}_mps2"] = acc[:, j]
    cols["sma_m"] = np.full(len(cols["t_s"]), a)
    if rnp:
        n = len(cols["t_s"])
        P = np.repeat(passive_rot(0, 1.0e-3) @ passive_rot(2, 7.7e-4), n, axis=0)
        N = np.repeat(passive_rot(2, 3.1e-5), n, axis=0)
        R = passive_rot(2, 1.0233 + OMEGA * cols["t_s"])
        T = R @ N @ P
        for name, M in (("P", P), ("N", N), ("R", R), ("T_j2000_to_ecef", T)):
            for i in range(3):
                for k in range(3):
                    cols[f"{name}_{i}{k}"] = M[:, i, k]
        re = np.einsum("nij,nj->ni", T, r)
        for j, ax in enumerate("xyz"):
            cols[f"r_ecef_{ax}_m"] = re[:, j]
    if attitude:
        # body = LVLH pitched by -11.6 deg: its inertial rate follows the (non-uniform) orbit
        Tb = euler_to_mat(np.radians([[0.0, -11.6, 0.0]]), "yaw_pitch_roll") @ lvlh_matrix(r, v)
        q = mat_to_quat(Tb)
        for k, c in enumerate("sxyz"):
            cols[f"q_j2000_body_{c}"] = q[:, k]
    return FederateLog(columns=cols, meta=_meta(scenario))


GRID = np.arange(0.0, 28800.0 + 1, 60.0)


def test_criteria_data_covers_every_test_case():
    sets = load_criteria_sets()
    assert set(sets) == {f"TC{i}" for i in range(1, 11)} | {"FULL"}
    tol = {(k, c.id): (c.tolerance, c.unit) for k, s in sets.items() for c in s.criteria}
    # CRITERIA.md, row by row
    assert tol[("TC2", "pos_j2000")] == (1e-3, "m")
    assert tol[("TC2", "rnp_elements")] == (1e-9, "1")
    assert tol[("TC2", "pos_ecef")] == (1e-2, "m")
    assert tol[("TC2", "sma")] == (1e-3, "m")
    assert tol[("TC3", "pos_j2000")] == (0.1, "m") and tol[("TC3", "pos_ecef")] == (0.1, "m")
    assert tol[("TC4", "pos_j2000")] == (1e-3, "m")
    assert tol[("TC5", "density")] == (1e-13, "kg/m^3")
    assert tol[("TC6", "pos_j2000")] == (0.1, "m")
    assert tol[("TC7", "pos_j2000")] == (10.0, "m")
    assert tol[("TC8", "attitude_j2000_rpy")] == (0.1, "deg")
    assert tol[("TC9", "attitude_j2000_rpy")] == (0.1, "deg")
    assert tol[("TC10", "attitude_j2000_pyr")] == (0.1, "deg")
    assert tol[("FULL", "pos_j2000")] == (10.0, "m")
    assert tol[("FULL", "attitude_j2000_pyr")] == (1.0, "deg")
    assert tol[("TC1", "constants")] == (1e-15, "relative")
    for k, s in sets.items():
        for c in s.criteria:
            assert c.kind in ("pass", "info")
            assert c.quantity in METRICS or c.quantity in META_METRICS, (k, c.quantity)
    scen = [s for cs in sets.values() for s in cs.scenarios]
    assert len(scen) == len(set(scen)), "a scenario in two criteria sets"
    assert {"RUN_2", "RUN_6C", "RUN_10D", "FULL"} <= set(scen)


def test_identical_logs_pass_and_2mm_offset_fails(tmp_path: Path, capsys):
    a = kepler_log(GRID)
    pa_ = tmp_path / "a.parquet"
    write_log(a, pa_)
    assert main_compare([str(pa_), str(pa_)]) == 0
    out = capsys.readouterr().out
    assert "PASS: RUN_2 [TC2] 4/4" in out
    b = kepler_log(GRID)
    b.columns["r_j2000_x_m"] = b.columns["r_j2000_x_m"] + 2e-3
    pb = tmp_path / "b.csv"
    write_log(b, pb)
    js = tmp_path / "r.json"
    assert main_compare([str(pa_), str(pb), "--json", str(js)]) == 1
    out = capsys.readouterr().out
    print(out)
    doc = json.loads(js.read_text())
    crit = {c["id"]: c for c in doc["scenarios"]["RUN_2"][0]["criteria"]}
    err = abs(crit["pos_j2000"]["value"] - 2e-3)
    print(f"2 mm offset measured as {crit['pos_j2000']['value']!r} m (error {err:.1e} m)")
    assert crit["pos_j2000"]["status"] == FAIL and err < 1e-9
    assert crit["pos_j2000"]["margin"] == pytest.approx(0.5, rel=1e-6)
    assert crit["sma"]["status"] == PASS and crit["rnp_elements"]["status"] == PASS
    assert "FAIL: RUN_2 [TC2] 3/4" in out and "FAILED: pos_j2000" in out
    # 0.9 mm is inside the 1e-3 m tolerance
    b.columns["r_j2000_x_m"] = a.columns["r_j2000_x_m"] + 0.9e-3
    assert compare_logs(a, b).exit_code() == 0


def test_not_comparable_makes_result_incomplete(capsys, tmp_path: Path):
    a = kepler_log(GRID)
    b = kepler_log(GRID, rnp=False)
    res = compare_logs(a, b)
    st = {r.id: r for r in res.results}
    assert st["rnp_elements"].status == NOT_COMPARABLE
    assert "missing in B" in st["rnp_elements"].reason or "both" in st["rnp_elements"].reason
    assert st["pos_ecef"].status == NOT_COMPARABLE and "missing in B" in st["pos_ecef"].reason
    assert st["pos_j2000"].status == PASS
    assert res.status == "INCOMPLETE" and not res.passed and res.exit_code() == 1
    assert "INCOMPLETE" in res.summary_line()
    # informational items never change the verdict
    assert st["vel_j2000"].status == INFO


def test_auto_needs_same_scenario(tmp_path: Path, capsys):
    a, b = kepler_log(GRID[:5]), kepler_log(GRID[:5], scenario="RUN_3B")
    with pytest.raises(DyncompInputError, match="different scenarios"):
        compare_logs(a, b)
    pa_, pb = tmp_path / "a.parquet", tmp_path / "b.parquet"
    write_log(a, pa_)
    write_log(b, pb)
    assert main_compare([str(pa_), str(pb)]) == 2
    assert "RUN_3B" in capsys.readouterr().err
    # five rows (0-240 s) do not cover the 28,800-s run: not comparable, never a pass
    res = compare_logs(a, b, "TC3")
    by = {r.id: r for r in res.results}
    print(f"5-row logs under TC3: {res.status}; pos_j2000: {by['pos_j2000'].reason}")
    assert res.criteria_set == "TC3" and res.status == "INCOMPLETE" and not res.passed
    assert by["pos_j2000"].status == NOT_COMPARABLE
    assert by["pos_j2000"].reason == "common rows cover 0-240 s of 0-28800 s"
    assert any("different scenarios" in n for n in res.notes)
    full = compare_logs(kepler_log(GRID), kepler_log(GRID, scenario="RUN_3B"), "TC3")
    assert full.passed, full.summary_line()
    with pytest.raises(DyncompInputError, match="unknown criteria set"):
        compare_logs(a, a, "TC99")
    assert main_compare([str(pa_), str(pa_), "--criteria", "TC99"]) == 2
    assert main_compare([str(pa_)]) == 2  # usage


def _interp_case(offset: float, accel: bool):
    a = kepler_log(GRID, accel=accel)
    tb = GRID[:-1] + offset
    b = kepler_log(tb, accel=accel)
    res = compare_logs(b, a, "TC2")  # B (= a, 60 s grid) interpolated onto A's offset times
    assert res.alignment["method"] == "interpolated"
    assert res.alignment["n_common"] == len(tb)
    assert any("ALIGNMENT" in n for n in res.notes)
    return {r.id: r for r in res.results}


@pytest.mark.parametrize("offset", [10.0, 30.0])
def test_hermite_alignment_accuracy(offset: float):
    """Interpolation error of the engine on an exact Kepler orbit sampled every 60 s."""
    with_a = _interp_case(offset, accel=True)
    no_a = _interp_case(offset, accel=False)
    e_pa, e_va = with_a["pos_j2000"].value, with_a["vel_j2000"].value
    e_p, e_v = no_a["pos_j2000"].value, no_a["vel_j2000"].value
    print(
        f"offset {offset:g} s: position error {e_pa:.2e} m (r, v, a), {e_p:.2e} m (r, v); "
        f"velocity error {e_va:.2e} m/s (v, a), {e_v:.2e} m/s (r, v); "
        f"RNP {with_a['rnp_elements'].value:.1e}; ECEF {with_a['pos_ecef'].value:.2e} m"
    )
    # "far below 1e-3 m" (the TC2 position tolerance); ~1e-14 relative is the rounding floor
    # of the high-order Hermite polynomials on 7e6 m coordinates
    assert e_pa < 1e-6 and e_p < 1e-6
    assert e_va < 1e-8 and e_v < 1e-7
    assert with_a["rnp_elements"].value < 1e-11
    assert with_a["pos_j2000"].status == PASS and with_a["sma"].status == PASS


@pytest.mark.parametrize("offset", [10.0, 30.0])
def test_slerp_alignment_accuracy(offset: float):
    a = kepler_log(GRID, rnp=False)
    b = kepler_log(GRID[:-1] + offset, rnp=False)
    res = compare_logs(b, a, "TC8")
    by = {r.id: r for r in res.results}
    ang = by["rotation_angle"].value
    eul = by["attitude_j2000_rpy"].value
    print(f"offset {offset:g} s: SLERP rotation-angle error {ang:.2e} deg, per axis {eul:.2e} deg")
    # the body follows LVLH on an e = 0.0078 orbit: the rate varies by ~1.6 % per orbit and
    # SLERP assumes it constant over a step: error ~ h² dω/dt / 8 ≈ 5e-4 deg for h = 60 s,
    # 200 times below the 0.1 deg criterion
    assert ang < 1e-3 and eul < 1e-3
    assert by["attitude_j2000_rpy"].status == PASS


def _rotated(log: FederateLog, axis: int, deg: float) -> FederateLog:
    q = np.column_stack([log.columns[f"q_j2000_body_{c}"] for c in "sxyz"])
    from dyncomp.compare.rotations import quat_to_mat

    T = passive_rot(axis, np.radians(deg)) @ quat_to_mat(q)
    q2 = mat_to_quat(T)
    cols = dict(log.columns)
    for k, c in enumerate("sxyz"):
        cols[f"q_j2000_body_{c}"] = q2[:, k]
    if "T_j2000_body_00" in cols:
        for i in range(3):
            for j in range(3):
                cols[f"T_j2000_body_{i}{j}"] = T[:, i, j]
    return FederateLog(columns=cols, meta=dict(log.meta))


def test_attitude_per_axis_and_rotation_angle():
    a = kepler_log(GRID, scenario="RUN_8A", rnp=False)
    b = _rotated(a, 0, 0.15)  # 0.15 deg about body x
    res = compare_logs(a, b)
    by = {r.id: r for r in res.results}
    att, rot = by["attitude_j2000_rpy"], by["rotation_angle"]
    print(
        f"0.15 deg about body x: per-axis max {att.value:.6f} deg (worst "
        f"{att.details['worst_axis']}), rotation angle {rot.value:.6f} deg"
    )
    assert att.status == FAIL and res.exit_code() == 1
    assert rot.value == pytest.approx(0.15, abs=1e-9)
    assert att.value >= 0.1
    c = _rotated(a, 1, 0.05)
    res = compare_logs(a, c)
    by = {r.id: r for r in res.results}
    print(f"0.05 deg about body y: per-axis {by['attitude_j2000_rpy'].value:.6f} deg")
    assert res.passed and by["rotation_angle"].value == pytest.approx(0.05, abs=1e-9)
    # wrap-around: yaw +179.99 vs -179.99 deg is 0.02 deg apart, not 359.98
    d = FederateLog(columns=dict(a.columns), meta=dict(a.meta))
    e = FederateLog(columns=dict(a.columns), meta=dict(a.meta))
    for log, yaw in ((d, 179.99), (e, -179.99)):
        q = mat_to_quat(euler_to_mat(np.radians([[0.0, 10.0, yaw]]), "roll_pitch_yaw"))
        for k, ch in enumerate("sxyz"):
            log.columns[f"q_j2000_body_{ch}"] = np.full(len(GRID), q[0, k])
    by = {r.id: r for r in compare_logs(d, e).results}
    print(f"yaw 179.99 vs -179.99 deg: per-axis {by['attitude_j2000_rpy'].value:.6f} deg")
    assert by["attitude_j2000_rpy"].value == pytest.approx(0.02, abs=1e-9)


def test_tc10_uses_pyr_and_lvlh(data: Path):
    d = data / "jeod"
    a = import_jeod_csv(d / "RUN_10A_log_state_ASCII.csv", "RUN_10A")
    b = _rotated(a, 2, 0.2)
    res = compare_logs(a, b)
    by = {r.id: r for r in res.results}
    assert res.criteria_set == "TC10"
    assert by["attitude_j2000_pyr"].details["sequence"] == "pitch_yaw_roll"
    lv = by["attitude_lvlh_pyr"]
    print(
        f"RUN_10A +0.2 deg about body z: J2000 PYR {by['attitude_j2000_pyr'].value:.4f} deg, "
        f"LVLH PYR {lv.value:.4f} deg, angle {by['rotation_angle'].value:.6f} deg"
    )
    assert by["rotation_angle"].value == pytest.approx(0.2, abs=1e-9)
    assert by["attitude_j2000_pyr"].status == FAIL


def test_jeod_runs_9a_9c_rotation_equal(data: Path):
    """CRITERIA.md: 9C must equal 9A in rotation (the translation differs)."""
    d = data / "jeod"
    a = import_jeod_csv(d / "RUN_9A_log_state_ASCII.csv", "RUN_9A")
    c = import_jeod_csv(d / "RUN_9C_log_state_ASCII.csv", "RUN_9C")
    res = compare_logs(a, c, "TC9")
    by = {r.id: r for r in res.results}
    print(
        f"JEOD 9A vs 9C: attitude per axis {by['attitude_j2000_rpy'].value:.2e} deg, "
        f"position {by['pos_j2000'].value:.3f} m (info)"
    )
    assert res.passed and by["attitude_j2000_rpy"].value < 1e-9
    assert by["pos_j2000"].value > 1.0  # the 10 N push moved 9C


def test_constants_tc1():
    t = np.array([0.0, 1.0])
    a, b = kepler_log(t, "RUN_1"), kepler_log(t, "RUN_1")
    res = compare_logs(a, b)
    assert res.criteria_set == "TC1" and res.passed
    b.meta["constants"]["mu_earth_m3ps2"] = MU * (1 + 1e-14)
    b.meta["constants_end"]["mu_earth_m3ps2"] = MU * (1 + 1e-14)
    by = {r.id: r for r in compare_logs(a, b).results}
    print(f"mu differs by 1e-14: relative {by['constants'].value:.2e}")
    assert by["constants"].status == FAIL and by["constants"].details["worst"] == "mu_earth_m3ps2"
    assert by["constants_unchanged"].status == PASS
    b = kepler_log(t, "RUN_1")
    b.meta["constants_end"]["r_eq_earth_m"] = 6378137.0 + 1e-3
    by = {r.id: r for r in compare_logs(a, b).results}
    assert by["constants_unchanged"].status == FAIL
    assert by["constants_unchanged"].details["worst"] == "B.r_eq_earth_m"
    del b.meta["constants_end"]
    res = compare_logs(a, b)
    by = {r.id: r for r in res.results}
    assert by["constants_unchanged"].status == NOT_COMPARABLE and res.status == "INCOMPLETE"


def test_no_overlap_is_not_comparable():
    a = kepler_log(GRID[:10])
    b = kepler_log(GRID[20:30] + 7.0)
    res = compare_logs(a, b)
    assert all(r.status == NOT_COMPARABLE for r in res.results if r.criterion.kind == "pass")
    assert res.exit_code() == 1
    assert "no common times" in res.results[0].reason


def test_unset_t0_cells_are_excluded():
    a = kepler_log(GRID, "RUN_7A", rnp=False)
    b = kepler_log(GRID, "RUN_7A", rnp=False)
    # JEOD-style: acceleration logged as zeros at t = 0, flagged by the importer
    for ax in "xyz":
        b.columns[f"a_j2000_{ax}_mps2"] = b.columns[f"a_j2000_{ax}_mps2"].copy()
        b.columns[f"a_j2000_{ax}_mps2"][0] = 0.0
    b.meta["import"] = {"unset_at_t0": {"time_s": 0.0, "columns": ["a_j2000_x_mps2"]}}
    from dyncomp.compare.engine import _blank_unset

    cols = dict(b.columns)
    assert _blank_unset(cols, b) == 1 and np.isnan(cols["a_j2000_x_mps2"][0])
    assert compare_logs(a, b).passed


def test_attitude_from_logged_euler_and_consistency_note():
    a = kepler_log(GRID, scenario="RUN_8A", rnp=False)
    q = np.column_stack([a.columns.pop(f"q_j2000_body_{c}") for c in "sxyz"])
    from dyncomp.compare.rotations import mat_to_euler, quat_to_mat

    eul = mat_to_euler(quat_to_mat(q), "roll_pitch_yaw")
    for k in range(3):
        a.columns[f"euler_j2000_{k + 1}_rad"] = eul[:, k]
    b = kepler_log(GRID, scenario="RUN_8A", rnp=False)
    res = compare_logs(a, b)
    by = {r.id: r for r in res.results}
    print(f"Euler-only log vs quaternion log: {by['attitude_j2000_rpy'].value:.2e} deg")
    assert res.passed and by["attitude_j2000_rpy"].value < 1e-12
    # a log whose quaternion and matrix disagree gets a note
    c = kepler_log(GRID, scenario="RUN_8A", rnp=False)
    T = quat_to_mat(q)
    for i in range(3):
        for j in range(3):
            c.columns[f"T_j2000_body_{i}{j}"] = T[:, i, j]
    c.columns["q_j2000_body_s"] = c.columns["q_j2000_body_s"] * 0.999
    res = compare_logs(b, c)
    assert any("disagree" in n and n.startswith("B") for n in res.notes), res.notes


def test_result_json_is_strict():
    """to_dict() must be strict JSON (no NaN token), also with rows lacking data: a row
    without data is the string "nan" (as every non-finite number in dyncomp's JSON)."""
    a = kepler_log(GRID[:10], "RUN_7A", rnp=False)
    b = kepler_log(GRID[:10], "RUN_7A", rnp=False)
    b.meta["import"] = {"unset_at_t0": {"time_s": 0.0, "columns": list(b.columns)[1:4]}}
    res = compare_logs(a, b)
    text = json.dumps(res.to_dict(), allow_nan=False)
    by = {r.id: r for r in res.results}
    assert by["pos_j2000"].details["rows_without_data"] == 1
    assert '"series": ["nan"' in text
