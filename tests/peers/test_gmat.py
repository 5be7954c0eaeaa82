"""GMAT (gmatpy 0.2.1, R2026a engine) as a federate: configuration, refusals, and the measured
agreement with dyncomp's reference on RUN_2, RUN_3B, RUN_4 and RUN_6D.

The tests marked ``peers`` run GMAT: they need a Python 3.12 interpreter (``DYNCOMP_GMAT_PYTHON``
or ``python3.12`` on PATH) and install gmatpy into the adapter's venv on first use. When that
is impossible they FAIL with the reason and the instructions; they never skip. The others
check the adapter's own decisions without running GMAT.
"""

from __future__ import annotations

import ast
import datetime as dt
import math
import sys
from pathlib import Path

import erfa
import numpy as np
import pytest

from dyncomp.catalogue import load_scenario
from dyncomp.compare.engine import compare_logs
from dyncomp.federates import DyncompRunError, run_reference
from dyncomp.logio import read_log, write_log
from dyncomp.peers import gmat
from dyncomp.peers.base import PeerUnavailable, ScenarioRefused

RUNNER = Path(gmat.__file__).with_name("_gmat_runner.py")


@pytest.fixture(scope="module", autouse=True)
def gravity_data(data: Path):
    """The scenarios' GGM05C field from the repository's data folder."""
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("DYNCOMP_DATA", str(data / "gravity"))
        yield


# ---------------------------------------------------------------------------------------------
# Without GMAT: the adapter's decisions


@pytest.mark.parametrize(
    "sid,words",
    [
        ("RUN_1", "constants"),
        ("RUN_5A", "MET"),
        ("RUN_6A", "constant density"),
        ("RUN_6B", "MET2 atmosphere"),
        ("RUN_7C", "MET2 atmosphere"),
        ("RUN_8A", "rotation"),
        ("RUN_9A", "rotation"),
        ("RUN_10A", "gravity-gradient torque"),
        ("FULL", "rotational dynamics"),
    ],
)
def test_refuses_what_gmat_cannot_model(sid: str, words: str) -> None:
    with pytest.raises(ScenarioRefused) as exc:
        gmat.GmatAdapter().configure(load_scenario(sid))
    msg = str(exc.value)
    print(f"{sid}: {msg}")
    assert sid in msg and words in msg


def test_configuration_records_time_and_earth_orientation_settings() -> None:
    cfg = gmat.GmatAdapter().configure(load_scenario("RUN_2"))
    st = cfg.settings
    # the scenario: 2007-11-20 00:00:00 UTC with TAI-UTC 32 s, UT1-TAI -32.469 s; the real
    # TAI-UTC of that day (erfa's leap-second table) is 33 s
    real = erfa.dat(2007, 11, 20, 0.0)
    assert st["Sat.Epoch"] == "20 Nov 2007 00:00:32.000"
    assert st["time.gmat_tai_minus_utc_s"] == real == 33.0
    assert st["EOP.UT1-UTC_s"] == pytest.approx(-32.469 + real, abs=1e-12)
    assert st["EOP.UT1-UTC_s"] == 0.531
    assert (st["EOP.x_p_arcsec"], st["EOP.y_p_arcsec"]) == (0.0, 0.0)
    assert st["Prop.Type"] == "PrinceDormand78" and st["FM.ErrorControl"] == "None"
    assert st["Prop.InitialStepSize_s"] == st["Prop.MaxStep_s"] == 60.0
    assert st["SolarSystem.UseTTForEphemeris"] is True
    assert st["Earth.Mu_km3ps2"] == pytest.approx(398600.4415, rel=1e-15)
    assert "diagnostic.ut1_minus_utc_s" not in st
    meta = cfg.as_meta()
    assert meta["tool"] == "GMAT" and "0.2.1" in meta["tool_version"]
    assert any("TAI" in n for n in meta["notes"])


def test_eop_file_rows() -> None:
    text = gmat.eop_text(dt.date(2007, 11, 19), 3, 0.5310778, 0.0, 0.0)
    rows = [ln.split() for ln in text.splitlines() if ln.startswith("2007")]
    assert len(rows) == 3
    mjd = erfa.cal2jd(2007, 11, 20)[1]  # independent MJD of the epoch's day
    row = rows[1]
    print("EOP row:", " ".join(row))
    assert int(row[3]) == int(mjd) == 54424
    assert float(row[6]) == 0.5310778 and float(row[4]) == float(row[5]) == 0.0


def test_burn_attitude_equals_the_reference_initial_attitude() -> None:
    """RUN_6D: the Spinner's initial DCM and body rate against dyncomp's logged attitude."""
    sc = load_scenario("RUN_6D")
    st = gmat.GmatAdapter().configure(sc).settings
    ref = run_reference(sc, "reference")
    t_ref = ref.mat("T_j2000_body")[0]
    err = np.abs(np.array(st["Sat.DCM_j2000_to_body"]) - t_ref).max()
    w_ref = ref.vec("w_body", "radps")[0]
    w_err = np.abs(np.array(st["Sat.AngularVelocity_body_degps"]) * math.pi / 180 - w_ref).max()
    print(f"RUN_6D initial DCM error {err:.2e}, body rate error {w_err:.2e} rad/s")
    assert err < 1e-14 and w_err < 1e-18
    assert st["Sat.Attitude"] == "Spinner"
    assert st["burns"][0]["direction_body"] == [1.0, 0.0, 0.0]
    assert st["burns"][0]["thrust_N"] == 66400.0


def test_runner_does_not_import_dyncomp() -> None:
    tree = ast.parse(RUNNER.read_text(encoding="utf-8"))
    names = [a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names]
    names += [n.module or "" for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)]
    assert not [n for n in names if n.split(".")[0] == "dyncomp"], names


def test_discovery_rejects_a_python_that_is_not_3_12(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv(gmat.ENV_PYTHON, sys.executable)  # the 3.11 (or other) running pytest
    if sys.version_info[:2] == (3, 12):
        pytest.fail("this check needs the test interpreter not to be 3.12")
    with pytest.raises(PeerUnavailable) as exc:
        gmat.find_python()
    print(exc.value)
    assert gmat.ENV_PYTHON in str(exc.value) and "python3.12" in str(exc.value)
    monkeypatch.setenv(gmat.ENV_PYTHON, "/nonexistent/python3.12")
    with pytest.raises(PeerUnavailable, match=r"not a runnable Python 3\.12"):
        gmat.find_python()


def test_rows_off_the_grid_are_not_silently_accepted() -> None:
    """The report -> log conversion snaps rows within 1e-6 s and fails on a missing time."""
    sc = load_scenario("RUN_2")
    cfg = gmat.GmatAdapter().configure(sc)
    names = [c for _, c, _ in gmat._report_params(False)]
    n = 481
    cols = {c: [1.0] * n for c in names}
    for sat in gmat._CARRIERS:
        for i in (1, 2, 3):
            for j in (1, 2, 3):
                cols[f"{sat}.DCM{i}{j}"] = [float(i == j)] * n
    t = [60.0 * k + (1.2e-7 if k % 2 else -1.4e-7) for k in range(n)]
    res = {
        "columns": {**cols, "t_raw": t},
        "gmatpy_version": "0.2.1",
        "engine": "GMAT R2026a",
        "python": "3.12",
        "startup": "",
        "timings_s": {},
        "report_rows": n,
    }
    log = gmat.GmatAdapter()._to_log(cfg, sc, res, "", 0.0)
    assert np.array_equal(log.t, np.arange(n) * 60.0)
    assert log.meta["peer"]["time_offsets_s"]["max_abs"] == pytest.approx(1.4e-7, rel=1e-6)
    t[100] += 5e-6
    with pytest.raises(DyncompRunError, match=r"first t = 6000.0 s"):
        gmat.GmatAdapter()._to_log(cfg, sc, res, "", 0.0)


# ---------------------------------------------------------------------------------------------
# With GMAT


@pytest.fixture(scope="module")
def gmat_python() -> Path:
    try:
        return gmat.setup()
    except PeerUnavailable as exc:
        pytest.fail(
            f"GMAT cannot be set up on this machine: {exc}\n"
            "Instructions: install Python 3.12 (`pyenv install 3.12`), put python3.12 on PATH or "
            f"set {gmat.ENV_PYTHON}, then `dyncomp peers setup gmat`."
        )


_RUNS: dict[tuple[str, float | None], tuple] = {}


def _run(sid: str, diag: float | None = None):
    key = (sid, diag)
    if key not in _RUNS:
        sc = load_scenario(sid)
        adapter = gmat.GmatAdapter(diagnostic_ut1_minus_utc_s=diag)
        log = adapter.run(adapter.configure(sc), sc)
        ref = run_reference(sc, "reference")
        _RUNS[key] = (log, ref, compare_logs(ref, log))
    return _RUNS[key]


def _by_id(cmp) -> dict:
    return {r.id: r for r in cmp.results}


def _show(sid: str, cmp) -> None:
    for r in cmp.results:
        v = "-" if r.value_si is None else f"{r.value_si:.3e}"
        print(f"{sid} {r.id:14} {v:>10}  {r.status}")


@pytest.mark.peers
def test_run_2_fails_tc2_through_the_equation_of_the_equinoxes(gmat_python: Path) -> None:
    log, _ref, cmp = _run("RUN_2")
    _show("RUN_2", cmp)
    res = _by_id(cmp)
    assert res["pos_j2000"].status == "PASS" and res["pos_j2000"].value_si < 1e-5
    assert res["sma"].status == "PASS"
    rnp = res["rnp_elements"]
    d = rnp.details
    print(f"RNP: P {d['max_P']:.2e}, N {d['max_N']:.2e}, R {d['max_R']:.3e}")
    assert rnp.status == "FAIL" and res["pos_ecef"].status == "FAIL"
    # R only: IERS 1996's EqEq terms, 0.00264" sin(Omega) + 0.000063" sin(2 Omega) ~ 5.7e-9 rad
    assert 5.5e-9 < d["max_R"] < 5.9e-9
    assert d["max_P"] < 1e-14 and d["max_N"] < 1e-13
    assert 0.03 < res["pos_ecef"].value_si < 0.045  # 5.68e-9 rad x 6.76e6 m
    peer = log.meta["peer"]
    assert peer["settings"]["EOP.UT1-UTC_s"] == 0.531
    assert "gmatpy 0.2.1" in log.meta["federate_version"]
    off = peer["time_offsets_s"]["max_abs"]
    print(f"GMAT's epochs off the 60 s grid by up to {off:.2e} s (snapped, recorded)")
    assert 0.0 < off < 1e-6


@pytest.mark.peers
def test_run_2_diagnostic_ut1_shift_cancels_the_eqeq_offset(gmat_python: Path) -> None:
    log, _ref, cmp = _run("RUN_2", gmat.EQEQ_DIAGNOSTIC_UT1_MINUS_UTC_S)
    _show("RUN_2 (UT1-UTC 0.5310778)", cmp)
    res = _by_id(cmp)
    assert res["rnp_elements"].value_si < 1e-10  # measured 1.35e-11
    assert res["pos_ecef"].value_si < 1e-3  # measured 9.0e-5 m
    assert any("DIAGNOSTIC" in n for n in cmp.notes), cmp.notes
    assert log.meta["peer"]["settings"]["diagnostic.ut1_minus_utc_s"] == 0.5310778


@pytest.mark.peers
@pytest.mark.parametrize(
    "sid,bound_m",
    [("RUN_3B", 1e-3), ("RUN_4", 1e-5), ("RUN_6D", 0.05)],
)
def test_translational_scenarios_pass(
    gmat_python: Path, sid: str, bound_m: float, tmp_path
) -> None:
    log, _ref, cmp = _run(sid)
    _show(sid, cmp)
    assert cmp.passed, [(r.id, r.status, r.value_si) for r in cmp.pass_results]
    pos = _by_id(cmp)["pos_j2000"].value_si
    assert pos < bound_m
    # the log survives the interchange format (metadata types, columns)
    path = tmp_path / f"{sid}.gmat.parquet"
    write_log(log, path)
    back = read_log(path)
    assert back.meta["peer"]["tool"] == "GMAT"
    assert np.array_equal(back.t, log.t)


@pytest.mark.peers
def test_run_6d_burn_delta_v(gmat_python: Path) -> None:
    """The Spinner attitude's epoch noise tilts the thrust by ~1e-10 rad: dv 1.04e-6 m/s."""
    log, ref, _cmp = _run("RUN_6D")
    v_g, v_r = log.vec("v_j2000", "mps"), ref.vec("v_j2000", "mps")
    i0, i1 = (int(np.nonzero(log.t == t)[0][0]) for t in (960.0, 1080.0))
    dv_r = v_r[i1] - v_r[i0]  # burn (3187.2 m/s along body X) plus 120 s of gravity
    dv_g = v_g[i1] - v_g[i0]
    err = np.linalg.norm(dv_g - dv_r)
    print(
        f"RUN_6D: velocity change 960-1080 s {np.linalg.norm(dv_r):.3f} m/s; GMAT - ref {err:.2e}"
    )
    assert np.linalg.norm(dv_r) > 3000.0
    assert err < 5e-6
