"""The N-federate matrix (`dyncomp matrix DIR`, `dyncomp compare A B C ...`): a submissions
folder of five federates (reference, reference-parity, analytic, JEOD's rows and a log with a
seeded fault: the IERS 1996 equation of the equinoxes), checked against the pairwise `dyncomp
compare` it must equal exactly, with JUnit case counts, the RNP split by matrix, the likely
causes of each FAIL and the HTML rendered in a real browser (headless Chromium)."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from dyncomp.catalogue import load_scenario
from dyncomp.cli import main
from dyncomp.conventions import inject_eqeq_iers1996
from dyncomp.federates import run_federate
from dyncomp.logio import write_log

SCENARIOS = ("RUN_2", "RUN_3B")


def _seeded(log, scenario):
    bad = inject_eqeq_iers1996(log, load_scenario(scenario))
    bad.meta["federate"] = "seeded-eqeq"
    bad.meta["x_injected_faults"] = bad.meta.pop("injected_faults", [])
    return bad


@pytest.fixture(scope="module")
def subs(tmp_path_factory, data) -> dict:
    """submissions/<federate>/<scenario>.<ext>: reference, reference-parity (both scenarios),
    analytic (RUN_2: point-mass TC2, where it is a valid reference), jeod (RUN_3B: JEOD's
    ASCII state rows as they ship), seeded-eqeq (RUN_2); plus every log also as a Parquet file
    for `dyncomp compare` (JEOD's imported)."""
    from dyncomp.importers.jeod import import_jeod_csv

    root = tmp_path_factory.mktemp("matrix")
    sub, flat = root / "submissions", root / "flat"
    flat.mkdir()
    logs: dict[tuple[str, str], Path] = {}

    def put(fed: str, sc: str, log) -> None:
        (sub / fed).mkdir(parents=True, exist_ok=True)
        write_log(log, sub / fed / f"{sc}.parquet")
        log.meta["federate"] = fed
        write_log(log, flat / f"{sc}.{fed}.parquet")
        logs[(sc, fed)] = flat / f"{sc}.{fed}.parquet"

    for sc in SCENARIOS:
        ref = run_federate(sc, "reference")
        put("reference", sc, ref)
        put("reference-parity", sc, run_federate(sc, "reference-parity"))
    put("analytic", "RUN_2", run_federate("RUN_2", "analytic"))
    put("seeded-eqeq", "RUN_2", _seeded(run_federate("RUN_2", "reference"), "RUN_2"))
    (sub / "jeod").mkdir()
    src = data / "jeod" / "RUN_3B_log_state_ASCII.csv"
    shutil.copy(src, sub / "jeod" / src.name)
    jl = import_jeod_csv(src, "RUN_3B")
    jl.meta["federate"] = "jeod"
    write_log(jl, flat / "RUN_3B.jeod.parquet")
    logs[("RUN_3B", "jeod")] = flat / "RUN_3B.jeod.parquet"
    out = root / "out"
    out.mkdir()
    rc = main(
        [
            "matrix",
            str(sub),
            "--json",
            str(out / "m.json"),
            "--junit",
            str(out / "m.xml"),
            "--html",
            str(out / "m.html"),
        ]
    )
    return {"root": root, "sub": sub, "out": out, "rc": rc, "logs": logs}


def test_matrix_exit_code_and_federates(subs) -> None:
    doc = json.loads((subs["out"] / "m.json").read_text())
    m = doc["matrix"]["scenarios"]
    print({sc: v["federates"] for sc, v in m.items()})
    assert subs["rc"] == 1  # the seeded fault FAILs TC2
    assert m["RUN_2"]["federates"] == ["analytic", "reference", "reference-parity", "seeded-eqeq"]
    assert m["RUN_3B"]["federates"] == ["jeod", "reference", "reference-parity"]


def test_matrix_values_equal_pairwise_compare(subs, capsys) -> None:
    """Every cell (value, margin, verdict, time of max) equals `dyncomp compare A B` of the
    pair, exactly; the matrix is symmetric."""
    doc = json.loads((subs["out"] / "m.json").read_text())
    n_cells = 0
    for sc, m in doc["matrix"]["scenarios"].items():
        feds = m["federates"]
        for i, fa in enumerate(feds):
            for j in range(i + 1, len(feds)):
                fb = feds[j]
                pj = subs["root"] / f"pair-{sc}-{fa}-{fb}.json"
                main(
                    [
                        "compare",
                        str(subs["logs"][(sc, fa)]),
                        str(subs["logs"][(sc, fb)]),
                        "--json",
                        str(pj),
                    ]
                )
                pair = json.loads(pj.read_text())["scenarios"][sc][0]
                for crit in pair["criteria"]:
                    cell = m["criteria"][crit["id"]]["cells"][i][j]
                    assert cell == m["criteria"][crit["id"]]["cells"][j][i]
                    for k_cell, k_pair in (
                        ("value", "value"),
                        ("margin", "margin"),
                        ("verdict", "status"),
                        ("t_of_max_s", "t_of_max_s"),
                        ("tolerance", "tolerance"),
                    ):
                        assert cell[k_cell] == crit[k_pair], (sc, fa, fb, crit["id"], k_cell)
                    n_cells += 1
    capsys.readouterr()
    print(f"{n_cells} matrix cells equal to the pairwise dyncomp compare values exactly")
    assert n_cells >= 9 * 4


def test_compare_n_logs_equals_matrix(subs) -> None:
    """`dyncomp compare A B C D` (RUN_2's four logs) makes the same matrix as `dyncomp matrix`."""
    files = [
        str(subs["logs"][("RUN_2", f)])
        for f in ("analytic", "reference", "reference-parity", "seeded-eqeq")
    ]
    out = subs["root"] / "n.json"
    rc = main(["compare", *files, "--json", str(out)])
    n = json.loads(out.read_text())
    m = json.loads((subs["out"] / "m.json").read_text())["matrix"]["scenarios"]["RUN_2"]
    assert rc == 1
    assert len(n["overview"]) == 6  # 4 logs: every pair
    got = n["matrix"]["scenarios"]["RUN_2"]["criteria"]
    for cid, ent in m["criteria"].items():
        vals = [[None if c is None else c["value"] for c in row] for row in ent["cells"]]
        assert vals == [
            [None if c is None else c["value"] for c in row] for row in got[cid]["cells"]
        ]


def test_junit_one_case_per_pair_and_criterion(subs) -> None:
    doc = json.loads((subs["out"] / "m.json").read_text())
    expected = sum(len(c["criteria"]) for comps in doc["scenarios"].values() for c in comps)
    pairs = len(doc["overview"])
    root = ET.parse(subs["out"] / "m.xml").getroot()
    cases = [tc for tc in root.iter("testcase") if tc.get("classname", "").startswith("RUN_")]
    print(f"{pairs} pairs, {len(cases)} JUnit cases, expected {expected}")
    assert pairs == 6 + 3
    assert len(cases) == expected
    names = {(tc.get("classname"), tc.get("name")) for tc in cases}
    assert len(names) == len(cases)  # each pair x criterion its own case
    fails = [tc for tc in cases if tc.find("failure") is not None]
    assert fails and all(
        "likely cause 1: eqeq_iers1996" in tc.find("failure").text
        for tc in fails
        if "seeded-eqeq" in tc.get("classname")
    )


def test_rnp_split_in_every_report(subs, capsys) -> None:
    doc = json.loads((subs["out"] / "m.json").read_text())
    m = doc["matrix"]["scenarios"]["RUN_2"]
    feds = m["federates"]
    cell = m["criteria"]["rnp_elements"]["cells"][feds.index("reference")][
        feds.index("seeded-eqeq")
    ]
    split = {d["matrix"]: d for d in cell["rnp"]}
    print("reference vs seeded-eqeq RNP by matrix:", split)
    assert {"P", "N", "R"} <= set(split)
    assert split["P"]["max"] == 0.0 and split["N"]["max"] == 0.0  # the fault is in R only
    assert 5.0e-9 < split["R"]["max"] < 6.5e-9 and split["R"]["element"].startswith("R_")
    assert split["R"]["t_s"] == cell["t_of_max_s"]
    xml = (subs["out"] / "m.xml").read_text()
    assert re.search(r"by matrix: P [0-9.e+-]+ \(P_\d\d, t = [0-9.e+]+ s\); N .*; R ", xml)
    html = (subs["out"] / "m.html").read_text()
    assert "rnp_elements by matrix (max, element, time of max): P " in html
    main(
        [
            "compare",
            str(subs["logs"][("RUN_2", "reference")]),
            str(subs["logs"][("RUN_2", "seeded-eqeq")]),
        ]
    )
    term = capsys.readouterr().out
    assert re.search(r"rnp_elements by matrix: P .*; N .*; R 5\.\d+e-09 \(R_\d\d, t = ", term)
    assert "likely cause 1: eqeq_iers1996" in term


def test_likely_causes_only_on_fail(subs) -> None:
    from dyncomp.conventions import iers1996_eqeq_change
    from dyncomp.logio import read_log

    ref = read_log(subs["logs"][("RUN_2", "reference")])
    injected = float(iers1996_eqeq_change(ref, load_scenario("RUN_2")).mean())
    print(f"injected GAST change (mean over the run): {injected:.4e} rad")
    doc = json.loads((subs["out"] / "m.json").read_text())
    n_fail = 0
    for comps in doc["scenarios"].values():
        for c in comps:
            if c["status"] == "FAIL":
                n_fail += 1
                top = c["likely_causes"][0]
                print(c["a"], "vs", c["b"], top["kind"], top["estimate"], top["unit"])
                assert "seeded-eqeq" in (c["a"] + c["b"])
                assert top["kind"] == "eqeq_iers1996" and top["unit"] == "rad"
                # the injected change of GAST (complementary terms and mean obliquity)
                assert abs(top["estimate"] - injected) < 0.1 * abs(injected)
                assert top["residual"] and c["likely_causes_error"] == ""
            else:
                assert c["likely_causes"] is None
    assert n_fail == 3


def test_report_written_when_diagnosis_raises(subs, monkeypatch, tmp_path) -> None:
    import dyncomp.diagnose

    def boom(*a, **k):
        raise RuntimeError("diagnosis exploded")

    monkeypatch.setattr(dyncomp.diagnose, "likely_causes", boom)
    files = [str(subs["logs"][("RUN_2", f)]) for f in ("reference", "seeded-eqeq")]
    rc = main(
        [
            "compare",
            *files,
            "--json",
            str(tmp_path / "a.json"),
            "--html",
            str(tmp_path / "a.html"),
            "--junit",
            str(tmp_path / "a.xml"),
        ]
    )
    c = json.loads((tmp_path / "a.json").read_text())["scenarios"]["RUN_2"][0]
    assert rc == 1 and c["likely_causes"] == []
    assert "RuntimeError: diagnosis exploded" in c["likely_causes_error"]
    assert "the diagnosis failed" in (tmp_path / "a.html").read_text()
    assert "the diagnosis failed" in (tmp_path / "a.xml").read_text()


def _n_criteria(subs) -> int:
    m = json.loads((subs["out"] / "m.json").read_text())["matrix"]["scenarios"]
    return sum(len(v["criteria"]) for v in m.values())


def test_html_links_reach_every_pair(subs) -> None:
    html = (subs["out"] / "m.html").read_text()
    ids = set(re.findall(r"id='([^']+)'", html))
    links = set(re.findall(r"href='#([^']+)'", html))
    print(f"{len(links)} matrix links, {html.count('<table class=' + chr(39) + 'heat')} heat maps")
    assert html.count("<table class='heat'>") == _n_criteria(subs)  # one per scenario x criterion
    assert len(links) == 9 and links <= ids  # every pair's section is one click away


def test_matrix_bad_folder(tmp_path, capsys) -> None:
    assert main(["matrix", str(tmp_path / "nope")]) == 2
    (tmp_path / "fed").mkdir()
    (tmp_path / "fed" / "notascenario.parquet").write_bytes(b"x")
    assert main(["matrix", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "notascenario.parquet: the file name does not start with a scenario id" in err


def _chromium() -> str:
    for name in ("chromium", "chromium-browser", "google-chrome"):
        exe = shutil.which(name)
        if exe:
            return exe
    raise AssertionError(
        "no Chromium to render the matrix report: install it (Debian: apt-get install -y "
        "chromium) — the HTML must be checked in a real browser"
    )


def test_html_renders_in_chromium(subs) -> None:
    """Headless Chromium loads the report: its DOM holds the heat maps and the pair sections,
    and the screenshot is a real image (a person looks at it: see docs/comparison.md)."""
    exe = _chromium()
    page = (subs["out"] / "m.html").resolve().as_uri()
    flags = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking"]
    dom = subprocess.run(
        [exe, *flags, "--dump-dom", page], capture_output=True, text=True, timeout=120
    ).stdout
    assert dom.count('class="heat"') == _n_criteria(subs), dom[:500]
    assert 'id="pair-RUN_2-reference-vs-seeded-eqeq"' in dom
    png = subs["out"] / "m.png"
    subprocess.run(
        [exe, *flags, f"--screenshot={png}", "--window-size=1400,2000", page],
        capture_output=True,
        timeout=120,
    )
    data = png.read_bytes()
    print(f"screenshot {png}: {len(data)} bytes")
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000


def test_matrix_two_logs_of_one_scenario(subs, tmp_path, capsys) -> None:
    """A federate folder with two logs of one scenario is refused, naming both files."""
    fed = tmp_path / "sub" / "reference"
    fed.mkdir(parents=True)
    for name in ("RUN_2.parquet", "RUN_2.again.parquet"):
        shutil.copy(subs["logs"][("RUN_2", "reference")], fed / name)
    assert main(["matrix", str(tmp_path / "sub")]) == 2
    err = capsys.readouterr().err
    assert "2 files for RUN_2 (RUN_2.again.parquet, RUN_2.parquet)" in err
