"""Regressions of issue 8's D5 and D6 through the command line, and a suite that always writes
all its reports with the failed part marked.

D6: a difference that overflows to inf is a FAIL (exit 1), not NOT_COMPARABLE "no common row
with data". D5: a JEOD file with one value of 5.7e306 must not kill the suite: every report is
written and parses (strict JSON, inf as the string "inf")."""

from __future__ import annotations

import json
import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from dyncomp.cli import main
from dyncomp.importers import import_jeod_csv
from dyncomp.logio import write_log

REPORTS = ("summary.json", "junit.xml", "report.html")


def _strict(text: str):
    def refuse(tok):
        raise ValueError(f"non-JSON number token {tok}")

    return json.loads(text, parse_constant=refuse)


def _reports(out: Path) -> tuple[dict, ET.Element, str]:
    """The three reports of a suite: all there, all parse."""
    missing = [n for n in REPORTS if not (out / n).is_file()]
    assert not missing, f"reports missing: {missing}"
    return (
        _strict((out / "summary.json").read_text(encoding="utf-8")),
        ET.parse(out / "junit.xml").getroot(),
        (out / "report.html").read_text(encoding="utf-8"),
    )


def _edit_cell(path: Path, row: int, column: str, text: str) -> None:
    """Replace one cell of a JEOD CSV (row 0 = the first data row)."""
    lines = path.read_text().splitlines()
    head = lines[0].split(",")
    cells = lines[1 + row].split(",")
    cells[head.index(column)] = text
    lines[1 + row] = ",".join(cells)
    path.write_text("\n".join(lines) + "\n")


def test_d6_an_overflowing_difference_is_a_fail(tmp_path: Path, data: Path, capsys):
    """RUN_3B's position off by 5.7e306 m on every row: the norm of the difference overflows to
    inf on every row; the verdict is FAIL with the value inf (it was NOT_COMPARABLE "no common
    row with data"), exit 1, and the JSON, JUnit and HTML reports say "inf"."""
    src = data / "jeod" / "RUN_3B_log_state_ASCII.csv"
    a = import_jeod_csv(src, "RUN_3B")
    b = import_jeod_csv(src, "RUN_3B")
    b.columns["r_j2000_x_m"] = b.columns["r_j2000_x_m"] * 0 + 5.7e306
    write_log(a, tmp_path / "a.parquet")
    write_log(b, tmp_path / "b.parquet")
    out = {k: tmp_path / f"r.{k}" for k in ("json", "xml", "html")}
    code = main(
        [
            *("compare", str(tmp_path / "a.parquet"), str(tmp_path / "b.parquet")),
            *("--json", str(out["json"]), "--junit", str(out["xml"]), "--html", str(out["html"])),
        ]
    )
    cap = capsys.readouterr()
    print(cap.out[-1500:])
    assert code == 1 and "Traceback" not in cap.err and cap.err == ""
    line = next(ln for ln in cap.out.splitlines() if ln.strip().startswith("pos_j2000"))
    assert "inf m" in line and "FAIL" in line and "overflows" in line
    assert "no common row with data" not in cap.out
    doc = _strict(out["json"].read_text())
    pos = next(c for c in doc["scenarios"]["RUN_3B"][0]["criteria"] if c["id"] == "pos_j2000")
    print(f"pos_j2000: {pos['status']} value {pos['value']} ({pos['reason']})")
    assert pos["status"] == "FAIL" and pos["value"] == "inf" and pos["margin"] == 0.0
    assert doc["passed"] is False and doc["exit_code"] == 1
    fails = ET.parse(out["xml"]).getroot().findall(".//failure")
    assert any("max inf m" in f.get("message") for f in fails)
    assert "<td>inf m</td>" in out["html"].read_text()


@pytest.mark.slow
def test_d5_a_huge_jeod_value_is_refused_and_the_suite_reports_the_rest(
    tmp_path: Path, data: Path, capsys
):
    """A copy of JEOD's rows whose RUN_8A state file has r_x = 5.7e306 m on one row: the suite
    runs to the end and writes all three reports; the JEOD import is refused as bad input
    (file, line, column named; a marked failed part), the reference pairs are reported, exit 2."""
    jeod = tmp_path / "jeod"
    shutil.copytree(data / "jeod", jeod)
    _edit_cell(jeod / "RUN_8A_log_state_ASCII.csv", 10, "r_x", "5.7e306")
    out = tmp_path / "out"
    code = main(["suite", "--out", str(out), "--scenarios", "RUN_8A", "--jeod-dir", str(jeod)])
    cap = capsys.readouterr()
    print(cap.out[-2500:])
    assert "Traceback" not in cap.err
    summary, junit, _page = _reports(out)
    assert code == 2 and summary["exit_code"] == 2
    msgs = " ".join(json.dumps(f) for f in summary["failures"])
    assert "RUN_8A_log_state_ASCII.csv" in msgs and "line 12" in msgs and "'r_x'" in msgs
    assert "not a plausible value" in msgs
    ours = [c for c in summary["scenarios"]["RUN_8A"] if not c["peer"]]
    assert ours and all(c["status"] == "PASS" for c in ours)
    assert junit.findall("testsuite")


@pytest.mark.slow
def test_a_refused_jeod_file_is_a_marked_part_and_the_rest_is_reported(
    tmp_path: Path, data: Path, capsys
):
    """A JEOD state file the importer refuses (a cell that is not a number): the suite still
    runs every scenario and writes all three reports; the refused import is a failed part
    (bad input) in each, naming the file; exit 2."""
    jeod = tmp_path / "jeod"
    shutil.copytree(data / "jeod", jeod)
    _edit_cell(jeod / "RUN_9A_log_state_ASCII.csv", 3, "v_y", "abc")
    out = tmp_path / "out"
    code = main(
        ["suite", "--out", str(out), "--scenarios", "RUN_8A", "RUN_9A", "--jeod-dir", str(jeod)]
    )
    cap = capsys.readouterr()
    print(cap.out[-2000:])
    assert code == 2 and "Traceback" not in cap.err
    assert "FAILED PART: import RUN_9A jeod: bad input:" in cap.out
    assert "RUN_9A_log_state_ASCII.csv" in cap.out
    summary, junit, page = _reports(out)
    fails = summary["failures"]
    assert {(f["stage"], f["subject"], f["exit_code"]) for f in fails} == {
        ("import", "RUN_9A jeod", 2),
        ("import", "RUN_9A jeod state+RNP", 2),
    }
    assert all("RUN_9A_log_state_ASCII.csv" in f["message"] for f in fails)
    got = {(o["scenario"], o["b"].split(" (")[0]) for o in summary["overview"]}
    print(sorted(got))
    assert ("RUN_9A", "dyncomp-reference-parity") in got and ("RUN_8A", "jeod") in got
    assert not any(s == "RUN_9A" and b.startswith("jeod") for s, b in got)
    assert all(o["status"] == "PASS" for o in summary["overview"])
    errors = [e.get("message") for e in junit.iter("error")]
    assert sum("RUN_9A_log_state_ASCII.csv" in m for m in errors) == 2
    assert "<h2 id='failed-parts'>Failed parts</h2>" in page and "RUN_9A jeod" in page


@pytest.mark.slow
def test_the_default_suite_compares_with_the_jeod_rows_of_the_package(tmp_path: Path, capsys):
    """With no option the suite compares with the JEOD rows that ship with dyncomp and shows
    the JEOD pairs beside the others; --no-jeod turns that off."""
    out = tmp_path / "out"
    code = main(["suite", "--out", str(out), "--scenarios", "RUN_9A"])
    text = capsys.readouterr().out
    print(text[-1200:])
    assert code == 0
    summary, _, page = _reports(out)
    bs = [o["b"].split(" (")[0] for o in summary["overview"]]
    assert bs == ["dyncomp-reference-parity", "jeod", "jeod", "jeod state+RNP", "jeod state+RNP"]
    assert "reference vs jeod state+RNP" in text.split("== pairs")[1]
    assert "<h2 id='pairs'>Pairs side by side</h2>" in page and "reference vs jeod</th>" in page
    out2 = tmp_path / "out2"
    assert main(["suite", "--out", str(out2), "--scenarios", "RUN_9A", "--no-jeod"]) == 0
    capsys.readouterr()
    summary2 = json.loads((out2 / "summary.json").read_text())
    assert [o["b"] for o in summary2["overview"]] == ["dyncomp-reference-parity"]
    assert main(["suite", "--no-jeod", "--jeod-dir", str(tmp_path)]) == 2  # one or the other
