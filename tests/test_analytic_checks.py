"""The analytic checks of CRITERIA.md on real runs (every check PASSes or reports), and a
deliberately broken log makes each pass check FAIL."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

from dyncomp.analytic import checks as ck
from dyncomp.analytic.checks import CHECK_SCENARIOS, FAIL, INFO, PASS, run_checks
from dyncomp.catalogue import load_scenario
from dyncomp.compare.rotations import euler_to_mat, lvlh_matrix, mat_to_euler, passive_rot
from dyncomp.federates import run_federate

IDS = list(dict.fromkeys(CHECK_SCENARIOS))
PARITY_IDS = ["RUN_8A", "RUN_9A", "RUN_9B", "RUN_9C", "RUN_9D"]


@pytest.fixture(scope="module")
def logs():
    out = {(sid, "reference"): run_federate(sid, "reference") for sid in IDS}
    out.update(
        {(sid, "reference-parity"): run_federate(sid, "reference-parity") for sid in PARITY_IDS}
    )
    return out


@pytest.fixture(scope="module")
def results(logs):
    return {fed: run_checks(IDS, fed, logs) for fed in ("reference", "reference-parity")}


def _show(res):
    for r in res:
        err = "-" if r.error is None else f"{r.error:.3e}"
        tol = "-" if r.tolerance is None else f"{r.tolerance:.3e}"
        print(
            f"  {r.federate:16s} {r.id:32s} {r.scenario:22s} value {r.value!r} expected "
            f"{r.expected!r} |err| {err} tol {tol} {r.unit} {r.status}"
        )


def _pick(res, cid, sid=None):
    got = [r for r in res if r.id == cid and (sid is None or sid in r.scenarios)]
    assert got, f"no {cid} result for {sid}"
    return got


@pytest.mark.slow
def test_every_check_passes_on_the_reference_federate(results):
    res = results["reference"]
    _show(res)
    ids = {r.id for r in res}
    for cid in (
        "TC5.kepler",
        "TC5.equal",
        "TC6.ideal_inclination",
        "TC6.ideal_speed",
        "TC6.impulsive_inclination",
        "TC6.impulsive_speed",
        "TC8.inertial_constant",
        "TC8.lvlh_nearly_constant",
        "TC9.attitude_equal",
        "TC9.rate_equal",
        "TC9.translation_differs",
        "TC10.pitch_period",
        "TC10.oop_period",
    ):
        assert cid in ids, cid
    bad = [r for r in res if r.status == FAIL]
    assert not bad, [(r.id, r.scenario, r.description) for r in bad]
    assert all(r.status == INFO for r in res if r.tolerance is None)
    assert sum(r.status == PASS for r in res) >= 30 + 4 + 6 + 1 + 4


def test_parity_federate_rotation_checks(results):
    res = results["reference-parity"]
    _show(res)
    assert [r.status for r in _pick(res, "TC8.inertial_constant")] == [PASS]
    for r in _pick(res, "TC9.attitude_equal") + _pick(res, "TC9.rate_equal"):
        assert r.status == PASS and r.value <= 1e-12
    assert len(_pick(res, "TC9.attitude_equal")) == 2


def test_tc5_and_tc8_numbers(results):
    res = results["reference"]
    for r in _pick(res, "TC5.kepler"):
        print(f"{r.scenario}: |r - r_kepler| max {r.value:.3e} m (tolerance 1e-3 m)")
        assert r.value < 1e-4
    eq = _pick(res, "TC5.equal")[0]
    print(f"5A-5C position spread {eq.value:.3e} m")
    assert eq.scenarios == ("RUN_5A", "RUN_5B", "RUN_5C")
    a = _pick(res, "TC8.inertial_constant")[0]
    b = _pick(res, "TC8.lvlh_nearly_constant")[0]
    d = b.details["max_abs_difference_from_kepler_drift_deg"]
    print(
        f"8A rotation from t=0 {a.value:.3e} rad; 8B LVLH range {b.value:.6f} deg, Kepler "
        f"drift {b.expected:.6f} deg, max |difference| {d:.2e} deg"
    )
    assert a.value <= 1e-10
    assert d < 1e-6  # the 8B drift is the eccentric orbit's, to the last digits


def test_tc6_delta_v_and_end_states(results):
    res = results["reference"]
    dv_spec = {"RUN_6C": 2697.0, "RUN_6D": 3187.2}  # SCENARIOS.md sec. 9
    for r in _pick(res, "TC6.impulsive_speed"):
        sid = r.scenarios[0]
        det = r.details
        print(
            f"{sid}: dv {det['delta_v_mps']:.1f} m/s over {det['burn_s']:.0f} s; speed "
            f"achieved {r.value:.3f} vs impulsive {r.expected:.3f} m/s (|err| {r.error:.3f}, tol "
            f"{r.tolerance:.3f}); inclination achieved vs impulsive "
            f"{_pick(res, 'TC6.impulsive_inclination', sid)[0].error:.2e} deg"
        )
        if sid in dv_spec:
            assert abs(det["delta_v_mps"] - dv_spec[sid]) < 0.05
        assert r.status == PASS
    c = _pick(res, "TC6.ideal_inclination", "RUN_6C")[0]
    d = _pick(res, "TC6.ideal_speed", "RUN_6D")[0]
    print(
        f"6C inclination {c.value:.3f} deg (paper ideal 31.4); 6D speed {d.value:.1f} m/s "
        "(paper ideal 10800)"
    )
    assert c.status == INFO and 31.0 < c.value < 51.0
    assert d.status == INFO and d.value > 10000.0


def test_tc9_translation_differs(results):
    for r in _pick(results["reference"], "TC9.translation_differs"):
        print(f"{r.scenario}: max position difference {r.value:.3f} m")
        assert r.value > 100.0


# ------------------------------------------------------------------- broken logs FAIL
def _broken(logs, sid, fed="reference"):
    log = copy.deepcopy(logs[(sid, fed)])
    return log


def _statuses(res, cid, sid):
    return [r.status for r in res if r.id == cid and sid in r.scenarios]


def test_broken_tc5_fails(logs):
    b = _broken(logs, "RUN_5B")
    b.columns["r_j2000_z_m"] = b.columns["r_j2000_z_m"] + 2e-3 * (b.t > 20000)
    res = run_checks(ck.TC5_IDS, "reference", {**logs, ("RUN_5B", "reference"): b})
    _show([r for r in res if r.id.startswith("TC5")])
    assert _statuses(res, "TC5.equal", "RUN_5B") == [FAIL]
    assert _statuses(res, "TC5.kepler", "RUN_5B") == [FAIL]
    assert _statuses(res, "TC5.kepler", "RUN_5A") == [PASS]


def test_broken_tc6_fails(logs):
    b = _broken(logs, "RUN_6C_VAL")
    after = b.t > 1048.0
    for a in "xyz":  # 0.1 % more speed after the burn: 7.8 m/s, above the 2.1 m/s tolerance
        b.columns[f"v_j2000_{a}_mps"] = b.columns[f"v_j2000_{a}_mps"] * np.where(after, 1.001, 1)
    res = run_checks(["RUN_6C_VAL"], "reference", {("RUN_6C_VAL", "reference"): b})
    _show(res)
    assert _statuses(res, "TC6.impulsive_speed", "RUN_6C_VAL") == [FAIL]


def test_broken_tc8_fails(logs):
    b = _broken(logs, "RUN_8A")
    tm = b.mat("T_j2000_body")
    tm[-1] = passive_rot(2, 1e-9)[0] @ tm[-1]
    for i in range(3):
        for j in range(3):
            b.columns[f"T_j2000_body_{i}{j}"] = tm[:, i, j].copy()
    res = run_checks(["RUN_8A"], "reference", {("RUN_8A", "reference"): b})
    _show(res)
    assert _statuses(res, "TC8.inertial_constant", "RUN_8A") == [FAIL]


def test_broken_tc9_fails(logs):
    b = _broken(logs, "RUN_9D")
    b.columns["w_body_y_radps"] = b.columns["w_body_y_radps"] + 1e-11
    tm = b.mat("T_j2000_body")
    tm[200] = passive_rot(0, 1e-11)[0] @ tm[200]
    for i in range(3):
        for j in range(3):
            b.columns[f"T_j2000_body_{i}{j}"] = tm[:, i, j].copy()
    lg = {k: v for k, v in logs.items() if k[1] == "reference"}
    res = run_checks(["RUN_9B", "RUN_9D"], "reference", {**lg, ("RUN_9D", "reference"): b})
    _show(res)
    assert _statuses(res, "TC9.attitude_equal", "RUN_9D") == [FAIL]
    assert _statuses(res, "TC9.rate_equal", "RUN_9D") == [FAIL]


def _with_pitch_scaled(log, factor):
    """The log with its LVLH pitch libration (PYR angle 1 about 90 deg) scaled by factor."""
    b = copy.deepcopy(log)
    r, v = b.vec("r_j2000", "m"), b.vec("v_j2000", "mps")
    t_l = lvlh_matrix(r, v)
    t_lb = b.mat("T_j2000_body") @ np.swapaxes(t_l, 1, 2)
    e = mat_to_euler(t_lb, "pitch_yaw_roll")
    e[:, 0] = 0.5 * math.pi + factor * (e[:, 0] - 0.5 * math.pi)
    tm = euler_to_mat(e, "pitch_yaw_roll") @ t_l
    for i in range(3):
        for j in range(3):
            b.columns[f"T_j2000_body_{i}{j}"] = tm[:, i, j].copy()
    return b


@pytest.mark.slow
def test_broken_tc10_fails(logs):
    sid = "PAPER_10A"
    amp = _with_pitch_scaled(logs[(sid, "reference")], 1.05)
    slow = copy.deepcopy(logs[(sid, "reference")])
    slow.columns["t_s"] = slow.columns["t_s"] * 1.01
    for label, log in (("amplitude x1.05", amp), ("clock x1.01", slow)):
        res = run_checks([sid], "reference", {(sid, "reference"): log})
        print(label)
        _show(res)
        st = {r.id: r.status for r in res}
        if label.startswith("amplitude"):
            assert st["TC10.pitch_amplitude"] == FAIL
            assert st["TC10.pitch_amplitude_integration"] == FAIL
            assert st["TC10.pitch_period"] == PASS
        else:
            assert st["TC10.pitch_period"] == FAIL and st["TC10.oop_period"] == FAIL


@pytest.mark.slow
def test_tc10_integration_checks_are_tight(logs):
    """Against the independent integration the checks are tight (1e-9 relative, 1e-7 deg): a
    1e-7 clock error, far inside the theory's 0.2 %, fails the integration period checks; a
    1e-6 deg attitude offset about body Y fails the attitude check and nothing else."""
    sid = "RUN_10A"
    log = logs[(sid, "reference")]
    res = run_checks([sid], "reference", {(sid, "reference"): log})
    _show(res)
    st = {r.id: r for r in res}
    att = st["TC10.attitude_integration"]
    print(f"{sid}: attitude vs integration {att.value:.3e} deg (tolerance {att.tolerance} deg)")
    assert att.status == PASS and att.value < ck.TC10_ATTITUDE_DEG
    for cid in ("pitch_period", "pitch_amplitude", "oop_period", "oop_amplitude"):
        r = st[f"TC10.{cid}_integration" if cid.startswith("pitch") else f"TC10.{cid}"]
        print(f"  {r.id}: |rel err| {abs(r.value / r.expected - 1):.2e}")
        assert r.status == PASS and abs(r.value / r.expected - 1) < ck.TC10_INTEGRATION_REL
    assert st["TC10.oop_period_linear"].status == PASS

    slow = copy.deepcopy(log)
    slow.columns["t_s"] = slow.columns["t_s"] * (1.0 + 1e-7)
    st = {r.id: r.status for r in run_checks([sid], "reference", {(sid, "reference"): slow})}
    print("clock x(1 + 1e-7):", st)
    assert st["TC10.pitch_period_integration"] == FAIL and st["TC10.oop_period"] == FAIL
    assert st["TC10.pitch_period"] == PASS and st["TC10.oop_period_linear"] == PASS

    tilted = copy.deepcopy(log)
    tm = passive_rot(1, math.radians(1e-6)) @ tilted.mat("T_j2000_body")
    for i in range(3):
        for j in range(3):
            tilted.columns[f"T_j2000_body_{i}{j}"] = tm[:, i, j].copy()
    res = run_checks([sid], "reference", {(sid, "reference"): tilted})
    st = {r.id: r for r in res}
    print(f"tilted 1e-6 deg: attitude {st['TC10.attitude_integration'].value:.3e} deg")
    assert st["TC10.attitude_integration"].status == FAIL
    assert abs(st["TC10.attitude_integration"].value - 1e-6) < 1e-8


def test_a_log_without_attitude_fails_with_the_reason(logs):
    b = _broken(logs, "RUN_10A")
    del b.columns["T_j2000_body_00"]
    res = run_checks(["RUN_10A"], "reference", {("RUN_10A", "reference"): b})
    _show(res)
    assert [r.status for r in res] == [FAIL]
    assert "T_j2000_body_00" in res[0].description


def test_run_checks_picks_the_federate_and_the_scenarios(logs):
    res = run_checks(["RUN_8A"], "reference-parity", logs)
    assert [(r.id, r.federate) for r in res] == [("TC8.inertial_constant", "reference-parity")]
    assert run_checks(["RUN_2"], "reference", logs) == []


def test_pitch_scaling_helper_is_faithful(logs):
    """The broken-log helper itself: factor 1 reproduces the attitude."""
    log = logs[("RUN_10A", "reference")]
    same = _with_pitch_scaled(log, 1.0)
    d = np.max(np.abs(same.mat("T_j2000_body") - log.mat("T_j2000_body")))
    print(f"pitch-scaling helper at factor 1: max |dT| {d:.1e}")
    assert d < 1e-12
    cfg = load_scenario("RUN_10A").to_engine_config("reference")
    assert cfg["initial_state"]["attitude_sequence"] == "roll_pitch_yaw"


# ------------------------------------------------------------------- suite integration
@pytest.mark.slow
def test_suite_reports_the_checks_and_fails_on_a_failing_check(tmp_path, capsys, monkeypatch):
    import json
    import xml.etree.ElementTree as ET

    from dyncomp.suite import suite_main

    out = tmp_path / "ok"
    assert suite_main(str(out), ["RUN_8A", "RUN_8B"], None) == 0
    text = capsys.readouterr().out
    print(text[-1500:])
    assert "TC8.inertial_constant" in text and "analytic checks passed, 0 failed" in text
    doc = json.loads((out / "summary.json").read_text())
    got = {(c["id"], c["federate"]) for c in doc["analytic_checks"]}
    assert got == {
        (cid, fed)
        for cid in ("TC8.inertial_constant", "TC8.lvlh_nearly_constant")
        for fed in ("reference", "reference-parity")
    }
    assert doc["passed"] is True
    suites = ET.parse(out / "junit.xml").getroot().findall("testsuite")
    chk = [s for s in suites if s.get("name") == "analytic checks"]
    assert len(chk) == 1 and chk[0].get("tests") == "4" and chk[0].get("skipped") == "2"
    html_text = (out / "report.html").read_text()
    assert "<h2 id='analytic-checks'>Analytic checks</h2>" in html_text
    assert html_text.index("Overview") < html_text.index("Analytic checks")

    # a pass check that fails makes the suite fail (tolerance below any achievable value)
    monkeypatch.setattr(ck, "TC8_TOL_RAD", -1.0)
    bad = tmp_path / "bad"
    assert suite_main(str(bad), ["RUN_8A"], None) == 1
    text = capsys.readouterr().out
    assert "analytic checks passed, 2 failed" in text
    doc = json.loads((bad / "summary.json").read_text())
    assert doc["passed"] is False and doc["analytic_checks_passed"] is False
    assert len(ET.parse(bad / "junit.xml").getroot().findall(".//failure")) == 2


@pytest.mark.slow
def test_suite_html_has_the_tc10_table_and_plot(tmp_path, capsys):
    from dyncomp.suite import suite_main

    assert suite_main(str(tmp_path), ["PAPER_10A"], None) == 0
    capsys.readouterr()
    text = (tmp_path / "report.html").read_text()
    assert "TC10 gravity-gradient libration: measured vs exact vs linear" in text
    assert text.count("<img alt='libration PAPER_10A'") == 1
    for q in ("pitch period [s]", "out-of-plane amplitude [deg]"):
        assert text.count(f"<td>{q}</td>") == 2  # reference and reference-parity
