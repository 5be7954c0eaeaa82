"""Review findings on the JEOD importer: unknown scenarios, real line numbers, duplicate header
columns, the sampled-file marker, one common-time helper."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from dyncomp import DyncompInputError
from dyncomp.compare.align import common_time_indices
from dyncomp.importers import import_jeod_csv, jeod, merge_logs
from dyncomp.importers.cli import main_import


def _file(data: Path, name: str) -> Path:
    p = data / "jeod" / name
    assert p.is_file(), f"reference JEOD file missing: {p}"
    return p


def test_unknown_scenario_is_refused(data: Path, tmp_path: Path, capsys):
    src = _file(data, "RUN_8A_log_state_ASCII.csv")
    with pytest.raises(DyncompInputError) as ei:
        import_jeod_csv(src, "RUN_NOPE")
    msg = str(ei.value)
    print(msg)
    assert "'RUN_NOPE' is not in the catalogue" in msg and "RUN_8A" in msg and "FULL" in msg
    with pytest.raises(DyncompInputError, match="did you mean 'RUN_8A'"):
        import_jeod_csv(src, "run_8a")
    out = tmp_path / "x.parquet"
    assert main_import(["jeod-csv", str(src), "--scenario", "RUN_NOPE", "--out", str(out)]) == 2
    assert "RUN_NOPE" in capsys.readouterr().err
    assert not out.exists()


def test_line_numbers_count_blank_lines(data: Path, tmp_path: Path):
    lines = _file(data, "RUN_8A_log_state_ASCII.csv").read_text().splitlines()
    head = lines[0].split(",")
    row = lines[3].split(",")
    row[head.index("q_s")] = "bad"
    # header, blank, data row 1, blank, blank, data row 2, data row 3 (bad) ...
    text = [lines[0], "", lines[1], "", "", lines[2], ",".join(row), *lines[4:]]
    p = tmp_path / "RUN_8A_log_state_ASCII.csv"
    p.write_text("\n".join(text) + "\n")
    with pytest.raises(DyncompInputError) as ei:
        import_jeod_csv(p, "RUN_8A")
    print(ei.value)
    assert "line 7 (data row 3), column 'q_s': 'bad' is not a number" in str(ei.value)
    # blank lines themselves are harmless
    row[head.index("q_s")] = lines[3].split(",")[head.index("q_s")]
    text[6] = ",".join(row)
    p.write_text("\n".join(text) + "\n")
    assert len(import_jeod_csv(p, "RUN_8A")) == len(lines) - 1


def test_duplicate_header_column_is_refused(data: Path, tmp_path: Path):
    lines = _file(data, "RUN_8A_log_state_ASCII.csv").read_text().splitlines()
    head = lines[0].split(",")
    j = head.index("r_y")
    head[j] = "r_x"  # r_x twice: the set of names is still that of a state log minus r_y
    rows = [ln.split(",") for ln in lines[1:]]
    # add the missing r_y at the end so that the name set equals the state header exactly
    p = tmp_path / "dup.csv"
    p.write_text("\n".join([",".join([*head, "r_y"])] + [",".join([*r, r[j]]) for r in rows]))
    with pytest.raises(DyncompInputError) as ei:
        import_jeod_csv(p, "RUN_8A")
    print(ei.value)
    assert "column 'r_x' appears twice" in str(ei.value) and "dup.csv" in str(ei.value)


def test_sampled_files_are_marked_and_truncated_ones_not(data: Path, tmp_path: Path):
    src = _file(data, "RUN_9A_log_state_ASCII.csv")
    log = import_jeod_csv(src, "RUN_9A")
    samp = log.meta["import"]["sampling"]
    print(f"sampling: {samp}")
    assert samp["rows"] == len(log) and samp["rows_full"] == 481
    assert samp["windows_s"][0][0] == 0.0 and samp["windows_s"][-1][1] == 28800.0
    assert len(samp["windows_s"]) == 5
    # the first three data rows only: not a window sample of the run (it stops at 120 s)
    lines = src.read_text().splitlines()
    cut = tmp_path / "cut.csv"
    cut.write_text("\n".join(lines[:4]) + "\n")
    assert "sampling" not in import_jeod_csv(cut, "RUN_9A").meta["import"]
    # a merge of sampled files is sampled, with its own row count
    rnp = import_jeod_csv(_file(data, "RUN_6B_log_Earth_RNP_ascii.csv"), "RUN_6B")
    st = import_jeod_csv(_file(data, "RUN_6B_log_state_ASCII.csv"), "RUN_6B")
    m = merge_logs(st, rnp)
    print(f"merged sampling: {m.meta['import']['sampling']}")
    assert m.meta["import"]["sampling"]["rows"] == len(m)


def test_one_common_time_helper():
    assert not hasattr(jeod, "_same_times")
    assert jeod.common_time_indices is common_time_indices
    ta = np.array([0.0, 60.0, 120.0, 180.0 + 5e-10, 240.0])
    tb = np.array([-60.0, 0.0, 120.0, 180.0, 300.0])
    ia, ib = common_time_indices(ta, tb)
    print(f"common: {ia.tolist()} / {ib.tolist()}")
    assert ia.tolist() == [0, 2, 3] and ib.tolist() == [1, 2, 3]
    ia, ib = common_time_indices(tb, ta)
    assert ia.tolist() == [1, 2, 3] and ib.tolist() == [0, 2, 3]
