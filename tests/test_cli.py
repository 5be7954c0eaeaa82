"""The command line as a user meets it: exit codes, messages, files written."""

from __future__ import annotations

import json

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


def test_model_missing_scenario_is_refused_with_its_name(capsys):
    from dyncomp import _core
    from dyncomp.catalogue import list_scenarios, load_scenario

    available = set(_core.available_models())
    for info in list_scenarios():
        sc = load_scenario(info.id)
        hard = [
            m
            for m in sc.required_models()
            if m not in available and m not in sc.logged_only_models()
        ]
        if hard:
            assert main(["run", info.id]) == 2
            err = capsys.readouterr().err
            print(f"{info.id}: {err.strip()[:160]}")
            assert hard[0] in err
            return
    print("every scenario's models are built: nothing to refuse")


def test_suite_runs_tc1_tc2_and_writes_reports(tmp_path, capsys):
    code = main(["suite", "--out", str(tmp_path), "--scenarios", "RUN_1", "RUN_2"])
    out = capsys.readouterr().out
    print(out[-2000:])
    assert code == 0
    for name in ("report.html", "summary.json", "junit.xml"):
        assert (tmp_path / name).stat().st_size > 0


def test_suite_names_the_missing_data_file_and_runs_the_rest(tmp_path, monkeypatch, capsys):
    """Without the gravity field a scenario is not run, the reason names the file and where to
    put it, the other scenarios still run and pass, and the suite says it is incomplete."""
    empty = tmp_path / "no-fields"
    empty.mkdir()
    monkeypatch.setenv("DYNCOMP_DATA", str(empty))
    code = main(["suite", "--out", str(tmp_path / "out"), "--scenarios", "RUN_2", "RUN_3A"])
    out = capsys.readouterr().out
    print(out[-800:])
    assert code == 1
    assert "NOT RUN: RUN_3A" in out and "GGM05C" in out and "DYNCOMP_DATA" in out
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert [r["scenario"] for r in summary["not_run"]] == ["RUN_3A"]
    assert all(o["status"] == "PASS" for o in summary["overview"])


def test_suite_against_jeod_rows(tmp_path, shared, capsys):
    """With --jeod-dir the reference federates are compared with JEOD's rows too; criteria JEOD
    did not log (planet-fixed position of RUN_3B) are INCOMPLETE, never passed, and only a FAIL
    fails the suite."""
    code = main(
        [
            "suite",
            "--out",
            str(tmp_path),
            "--scenarios",
            "RUN_3B",
            "RUN_9A",
            "--jeod-dir",
            str(shared / "reference" / "jeod"),
        ]
    )
    out = capsys.readouterr().out
    print(out[-1500:])
    assert code == 0
    summary = json.loads((tmp_path / "summary.json").read_text())
    jeod = [c for rs in summary["scenarios"].values() for c in rs if c["b"].startswith("jeod")]
    assert len(jeod) == 4
    for c in jeod:
        for x in c["criteria"]:
            if x["kind"] != "pass":
                continue
            value = "-" if x["value"] is None else f"{x['value']:.3e}"
            print(f"{c['scenario']} {c['a']} vs JEOD: {x['id']} = {value} ({x['status']})")
            if x["quantity"] == "pos_ecef":
                assert x["status"] == "NOT_COMPARABLE" and "r_ecef" in x["reason"]
            else:
                assert x["status"] == "PASS"
    inc = [c for c in jeod if c["status"] == "INCOMPLETE"]
    assert {c["scenario"] for c in inc} == {"RUN_3B"}
