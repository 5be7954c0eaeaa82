"""JEOD importer on every file of python/dyncomp/data/jeod, checking the conversions against
the independent facts of COLUMNS.md / SCENARIOS.md (orthonormal matrices, R N P = Tpfix,
quaternion = matrix, equation of the equinoxes = Δψ cos ε, initial LVLH attitudes)."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

from dyncomp import DyncompInputError
from dyncomp.compare.rotations import lvlh_matrix, mat_to_euler, quat_to_mat
from dyncomp.importers import import_jeod_csv, merge_logs
from dyncomp.importers.cli import main_import
from dyncomp.logio import read_log

EXPECTED_FILES = {
    "RUN_10A_log_state_ASCII.csv": "state",
    "RUN_3B_log_state_ASCII.csv": "state",
    "RUN_5C_log_state_ASCII.csv": "state",
    "RUN_6B_log_Earth_RNP_ascii.csv": "earth_rnp",
    "RUN_6B_log_aero.csv": "aero",
    "RUN_6B_log_state_ASCII.csv": "state",
    "RUN_6C_log_state_ASCII.csv": "state",
    "RUN_7A_log_state_ASCII.csv": "state",
    "RUN_8A_log_state_ASCII.csv": "state",
    "RUN_9A_log_state_ASCII.csv": "state",
    "RUN_9C_log_state_ASCII.csv": "state",
}


def _jeod(data: Path) -> Path:
    d = data / "jeod"
    missing = [f for f in EXPECTED_FILES if not (d / f).is_file()]
    assert not missing, f"reference JEOD files missing in {d}: {missing}"
    return d


def _raw(path: Path) -> dict[str, np.ndarray]:
    with path.open() as fh:
        rows = list(csv.DictReader(fh))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def test_every_reference_file_imports(data: Path):
    d = _jeod(data)
    files = sorted(d.glob("*.csv"))
    assert {f.name for f in files} >= set(EXPECTED_FILES)
    for f in files:
        run = f.name.split("_log")[0]
        log = import_jeod_csv(f, run)
        raw = _raw(f)
        kind = log.meta["import"]["kind"]
        print(f"{f.name}: kind {kind}, {len(log)} rows, {len(log.columns)} columns")
        assert kind == EXPECTED_FILES.get(f.name, kind)
        assert len(log) == len(raw["t"])
        assert np.array_equal(log.t, raw["t"])
        assert log.meta["scenario"] == run and log.meta["federate"] == "jeod"
        assert log.meta["epoch_utc"] == "2007-11-20T00:00:00Z"
        assert log.meta["tai_minus_utc_s"] == 32 and log.meta["ut1_minus_utc_s"] == -0.469
        assert log.meta["import"]["conversions"], "conversions must be recorded"


def test_state_quaternion_matches_matrix_every_row(data: Path):
    d = _jeod(data)
    worst_all = 0.0
    for name, kind in EXPECTED_FILES.items():
        if kind != "state":
            continue
        log = import_jeod_csv(d / name, name.split("_log")[0])
        q = np.column_stack([log.columns[f"q_j2000_body_{c}"] for c in "sxyz"])
        T = log.mat("T_j2000_body")
        raw = _raw(d / name)
        # positions/velocities untouched
        assert np.array_equal(log.columns["r_j2000_x_m"], raw["r_x"])
        assert np.array_equal(log.columns["v_j2000_z_mps"], raw["v_z"])
        worst = float(np.abs(quat_to_mat(q) - T).max())
        orth = float(np.abs(T @ np.swapaxes(T, 1, 2) - np.eye(3)).max())
        unit = float(np.abs(np.linalg.norm(q, axis=1) - 1).max())
        print(f"{name}: |T(q) - T| max {worst:.2e}, |T T^T - I| {orth:.2e}, ||q|-1| {unit:.2e}")
        # q vs T: the brief's 1e-15; T's own orthonormality as logged (17 digits) to 2e-15
        assert worst <= 1e-15 and orth <= 2e-15 and unit <= 1e-15
        worst_all = max(worst_all, worst)
        # rows kept as JEOD wrote them up to the recorded sign flips
        flipped = set(log.meta["import"]["quaternion_rows_flipped"])
        for i in range(len(log)):
            sgn = -1.0 if (i + 1) in flipped else 1.0
            assert log.columns["q_j2000_body_s"][i] == sgn * raw["q_s"][i]
    print(f"all state files: quaternion vs matrix {worst_all:.2e}")


def test_initial_attitudes_match_scenarios(data: Path):
    """SCENARIOS.md 10.4: YPR [0, -11.6, 0] deg w.r.t. LVLH by default, RPY [0, 85, 1] deg
    for RUN_10A, YPR [0, 0, 0] for RUN_6C."""
    d = _jeod(data)
    cases = {
        "RUN_3B": ("yaw_pitch_roll", [0.0, -11.6, 0.0]),
        "RUN_5C": ("yaw_pitch_roll", [0.0, -11.6, 0.0]),
        "RUN_8A": ("yaw_pitch_roll", [0.0, -11.6, 0.0]),
        "RUN_6C": ("yaw_pitch_roll", [0.0, 0.0, 0.0]),
        "RUN_10A": ("roll_pitch_yaw", [0.0, 85.0, 1.0]),
    }
    for run, (seq, want) in cases.items():
        log = import_jeod_csv(d / f"{run}_log_state_ASCII.csv", run)
        r, v = log.vec("r_j2000", "m")[:1], log.vec("v_j2000", "mps")[:1]
        T_lvlh_body = log.mat("T_j2000_body")[:1] @ np.swapaxes(lvlh_matrix(r, v), 1, 2)
        got = np.degrees(mat_to_euler(T_lvlh_body, seq)[0])
        err = float(np.abs(got - want).max())
        print(f"{run}: {seq} {got} deg, error {err:.1e} deg")
        assert err < 1e-12


def test_rnp_conversions(data: Path):
    d = _jeod(data)
    f = d / "RUN_6B_log_Earth_RNP_ascii.csv"
    log = import_jeod_csv(f, "RUN_6B")
    raw = _raw(f)
    P, N, R, T = (log.mat(m) for m in ("P", "N", "R", "T_j2000_to_ecef"))
    orth = max(float(np.abs(M @ np.swapaxes(M, 1, 2) - np.eye(3)).max()) for M in (P, N, R))
    rnp = float(np.abs(R @ N @ P - T).max())
    # the conventional R = R3(GAST): R[0,1] = +sin(GAST)
    gast = log.columns["gast_rad"]
    r3 = float(
        max(np.abs(R[:, 0, 1] - np.sin(gast)).max(), np.abs(R[:, 0, 0] - np.cos(gast)).max())
    )
    # equation of the equinoxes: Δψ cos ε (ε_A of the IAU-1980 model, IAU 1976 formula)
    t_tt_cent = (2454424.500742870 - 2451545.0 + log.t / 86400.0) / 36525.0
    eps_a = np.radians(
        (84381.448 - 46.8150 * t_tt_cent - 0.00059 * t_tt_cent**2 + 0.001813 * t_tt_cent**3)
        / 3600.0
    )
    # JEOD uses the true obliquity ε_A + Δε (with ε_A alone the difference is 4.8e-10 rad)
    eqeq = log.columns["dpsi_rad"] * np.cos(eps_a + log.columns["deps_rad"])
    eq_err = float(np.abs(log.columns["eqeq_rad"] - eqeq).max())
    print(
        f"RNP: orthonormal {orth:.2e}, |R N P - Tpfix| {rnp:.2e}, R = R3(GAST) {r3:.2e}, "
        f"eqeq vs dpsi cos eps {eq_err:.2e} rad"
    )
    assert orth <= 1e-15
    assert rnp <= 1e-15
    assert r3 <= 1e-15
    assert eq_err < 1e-12  # a wrong unit (arcsec, degrees...) would be off by > 1e-5 rad
    # transposes really happened: P_01 is JEOD's P10
    assert np.array_equal(log.columns["P_01"], raw["P10"])
    assert np.array_equal(log.columns["T_j2000_to_ecef_01"], raw["Tpfix01"])


def test_aero_and_merge(data: Path):
    d = _jeod(data)
    st = import_jeod_csv(d / "RUN_6B_log_state_ASCII.csv", "RUN_6B")
    rnp = import_jeod_csv(d / "RUN_6B_log_Earth_RNP_ascii.csv", "RUN_6B", kind="earth_rnp")
    aero = import_jeod_csv(d / "RUN_6B_log_aero.csv", "RUN_6B")
    # |F_aero| / m = |non-grav accel| for the 1-kg sphere (COLUMNS.md)
    m = merge_logs(merge_logs(st, rnp), aero)
    f = np.linalg.norm(m.vec("f_aero_struct", "N"), axis=1)
    ng = np.linalg.norm(m.vec("a_nongrav_j2000", "mps2"), axis=1)
    rel = float(np.abs(f - ng).max() / ng.max())
    print(f"merged RUN_6B: {len(m)} rows, {len(m.columns)} columns; |F|/1kg vs |ng| rel {rel:.1e}")
    assert rel < 1e-12
    assert "rho_kgpm3" in m.columns and "P_00" in m.columns and "q_j2000_body_s" in m.columns
    assert set(m.t) == set(st.t) & set(rnp.t) & set(aero.t)
    with pytest.raises(DyncompInputError, match="different scenarios"):
        merge_logs(st, import_jeod_csv(d / "RUN_6B_log_aero.csv", "RUN_7A"))
    with pytest.raises(DyncompInputError, match="header is that of a 'state' log"):
        import_jeod_csv(d / "RUN_6B_log_state_ASCII.csv", "RUN_6B", kind="aero")


def test_import_cli(data: Path, tmp_path: Path, capsys):
    d = _jeod(data)
    out = tmp_path / "jeod_6b.parquet"
    files = [str(d / "RUN_6B_log_state_ASCII.csv"), str(d / "RUN_6B_log_Earth_RNP_ascii.csv")]
    assert main_import(["jeod-csv", *files, "--scenario", "RUN_6B", "--out", str(out)]) == 0
    log = read_log(out)
    assert log.meta["scenario"] == "RUN_6B" and "P_00" in log.columns
    bad = tmp_path / "bad.csv"
    bad.write_text("t,r_x\n0,1\n")
    assert main_import(["jeod-csv", str(bad), "--scenario", "RUN_6B", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "bad.csv" in err and "header" in err
    bad.write_text((d / "RUN_8A_log_state_ASCII.csv").read_text().replace("0.2368", "x.2368", 1))
    assert main_import(["jeod-csv", str(bad), "--scenario", "RUN_8A", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    print(err.strip())
    assert "bad.csv" in err and "row 1" in err and "'q_s'" in err
    assert main_import(["jeod-csv", str(bad)]) == 2  # usage: --scenario and --out missing


def test_t0_derivative_zeros_are_flagged(data: Path, tmp_path: Path):
    """COLUMNS.md: JEOD may log derivatives at t = 0 before computing them (zeros)."""
    d = _jeod(data)
    src = d / "RUN_7A_log_state_ASCII.csv"
    clean = import_jeod_csv(src, "RUN_7A")
    assert clean.meta["import"]["unset_at_t0"]["columns"] == []
    lines = src.read_text().splitlines()
    head = lines[0].split(",")
    row0 = lines[1].split(",")
    for name in ("a_x", "a_y", "a_z"):
        row0[head.index(name)] = "0"
    p = tmp_path / "RUN_7A_log_state_ASCII.csv"
    p.write_text("\n".join([lines[0], ",".join(row0), *lines[2:]]) + "\n")
    log = import_jeod_csv(p, "RUN_7A")
    flagged = log.meta["import"]["unset_at_t0"]["columns"]
    print(f"flagged at t = 0: {flagged}")
    assert flagged == ["a_j2000_x_mps2", "a_j2000_y_mps2", "a_j2000_z_mps2"]
    assert log.columns["a_j2000_x_mps2"][0] == 0.0  # row kept
    assert any("unset_at_t0" in c for c in log.meta["import"]["conversions"])
