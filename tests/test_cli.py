"""The command line as a user meets it: exit codes, messages, files written."""

from __future__ import annotations

import json

import pytest

from dyncomp.cli import main
from dyncomp.logio import read_log, write_log


def test_list_shows_every_run(capsys):
    assert main(["list"]) == 0
    out = capsys.readouterr().out
    for sid in ("RUN_1", "RUN_2", "RUN_3A", "RUN_6C_VAL", "RUN_10D", "PAPER_10A", "FULL"):
        assert sid in out


def test_unknown_scenario_is_exit_2_naming_known_ones(capsys):
    assert main(["show", "RUN_99"]) == 2
    err = capsys.readouterr().err
    assert "RUN_99" in err and "RUN_2" in err


def test_bad_usage_is_exit_2():
    assert main(["run"]) == 2
    assert main(["frobnicate"]) == 2


def test_show_prints_resolved_settings(capsys):
    assert main(["show", "RUN_2", "--engine-config", "reference-parity"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["engine_config"]["integrator"]["method"] == "rk4_parity"
    assert doc["engine_config"]["integrator"]["step_s"] == 0.03125


def test_run_compare_detects_2mm_and_passes_identical(tmp_path, capsys):
    assert main(["run", "RUN_2", "--federate", "reference", "--out", str(tmp_path)]) == 0
    assert main(["run", "RUN_2", "--federate", "analytic", "--out", str(tmp_path)]) == 0
    ref = tmp_path / "RUN_2.reference.parquet"
    ana = tmp_path / "RUN_2.analytic.parquet"
    assert main(["compare", str(ref), str(ana)]) == 0
    assert main(["compare", str(ref), str(ref)]) == 0
    log = read_log(ref)
    log.columns["r_j2000_x_m"] = log.columns["r_j2000_x_m"] + 2e-3
    shifted = tmp_path / "shifted.parquet"
    write_log(log, shifted)
    capsys.readouterr()
    assert main(["compare", str(ana), str(shifted), "--json", str(tmp_path / "c.json")]) == 1
    res = json.loads((tmp_path / "c.json").read_text())
    assert res["passed"] is False
    doc = res["scenarios"]["RUN_2"][0]
    pos = next(c for c in doc["criteria"] if c["quantity"] == "pos_j2000" and c["kind"] == "pass")
    print(f"2 mm offset: measured {pos['value']:.6e} m, tolerance {pos['tolerance']} m")
    assert pos["status"] == "FAIL"
    assert abs(pos["value"] - 2e-3) < 1e-6


def test_model_missing_scenario_is_refused_with_its_name(tmp_path, monkeypatch, capsys):
    """A build without the drag model: `dyncomp run` of a drag scenario is refused (exit 2,
    naming the model), `dyncomp list` marks it "models missing" and still lists a drag-free
    scenario as runnable."""
    from dyncomp import _core

    built = list(_core.available_models())
    assert "drag" in built
    monkeypatch.setattr(_core, "available_models", lambda: [m for m in built if m != "drag"])
    capsys.readouterr()
    assert main(["run", "RUN_6B", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    print(f"run RUN_6B without drag: {err.strip()[:200]}")
    assert "RUN_6B" in err and "drag" in err
    assert not list(tmp_path.iterdir())
    assert main(["list"]) == 0
    rows = {ln.split()[0]: ln for ln in capsys.readouterr().out.splitlines()[1:] if ln.strip()}
    print(rows["RUN_6B"], rows["RUN_2"], sep="\n")
    assert "models missing" in rows["RUN_6B"] and "models missing" in rows["RUN_6A"]
    assert "runnable" in rows["RUN_2"] and "models missing" not in rows["RUN_2"]


@pytest.mark.slow
def test_suite_runs_tc1_tc2_and_writes_reports(tmp_path, capsys):
    code = main(["suite", "--out", str(tmp_path), "--scenarios", "RUN_1", "RUN_2"])
    out = capsys.readouterr().out
    print(out[-2000:])
    assert code == 0
    for name in ("report.html", "summary.json", "junit.xml"):
        assert (tmp_path / name).stat().st_size > 0


@pytest.mark.slow
def test_suite_names_the_missing_data_file_and_runs_the_rest(tmp_path, monkeypatch, capsys):
    """Without the gravity field a scenario is not run, the reason names the file and where to
    put it, the other scenarios still run and pass, and the suite says it is incomplete."""
    empty = tmp_path / "no-fields"
    empty.mkdir()
    from dyncomp.catalogue import datapath

    # an installation without its shipped fields (and none on DYNCOMP_DATA)
    monkeypatch.setattr(datapath, "BUILTIN_FIELDS_DIR", empty)
    monkeypatch.setenv("DYNCOMP_DATA", str(empty))
    code = main(
        ["suite", "--no-jeod", "--out", str(tmp_path / "out"), "--scenarios", "RUN_2", "RUN_3A"]
    )
    out = capsys.readouterr().out
    print(out[-800:])
    assert code == 1
    assert "NOT RUN: RUN_3A" in out and "GGM05C" in out and "DYNCOMP_DATA" in out
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert [r["scenario"] for r in summary["not_run"]] == ["RUN_3A"]
    assert all(o["status"] == "PASS" for o in summary["overview"])


@pytest.mark.slow
def test_suite_against_jeod_rows(tmp_path, data, capsys):
    """With --jeod-dir the reference federates are compared with JEOD's state rows (all rows)
    and with JEOD's state + Earth-RNP rows (the common rows): there RUN_3B's planet-fixed
    position, derived from JEOD's own T_j2000_to_ecef and r_j2000, passes the paper's 0.1 m.
    In the state-only comparison it is NOT_COMPARABLE (no T_j2000_to_ecef), never passed, and
    only a FAIL fails the suite."""
    code = main(
        [
            "suite",
            "--out",
            str(tmp_path),
            "--scenarios",
            "RUN_3B",
            "RUN_9A",
            "--jeod-dir",
            str(data / "jeod"),
        ]
    )
    out = capsys.readouterr().out
    print(out[-1500:])
    assert code == 0
    summary = json.loads((tmp_path / "summary.json").read_text())
    jeod = [c for rs in summary["scenarios"].values() for c in rs if c["b"].startswith("jeod")]
    merged = [c for c in jeod if c["b"].startswith("jeod state+RNP")]
    state = [c for c in jeod if c not in merged]
    assert len(state) == 4 and len(merged) == 4
    assert all("+aero" not in c["b"] for c in merged)
    for c in jeod:
        for x in c["criteria"]:
            if x["kind"] != "pass":
                continue
            value = "-" if x["value"] is None else f"{x['value']:.3e}"
            print(f"{c['scenario']} {c['a']} vs {c['b'][:20]}: {x['id']} = {value} ({x['status']})")
            if x["quantity"] == "pos_ecef" and c in state:
                assert x["status"] == "NOT_COMPARABLE" and "r_ecef" in x["reason"]
            else:
                assert x["status"] == "PASS"
    ecef = [
        x
        for c in merged
        if c["scenario"] == "RUN_3B"
        for x in c["criteria"]
        if x["quantity"] == "pos_ecef"
    ]
    assert len(ecef) == 2 and all(x["status"] == "PASS" and x["value"] < 0.1 for x in ecef)
    inc = [c for c in jeod if c["status"] == "INCOMPLETE"]
    assert {(c["scenario"], c in merged) for c in inc} == {("RUN_3B", False)}


@pytest.mark.slow
def test_suite_merges_jeod_aero_rows_of_run_6b(tmp_path, data, capsys):
    """RUN_6B: JEOD's density (aero file) is compared on the rows common to the state, RNP and
    aero files; the density must agree to the paper's density tolerance (TC5, 1e-13 kg/m^3)
    and the planet-fixed position to RUN_6B's position tolerance (0.1 m)."""
    code = main(
        [
            *("suite", "--out", str(tmp_path), "--scenarios", "RUN_6B"),
            *("--jeod-dir", str(data / "jeod")),
        ]
    )
    out = capsys.readouterr().out
    print(out[-1200:])
    assert code == 0
    summary = json.loads((tmp_path / "summary.json").read_text())
    merged = [c for c in summary["scenarios"]["RUN_6B"] if c["b"].startswith("jeod state+RNP")]
    assert len(merged) == 2 and all("+aero" in c["b"] for c in merged)
    for c in merged:
        rho = next(x for x in c["criteria"] if x["quantity"] == "density")
        ecef = next(x for x in c["criteria"] if x["quantity"] == "pos_ecef")
        print(
            f"RUN_6B {c['a']} vs JEOD: density {rho['value']:.3e} kg/m^3, r_ecef {ecef['value']:.3e} m"
        )
        assert rho["status"] != "NOT_COMPARABLE" and ecef["status"] != "NOT_COMPARABLE"
        assert rho["value"] < 1e-13 and ecef["value"] < 0.1


def test_suite_refuses_a_wrong_jeod_dir(tmp_path, capsys):
    """A misspelled --jeod-dir is exit 2 naming the path; a folder without any JEOD state log
    is exit 2 naming the file pattern expected. Nothing is run."""
    missing = tmp_path / "jeod-typo"
    code = main(
        ["suite", "--out", str(tmp_path / "o1"), "--scenarios", "RUN_2", "--jeod-dir", str(missing)]
    )
    err = capsys.readouterr().err
    print(err.strip())
    assert code == 2 and str(missing) in err and "no such folder" in err
    empty = tmp_path / "empty"
    empty.mkdir()
    (empty / "RUN_3B_log_aero.csv").write_text("t\n0\n")
    code = main(
        ["suite", "--out", str(tmp_path / "o2"), "--scenarios", "RUN_2", "--jeod-dir", str(empty)]
    )
    err = capsys.readouterr().err
    print(err.strip())
    assert code == 2 and str(empty) in err and "<RUN>_log_state_ASCII.csv" in err
    assert not (tmp_path / "o1").exists() and not (tmp_path / "o2").exists()


@pytest.mark.slow
def test_suite_says_which_scenarios_had_no_jeod_rows(tmp_path, data, capsys):
    """A valid --jeod-dir without rows of a requested scenario: the suite runs it, compares it
    with nothing from JEOD and says so."""
    jeod = data / "jeod"
    code = main(["suite", "--out", str(tmp_path), "--scenarios", "RUN_2", "--jeod-dir", str(jeod)])
    out = capsys.readouterr().out
    print(out[-400:])
    assert code == 0
    assert f"NOTE: no JEOD rows for RUN_2 (no RUN_2_log_state_ASCII.csv in {jeod})" in out
