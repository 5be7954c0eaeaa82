"""Review findings on the log IO: finite metadata, the CSV + sidecar pair, the one atomic
writer, 0-d columns and underscore numbers. (Parquet duplicate columns and the wrong-type
message: tests/test_logio.py::test_bad_parquet.)"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import numpy as np
import pytest

from dyncomp import DyncompInputError, logio
from dyncomp.catalogue import io as cio
from dyncomp.logio import FederateLog, read_log, sidecar_path, write_log


def _meta() -> dict:
    return {
        "schema_version": 1,
        "federate": "test",
        "federate_version": "0",
        "scenario": "RUN_2",
        "epoch_utc": "2007-11-20T00:00:00Z",
        "tai_minus_utc_s": 32.0,
        "ut1_minus_utc_s": -0.469,
        "models": {"gravity": "point mass"},
        "euler_sequences": {"lvlh": "pitch_yaw_roll", "j2000": "roll_pitch_yaw"},
        "constants": {"mu_earth_m3ps2": 3.986004415e14},
    }


def _log(n: int = 4, x0: float = 7.0e6) -> FederateLog:
    t = np.arange(n) * 60.0
    cols = {"t_s": t, "r_j2000_x_m": x0 + t, "r_j2000_y_m": 0 * t, "r_j2000_z_m": 0 * t + 1.0}
    return FederateLog(columns=cols, meta=_meta())


def _sidecar(p: Path, meta: dict) -> None:
    # json.dumps writes NaN / Infinity tokens, which json.loads reads back as floats
    sidecar_path(p).write_text(json.dumps(meta))


@pytest.mark.parametrize(
    ("key", "value", "where"),
    [
        ("tai_minus_utc_s", math.nan, "'tai_minus_utc_s'"),
        ("ut1_minus_utc_s", math.inf, "'ut1_minus_utc_s'"),
        ("models", {"integrator": {"step_s": math.nan}}, "'models.integrator.step_s'"),
        ("run_stats", {"wall_time_s": -math.inf}, "'run_stats.wall_time_s'"),
    ],
)
def test_non_finite_metadata_is_refused(tmp_path: Path, key: str, value, where: str):
    p = tmp_path / "run.csv"
    p.write_text("t_s\n0.0\n60.0\n")
    m = _meta()
    m[key] = value
    _sidecar(p, m)
    with pytest.raises(DyncompInputError) as ei:
        read_log(p)
    print(f"{key} = {value!r}: {ei.value}")
    assert where in str(ei.value) and "not a finite number" in str(ei.value)
    assert str(p) in str(ei.value)
    # and write_log refuses to produce such a file
    log = _log()
    log.meta[key] = value
    with pytest.raises(DyncompInputError, match="not a finite number"):
        write_log(log, tmp_path / "w.parquet")
    assert not (tmp_path / "w.parquet").exists()


def test_sidecar_names_the_csv_hash(tmp_path: Path):
    p = tmp_path / "run.csv"
    write_log(_log(), p)
    side = json.loads(sidecar_path(p).read_text())
    print(f"sidecar hash {side[logio.SIDECAR_HASH_KEY]}")
    assert len(side[logio.SIDECAR_HASH_KEY]) == 64
    back = read_log(p)
    assert back.meta == _meta()  # the hash is not part of the log metadata
    # the CSV replaced by another valid log's CSV, the old sidecar kept
    other = tmp_path / "other.csv"
    write_log(_log(x0=8.0e6), other)
    p.write_bytes(other.read_bytes())
    with pytest.raises(DyncompInputError) as ei:
        read_log(p)
    msg = str(ei.value)
    print(msg)
    assert str(p) in msg and str(sidecar_path(p)) in msg and "inconsistent" in msg
    # a hand-made pair (sidecar without a hash) is still read
    _sidecar(p, _meta())
    assert read_log(p).columns["r_j2000_x_m"][0] == 8.0e6


def test_interrupted_csv_write_is_detected(tmp_path: Path, monkeypatch):
    """CSV first, sidecar last: a crash in between leaves a pair read_log refuses."""
    p = tmp_path / "run.csv"
    write_log(_log(), p)
    order: list[str] = []
    real_bytes, real_text = logio.write_bytes_atomic, logio.write_text_atomic

    def bytes_spy(path, data):
        order.append(Path(path).name)
        return real_bytes(path, data)

    def crash(path, text):
        order.append(Path(path).name)
        raise OSError(28, "No space left on device", str(path))

    monkeypatch.setattr(logio, "write_bytes_atomic", bytes_spy)
    monkeypatch.setattr(logio, "write_text_atomic", crash)
    with pytest.raises(OSError):
        write_log(_log(x0=9.0e6), p)
    print(f"write order {order}")
    assert order == ["run.csv", "run.meta.json"]
    monkeypatch.setattr(logio, "write_text_atomic", real_text)
    with pytest.raises(DyncompInputError, match="inconsistent"):
        read_log(p)


def test_one_atomic_writer_fsync_mode_no_umask_flip(tmp_path: Path, monkeypatch):
    assert logio.atomic_write_bytes is cio.write_bytes_atomic
    assert logio.atomic_write_text is cio.write_text_atomic
    synced: list[int] = []
    real_fsync = os.fsync

    def fsync(fd):
        synced.append(fd)
        return real_fsync(fd)

    def no_umask(*_a):
        raise AssertionError("os.umask called: the process umask must not be flipped")

    umask = cio._current_umask()
    monkeypatch.setattr(os, "fsync", fsync)
    monkeypatch.setattr(os, "umask", no_umask)
    write_log(_log(), tmp_path / "a.parquet")
    write_log(_log(), tmp_path / "b.csv")
    cio.write_text_atomic(tmp_path / "plan.md", "x\n")
    print(f"fsync calls {len(synced)}; umask {umask:o}")
    assert len(synced) == 4  # parquet, csv, sidecar, text
    for name in ("a.parquet", "b.csv", "b.meta.json", "plan.md"):
        mode = (tmp_path / name).stat().st_mode & 0o777
        print(f"{name}: mode {mode:o}")
        assert mode == 0o666 & ~umask
    # an existing file keeps its mode
    os.chmod(tmp_path / "a.parquet", 0o600)
    write_log(_log(), tmp_path / "a.parquet")
    assert (tmp_path / "a.parquet").stat().st_mode & 0o777 == 0o600
    assert sorted(x.name for x in tmp_path.iterdir()) == [
        "a.parquet",
        "b.csv",
        "b.meta.json",
        "plan.md",
    ]


def test_zero_d_column_is_an_input_error():
    log = _log()
    log.columns["rho_kgpm3"] = np.float64(1e-12) * np.ones(())
    with pytest.raises(DyncompInputError) as ei:
        logio.validate_log(log)
    print(ei.value)
    assert "'rho_kgpm3'" in str(ei.value) and "0-d" in str(ei.value)
    log = _log()
    log.columns["t_s"] = np.array(0.0)
    with pytest.raises(DyncompInputError, match="'t_s'"):
        logio.validate_log(log)


def test_underscore_number_is_refused(tmp_path: Path):
    p = tmp_path / "u.csv"
    p.write_text("t_s,rho_kgpm3\n0.0,1e-12\n60.0,1_0\n")
    _sidecar(p, _meta())
    with pytest.raises(DyncompInputError) as ei:
        read_log(p)
    print(ei.value)
    assert "row 2, column 'rho_kgpm3': '1_0' is not a number" in str(ei.value)
