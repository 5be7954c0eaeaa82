"""`dyncomp suite --federates ...`: the peer adapters as log sources of the suite, every pair
compared, the matrix report written; cells a tool cannot run say why. The default suite is
unchanged. The tier marked `peers` runs the real Orekit (RUN_2 fails TC2 through IERS 1996's
equation of the equinoxes, explained as such; RUN_7A passes)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from dyncomp import DyncompInputError
from dyncomp.catalogue import load_scenario
from dyncomp.cli import main
from dyncomp.federates import run_federate
from dyncomp.peers.base import (
    Capabilities,
    PeerAdapter,
    PeerConfiguration,
    PeerUnavailable,
    ScenarioRefused,
)
from dyncomp.suite import PeerSource, default_sources, federate_sources, make_plan


def _pairs(plan) -> dict[str, int]:
    out: dict[str, int] = {}
    for c in plan.comparisons:
        out[c.scenario] = out.get(c.scenario, 0) + 1
    return out


def test_federates_compare_every_pair() -> None:
    """--federates: every pair of a scenario's logs (n (n - 1) / 2); the default plan keeps
    its pairs (reference vs each other federate, the reference federates vs JEOD's logs)."""
    ids = ["RUN_2", "RUN_3B"]
    default = make_plan(ids, default_sources())
    every = make_plan(
        ids,
        federate_sources(["reference", "reference-parity", "analytic", "jeod"]),
        all_pairs=True,
    )
    logs = {sc: sum(j.scenario == sc for j in every.logs) for sc in ids}
    print("logs per scenario", logs, "pairs default", _pairs(default), "every", _pairs(every))
    assert logs == {"RUN_2": 3, "RUN_3B": 4}  # RUN_3B: jeod and jeod state+RNP
    # every pair but JEOD's two views of its one run (state, state+RNP: the same rows)
    assert _pairs(every) == {"RUN_2": 3, "RUN_3B": 4 * 3 // 2 - 1}
    assert _pairs(default) == {"RUN_2": 2, "RUN_3B": 5}
    assert every.refused == [] and default.refused == []


def test_federates_unknown_name() -> None:
    with pytest.raises(DyncompInputError, match="unknown federate 'orekt'"):
        federate_sources(["reference", "orekt"])


class _Fake(PeerAdapter):
    """A stand-in tool: RUN_2 runs (the reference's log under its own name), RUN_3B refused."""

    name = "orekit"

    def tool_version(self) -> str:
        return "fake 1.0"

    def capabilities(self) -> Capabilities:
        return Capabilities(frozenset(), frozenset())

    def configure(self, scenario, allow_substitutes=False) -> PeerConfiguration:
        if scenario.id != "RUN_2":
            raise ScenarioRefused(f"{scenario.id}: spherical harmonics not modelled by the fake")
        return PeerConfiguration(scenario.id, "fake", "1.0")

    def run(self, config, scenario):
        log = run_federate(scenario.id, "reference")
        log.meta["federate"] = "orekit"
        return log


class _Missing(_Fake):
    def tool_version(self) -> str:
        raise PeerUnavailable("GMAT is not set up: run `python -m dyncomp peers setup gmat`")

    def configure(self, scenario, allow_substitutes=False) -> PeerConfiguration:
        self.tool_version()
        raise AssertionError("unreachable")


def test_cells_a_tool_cannot_run_say_why(tmp_path, monkeypatch, capsys) -> None:
    fakes = {"orekit": _Fake(), "gmat": _Missing()}
    monkeypatch.setattr(PeerSource, "adapter", lambda self: fakes[self.tool])
    out = tmp_path / "out"
    rc = main(
        [
            "suite",
            "--out",
            str(out),
            "--scenarios",
            "RUN_2",
            "RUN_3B",
            "--federates",
            "reference,orekit,gmat",
        ]
    )
    term = capsys.readouterr().out
    doc = json.loads((out / "summary.json").read_text())
    refused = {(r["scenario"], r["federate"]): r["reason"] for r in doc["refused"]}
    print(refused)
    assert refused[("RUN_3B", "orekit")].startswith("refused: RUN_3B: spherical harmonics")
    assert "peers setup gmat" in refused[("RUN_2", "gmat")]
    assert ("RUN_2", "orekit") not in refused
    # the tool not installed is a failed part (exit 2: how to install it), reported once
    assert rc == 2 and [f["subject"] for f in doc["failures"]] == ["gmat"]
    m = doc["matrix"]["scenarios"]
    assert m["RUN_2"]["federates"] == ["dyncomp-reference", "orekit", "gmat"]
    assert m["RUN_3B"]["refused"]["orekit"] == refused[("RUN_3B", "orekit")]
    cell = m["RUN_2"]["criteria"]["pos_j2000"]["cells"][0][1]
    assert cell["value"] == 0.0 and cell["verdict"] == "PASS"
    html = (out / "report.html").read_text()
    assert "<b>gmat</b> did not run RUN_2: unavailable: GMAT is not set up" in html
    assert "orekit: not run: refused: RUN_3B: spherical harmonics" in term
    plan = json.loads((out / "plan.json").read_text())
    assert len(plan["refused"]) == 3  # gmat twice, orekit on RUN_3B


def test_default_suite_unchanged(tmp_path) -> None:
    """`dyncomp suite` without --federates: the default sources and pairs, exit 0 (a subset
    of the catalogue here: the whole suite is the CI's), the matrix in the reports."""
    out = tmp_path / "out"
    rc = main(["suite", "--out", str(out), "--scenarios", "RUN_2", "RUN_3B"])
    doc = json.loads((out / "summary.json").read_text())
    print("exit", rc, "pairs", len(doc["overview"]), "verdict", doc["verdict"])
    assert rc == 0 and doc["refused"] == [] and doc["failures"] == []
    assert len(doc["overview"]) == 2 + 5
    assert "matrix" in doc and "Federate matrix" in (out / "report.html").read_text()


# ------------------------------------------------------------------------------ the real tools
def _peer_ready(tool: str) -> None:
    """Fail with the reason when the tool is not installed (a peer test never skips)."""
    src = PeerSource(tool)
    why = src.refusal(load_scenario("RUN_7A"))
    assert why is None or not why.startswith("unavailable"), why


@pytest.mark.peers
def test_suite_with_orekit(tmp_path: Path) -> None:
    """reference and Orekit on RUN_2, RUN_3B and RUN_7A: RUN_2 FAILs TC2 by ~5.7e-9 in R only
    (IERS 1996's equation of the equinoxes, the likely cause ranked first), RUN_3B passes,
    RUN_7A is refused (DE405 not in Orekit's data; no --allow-substitutes) with the reason."""
    _peer_ready("orekit")  # fails with the install instruction when Orekit is missing
    out = tmp_path / "out"
    rc = main(
        [
            "suite",
            "--out",
            str(out),
            "--scenarios",
            "RUN_2",
            "RUN_3B",
            "RUN_7A",
            "--federates",
            "reference,orekit",
        ]
    )
    doc = json.loads((out / "summary.json").read_text())
    comps = {c["scenario"]: c for cs in doc["scenarios"].values() for c in cs}
    r2, r7 = comps["RUN_2"], comps["RUN_3B"]
    crit2 = {c["id"]: c for c in r2["criteria"]}
    split = {d["matrix"]: d["max"] for d in crit2["rnp_elements"]["details"]["by_matrix"]}
    pos7 = next(c for c in r7["criteria"] if c["id"].startswith("pos"))
    print(
        f"RUN_2 {r2['status']}: RNP {split}; cause {r2['likely_causes'][0]['kind']} "
        f"{r2['likely_causes'][0]['estimate']} rad; RUN_3B {r7['status']} {pos7['value']} m"
    )
    assert rc == 1 and r2["status"] == "FAIL" and r7["status"] == "PASS"
    assert 5.0e-9 < split["R"] < 6.5e-9 and split["P"] < 1e-10 and split["N"] < 1e-10
    assert r2["likely_causes"][0]["kind"] == "eqeq_iers1996"
    assert r7["likely_causes"] is None
    assert pos7["value"] < 1e-3
    assert doc["matrix"]["scenarios"]["RUN_2"]["federates"] == ["dyncomp-reference", "orekit"]
    (ref7,) = doc["refused"]
    assert ref7["scenario"] == "RUN_7A" and "DE405" in ref7["reason"]
    assert ref7["reason"].startswith("refused: ") and "--allow-substitutes" in ref7["reason"]
