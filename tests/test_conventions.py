"""The conventions guide (dyncomp.conventions) and `dyncomp validate`.

Each trap is reproduced on the reference federate; its measured effect on the criteria is
checked against an independent estimate (pyerfa's frame bias, eect00 and gmst82, jplephem's
DE405 velocities, the rotation angle of the attitude matrix, the torque impulse), and
`validate` must name the trap in the faulty log. Facts that other teams measured with their
tools (../PEERS notes in the issue: Orekit's 8.7e-8, GMAT's 493 m, Basilisk's 0.076°) are
printed beside ours.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from dyncomp import cli
from dyncomp import conventions as cv
from dyncomp.catalogue import load_scenario
from dyncomp.federates import run_federate
from dyncomp.logio import write_log
from dyncomp.validate import validate

#: traps whose pass criteria must FAIL in their scenario (and the criteria that fail)
MUST_FAIL = {
    "frame_bias": {"pos_j2000", "rnp_elements"},
    "eqeq_iers1996": {"rnp_elements", "pos_ecef"},
    "ut1_not_reexpressed": {"rnp_elements", "pos_ecef"},
    "rnp_transposed": {"rnp_elements"},
    "quaternion_conjugate": {"attitude_j2000_rpy"},
    "quaternion_scalar_last": {"attitude_j2000_rpy"},
    "attitude_matrix_transposed": {"attitude_j2000_rpy"},
    "euler_sequence": {"attitude_j2000_rpy"},
    "degrees": {"attitude_j2000_rpy"},
    "km": {"pos_j2000", "pos_ecef"},
}


@pytest.fixture(scope="module")
def measured() -> dict[str, cv.TrapMeasurement]:
    return {m.trap: m for m in cv.measure_all()}


def test_every_trap_is_measured_and_fails_what_the_guide_says(measured):
    assert set(measured) == {t.id for t in cv.TRAPS}
    for trap, crits in MUST_FAIL.items():
        m = measured[trap]
        failed = {k for k, v in m.criteria.items() if v["status"] == "FAIL"}
        print(trap, m.scenario, {k: (v["status"], v["value"]) for k, v in m.criteria.items()})
        assert crits <= failed, f"{trap}: expected {crits} to fail, failed {failed}"


def _ratio(m: cv.TrapMeasurement, crit: str, est_key: str | None = None) -> float:
    got = m.criteria[crit]["value"]
    want = m.estimate[est_key or crit]
    unit = m.criteria[crit]["unit"]
    print(f"{m.trap} {crit}: measured {got:.6g} {unit}, independent estimate {want:.6g}")
    return got / want


def test_frame_bias_effect_matches_erfa_bias(measured):
    m = measured["frame_bias"]
    assert _ratio(m, "rnp_elements") == pytest.approx(1.0, rel=1e-6)
    assert _ratio(m, "pos_j2000") == pytest.approx(1.0, rel=1e-6)
    # the Orekit team saw 8.7e-8 on RUN_2's RNP with EME2000 taken as J2000
    assert m.criteria["rnp_elements"]["value"] == pytest.approx(8.7e-8, rel=0.01)


def test_eqeq_effect_matches_eect00(measured):
    m = measured["eqeq_iers1996"]
    # element-wise R difference of a Z rotation d lies in [d/sqrt2, d]
    assert 1 / math.sqrt(2) - 0.01 <= _ratio(m, "rnp_elements") <= 1.0 + 1e-3
    assert 0.85 <= _ratio(m, "pos_ecef") <= 1.0 + 1e-3
    # Orekit and GMAT: RNP 5.7e-9, planet-fixed 3.8 cm
    assert m.criteria["rnp_elements"]["value"] == pytest.approx(5.7e-9, rel=0.02)
    assert m.criteria["pos_ecef"]["value"] == pytest.approx(0.038, rel=0.03)


def test_ut1_second_matches_gmst82(measured):
    m = measured["ut1_not_reexpressed"]
    assert _ratio(m, "rnp_elements") == pytest.approx(1.0, rel=1e-3)
    assert _ratio(m, "pos_ecef") == pytest.approx(1.0, rel=1e-3)
    # GMAT with UT1-UTC -0.469 s typed directly: 493 m
    assert m.criteria["pos_ecef"]["value"] == pytest.approx(493.0, rel=0.01)


def test_tai_utc_33_moves_sun_and_moon_by_one_second(measured):
    m = measured["tai_utc_33"]
    assert _ratio(m, "sun_pos") == pytest.approx(1.0, rel=2e-3)
    assert _ratio(m, "moon_pos") == pytest.approx(1.0, rel=2e-2)


def test_attitude_traps_match_the_rotation_angle(measured):
    for trap in ("quaternion_conjugate", "attitude_matrix_transposed"):
        m = measured[trap]
        assert _ratio(m, "rotation_angle") == pytest.approx(1.0, abs=1e-9)


def test_km_and_switch_time(measured):
    assert _ratio(measured["km"], "pos_j2000") == pytest.approx(1.0, rel=1e-3)
    m = measured["switch_late"]
    assert _ratio(m, "rotation_angle") == pytest.approx(1.0, rel=0.05)
    # Basilisk team: +-1 s on the torque window gives 0.076 deg (RUN_9A, per axis)
    assert m.criteria["attitude_j2000_rpy"]["value"] == pytest.approx(0.076, rel=0.02)


@pytest.mark.parametrize("trap", [t.id for t in cv.TRAPS])
def test_validate_names_each_trap(trap):
    t = cv.TRAPS_BY_ID[trap]
    sc = load_scenario(t.scenario)
    _ref, bad = cv.faulty_log(t, sc)
    rep = validate(bad)
    print(trap, "->", sorted(set(rep.traps)), [c.name for c in rep.failed])
    assert rep.exit_code() == 1
    assert set(rep.traps) == {trap}


@pytest.mark.parametrize("trap", ["quaternion_conjugate", "quaternion_scalar_last"])
def test_validate_tells_which_of_q_and_t_is_wrong(trap):
    sc = load_scenario("RUN_8A")
    ref = run_federate("RUN_8A", "reference")
    inj = getattr(cv, f"inject_{trap}")
    rep = validate(inj(ref, sc, keep_matrix=True))
    by = {c.name: c for c in rep.checks}
    print({k: (c.status, c.trap) for k, c in by.items() if c.status != "PASS"})
    assert by["quaternion_vs_matrix"].status == "FAIL"
    assert by["quaternion_vs_matrix"].trap == trap
    assert by["t0.T_j2000_body"].status == "PASS"


def test_reference_log_validates_clean(tmp_path, capsys):
    log = run_federate("RUN_8A", "reference")
    path = tmp_path / "RUN_8A.reference.parquet"
    write_log(log, path)
    assert cli.main(["validate", str(path)]) == 0
    out = capsys.readouterr().out
    assert "PASS: every check passed" in out
    assert cli.main(["validate", str(path), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["passed"] and doc["comparable"]["attitude_j2000_rpy (pass)"] == "yes"


def test_validate_catches_metadata_and_grid_problems():
    log = run_federate("RUN_2", "reference")
    log.meta["scenario_sha256"] = "0" * 64
    log.meta["ut1_minus_utc_s"] = 0.531
    t = log.columns["t_s"].copy()
    t[1::4] -= 2.0**-22  # GMAT's OEM stamps: some states 2^-22 s early
    log.columns["t_s"] = t
    rep = validate(log)
    failed = {c.name: c.message for c in rep.failed}
    print(failed)
    assert {"scenario_sha256", "ut1_minus_utc_s", "time_grid"} <= set(failed)
    assert "2.38e-07" in failed["time_grid"]


def test_validate_catches_euler_offset():
    """Basilisk team: +0.5 rad on all three logged Euler angles passed silently before."""
    log = run_federate("RUN_8A", "reference")
    for k in (1, 2, 3):
        log.columns[f"euler_j2000_{k}_rad"] = log.columns[f"euler_j2000_{k}_rad"] + 0.5
    rep = validate(log)
    by = {c.name: c for c in rep.failed}
    print({k: c.message for k, c in by.items()})
    assert "euler_vs_attitude" in by and "t0.euler_j2000" in by


def test_validate_bad_input_exits_2(tmp_path, capsys):
    bad = tmp_path / "x.parquet"
    bad.write_bytes(b"not a parquet file")
    assert cli.main(["validate", str(bad)]) == 2
    assert str(bad) in capsys.readouterr().err


def test_plan_has_the_guide_and_t0_values():
    from dyncomp.plan import render_plan

    text = render_plan()
    for t in cv.TRAPS:
        assert f"(`{t.id}`)" in text
    assert "## 11. Reference values at t = 0" in text
    # t = 0 values are the reference's first row, which equals the scenario's initial state
    sc = load_scenario("RUN_2")
    r0 = sc.to_engine_config("reference")["initial_state"]["r_j2000_m"]
    assert f"{r0[0]:.10f}" in text
    g = run_federate("RUN_2", "reference").columns["gast_rad"][0]
    assert np.isfinite(g) and f"{g:.17g}" in text
