"""The suite's stages: the plan is data (jobs keyed by scenario sha256 and federate
name+version, JSON round trip), inputs are checked before anything runs, JEOD's rows are one
log source among others (the package's rows by default), imports run before simulations."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from dyncomp import DyncompInputError, __version__
from dyncomp import suite as S
from dyncomp.catalogue import load_scenario
from dyncomp.federates import FEDERATES, FederateInfo


def test_the_plan_is_data_keyed_by_scenario_hash_and_federate_version():
    plan = S.make_plan(["RUN_2", "RUN_8A"])
    sha2, sha8 = load_scenario("RUN_2").sha256(), load_scenario("RUN_8A").sha256()
    keys = [j.key for j in plan.logs]
    print("\n".join(keys))
    assert f"{sha2}/reference@{__version__}" in keys and f"{sha2}/analytic@{__version__}" in keys
    assert f"{sha8}/reference-parity@{__version__}" in keys
    jeod = [j for j in plan.logs if j.kind == "import"]
    # RUN_8A: JEOD's state file alone, and joined with JEOD's Earth-RNP file
    assert [j.federate for j in jeod] == ["jeod", "jeod state+RNP"]
    assert all(j.key.startswith(f"{sha8}/jeod") and "@sha256:" in j.key for j in jeod)
    assert [f[0] for f in jeod[1].files] == [
        "RUN_8A_log_state_ASCII.csv",
        "RUN_6B_log_Earth_RNP_ascii.csv",
    ]
    assert all(len(f[2]) == 64 for f in jeod[1].files)
    assert plan.sources[-1] == {"name": "jeod", "type": "jeod-folder", "folder": S.PACKAGE_JEOD}
    pairs = [
        (c.scenario, plan.job(c.a).federate, plan.job(c.b).federate, c.peer)
        for c in plan.comparisons
    ]
    assert pairs == [
        ("RUN_2", "reference", "analytic", False),
        ("RUN_2", "reference", "reference-parity", False),
        ("RUN_8A", "reference", "reference-parity", False),
        ("RUN_8A", "reference", "jeod", True),
        ("RUN_8A", "reference-parity", "jeod", True),
        ("RUN_8A", "reference", "jeod state+RNP", True),
        ("RUN_8A", "reference-parity", "jeod state+RNP", True),
    ]
    assert [(c.federate, len(c.logs)) for c in plan.checks] == [
        ("reference", 2),
        ("reference-parity", 2),
    ]
    assert plan.notes == [
        "no JEOD rows for RUN_2 (no RUN_2_log_state_ASCII.csv in the JEOD rows of dyncomp)"
    ]
    text = plan.to_json()
    back = S.SuitePlan.from_json(text)
    assert back == plan and back.to_json() == text
    assert json.loads(text)["schema"] == S.PLAN_SCHEMA


def test_no_jeod_and_other_jeod_folders(tmp_path: Path, data: Path):
    plan = S.make_plan(["RUN_8A"], S.default_sources(jeod=False))
    assert not [j for j in plan.logs if j.kind == "import"] and not any(
        c.peer for c in plan.comparisons
    )
    mine = tmp_path / "jeod"
    mine.mkdir()
    shutil.copy(data / "jeod" / "RUN_8A_log_state_ASCII.csv", mine)
    plan = S.make_plan(["RUN_8A"], S.default_sources(mine))
    assert [j.federate for j in plan.logs if j.kind == "import"] == ["jeod"]  # no RNP file here
    assert plan.sources[-1]["folder"] == str(mine)


def test_inputs_are_checked_before_anything_runs(tmp_path: Path, monkeypatch):
    ran = []
    monkeypatch.setitem(
        FEDERATES,
        "reference",
        FederateInfo("reference", "reference", "", lambda s, g: ran.append(s)),
    )
    with pytest.raises(DyncompInputError, match="RUN_99"):
        S.run_suite(tmp_path / "o1", ["RUN_2", "RUN_99"])
    with pytest.raises(DyncompInputError, match="no such folder"):
        S.run_suite(tmp_path / "o2", ["RUN_2"], jeod_dir=tmp_path / "nope")
    assert ran == [] and not (tmp_path / "o1").exists() and not (tmp_path / "o2").exists()


def test_imports_run_before_the_simulations_and_a_stale_plan_is_refused(tmp_path, monkeypatch):
    import dyncomp.importers.jeod as J

    order: list[str] = []
    real_import, real_run = J.import_jeod_csv, FEDERATES["reference"].run

    def spy_import(path, scenario, kind=None):
        order.append(f"import {Path(path).name}")
        return real_import(path, scenario, kind)

    def spy_run(sc, gf):
        order.append(f"run {sc.id}")
        return real_run(sc, gf)

    monkeypatch.setattr(J, "import_jeod_csv", spy_import)
    monkeypatch.setitem(FEDERATES, "reference", FederateInfo("reference", "reference", "", spy_run))
    plan = S.make_plan(["RUN_8A"], [S.FederateSource("reference"), S.JeodLogFolder()])
    ex = S.execute(S.SuitePlan.from_json(plan.to_json()))
    print(order)
    assert (
        order[-1] == "run RUN_8A" and order[:-1] and all(o.startswith("import") for o in order[:-1])
    )
    assert not ex.failures and len(ex.logs) == 3
    rs = S.evaluate(plan, ex)
    print([(c.label_b, c.verdict) for c in rs.comparisons])
    assert [c.verdict for c in rs.comparisons] == ["PASS", "PASS"]
    stale = S.SuitePlan.from_dict(
        {
            **plan.to_dict(),
            "logs": [{**j, "scenario_sha256": "0" * 64} for j in plan.to_dict()["logs"]],
        }
    )
    ex = S.execute(stale)
    assert len(ex.failures) == 3 and all("changed since the plan" in f.message for f in ex.failures)
    assert {f.exit_code for f in ex.failures} == {2}


@pytest.mark.slow
def test_peer_logs_folder_compares_with_an_earlier_suite(tmp_path: Path, capsys):
    """--peer-logs DIR: a folder of interchange logs is one more peer source. Against the logs
    of an earlier suite of the same version every difference is exactly zero; a folder that does
    not exist is exit 2 before anything runs."""
    from dyncomp.cli import main

    first = tmp_path / "first"
    assert main(["suite", "--out", str(first), "--scenarios", "RUN_2", "--no-jeod"]) == 0
    second = tmp_path / "second"
    code = main(
        [
            *("suite", "--out", str(second), "--scenarios", "RUN_2", "--no-jeod"),
            *("--peer-logs", str(first / "logs")),
        ]
    )
    out = capsys.readouterr().out
    print(out[-1500:])
    assert code == 0
    doc = json.loads((second / "summary.json").read_text())
    peers = [c for c in doc["scenarios"]["RUN_2"] if c["peer"]]
    got = sorted((c["a"], c["b"].split(" (")[0]) for c in peers)
    assert got == sorted(
        (a, b)
        for a in ("dyncomp-reference", "dyncomp-reference-parity")
        for b in ("analytic-kepler", "dyncomp-reference", "dyncomp-reference-parity")
    )
    same = [c for c in peers if c["a"] == c["b"].split(" (")[0]]
    for c in same:
        vals = [x["value"] for x in c["criteria"] if x["value"] is not None]
        print(f"{c['a']} vs its earlier log: max |difference| {max(vals)}")
        assert c["status"] == "PASS" and max(vals) == 0.0
    plan = S.SuitePlan.from_json((second / "plan.json").read_text())
    assert plan.sources[-1] == {
        "name": f"logs:{first / 'logs'}",
        "type": "log-folder",
        "folder": str(first / "logs"),
    }
    code = main(["suite", "--out", str(tmp_path / "x"), "--peer-logs", str(tmp_path / "nope")])
    assert code == 2 and "no such folder" in capsys.readouterr().err
