"""Review findings on the comparison: run coverage (a truncated log never passes; sampled
imports are noted) and the logs' time references."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from dyncomp.compare import NOT_COMPARABLE, PASS, compare_logs
from dyncomp.compare.cli import main_compare
from dyncomp.federates import run_federate
from dyncomp.importers import import_jeod_csv
from dyncomp.logio import FederateLog, write_log


@pytest.fixture(scope="module")
def run2() -> FederateLog:
    """RUN_2 on the analytic (Kepler + pyerfa) federate: 481 rows, 0-28,800 s."""
    log = run_federate("RUN_2", "analytic")
    assert len(log) == 481 and log.t[-1] == 28800.0
    return log


def _rows(log: FederateLog, keep: np.ndarray) -> FederateLog:
    return FederateLog(
        columns={k: v[keep] for k, v in log.columns.items()}, meta=dict(log.meta), source="cut"
    )


def test_truncated_log_is_incomplete(run2: FederateLog, tmp_path: Path, capsys):
    assert compare_logs(run2, run2).passed
    cut = _rows(run2, np.arange(3))
    res = compare_logs(run2, cut)
    print(res.summary_line())
    for r in res.pass_results:
        print(f"  {r.id}: {r.status} ({r.reason}); value {r.value}")
        assert r.status == NOT_COMPARABLE
        assert r.reason == "common rows cover 0-120 s of 0-28800 s"
    assert res.status == "INCOMPLETE" and res.exit_code() == 1
    assert any(n == "INCOMPLETE: common rows cover 0-120 s of 0-28800 s" for n in res.notes)
    pa_, pb = tmp_path / "full.parquet", tmp_path / "cut.csv"
    write_log(run2, pa_)
    write_log(cut, pb)
    assert main_compare([str(pa_), str(pb)]) == 1
    assert "INCOMPLETE" in capsys.readouterr().out
    # the start missing, and one row missing in the middle
    late = _rows(run2, np.arange(5, 481))
    assert "cover 300-28800 s" in compare_logs(run2, late).pass_results[0].reason
    hole = _rows(run2, np.r_[0:200, 201:481])
    r = compare_logs(hole, run2).pass_results[0]
    print(f"one row missing: {r.reason}")
    assert r.status == NOT_COMPARABLE and "miss 11940-12060 s" in r.reason


def test_sampled_peer_is_noted_and_must_be_matched(data: Path, tmp_path: Path):
    src = data / "jeod" / "RUN_9A_log_state_ASCII.csv"
    assert src.is_file(), f"reference JEOD file missing: {src}"
    j = import_jeod_csv(src, "RUN_9A")
    n = len(j)
    res = compare_logs(j, j)
    print(res.summary_line(), res.notes)
    assert res.passed
    assert any(f"peer log sampled: {n} of 481 rows" in x for x in res.notes)
    # the sampled log compared with itself minus one of its rows: not every sampled row common
    short = _rows(j, np.r_[0:10, 11:n])
    res = compare_logs(j, short)
    r = res.pass_results[0]
    print(f"sampled log minus a row: {r.reason}")
    assert r.status == NOT_COMPARABLE
    assert r.reason.startswith(f"common rows cover {n - 1} of the {n} rows of the sampled log A")
    # a JEOD file cut to its first three rows is not marked sampled: incomplete
    lines = src.read_text().splitlines()
    cut = tmp_path / "RUN_9A_log_state_ASCII.csv"
    cut.write_text("\n".join(lines[:4]) + "\n")
    res = compare_logs(j, import_jeod_csv(cut, "RUN_9A"))
    print(res.summary_line())
    assert res.status == "INCOMPLETE"
    assert res.pass_results[0].reason == "common rows cover 0-120 s of 0-28800 s"


@pytest.mark.parametrize(
    ("key", "value", "why"),
    [
        ("epoch_utc", "2007-11-20T00:00:01Z", "epoch_utc 2007-11-20T00:00:00Z (A) vs "),
        ("tai_minus_utc_s", 33.0, "tai_minus_utc_s 32.0 (A) vs 33.0 (B)"),
        ("ut1_minus_utc_s", -0.468, "ut1_minus_utc_s"),
    ],
)
def test_different_time_references_are_not_comparable(run2, key, value, why, tmp_path, capsys):
    other = FederateLog(columns=dict(run2.columns), meta=dict(run2.meta), source="other")
    other.meta[key] = value
    res = compare_logs(run2, other)
    print(f"{key} = {value!r}: {res.summary_line()}; {res.results[0].reason}")
    assert res.status == "INCOMPLETE" and res.exit_code() == 1
    for r in res.results:
        assert r.status == NOT_COMPARABLE and why in r.reason
        assert r.reason.startswith("time references differ: ")
    pa_, pb = tmp_path / "a.parquet", tmp_path / "b.parquet"
    write_log(run2, pa_)
    write_log(other, pb)
    assert main_compare([str(pa_), str(pb)]) == 1
    capsys.readouterr()


def test_equal_time_references_in_other_spellings_compare(run2: FederateLog):
    other = FederateLog(columns=dict(run2.columns), meta=dict(run2.meta), source="other")
    other.meta["epoch_utc"] = "2007-11-20T00:00:00.000Z"
    other.meta["ut1_minus_utc_s"] = -0.469  # run2 has 32.0 + (-32.469) = -0.4690000000000012
    res = compare_logs(run2, other)
    print(
        f"epoch spelled with .000, UT1-UTC -0.469 vs {run2.meta['ut1_minus_utc_s']!r}: "
        f"{res.summary_line()}"
    )
    assert res.passed and all(r.status == PASS for r in res.pass_results)
