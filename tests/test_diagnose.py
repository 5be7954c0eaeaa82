"""The seeded-fault corpus of `dyncomp explain` (docs/diagnosis.md): each case injects one
known defect into a reference log (the injections of dyncomp.conventions) or reruns the
reference with one setting changed, and checks that the diagnosis ranks the right kind first
with its estimate within 10 % of the injected value. The hit rate and every case's estimate
against the injected value are printed."""

from __future__ import annotations

import copy
import json
import math
from collections.abc import Callable
from functools import cache

import numpy as np
import pytest

from dyncomp import conventions as cv
from dyncomp.catalogue import load_scenario
from dyncomp.compare.rotations import passive_rot
from dyncomp.diagnose import KINDS, explain
from dyncomp.diagnose.common import W_BODY, attitude_T
from dyncomp.logio import FederateLog

GMST = cv.GMST_RATE_RADPS
MU_GGM05C, MU_GEMT1 = 3.986004415e14, 3.98600436e14


@cache
def ref(sid: str) -> FederateLog:
    from dyncomp.federates import run_reference

    return run_reference(load_scenario(sid), "reference")


def rerun(sid: str, change: Callable[[dict], None], note: str) -> FederateLog:
    from dyncomp import _core

    cfg = load_scenario(sid).to_engine_config("reference")
    change(cfg)
    out = _core.run_scenario(json.dumps(cfg))
    meta = copy.deepcopy(ref(sid).meta)
    meta["injected_faults"] = [note]
    return FederateLog(
        columns={k: np.asarray(v, float) for k, v in out["columns"].items()}, meta=meta
    )


def inject(sid: str, trap: str, **kw) -> FederateLog:
    return cv.TRAPS_BY_ID[trap].inject(ref(sid), load_scenario(sid), **kw)


def time_shift(sid: str, dt: float) -> FederateLog:
    """Ephemeris rows of A(t + dt) tagged t (r, v only; Taylor to third order)."""
    a = ref(sid)
    mu = a.meta["constants"]["mu_earth_m3ps2"]
    r = np.column_stack([a.columns[c] for c in cv.POS])
    v = np.column_stack([a.columns[f"v_j2000_{x}_mps"] for x in "xyz"])
    rn = np.linalg.norm(r, axis=1)[:, None]
    acc = np.column_stack([a.columns[f"a_j2000_{x}_mps2"] for x in "xyz"])
    jerk = -mu / rn**3 * (v - 3 * np.sum(r * v, 1)[:, None] * r / rn**2)
    r2 = r + v * dt + acc * dt**2 / 2 + jerk * dt**3 / 6
    v2 = v + acc * dt + jerk * dt**2 / 2
    cols = {"t_s": a.t.copy()}
    for k, x in enumerate("xyz"):
        cols[f"r_j2000_{x}_m"], cols[f"v_j2000_{x}_mps"] = r2[:, k], v2[:, k]
    return FederateLog(columns=cols, meta=copy.deepcopy(a.meta))


def gmst_rate(sid: str, rate: float) -> FederateLog:
    a = ref(sid)
    return cv._earth_spin(a, rate * a.t, f"Earth rotation rate off by {rate:g} rad/s")


def rate_in_j2000(sid: str) -> FederateLog:
    a = ref(sid)
    T = attitude_T(a)
    w = np.column_stack([a.columns[c] for c in W_BODY])
    cols = dict(a.columns)
    wj = np.einsum("nji,nj->ni", T, w)
    for k, c in enumerate(W_BODY):
        cols[c] = wj[:, k]
    return FederateLog(columns=cols, meta=a.meta)


def _v_intrack(cfg: dict, dv: float) -> None:
    v = np.array(cfg["initial_state"]["v_j2000_mps"])
    cfg["initial_state"]["v_j2000_mps"] = (v + dv * v / np.linalg.norm(v)).tolist()


def _r_radial(cfg: dict, dr: float) -> None:
    r = np.array(cfg["initial_state"]["r_j2000_m"])
    cfg["initial_state"]["r_j2000_m"] = (r + dr * r / np.linalg.norm(r)).tolist()


def _set(path: tuple, f) -> Callable[[dict], None]:
    def g(cfg):
        d = cfg
        for k in path[:-1]:
            d = d[k]
        d[path[-1]] = f(d[path[-1]])

    return g


def _bias_angle() -> float:
    from dyncomp.diagnose.common import rotvec

    return float(np.linalg.norm(rotvec(cv._frame_bias_matrix()[None])[0]))


def _eqeq0() -> float:
    return float(cv.iers1996_eqeq_change(ref("RUN_2"), load_scenario("RUN_2"))[0])


#: id -> (builder, expected kind, injected value: number, string or None)
CORPUS: dict[str, tuple[Callable[[], FederateLog], str, object]] = {
    "time_shift_+0.5s": (lambda: time_shift("RUN_2", 0.5), "time_tag_offset", 0.5),
    "time_shift_-2s_8x8": (lambda: time_shift("RUN_3B", -2.0), "time_tag_offset", -2.0),
    "mu_gemt1": (
        lambda: rerun("RUN_2", _set(("gravity", "mu_earth_m3ps2"), lambda m: MU_GEMT1), "mu"),
        "mu_difference",
        MU_GEMT1 - MU_GGM05C,
    ),
    "quaternion_conjugate": (
        lambda: inject("RUN_8A", "quaternion_conjugate"),
        "quaternion_conjugate",
        None,
    ),
    "quaternion_scalar_last": (
        lambda: inject("RUN_8A", "quaternion_scalar_last"),
        "quaternion_scalar_last",
        None,
    ),
    "attitude_matrix_transposed": (
        lambda: inject("RUN_8A", "attitude_matrix_transposed"),
        "attitude_matrix_transposed",
        None,
    ),
    "rnp_transposed": (lambda: inject("RUN_2", "rnp_transposed"), "rnp_transposed", None),
    "km": (lambda: inject("RUN_2", "km"), "km_vs_m", 1000.0),
    "euler_sequence": (
        lambda: inject("RUN_8A", "euler_sequence"),
        "euler_sequence",
        "yaw_pitch_roll",
    ),
    "degrees": (lambda: inject("RUN_8A", "degrees"), "degrees_vs_radians", 180 / math.pi),
    "eqeq_iers1996": (lambda: inject("RUN_2", "eqeq_iers1996"), "eqeq_iers1996", _eqeq0),
    "frame_bias": (lambda: inject("RUN_2", "frame_bias"), "frame_bias", _bias_angle),
    "ut1_+0.1s": (
        lambda: rerun("RUN_2", _set(("time", "ut1_minus_tai_s"), lambda x: x + 0.1), "dUT1"),
        "ut1_offset",
        0.1,
    ),
    "ut1_not_reexpressed": (
        lambda: cv.rerun_ut1_not_reexpressed(load_scenario("RUN_2"))[1],
        "ut1_offset",
        -1.0,
    ),
    "tai_utc_33": (lambda: cv.rerun_tai_utc_33(load_scenario("RUN_4"))[1], "tai_utc_offset", 1.0),
    "v0_+1mm/s_intrack": (
        lambda: rerun("RUN_2", lambda c: _v_intrack(c, 1e-3), "dv0"),
        "initial_state_error",
        1e-3,
    ),
    "r0_+10m_radial_8x8": (
        lambda: rerun("RUN_3B", lambda c: _r_radial(c, 10.0), "dr0"),
        "initial_state_error",
        10.0,
    ),
    "cd_x2_const_density": (
        lambda: rerun("RUN_6A", _set(("drag", "cd"), lambda x: 2 * x), "Cd x2"),
        "drag_scale",
        2.0,
    ),
    "cd_x0.5_met": (
        lambda: rerun("RUN_6B", _set(("drag", "cd"), lambda x: 0.5 * x), "Cd x0.5"),
        "drag_scale",
        0.5,
    ),
    "burn_1s_late": (
        lambda: cv.rerun_switch_late(load_scenario("RUN_6C"), 1.0)[1],
        "switch_time_offset",
        1.0,
    ),
    "burn_1s_early_departure": (
        lambda: cv.rerun_switch_late(load_scenario("RUN_6D"), -1.0)[1],
        "switch_time_offset",
        -1.0,
    ),
    "torque_1s_late": (
        lambda: cv.rerun_switch_late(load_scenario("RUN_9A"), 1.0)[1],
        "switch_time_offset",
        1.0,
    ),
    "no_third_body": (
        lambda: rerun(
            "RUN_4",
            lambda c: [c["gravity"][b].update(enabled=False) for b in ("sun", "moon")],
            "3b",
        ),
        "third_body",
        0.0,
    ),
    "gmst_rate_1e-12": (lambda: gmst_rate("RUN_2", 1e-12), "gmst_rate", 1e-12),
    "body_rate_j2000_axes": (lambda: rate_in_j2000("RUN_8B"), "body_rate_frame", None),
}

SCENARIO = {
    "time_shift_-2s_8x8": "RUN_3B",
    "r0_+10m_radial_8x8": "RUN_3B",
    "tai_utc_33": "RUN_4",
    "no_third_body": "RUN_4",
    "cd_x2_const_density": "RUN_6A",
    "cd_x0.5_met": "RUN_6B",
    "burn_1s_late": "RUN_6C",
    "burn_1s_early_departure": "RUN_6D",
    "torque_1s_late": "RUN_9A",
    "body_rate_j2000_axes": "RUN_8B",
}


def _scenario(case: str) -> str:
    if case in SCENARIO:
        return SCENARIO[case]
    return (
        "RUN_8A"
        if CORPUS[case][1]
        in (
            "quaternion_conjugate",
            "quaternion_scalar_last",
            "attitude_matrix_transposed",
            "euler_sequence",
            "degrees_vs_radians",
        )
        else "RUN_2"
    )


def _hit(case: str) -> tuple[bool, bool, str]:
    build, kind, want = CORPUS[case]
    want = want() if callable(want) else want
    e = explain(ref(_scenario(case)), build())
    top = e.causes[0] if e.causes else None
    kind_ok = top is not None and top.kind == kind
    if want is None or top is None:
        est_ok = kind_ok
    elif isinstance(want, str):
        est_ok = top.estimate == want
    elif want == 0.0:
        est_ok = isinstance(top.estimate, float) and abs(top.estimate) < 0.1
    else:
        est_ok = isinstance(top.estimate, float) and abs(top.estimate / want - 1) <= 0.10
    got = "-" if top is None else f"{top.kind} {top.estimate!r} {top.unit} (score {top.score:.3g})"
    got += f" -> {e.status}"
    return kind_ok, kind_ok and est_ok, f"{case:<28} want {kind} {want!r}; got {got}"


@pytest.mark.slow
def test_corpus_hit_rate() -> None:
    assert len(CORPUS) >= 20
    rows = [_hit(c) for c in CORPUS]
    for _, _, line in rows:
        print(line)
    kind_rate = sum(k for k, _, _ in rows) / len(rows)
    est_rate = sum(e for _, e, _ in rows) / len(rows)
    print(
        f"hit rate: kind first {kind_rate:.0%}, kind first and estimate within 10 % {est_rate:.0%}"
        f" of {len(rows)} seeded faults"
    )
    assert est_rate >= 0.9


def test_kinds_are_documented() -> None:
    from pathlib import Path

    doc = (Path(__file__).parents[1] / "docs" / "diagnosis.md").read_text()
    missing = [k for k in KINDS if f"`{k}`" not in doc]
    assert not missing, f"kinds not in docs/diagnosis.md: {missing}"


def test_bad_input_is_named() -> None:
    from dyncomp import DyncompInputError

    a = ref("RUN_2")
    only_t = FederateLog(columns={"t_s": a.t.copy()}, meta=a.meta)
    with pytest.raises(DyncompInputError, match="share no compared quantity"):
        explain(a, only_t)
    late = FederateLog(columns={k: v[:3] for k, v in a.columns.items()}, meta=a.meta)
    late.columns["t_s"] = late.columns["t_s"] + 0.5
    with pytest.raises(DyncompInputError, match="no common log time"):
        explain(a, late)


def test_no_difference() -> None:
    e = explain(ref("RUN_2"), ref("RUN_2"))
    print(e.status, e.difference)
    assert e.status == "NO_DIFFERENCE" and e.exit_code() == 0 and not e.causes


def test_rotvec_matches_passive_rotation() -> None:
    from dyncomp.diagnose.common import rot_from_vec, rotvec

    th = np.array([[0.0, 0.0, 0.3], [1e-7, -2e-7, 3e-8], [0.5, -1.0, 2.0]])
    assert np.allclose(rotvec(passive_rot(2, [0.3]))[0], [0, 0, 0.3], atol=1e-15)
    err = float(np.max(np.abs(rotvec(rot_from_vec(th)) - th)))
    print(f"rotvec(rot_from_vec(θ)) − θ: {err:.3g} rad")
    assert err < 1e-14


def test_earth_frame_tilt_and_spin() -> None:
    """Basilisk's SPICE IAU_EARTH case: another Earth-fixed frame, spin −207″ about Z and the pole
    tilted by 8.4″ in inertial axes (as measured with Basilisk), injected into T, R, r_ecef."""
    from dyncomp.diagnose.common import rot_from_vec

    a = ref("RUN_2")
    arc = math.pi / 648000
    tilt = np.array([8.4 * arc / math.sqrt(2), -8.4 * arc / math.sqrt(2), 0.0])
    spin = passive_rot(2, np.full(len(a.t), -207 * arc))
    Q = rot_from_vec(tilt[None])[0]
    cols = dict(a.columns)
    T = cv._get_m(a, "T_j2000_to_ecef")
    Tb = spin @ T @ Q
    cv._set_m(cols, "T_j2000_to_ecef", Tb)
    cv._set_m(cols, "R", spin @ cv._get_m(a, "R"))
    r = cv._get_v(a, cv.POS)
    cv._set_v(cols, cv.ECEF, np.einsum("nij,nj->ni", Tb, r))
    e = explain(a, FederateLog(columns=cols, meta=a.meta))
    top = e.causes[0]
    d = top.details
    print(
        f"{top.kind}: tilt {d['tilt_rad'] / arc:.4g}″ (8.4), spin {d['spin_rad'] / arc:.5g}″ (−207)"
    )
    print(top.evidence, top.residual)
    assert top.kind == "earth_frame_rotation"
    assert abs(d["tilt_rad"] / arc - 8.4) < 0.084 and abs(d["spin_rad"] / arc + 207) < 0.2


@pytest.mark.parametrize(
    ("case", "change"),
    [
        ("cd_x2_const_density", "cd_x2"),
        ("burn_1s_late", "windows_+1s"),
        ("no_third_body", "no_third_body"),
        ("tai_utc_33", "tai_utc_+1s"),
        ("eqeq_iers1996", "eqeq_iers1996"),
    ],
)
def test_attribution_by_reruns(case: str, change: str) -> None:
    from dyncomp.diagnose.attribution import attribute

    sid = _scenario(case)
    b = CORPUS[case][0]()
    rows = attribute(b, sid, ref=ref(sid))
    for r in rows[:3]:
        print(f"{case}: {r['change']} leaves {r['score']:.3g} (before {r['score_before']:.3g})")
    assert rows[0]["change"] == change and rows[0]["explains"]
    e = explain(ref(sid), b)
    e.reruns = rows
    assert e.status == "EXPLAINED" and e.exit_code() == 0


def test_attribution_field_gemt1() -> None:
    """A peer run with GEM-T1's μ and field in the 8×8 case: the field change reproduces it."""
    from dyncomp.diagnose.attribution import CHANGES_BY_ID, attribute
    from dyncomp.diagnose.attribution import rerun as rerun_change

    sc = load_scenario("RUN_3B")
    b = rerun_change(sc, CHANGES_BY_ID["field_gemt1"], ref("RUN_3B"))
    rows = attribute(b, sc, ref=ref("RUN_3B"))
    print([(r["change"], f"{r['score']:.3g}") for r in rows[:3]])
    assert rows[0]["change"] == "field_gemt1" and rows[0]["score"] < 1e-6


def write(log: FederateLog, path) -> None:
    from dyncomp.logio import write_log

    meta = {k: v for k, v in log.meta.items() if k != "injected_faults"}
    write_log(FederateLog(columns=log.columns, meta=meta), path)


def test_cli_explain_rerun(tmp_path, capsys) -> None:
    """Cd doubled: the fit alone leaves the linearisation residual (LIKELY, exit 1); with
    --rerun the Cd×2 rerun reproduces B (EXPLAINED, exit 0)."""
    from dyncomp.cli import main

    pa, pb = tmp_path / "a.parquet", tmp_path / "b.parquet"
    write(ref("RUN_6A"), pa)
    write(CORPUS["cd_x2_const_density"][0](), pb)
    assert main(["explain", str(pa), str(pb)]) == 1
    assert capsys.readouterr().out.rstrip().endswith("LIKELY")
    assert main(["explain", str(pa), str(pb), "--rerun", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    r0 = doc["reruns"][0]
    print(doc["status"], r0["change"], f"{r0['score']:.3g} (before {r0['score_before']:.3g})")
    assert doc["status"] == "EXPLAINED" and r0["change"] == "cd_x2"


def test_cli_explain(tmp_path, capsys) -> None:
    from dyncomp.cli import main

    pa, pb = tmp_path / "a.parquet", tmp_path / "b.parquet"
    write(ref("RUN_2"), pa)
    write(inject("RUN_2", "eqeq_iers1996"), pb)
    assert main(["explain", str(pa), str(pb), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    print(doc["status"], doc["causes"][0]["kind"], doc["causes"][0]["estimate"])
    assert doc["status"] == "EXPLAINED" and doc["causes"][0]["kind"] == "eqeq_iers1996"
    assert main(["explain", str(pa), str(tmp_path / "missing.parquet")]) == 2
    # an unexplained difference: two superposed faults (EqEq terms and a frame bias)
    wild = cv.TRAPS_BY_ID["frame_bias"].inject(
        inject("RUN_2", "eqeq_iers1996"), load_scenario("RUN_2")
    )
    write(wild, pb)
    code = main(["explain", str(pa), str(pb)])
    out = capsys.readouterr().out
    print(out.splitlines()[-1])
    assert code == 1 and out.rstrip().endswith("UNEXPLAINED")


def test_likely_causes_api() -> None:
    from dyncomp.diagnose import likely_causes

    out = likely_causes(ref("RUN_8A"), inject("RUN_8A", "quaternion_conjugate"))
    print(out[0]["kind"], out[0]["residual"].get("att_q"))
    assert out[0]["kind"] == "quaternion_conjugate" and out[0]["explains"]
    assert {"kind", "description", "estimate", "unit", "residual", "evidence"} <= set(out[0])


def test_real_orekit_eme2000_is_the_frame_bias(data) -> None:
    """Orekit's own RUN_2 OEM in EME2000 (python/dyncomp/data/ccsds): the 0.76 m difference
    is the frame bias, estimated against erfa.bp06 (independent), and removed by it."""
    from dyncomp.importers.ccsds import import_ccsds

    b = import_ccsds(data / "ccsds" / "RUN_2_orekit_eme2000.oem.kvn", "RUN_2")
    e = explain(ref("RUN_2"), b)
    top = e.causes[0]
    print(e.render(2))
    want = _bias_angle()
    print(f"frame bias: estimated {top.estimate:.6g} rad, erfa.bp06 {want:.6g} rad")
    assert top.kind == "frame_bias" and e.status == "EXPLAINED"
    assert abs(top.estimate / want - 1) < 1e-3
    assert top.residual["r_j2000"] < 1e-5 < e.difference["r_j2000"] / 1e4


def test_real_jeod_rows_within_tolerance(data) -> None:
    """JEOD's logged RUN_3B rows against the reference: a difference above the floor but inside
    every tolerance (status WITHIN_TOLERANCE, exit 0)."""
    from dyncomp.importers.jeod import import_jeod_csv

    b = import_jeod_csv(data / "jeod" / "RUN_3B_log_state_ASCII.csv", "RUN_3B")
    e = explain(ref("RUN_3B"), b)
    print(e.status, {k: f"{v:.3g}" for k, v in e.difference.items()})
    assert e.status == "WITHIN_TOLERANCE" and e.exit_code() == 0


@pytest.mark.parametrize(
    ("case", "want"),
    [
        ("v0_+1mm/s_intrack", 1e-3),
        ("r0_+10m_radial_8x8", 10.0),
        ("cd_x2_const_density", 2.0),
        ("burn_1s_early_departure", -1.0),
        ("no_third_body", 0.0),
    ],
)
def test_rerun_at_the_estimate(case: str, want: float) -> None:
    """The linearised fits leave (Δr)²/r; rerunning the engine at the fitted value and
    refining by Gauss–Newton on reruns reproduces B to within every tolerance and recovers
    the injected value (for the initial state: |Δv0| or |Δr0|)."""
    from dyncomp.diagnose.attribution import confirm

    sid = _scenario(case)
    b = CORPUS[case][0]()
    e = explain(ref(sid), b)
    r = confirm(e.causes, b, sid, top=1)[0]
    x = np.asarray(r["estimate_rerun"])
    got = float(np.linalg.norm(x[3:] if want == 1e-3 else x[:3])) if len(x) == 6 else x[0]
    print(
        f"{case}: fit {r['estimate_fit']}, rerun {x.tolist()} -> {got:.9g} (injected {want}); "
        f"score {r['score_before']:.3g} -> {r['score_at_fit']:.3g} -> {r['score']:.3g}"
    )
    assert r["explains"] and r["score"] < 1e-2
    assert abs(got - want) <= 1e-4 * max(abs(want), 1.0)
