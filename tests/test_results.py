"""Results as data: verdicts, findings, the tidy ResultSet, its JSON and pyarrow forms."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from dyncomp.compare import compare_logs
from dyncomp.importers import import_jeod_csv
from dyncomp.results import (
    ROW_COLUMNS,
    Comparison,
    Failure,
    Finding,
    ResultSet,
    Verdict,
    diff_rows,
    json_number,
    number_from_json,
)


def _strict(text: str):
    """json.loads that refuses NaN / Infinity tokens (they are not JSON)."""

    def refuse(tok):
        raise ValueError(f"non-JSON number token {tok}")

    return json.loads(text, parse_constant=refuse)


def test_verdict_is_a_string_enum():
    assert Verdict.PASS == "PASS" and f"{Verdict.NOT_COMPARABLE}" == "NOT_COMPARABLE"
    assert json.dumps([Verdict.FAIL]) == '["FAIL"]'
    assert [v.value for v in Verdict] == ["PASS", "FAIL", "NOT_COMPARABLE", "INCOMPLETE", "INFO"]


@pytest.mark.parametrize(
    ("x", "text"),
    [(1.5, 1.5), (math.inf, "inf"), (-math.inf, "-inf"), (math.nan, "nan"), (None, None)],
)
def test_json_numbers_round_trip(x, text):
    assert json_number(x) == text
    back = number_from_json(json_number(x))
    assert (back is None and x is None) or (math.isnan(back) and math.isnan(x)) or back == x


def test_finding_error_and_margin():
    crit = Finding("pos", "position", Verdict.PASS, "m", value=0.02, tolerance=0.1)
    assert crit.error == 0.02 and crit.margin == pytest.approx(5.0)
    check = Finding(
        "TC5.kepler", "kepler", Verdict.FAIL, "m", 3.0, 1.0, 0.5, origin="check", federate="x"
    )
    assert check.error == 2.0 and check.margin == 0.25 and not check.passed
    zero = Finding("pos", "position", Verdict.PASS, "m", value=0.0, tolerance=0.1)
    over = Finding("pos", "position", Verdict.FAIL, "m", value=math.inf, tolerance=0.1)
    info = Finding("v", "velocity", Verdict.NOT_COMPARABLE, "m/s", binding=False)
    print(f"margins: zero diff {zero.margin}, inf diff {over.margin}")
    assert zero.margin == math.inf and over.margin == 0.0
    assert info.passed and info.kind == "info" and info.margin is None
    deg = Finding("att", "attitude", Verdict.PASS, "deg", value=0.1, tolerance=0.1)
    assert deg.value_si == pytest.approx(0.1 * math.pi / 180, rel=1e-15)


def _jeod_result_set(data: Path) -> ResultSet:
    d = data / "jeod"
    a = import_jeod_csv(d / "RUN_3B_log_state_ASCII.csv", "RUN_3B")
    b = import_jeod_csv(d / "RUN_3B_log_state_ASCII.csv", "RUN_3B")
    b.columns["r_j2000_z_m"] = b.columns["r_j2000_z_m"] + 0.25 * np.sin(b.t / 900)
    c9 = import_jeod_csv(d / "RUN_9A_log_state_ASCII.csv", "RUN_9A")
    check = Finding(
        "TC9.attitude_equal",
        "9C = 9A",
        Verdict.PASS,
        "rad",
        1e-13,
        0.0,
        1e-12,
        origin="check",
        scenarios=("RUN_9A", "RUN_9C"),
        federate="reference",
        times_s=np.array([0.0, 60.0]),
        traces={"angle": np.array([0.0, math.nan])},
    )
    return ResultSet(
        [compare_logs(a, b), compare_logs(c9, c9)],
        checks=[check],
        not_run=[("RUN_3A", "GGM05C not found")],
        failures=[Failure("import", "RUN_8A jeod", "bad cell", 2, "RUN_8A")],
        notes=["a note"],
        title="t",
    )


def test_result_set_json_round_trip_and_tidy_rows(data: Path):
    rs = _jeod_result_set(data)
    doc = _strict(rs.to_json())
    back = ResultSet.from_dict(doc)
    assert back.to_dict() == doc, "to_dict(from_dict(doc)) must give doc back"
    assert [c.verdict for c in back.comparisons] == [c.verdict for c in rs.comparisons]
    assert back.exit_code() == rs.exit_code() == 2 and back.verdict == Verdict.FAIL
    rows = list(rs.rows())
    n = sum(len(c.findings) for c in rs.comparisons) + 1
    print(f"{len(rows)} tidy rows ({n} expected); verdict {rs.verdict}, exit {rs.exit_code()}")
    assert len(rows) == n and all(tuple(r) == ROW_COLUMNS for r in rows)
    pos = next(r for r in rows if r["scenario"] == "RUN_3B" and r["criterion"] == "pos_j2000")
    assert pos["verdict"] == "FAIL" and 0.2 < pos["value"] <= 0.25 and pos["tolerance"] == 0.1
    chk = rows[-1]
    assert (chk["a"], chk["origin"], chk["criteria_set"]) == ("reference", "check", "TC9")
    assert doc["failures"][0]["exit_code"] == 2 and doc["not_run"][0]["scenario"] == "RUN_3A"
    assert doc["analytic_checks"][0]["traces"]["angle"] == [0.0, "nan"]
    assert diff_rows(rs, back) == []


def test_result_set_to_arrow(data: Path):
    rs = _jeod_result_set(data)
    table = rs.to_arrow()
    print(table.schema)
    assert table.num_rows == len(list(rs.rows())) and table.column_names == list(ROW_COLUMNS)
    vals = table.column("value").to_pylist()
    nc = [r["value"] is None for r in rs.rows()]
    assert [math.isnan(v) for v in vals] == nc  # absent values are NaN in the table
    assert str(table.schema.field("value").type) == "double"


def test_diff_rows_sees_a_changed_verdict_and_value(data: Path):
    rs = _jeod_result_set(data)
    other = ResultSet.from_dict(rs.to_dict())
    f = other.comparisons[0].findings[0]
    f.value = f.value * (1 + 1e-12)
    f.verdict = Verdict.FAIL if f.verdict != Verdict.FAIL else Verdict.PASS
    diffs = diff_rows(rs, other)
    print("\n".join(diffs))
    assert len(diffs) == 2 and "verdict" in diffs[0] + diffs[1]
    assert diff_rows(rs, other, rtol=1e-9) == [d for d in diffs if "verdict" in d]
    other.comparisons.pop()
    assert any(d.startswith("only before") for d in diff_rows(rs, other))


def test_comparison_verdicts():
    def comp(*verdicts, peer=False):
        fs = [Finding(f"c{i}", "", v) for i, v in enumerate(verdicts)]
        return Comparison("RUN_2", "TC2", "", "a", "b", {}, fs, peer=peer)

    assert comp(Verdict.PASS, Verdict.PASS).verdict == Verdict.PASS
    assert comp(Verdict.PASS, Verdict.NOT_COMPARABLE).verdict == Verdict.INCOMPLETE
    assert comp(Verdict.FAIL, Verdict.NOT_COMPARABLE).verdict == Verdict.FAIL
    assert comp().verdict == Verdict.INCOMPLETE  # no pass criterion: never a PASS
    assert comp(Verdict.NOT_COMPARABLE, peer=True).acceptable
    assert not comp(Verdict.FAIL, peer=True).acceptable
    assert not comp(Verdict.NOT_COMPARABLE).acceptable
    assert ResultSet([comp(Verdict.PASS)]).exit_code() == 0
    assert ResultSet([comp(Verdict.PASS)], not_run=[("X", "y")]).exit_code() == 1
    assert ResultSet().exit_code() == 1  # nothing compared is not a pass
    rs = ResultSet([comp(Verdict.PASS)], failures=[Failure("run", "x", "m", 3)])
    assert rs.exit_code() == 3
