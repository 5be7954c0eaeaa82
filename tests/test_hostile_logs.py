"""Regression tests of issue 8 (hostile input), the log-reading half: each defect by its name.

Every bad input runs the real command line (a subprocess: ``python -m dyncomp.cli``) and must
exit 2 with one message naming the file (and row / line / column where they apply), with no
traceback and no RuntimeWarning on stderr.
"""

from __future__ import annotations

import hashlib
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from dyncomp import DyncompInputError
from dyncomp.catalogue import load_scenario
from dyncomp.catalogue.io import clean_stale_temps, write_bytes_atomic
from dyncomp.importers.jeod import import_jeod_csv
from dyncomp.logio import (
    PARQUET_HASH_KEY,
    QUAT_NORM_TOL,
    content_sha256,
    read_log,
    sidecar_path,
    write_log,
)

STATE = "RUN_6B_log_state_ASCII.csv"


def cli(*args: str, timeout: float = 120) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONWARNINGS="default")
    return subprocess.run(
        [sys.executable, "-m", "dyncomp.cli", *map(str, args)],
        capture_output=True,
        text=True,
        timeout=timeout,
        env=env,
    )


def assert_input_error(r: subprocess.CompletedProcess, *want: str) -> str:
    """Exit 2, one clean message containing every ``want``, no traceback or warning."""
    err = r.stderr
    print(f"exit {r.returncode}: {err.strip()}")
    assert r.returncode == 2, (r.returncode, err, r.stdout[-500:])
    assert "Traceback" not in err and "Warning" not in err, err
    for w in want:
        assert w in err, (w, err)
    return err


@pytest.fixture(scope="module")
def state_log(data):
    return import_jeod_csv(data / "jeod" / STATE, "RUN_6B")


@pytest.fixture()
def good(tmp_path, state_log) -> Path:
    """A valid Parquet log of JEOD's RUN_6B state rows (the B side of the comparisons)."""
    p = tmp_path / "good.parquet"
    write_log(state_log, p)
    return p


def write_raw_parquet(path: Path, columns: dict, meta: dict) -> Path:
    """A Parquet log as another writer could make it: no validation, a correct content hash
    and page checksums, so only the validation layer stands between it and the comparison."""
    raw = json.dumps(meta).encode()
    arrays = [(k, np.asarray(v, dtype=np.float64)) for k, v in columns.items()]
    t = pa.table(dict(arrays)).replace_schema_metadata(
        {b"dyncomp": raw, PARQUET_HASH_KEY: content_sha256(raw, arrays).encode()}
    )
    pq.write_table(t, path, write_page_checksum=True)
    return path


def write_raw_csv(path: Path, columns: dict, meta: dict, prefix: bytes = b"") -> Path:
    names = list(columns)
    lines = [",".join(names)] + [
        ",".join(repr(float(columns[n][i])) for n in names) for i in range(len(columns["t_s"]))
    ]
    path.write_bytes(prefix + ("\n".join(lines) + "\n").encode())
    sidecar_path(path).write_text(json.dumps(meta))
    return path


def _meta(log, **edit) -> dict:
    m = json.loads(json.dumps(log.meta))
    for k, v in edit.items():
        m[k] = v
    return m


# ---------------------------------------------------------------------------------- D1


def test_D1_jeod_csv_header_without_rows(tmp_path, data):
    src = (data / "jeod" / STATE).read_text().splitlines()
    f = tmp_path / STATE
    f.write_text(src[0] + "\n")
    r = cli("import", "jeod-csv", f, "--scenario", "RUN_6B", "--out", tmp_path / "o.parquet")
    assert_input_error(r, str(f), "line 1", "no data rows")
    assert not (tmp_path / "o.parquet").exists()


# ---------------------------------------------------------------------------------- D2


def _annotated(data, tmp_path, unit_of: dict[str, tuple[str, float]]) -> Path:
    """JEOD's state file with ``{unit}`` annotations; values divided by the factor so that the
    file holds the same physical numbers in those units."""
    lines = (data / "jeod" / STATE).read_text().splitlines()
    head = lines[0].split(",")
    rows = [ln.split(",") for ln in lines[1:]]
    for j, h in enumerate(head):
        if h in unit_of:
            unit, factor = unit_of[h]
            head[j] = f"{h} {{{unit}}}"
            for r in rows:
                r[j] = repr(float(r[j]) / factor)
    f = tmp_path / STATE
    f.write_text("\n".join([",".join(head)] + [",".join(r) for r in rows]) + "\n")
    return f


def test_D2_trick_units_are_converted_and_recorded(tmp_path, data, state_log):
    units = {f"r_{c}": ("km", 1e3) for c in "xyz"}
    units |= {f"v_{c}": ("km/s", 1e3) for c in "xyz"}
    units |= {"t": ("s", 1.0), "q_s": ("1", 1.0), "w_x": ("d/s", np.pi / 180)}
    f = _annotated(data, tmp_path, units)
    out = tmp_path / "o.parquet"
    r = cli("import", "jeod-csv", f, "--scenario", "RUN_6B", "--out", out)
    assert r.returncode == 0, r.stderr
    log = read_log(out)
    worst_r = np.max(np.abs(log.vec("r_j2000", "m") - state_log.vec("r_j2000", "m")))
    worst_w = np.max(np.abs(log.columns["w_body_x_radps"] - state_log.columns["w_body_x_radps"]))
    print(f"km -> m: max |diff| {worst_r:.3e} m; deg/s -> rad/s: {worst_w:.3e} rad/s")
    assert worst_r <= 1e-9 * 7e6 and worst_w <= 1e-15
    rec = {c["column"]: c for c in log.meta["import"]["unit_conversions"]}
    assert set(rec) == {"r_x", "r_y", "r_z", "v_x", "v_y", "v_z", "w_x"}  # t {s}, q_s {1}: same
    assert rec["r_x"]["factor"] == 1000.0 and rec["r_x"]["from_unit"] == "km"
    assert abs(rec["w_x"]["factor"] - np.pi / 180) < 1e-18
    assert any("r_x km -> m (x 1000.0)" in c for c in log.meta["import"]["conversions"])
    assert not any("units already SI" in c for c in log.meta["import"]["conversions"])


@pytest.mark.parametrize(
    "unit,why", [("furlong", "is not one dyncomp"), ("s", "cannot be converted")]
)
def test_D2_unknown_or_wrong_unit_is_refused(tmp_path, data, unit, why):
    f = _annotated(data, tmp_path, {"r_y": (unit, 1.0)})
    r = cli("import", "jeod-csv", f, "--scenario", "RUN_6B", "--out", tmp_path / "o.parquet")
    assert_input_error(r, str(f), "column 3 'r_y'", f"unit {unit!r}", why)


# ---------------------------------------------------------------------------------- D3


@pytest.mark.parametrize(
    "epoch", ["2007-13-45T00:00:00Z", "2007-11-20T24:00:00Z", "0000-11-20T00:00:00Z"]
)
def test_D3_impossible_epoch_is_an_input_error(tmp_path, state_log, good, epoch):
    bad = write_raw_parquet(
        tmp_path / "a.parquet", state_log.columns, _meta(state_log, epoch_utc=epoch)
    )
    r = cli("compare", bad, good)
    assert_input_error(r, str(bad), "epoch_utc", epoch)


# ---------------------------------------------------------------------------------- D4


@pytest.mark.parametrize(
    "unset,want",
    [
        ("a string", "unset_at_t0: expected an object"),
        ({"time_s": "zero", "columns": []}, "unset_at_t0.time_s"),
        ({"time_s": 0.0, "columns": ["t_s"]}, "time column t_s cannot be flagged"),
        ({"time_s": 0.0, "columns": "a_j2000_x_mps2"}, "unset_at_t0.columns"),
        ({"time_s": 0.0, "columns": ["rho_kgpm3"]}, "'rho_kgpm3' is not a column of this log"),
    ],
)
def test_D4_unset_at_t0_is_validated(tmp_path, state_log, good, unset, want):
    meta = _meta(state_log)
    meta["import"]["unset_at_t0"] = unset
    bad = write_raw_parquet(tmp_path / "a.parquet", state_log.columns, meta)
    assert_input_error(cli("compare", bad, good), str(bad), want)


# ---------------------------------------------------------------------------------- D7


def test_D7_all_zero_quaternion_is_refused_naming_row_and_column(tmp_path, state_log, good):
    cols = {k: v.copy() for k, v in state_log.columns.items() if not k.startswith("T_j2000_body")}
    for c in "sxyz":
        cols[f"q_j2000_body_{c}"][3] = 0.0
    bad = write_raw_csv(tmp_path / "a.csv", cols, _meta(state_log))
    assert_input_error(cli("compare", bad, good), str(bad), "row 4", "q_j2000_body_s", "norm 0.0")


def test_non_unit_quaternion_and_non_rotation_matrix_are_refused(tmp_path, state_log, good):
    cols = {k: v.copy() for k, v in state_log.columns.items()}
    for c in "sxyz":
        cols[f"q_j2000_body_{c}"][5] *= 1 + 10 * QUAT_NORM_TOL
    bad = write_raw_parquet(tmp_path / "q.parquet", cols, _meta(state_log))
    assert_input_error(cli("compare", bad, good), "row 6", "quaternion norm")
    cols = {k: v.copy() for k, v in state_log.columns.items()}
    cols["T_j2000_body_01"][2] += 1e-3
    bad = write_raw_parquet(tmp_path / "T.parquet", cols, _meta(state_log))
    assert_input_error(cli("compare", bad, good), "row 3", "T_j2000_body", "not a rotation")


# ---------------------------------------------------------------------------------- D8


def test_D8_invalid_utf8_in_a_parquet_column_name(tmp_path, state_log, good):
    cols = dict(state_log.columns)
    cols["x_extraname"] = np.zeros(len(state_log))
    p = tmp_path / "a.parquet"
    write_log(type(state_log)(columns=cols, meta=state_log.meta), p)
    raw = p.read_bytes()
    assert raw.count(b"x_extraname") >= 1
    p.write_bytes(raw.replace(b"x_extraname", b"x_\xff\xfetraname"))
    assert_input_error(cli("compare", p, good), str(p))
    with pytest.raises(DyncompInputError):
        read_log(p)


# ---------------------------------------------------------------------------------- D9


def _data_page_ranges(path: Path) -> list[tuple[int, int]]:
    md = pq.ParquetFile(path).metadata
    out = []
    for rg in range(md.num_row_groups):
        for c in range(md.num_columns):
            cc = md.row_group(rg).column(c)
            start = cc.dictionary_page_offset or cc.data_page_offset
            out.append((start, start + cc.total_compressed_size))
    return out


def test_D9_single_bit_flips_in_data_pages_are_input_errors(tmp_path, good):
    raw = good.read_bytes()
    ranges = _data_page_ranges(good)
    rng = np.random.default_rng(9)
    ref = read_log(good)
    caught = accepted_same = 0
    changed = []
    first_refused = None
    for k in range(300):
        a, b = ranges[rng.integers(len(ranges))]
        pos = int(rng.integers(a, b))
        flipped = bytearray(raw)
        flipped[pos] ^= 1 << int(rng.integers(8))
        p = tmp_path / f"flip{k}.parquet"
        p.write_bytes(bytes(flipped))
        try:
            back = read_log(p)
        except DyncompInputError as e:
            assert str(p) in str(e)
            caught += 1
            first_refused = first_refused or p
            continue
        same = all(np.array_equal(back.columns[c], ref.columns[c]) for c in ref.columns)
        accepted_same += same
        if not same:
            changed.append(pos)
    print(
        f"300 single bit flips in data pages: {caught} refused, {accepted_same} accepted with "
        f"identical values, {len(changed)} accepted with changed values"
    )
    # a flip the hash cannot see changes no value (page-header fields such as statistics)
    assert not changed
    assert caught + accepted_same == 300 and caught >= 240
    # and on the command line: exit 2 naming the file, never a verdict
    assert_input_error(cli("compare", first_refused, good), str(first_refused))


def test_D9_content_hash_covers_the_metadata(tmp_path, good):
    raw = good.read_bytes()
    i = raw.index(b"mu_earth_m3ps2") + len(b'mu_earth_m3ps2": ')
    assert raw[i : i + 3] == b"398", raw[i - 20 : i + 20]
    p = tmp_path / "m.parquet"
    p.write_bytes(raw[:i] + b"499" + raw[i + 3 :])
    assert_input_error(cli("compare", p, good), str(p), "content hash mismatch")


def test_D9_parquet_written_with_checksums_and_hash(good):
    md = pq.ParquetFile(good).metadata.metadata
    assert len(md[PARQUET_HASH_KEY]) == 64


def test_D9_parquet_without_hash_still_reads(tmp_path, state_log):
    """Backwards compatibility: files written before the hash existed are read."""
    t = pa.table({k: v for k, v in state_log.columns.items()}).replace_schema_metadata(
        {b"dyncomp": json.dumps(state_log.meta).encode()}
    )
    p = tmp_path / "old.parquet"
    pq.write_table(t, p)
    assert len(read_log(p)) == len(state_log)


# ------------------------------------------------------------------------ scenario hash


def test_scenario_sha256_checked_against_the_catalogue(tmp_path, state_log, good):
    right = load_scenario("RUN_6B").sha256()
    ok = write_raw_parquet(
        tmp_path / "ok.parquet", state_log.columns, _meta(state_log, scenario_sha256=right)
    )
    assert read_log(ok).meta["scenario_sha256"] == right
    zero = write_raw_parquet(
        tmp_path / "z.parquet", state_log.columns, _meta(state_log, scenario_sha256="0" * 64)
    )
    assert_input_error(cli("compare", zero, good), str(zero), "scenario_sha256", "not all zero")
    other = write_raw_parquet(
        tmp_path / "o.parquet",
        state_log.columns,
        _meta(state_log, scenario_sha256=hashlib.sha256(b"x").hexdigest()),
    )
    assert_input_error(cli("compare", other, good), "not the hash of catalogue scenario RUN_6B")


# ------------------------------------------------------------------------------ minor


def test_minor_folder_and_fifo_given_to_compare(tmp_path, good):
    d = tmp_path / "a_folder.parquet"
    d.mkdir()
    assert_input_error(cli("compare", d, good), str(d), "is a folder")
    fifo = tmp_path / "pipe.parquet"
    os.mkfifo(fifo)
    t0 = time.perf_counter()
    assert_input_error(cli("compare", good, fifo, timeout=60), str(fifo), "FIFO")
    print(f"FIFO refused in {time.perf_counter() - t0:.2f} s (no blocking open)")


def test_minor_utf8_bom_is_accepted(tmp_path, data, state_log):
    f = tmp_path / STATE
    f.write_bytes(b"\xef\xbb\xbf" + (data / "jeod" / STATE).read_bytes())
    out = tmp_path / "o.csv"
    r = cli("import", "jeod-csv", f, "--scenario", "RUN_6B", "--out", out)
    assert r.returncode == 0, r.stderr
    ours = write_raw_csv(tmp_path / "b.csv", state_log.columns, state_log.meta, b"\xef\xbb\xbf")
    back = read_log(ours)
    assert all(np.array_equal(back.columns[c], state_log.columns[c]) for c in state_log.columns)


def test_minor_import_errors_name_the_file_line_and_source_column(tmp_path, data):
    lines = (data / "jeod" / STATE).read_text().splitlines()
    cells = lines[7].split(",")
    cells[2] = "nan"  # r_y of data row 7 = line 8
    lines[7] = ",".join(cells)
    lines.insert(3, "")  # a blank line: the file's line numbers shift, data rows do not
    f = tmp_path / STATE
    f.write_text("\n".join(lines) + "\n")
    r = cli("import", "jeod-csv", f, "--scenario", "RUN_6B", "--out", tmp_path / "o.parquet")
    assert_input_error(r, str(f), "line 9 (data row 7)", "column 'r_y'", "not finite")


def test_minor_duplicate_time_in_jeod_file_names_line(tmp_path, data):
    lines = (data / "jeod" / STATE).read_text().splitlines()
    lines.insert(5, lines[4])
    f = tmp_path / STATE
    f.write_text("\n".join(lines) + "\n")
    r = cli("import", "jeod-csv", f, "--scenario", "RUN_6B", "--out", tmp_path / "o.parquet")
    assert_input_error(r, str(f), "line 6 (data row 5)", "column 't'", "duplicate time")


def test_minor_no_runtime_warning_on_degenerate_logs(tmp_path, state_log, good):
    """A log at the Earth's centre (|r| = 0: LVLH undefined, sma division by zero) passes the
    reader (finite values); the comparison must report it without numpy warnings."""
    cols = {k: v.copy() for k, v in state_log.columns.items()}
    for c in "xyz":
        cols[f"r_j2000_{c}_m"][:] = 0.0
        cols[f"v_j2000_{c}_mps"][:] = 0.0
    a = write_raw_parquet(tmp_path / "a.parquet", cols, _meta(state_log))
    r = cli("compare", a, good, "--criteria", "FULL")
    print(r.stdout[-800:])
    assert r.returncode in (1, 2) and "Warning" not in r.stderr and "Traceback" not in r.stderr


def test_minor_stale_temp_files_are_cleaned_on_next_write(tmp_path):
    dead = tmp_path / ".run.parquet.4194999.abcd_123.tmp"  # beyond Linux's pid_max
    live = tmp_path / f".run.parquet.{os.getpid()}.abcd_123.tmp"
    old_legacy = tmp_path / ".run.parquet.k2j4h5g6.tmp"
    new_legacy = tmp_path / ".other.csv.zzzzzzzz.tmp"
    foreign = tmp_path / ".someone-elses.tmp"
    for f in (dead, live, old_legacy, new_legacy, foreign):
        f.write_text("partial")
    two_hours_ago = time.time() - 7200
    os.utime(old_legacy, (two_hours_ago, two_hours_ago))
    write_bytes_atomic(tmp_path / "x.bin", b"data")
    left = sorted(p.name for p in tmp_path.iterdir())
    print(left)
    assert not dead.exists() and not old_legacy.exists()
    assert live.exists() and new_legacy.exists() and foreign.exists()
    assert clean_stale_temps(tmp_path) == []


# ------------------------------------------------------------- found by the fuzz lane


@pytest.mark.parametrize(
    "value,want",
    [
        ("1.7976931348623157e308", "quaternion norm inf"),  # was a RuntimeWarning (overflow)
        ("0.717e117043670277", "line 12"),  # was a hang: a 10**117043670277 fraction
    ],
)
def test_fuzz_ccsds_aem_edge_numbers(tmp_path, data, value, want):
    src = (data / "ccsds" / "RUN_8A_orekit_gcrf.aem.kvn").read_text().splitlines()
    first = next(i for i, ln in enumerate(src) if ln[:4].isdigit() and len(ln.split()) == 5)
    cells = src[first].split()
    cells[2] = value
    src[first] = " ".join(cells)
    f = tmp_path / "RUN_8A_orekit_gcrf.aem.kvn"
    f.write_text("\n".join(src) + "\n")
    r = cli(
        "import", "ccsds", f, "--scenario", "RUN_8A", "--out", tmp_path / "o.parquet", timeout=60
    )
    assert_input_error(r, str(f), f"line {first + 1}" if want.startswith("line") else want)
