"""Log interchange: bit-exact round trips and validation messages naming file, row, column."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from dyncomp import DyncompInputError
from dyncomp.compare.cli import main_compare
from dyncomp.logio import (
    COLUMNS,
    FederateLog,
    read_log,
    sidecar_path,
    write_log,
)


def _meta(scenario: str = "RUN_2") -> dict:
    return {
        "schema_version": 1,
        "federate": "test",
        "federate_version": "0",
        "scenario": scenario,
        "epoch_utc": "2007-11-20T00:00:00Z",
        "tai_minus_utc_s": 32.0,
        "ut1_minus_utc_s": -0.469,
        "models": {"gravity": "point mass"},
        "euler_sequences": {"lvlh": "pitch_yaw_roll", "j2000": "roll_pitch_yaw"},
        "constants": {"mu_earth_m3ps2": 3.986004415e14, "r_eq_earth_m": 6378137.0},
        "constants_end": {"mu_earth_m3ps2": 3.986004415e14, "r_eq_earth_m": 6378137.0},
    }


def _log(n: int = 7) -> FederateLog:
    rng = np.random.default_rng(7)
    cols = {"t_s": np.arange(n) * 60.0}
    for c in ("r_j2000", "v_j2000"):
        unit = "m" if c[0] == "r" else "mps"
        for ax in "xyz":
            cols[f"{c}_{ax}_{unit}"] = rng.normal(size=n) * 1e6
    cols["rho_kgpm3"] = np.abs(rng.normal(size=n)) * 1e-12
    cols["x_my_extra"] = rng.normal(size=n)
    # awkward values: -0, tiny, huge, many digits
    cols["r_j2000_x_m"][0] = -0.0
    cols["r_j2000_y_m"][1] = 5e-324
    cols["r_j2000_z_m"][2] = 1.7976931348623157e308
    cols["v_j2000_x_mps"][3] = 0.1 + 0.2
    return FederateLog(columns=cols, meta=_meta())


@pytest.mark.parametrize("suffix", [".parquet", ".csv"])
def test_round_trip_bit_identical(tmp_path: Path, suffix: str):
    log = _log()
    p = tmp_path / f"run{suffix}"
    write_log(log, p)
    back = read_log(p)
    assert back.meta == log.meta
    assert set(back.columns) == set(log.columns)
    worst = 0
    for name, v in log.columns.items():
        w = back.columns[name]
        same = v.view(np.uint64) == w.view(np.uint64)
        worst = max(worst, int((~same).sum()))
        assert same.all(), name
    print(f"{suffix}: {len(log.columns)} columns x {len(log)} rows, {worst} bit differences")
    if suffix == ".csv":
        assert sidecar_path(p).is_file()
    # no temporary files left behind
    assert sorted(x.name for x in tmp_path.iterdir()) == sorted(
        [p.name] + ([sidecar_path(p).name] if suffix == ".csv" else [])
    )


def test_failed_write_leaves_old_file(tmp_path: Path):
    p = tmp_path / "run.parquet"
    write_log(_log(), p)
    before = p.read_bytes()
    bad = _log()
    bad.columns["rho_kgpm3"][2] = math.nan
    with pytest.raises(DyncompInputError):
        write_log(bad, p)
    assert p.read_bytes() == before
    assert [x.name for x in tmp_path.iterdir()] == ["run.parquet"]


def test_schema_is_data():
    # every schema column carries a group, unit and frame; units are part of the names
    assert COLUMNS["r_j2000_x_m"][1] == "m"
    assert COLUMNS["rho_kgpm3"][1] == "kg/m^3"
    assert COLUMNS["q_j2000_body_s"][1] == "1"
    assert len([c for c in COLUMNS if c.startswith("P_")]) == 9


# ---------------------------------------------------------------- bad files


def _write_csv(tmp_path: Path, text: str, meta: dict | None = None, name="bad.csv") -> Path:
    p = tmp_path / name
    p.write_text(text)
    sidecar_path(p).write_text(json.dumps(meta or _meta()))
    return p


HEAD = "t_s,r_j2000_x_m,r_j2000_y_m,r_j2000_z_m\n"


def _rows(n=4, start=0):
    return "".join(f"{60.0 * i},{1.0 + i},{2.0},{3.0}\n" for i in range(start, start + n))


CASES = {
    # name: (csv text, substrings the message must contain)
    "nan": (HEAD + _rows(2) + "120.0,nan,2.0,3.0\n", ["row 3", "r_j2000_x_m", "t = 120.0"]),
    "inf": (HEAD + _rows(3) + "180.0,1.0,inf,3.0\n", ["row 4", "r_j2000_y_m", "not finite"]),
    "non_numeric": (HEAD + _rows(1) + "60.0,1.0,abc,3.0\n", ["row 2", "r_j2000_y_m", "'abc'"]),
    "truncated": (HEAD + _rows(3) + "180.0,4.0", ["row 4", "truncated"]),
    "non_monotonic": (HEAD + _rows(3) + "100.0,1,2,3\n", ["row 4", "t_s", "decreasing"]),
    "duplicate": (HEAD + _rows(3) + "120.0,1,2,3\n", ["row 4", "t_s", "duplicate"]),
    "wrong_unit_time": (
        "t_ms,r_j2000_x_m,r_j2000_y_m,r_j2000_z_m\n" + _rows(2),
        ["'t_ms'", "'t_s'", "wrong unit"],
    ),
    "wrong_unit_km": (
        "t_s,r_j2000_x_km,r_j2000_y_km,r_j2000_z_km\n" + _rows(2),
        ["'r_j2000_x_km'", "'r_j2000_x_m'", "unit m"],
    ),
    "unknown_column": (HEAD.strip() + ",foo_bar\n" + "0,1,2,3,4\n", ["'foo_bar'", "x_"]),
    "missing_column": (
        "t_s,r_j2000_x_m,r_j2000_y_m\n0,1,2\n60,1,2\n",
        ["'r_j2000_z_m'", "missing", "position"],
    ),
    "missing_time": ("r_j2000_x_m,r_j2000_y_m,r_j2000_z_m\n1,2,3\n", ["'t_s'", "missing"]),
    "garbage": (HEAD + _rows(2) + "\x00\x01\x02garbage\xff\n", ["row 3", "NUL"]),
    "empty": ("", ["empty"]),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_csv_read_log_and_cli(tmp_path: Path, case: str, capsys):
    text, want = CASES[case]
    p = _write_csv(tmp_path, text)
    with pytest.raises(DyncompInputError) as ei:
        read_log(p)
    msg = str(ei.value)
    print(f"{case}: {msg}")
    assert str(p) in msg
    for w in want:
        assert w in msg, (w, msg)
    good = tmp_path / "good.parquet"
    write_log(_log(), good)
    assert main_compare([str(good), str(p), "--criteria", "TC2"]) == 2
    err = capsys.readouterr().err
    assert str(p) in err and want[0] in err


def test_bad_metadata(tmp_path: Path):
    m = _meta()
    m["colour"] = "blue"
    p = _write_csv(tmp_path, HEAD + _rows(2), m)
    with pytest.raises(DyncompInputError, match=r"bad\.csv.*unknown key\(s\) colour"):
        read_log(p)
    m = _meta()
    del m["epoch_utc"]
    p = _write_csv(tmp_path, HEAD + _rows(2), m, "b2.csv")
    with pytest.raises(DyncompInputError, match=r"b2\.csv.*missing required key\(s\) epoch_utc"):
        read_log(p)
    m = _meta()
    m["euler_sequences"]["j2000"] = "roll_roll_roll"
    p = _write_csv(tmp_path, HEAD + _rows(2), m, "b3.csv")
    with pytest.raises(DyncompInputError, match=r"euler_sequences\.j2000"):
        read_log(p)
    p = tmp_path / "nometa.csv"
    p.write_text(HEAD + _rows(2))
    with pytest.raises(DyncompInputError, match=r"nometa\.meta\.json not found"):
        read_log(p)


def _raw_parquet_error(path: Path, table: pa.Table) -> str:
    """Write ``table`` behind write_log's back (valid metadata) and return read_log's error."""
    pq.write_table(table.replace_schema_metadata({b"dyncomp": json.dumps(_meta()).encode()}), path)
    with pytest.raises(DyncompInputError) as ei:
        read_log(path)
    print(ei.value)
    return str(ei.value)


def test_bad_parquet(tmp_path: Path, capsys):
    good = tmp_path / "good.parquet"
    write_log(_log(), good)
    data = good.read_bytes()
    cut = tmp_path / "cut.parquet"
    cut.write_bytes(data[: len(data) // 2])
    with pytest.raises(DyncompInputError, match=r"cut\.parquet.*truncated or garbled"):
        read_log(cut)
    assert main_compare([str(good), str(cut)]) == 2
    assert "cut.parquet" in capsys.readouterr().err
    # NaN inside a Parquet file
    t = pa.table({"t_s": [0.0, 60.0, 120.0], "rho_kgpm3": [1e-12, float("nan"), 1e-12]})
    msg = _raw_parquet_error(tmp_path / "nan.parquet", t)
    assert "row 2" in msg and "rho_kgpm3" in msg
    # string column: the column and its type are named (no row: every row of it is wrong)
    t = pa.table({"t_s": [0.0, 60.0], "rho_kgpm3": ["a", "b"]})
    msg = _raw_parquet_error(tmp_path / "str.parquet", t)
    assert "str.parquet" in msg and "column 'rho_kgpm3': type string" in msg
    assert "row 1" not in msg
    # a duplicated column name is named as such, not "truncated or garbled"
    t = pa.Table.from_arrays(
        [pa.array([0.0, 60.0]), pa.array([1e-12, 1e-12]), pa.array([1e-12, 2e-12])],
        names=["t_s", "rho_kgpm3", "rho_kgpm3"],
    )
    msg = _raw_parquet_error(tmp_path / "dup.parquet", t)
    assert "duplicate column 'rho_kgpm3'" in msg and "truncated or garbled" not in msg
    # no metadata
    t = pa.table({"t_s": [0.0, 60.0]})
    nm = tmp_path / "nometa.parquet"
    pq.write_table(t, nm)
    with pytest.raises(DyncompInputError, match="no 'dyncomp' entry"):
        read_log(nm)


def test_binary_garbage(tmp_path: Path, capsys):
    p = tmp_path / "noise.csv"
    p.write_bytes(bytes(range(256)) * 4)
    sidecar_path(p).write_text(json.dumps(_meta()))
    with pytest.raises(DyncompInputError) as ei:
        read_log(p)
    print(ei.value)
    assert "noise.csv" in str(ei.value)
    assert main_compare([str(p), str(p)]) == 2
    assert "noise.csv" in capsys.readouterr().err


def test_scalar_lists_may_be_partial_but_vectors_not(tmp_path: Path):
    n = 3
    log = FederateLog(
        columns={"t_s": np.arange(n) * 60.0, "inc_rad": np.ones(n), "gast_rad": np.ones(n)},
        meta=_meta(),
    )
    p = tmp_path / "partial.parquet"
    write_log(log, p)
    assert set(read_log(p).columns) == {"t_s", "inc_rad", "gast_rad"}
    log.columns["T_j2000_body_00"] = np.ones(n)
    with pytest.raises(DyncompInputError, match="'T_j2000_body_01': missing"):
        write_log(log, p)
