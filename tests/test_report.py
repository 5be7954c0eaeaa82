"""Reports: terminal table, JSON, JUnit XML and HTML are written atomically and parse."""

from __future__ import annotations

import base64
import json
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from dyncomp.compare import compare_logs
from dyncomp.compare.cli import main_compare
from dyncomp.importers import import_jeod_csv
from dyncomp.logio import write_log
from dyncomp.report import format_table, write_html, write_json, write_junit


def _results(data: Path):
    d = data / "jeod"
    a = import_jeod_csv(d / "RUN_9A_log_state_ASCII.csv", "RUN_9A")
    c = import_jeod_csv(d / "RUN_9C_log_state_ASCII.csv", "RUN_9C")
    b3 = import_jeod_csv(d / "RUN_3B_log_state_ASCII.csv", "RUN_3B")
    moved = import_jeod_csv(d / "RUN_3B_log_state_ASCII.csv", "RUN_3B")
    moved.columns["r_j2000_z_m"] = moved.columns["r_j2000_z_m"] + 0.25 * np.sin(moved.t / 900)
    return [compare_logs(a, c, "TC9"), compare_logs(b3, moved), compare_logs(a, a)]


def test_table_json_junit_html(data: Path, tmp_path: Path):
    res = _results(data)
    table = format_table(res)
    print(table)
    assert "PASS" in table and "FAIL" in table and "N-C" in table
    lines = [ln for ln in table.splitlines() if ln.startswith("   pos_j2000")]
    assert lines, table

    js = tmp_path / "r.json"
    write_json(res, js)
    doc = json.loads(js.read_text())
    assert set(doc["scenarios"]) == {"RUN_9A", "RUN_3B"}
    assert len(doc["scenarios"]["RUN_9A"]) == 2 and doc["passed"] is False
    c3 = {c["id"]: c for c in doc["scenarios"]["RUN_3B"][0]["criteria"]}
    print(f"RUN_3B +0.25 m sine: pos_j2000 {c3['pos_j2000']['value']:.4f} m")
    assert c3["pos_j2000"]["status"] == "FAIL" and 0.2 < c3["pos_j2000"]["value"] <= 0.25
    assert len(c3["pos_j2000"]["series"]) == len(c3["pos_j2000"]["times_s"]) == 42

    ju = tmp_path / "junit.xml"
    write_junit(res, ju)
    root = ET.parse(ju).getroot()
    suites = root.findall("testsuite")
    assert len(suites) == 3
    n_cases = [len(s.findall("testcase")) for s in suites]
    assert n_cases == [len(r.results) for r in res]
    fails = root.findall(".//failure")
    assert len(fails) == 1 and "tolerance 0.1 m" in fails[0].get("message")
    errors = root.findall(".//error")  # the pass criterion pos_ecef is not comparable
    assert len(errors) == 1 and "not comparable" in errors[0].get("message")
    assert root.findall(".//skipped")

    ht = tmp_path / "r.html"
    write_html(res, ht, title="test report")
    text = ht.read_text()
    imgs = re.findall(r"<img alt='([^']+)' src='data:image/png;base64,([^']+)'>", text)
    with_data = [c for r in res for c in r.results if c.times_s.size]
    print(f"HTML: {len(imgs)} plots for {len(with_data)} criteria with data, {len(text)} bytes")
    assert len(imgs) == len(with_data)
    for _, b64 in imgs:
        assert base64.b64decode(b64)[:8] == b"\x89PNG\r\n\x1a\n"
    assert text.index("Overview") < text.index("<h2>RUN_9A</h2>") < text.index("<h2>RUN_3B</h2>")
    assert "<title>test report</title>" in text
    assert sorted(p.name for p in tmp_path.iterdir()) == ["junit.xml", "r.html", "r.json"]


def test_cli_writes_all_reports(data: Path, tmp_path: Path, capsys):
    d = data / "jeod"
    a = import_jeod_csv(d / "RUN_8A_log_state_ASCII.csv", "RUN_8A")
    pa_ = tmp_path / "a.parquet"
    write_log(a, pa_)
    out = {k: tmp_path / f"o.{k}" for k in ("json", "xml", "html")}
    code = main_compare(
        [
            str(pa_),
            str(pa_),
            "--json",
            str(out["json"]),
            "--junit",
            str(out["xml"]),
            "--html",
            str(out["html"]),
        ]
    )
    assert code == 0, capsys.readouterr().out
    json.loads(out["json"].read_text())
    ET.parse(out["xml"])
    assert out["html"].read_text().count("<img") == 4
