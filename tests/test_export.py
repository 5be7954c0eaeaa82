"""Exports (CCSDS OEM/AEM in KVN and XML, Trick CSV) of real reference runs, imported back:
exact to the printed digits (bit for bit where the unit change is a power of ten)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from dyncomp.cli import main
from dyncomp.importers.ccsds import import_ccsds
from dyncomp.importers.trick import import_trick
from dyncomp.logio import read_log


@pytest.fixture(scope="module")
def runs(tmp_path_factory) -> dict[str, Path]:
    out = tmp_path_factory.mktemp("runs")
    for run in ("RUN_2", "RUN_8A"):
        assert main(["run", run, "--out", str(out)]) == 0
    return {r: out / f"{r}.reference.parquet" for r in ("RUN_2", "RUN_8A")}


def _same(a: np.ndarray, b: np.ndarray) -> bool:
    return a.shape == b.shape and bool(np.all(a.view(np.int64) == b.view(np.int64)))


@pytest.mark.parametrize("run", ["RUN_2", "RUN_8A"])
@pytest.mark.parametrize("enc", ["kvn", "xml"])
def test_oem_round_trip_is_bit_exact(runs, tmp_path, run, enc) -> None:
    ref = read_log(runs[run])
    f = tmp_path / f"x.oem.{enc}"
    assert main(["export", "oem", str(runs[run]), "--out", str(f), "--encoding", enc]) == 0
    back = import_ccsds(f, run)
    names = [n for n in back.columns]
    assert {"t_s", "r_j2000_x_m", "v_j2000_z_mps", "a_j2000_y_mps2"} <= set(names)
    for n in names:
        assert _same(back.columns[n], ref.columns[n]), n
    print(f"{run} OEM {enc}: {len(names)} columns x {len(back)} rows identical bit for bit")


@pytest.mark.parametrize("enc", ["kvn", "xml"])
def test_aem_round_trip(runs, tmp_path, enc) -> None:
    ref = read_log(runs["RUN_8A"])
    f = tmp_path / f"x.aem.{enc}"
    assert main(["export", "aem", str(runs["RUN_8A"]), "--out", str(f)]) == 0
    assert f.read_text().lstrip().startswith("<" if enc == "xml" else "CCSDS_AEM_VERS")
    back = import_ccsds(f, "RUN_8A")
    assert _same(back.t, ref.t)
    for c in "sxyz":  # sign flips and reordering only: exact
        n = f"q_j2000_body_{c}"
        assert _same(back.columns[n], ref.columns[n]), n
    dT = np.max(np.abs(back.mat("T_j2000_body") - ref.mat("T_j2000_body")))
    w_ref = ref.vec("w_body", "radps")
    dw = np.max(np.abs(back.vec("w_body", "radps") - w_ref))
    scale = max(np.max(np.abs(w_ref)), 1e-300)
    print(
        f"AEM {enc}: q bit-exact; T from q within {dT:.1e}; w (deg/s, 17 digits) within "
        f"{dw:.1e} rad/s"
    )
    assert dT < 1e-15
    assert dw <= 4e-16 * max(scale, np.finfo(float).tiny) or dw == 0.0


def test_oem_and_aem_export_merge_back(runs, tmp_path) -> None:
    ref = read_log(runs["RUN_8A"])
    assert main(["export", "oem", str(runs["RUN_8A"]), "--out", str(tmp_path / "o.kvn")]) == 0
    assert main(["export", "aem", str(runs["RUN_8A"]), "--out", str(tmp_path / "a.xml")]) == 0
    back = import_ccsds([tmp_path / "o.kvn", tmp_path / "a.xml"], "RUN_8A")
    for n in ("r_j2000_x_m", "v_j2000_y_mps", "q_j2000_body_s"):
        assert _same(back.columns[n], ref.columns[n])


@pytest.mark.parametrize("ts", ["UTC", "TT", "GPS", "UT1"])
def test_time_systems_round_trip(runs, tmp_path, ts) -> None:
    ref = read_log(runs["RUN_2"])
    f = tmp_path / "t.oem"
    assert main(["export", "oem", str(runs["RUN_2"]), "--out", str(f), "--time-system", ts]) == 0
    assert f"TIME_SYSTEM = {ts}" in f.read_text()
    back = import_ccsds(f, "RUN_2")
    assert _same(back.t, ref.t)


def test_trick_csv_round_trip_via_jeod_preset(runs, tmp_path) -> None:
    for run in ("RUN_2", "RUN_8A"):
        ref = read_log(runs[run])
        f = tmp_path / f"{run}.csv"
        assert main(["export", "trick-csv", str(runs[run]), "--out", str(f)]) == 0
        head = f.read_text().splitlines()[0]
        assert head.startswith("sys.exec.out.time {s},")
        assert "earth.rnp.PJ2000.rotation[0][1] {1}" in head
        back = import_trick(f, run, preset="jeod")
        assert set(back.columns) == set(ref.columns)
        for n in ref.columns:
            assert _same(back.columns[n], ref.columns[n]), n
        print(f"{run} Trick CSV: {len(ref.columns)} columns identical bit for bit")


def test_export_refusals(runs, tmp_path, capsys) -> None:
    assert main(["export", "oem", str(tmp_path / "nope.parquet"), "--out", "x.oem"]) == 2
    assert "file not found" in capsys.readouterr().err
    # a log without the state: keep only t and the Earth orientation
    from dyncomp.logio import FederateLog, write_log

    ref = read_log(runs["RUN_2"])
    cols = {n: v for n, v in ref.columns.items() if n == "t_s" or n.startswith("P_")}
    p = tmp_path / "rnp.parquet"
    write_log(FederateLog(cols, ref.meta), p)
    assert main(["export", "oem", str(p), "--out", str(tmp_path / "x.oem")]) == 2
    err = capsys.readouterr().err
    assert "column 'r_j2000_x_m' missing" in err and "Traceback" not in err
    assert main(["export", "aem", str(p), "--out", str(tmp_path / "x.aem")]) == 2
    assert not (tmp_path / "x.aem").exists()
