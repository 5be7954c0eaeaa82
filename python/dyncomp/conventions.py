"""The conventions guide: every trap a team meets when it configures its simulator from the
catalogue, as data, with a way to reproduce it on dyncomp's own reference and an independent
estimate of what it does to the criteria.

A :class:`Trap` says what dyncomp (and JEOD) do, what a tool typically does instead, how to
check one's set-up, and either injects the wrong convention into a reference log
(``inject``: the same trajectory logged the other way) or reruns the reference with the wrong
setting (``rerun``: the engine configuration changed the way the tool would, the metadata
still claiming the scenario's values, as the tool's log would). :func:`measure` compares the
result with the correct reference under the scenario's criteria; :func:`Trap.estimate` gives
the size of the effect from an independent model (pyerfa, jplephem-free closed forms), so a
test can check the measurement rather than trusting it. ``dyncomp plan`` prints the guide
with the measured effects; ``dyncomp validate`` detects the traps in a log at t = 0; the
seeded-fault corpus of the diagnosis tests reuses the injections.
"""

from __future__ import annotations

import copy
import json
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import erfa
import numpy as np

from dyncomp.catalogue import Scenario, load_scenario
from dyncomp.compare.rotations import mat_to_euler, mat_to_quat, passive_rot
from dyncomp.logio import FederateLog

ARCSEC = math.pi / (180.0 * 3600.0)
#: dGMST/dUT1 [rad/s] (Aoki et al. 1982: 1.00273781191135448 rev per UT1 day)
GMST_RATE_RADPS = 1.00273781191135448 * 2.0 * math.pi / 86400.0

POS = ("r_j2000_x_m", "r_j2000_y_m", "r_j2000_z_m")
ECEF = ("r_ecef_x_m", "r_ecef_y_m", "r_ecef_z_m")
QUAT = ("q_j2000_body_s", "q_j2000_body_x", "q_j2000_body_y", "q_j2000_body_z")


def _vcols(stem: str, unit: str) -> tuple[str, str, str]:
    return (f"{stem}_x_{unit}", f"{stem}_y_{unit}", f"{stem}_z_{unit}")


def _mcols(stem: str) -> tuple[str, ...]:
    return tuple(f"{stem}_{i}{j}" for i in range(3) for j in range(3))


#: vector groups expressed in J2000 (rotated by a change of inertial frame)
J2000_VECTORS = tuple(
    _vcols(s, u)
    for s, u in (
        ("r_j2000", "m"),
        ("v_j2000", "mps"),
        ("a_j2000", "mps2"),
        ("a_nongrav_j2000", "mps2"),
        ("a_grav_earth_j2000", "mps2"),
        ("a_grav_3body_j2000", "mps2"),
        ("r_sun_j2000", "m"),
        ("r_moon_j2000", "m"),
    )
)


def _get_v(log: FederateLog, cols: tuple[str, ...]) -> np.ndarray | None:
    return np.column_stack([log.columns[c] for c in cols]) if log.has(*cols) else None


def _set_v(cols_out: dict[str, np.ndarray], cols: tuple[str, ...], v: np.ndarray) -> None:
    for k, c in enumerate(cols):
        cols_out[c] = np.ascontiguousarray(v[:, k])


def _get_m(log: FederateLog, stem: str) -> np.ndarray | None:
    cols = _mcols(stem)
    if not log.has(*cols):
        return None
    return np.stack([log.columns[c] for c in cols], axis=1).reshape(-1, 3, 3)


def _set_m(cols_out: dict[str, np.ndarray], stem: str, m: np.ndarray) -> None:
    flat = m.reshape(-1, 9)
    for k, c in enumerate(_mcols(stem)):
        cols_out[c] = np.ascontiguousarray(flat[:, k])


def _copy(log: FederateLog, note: str) -> tuple[FederateLog, dict[str, np.ndarray]]:
    cols = {k: np.array(v, copy=True) for k, v in log.columns.items()}
    meta = copy.deepcopy(log.meta)
    meta.setdefault("injected_faults", []).append(note)
    return FederateLog(columns=cols, meta=meta, source=log.source), cols


def _tt_centuries(log: FederateLog, scenario: Scenario) -> np.ndarray:
    """Julian centuries of TT since J2000 at the log's times (fixed offsets of the scenario)."""
    t = scenario.settings["time"]
    y, mo, d = (int(x) for x in t["epoch_utc"][:10].split("-"))
    hh, mi, ss = t["epoch_utc"][11:-1].split(":")
    djm0, djm = erfa.cal2jd(y, mo, d)
    sod = int(hh) * 3600 + int(mi) * 60 + float(ss)
    offset = t["tai_minus_utc_s"] + t["tt_minus_tai_s"]
    jd = (djm0 - 2451545.0) + djm + (sod + offset + log.t) / 86400.0
    return jd / 36525.0


# --------------------------------------------------------------------------- injections
def _rotate_inertial(log: FederateLog, B: np.ndarray, note: str) -> FederateLog:
    """The same trajectory expressed in inertial axes B·(J2000): vectors v' = B v, matrices
    that map J2000 to something get ·Bᵀ (so Earth-fixed and body vectors are unchanged)."""
    out, cols = _copy(log, note)
    for g in J2000_VECTORS:
        v = _get_v(log, g)
        if v is not None:
            _set_v(cols, g, v @ B.T)
    for stem in ("P", "T_j2000_to_ecef", "T_j2000_body"):
        m = _get_m(log, stem)
        if m is not None:
            _set_m(cols, stem, m @ B.T)
    T = _get_m(out, "T_j2000_body")
    if T is not None and log.has(*QUAT):
        _set_v(cols, QUAT, mat_to_quat(T))
    seq = (log.meta.get("euler_sequences") or {}).get("j2000")
    e_cols = ("euler_j2000_1_rad", "euler_j2000_2_rad", "euler_j2000_3_rad")
    if T is not None and seq and log.has(*e_cols):
        _set_v(cols, e_cols, mat_to_euler(T, seq))
    return out


def _frame_bias_matrix() -> np.ndarray:
    """The ICRS/GCRS -> mean J2000 frame bias (IERS 2003, erfa.bp06)."""
    rb, _rp, _rbp = erfa.bp06(2451545.0, 0.0)
    return np.asarray(rb)


def inject_frame_bias(log: FederateLog, scenario: Scenario) -> FederateLog:
    return _rotate_inertial(
        log, _frame_bias_matrix(), "frame_bias: inertial axes = EME2000 of a GCRF-based chain"
    )


def _earth_spin(log: FederateLog, dtheta: np.ndarray, note: str) -> FederateLog:
    """GAST changed by ``dtheta`` [rad]: R' = R3(dθ)·R, T' = R'·N·P, Earth-fixed position
    r' = T'·r (the inertial trajectory unchanged)."""
    out, cols = _copy(log, note)
    M = passive_rot(2, dtheta)
    for stem in ("R", "T_j2000_to_ecef"):
        m = _get_m(log, stem)
        if m is not None:
            _set_m(cols, stem, M @ m)
    r = _get_v(log, ECEF)
    if r is not None:
        _set_v(cols, ECEF, np.einsum("nij,nj->ni", M, r))
    for c in ("gast_rad", "eqeq_rad"):
        if c in cols:
            cols[c] = cols[c] + dtheta
    if "lon_rad" in cols:
        cols["lon_rad"] = cols["lon_rad"] - dtheta
    return out


def iers1996_eqeq_change(log: FederateLog, scenario: Scenario) -> np.ndarray:
    """GAST(IERS 1996) − GAST(dyncomp/JEOD) [rad]: the complementary terms 0.00264″ sin Ω +
    0.000063″ sin 2Ω (IERS Conventions 1996, ch. 5) plus Δψ (cos ε̄ − cos ε) for the mean
    obliquity ε̄ used instead of the true one ε = ε̄ + Δε."""
    tc = _tt_centuries(log, scenario)
    omega = np.array([erfa.faom03(x) for x in tc])
    comp = (0.00264 * np.sin(omega) + 0.000063 * np.sin(2 * omega)) * ARCSEC
    eps_mean = np.array([erfa.obl80(2451545.0, x * 36525.0) for x in tc])
    dpsi = log.columns["dpsi_rad"] if "dpsi_rad" in log.columns else np.zeros_like(tc)
    deps = log.columns["deps_rad"] if "deps_rad" in log.columns else np.zeros_like(tc)
    return comp + dpsi * (np.cos(eps_mean) - np.cos(eps_mean + deps))


def inject_eqeq_iers1996(log: FederateLog, scenario: Scenario) -> FederateLog:
    return _earth_spin(
        log,
        iers1996_eqeq_change(log, scenario),
        "eqeq_iers1996: GAST with the IERS 1996 complementary terms and the mean obliquity",
    )


def _transpose(log: FederateLog, stems: tuple[str, ...], note: str) -> FederateLog:
    out, cols = _copy(log, note)
    for stem in stems:
        m = _get_m(log, stem)
        if m is not None:
            _set_m(cols, stem, np.swapaxes(m, 1, 2))
    return out


def inject_rnp_transposed(log: FederateLog, scenario: Scenario) -> FederateLog:
    return _transpose(
        log,
        ("P", "N", "R", "T_j2000_to_ecef"),
        "rnp_transposed: P, N, R, T logged transposed (as JEOD logs them)",
    )


def inject_attitude_matrix_transposed(log: FederateLog, scenario: Scenario) -> FederateLog:
    return _transpose(
        log, ("T_j2000_body",), "attitude_matrix_transposed: T_body_to_j2000 logged as T_j2000_body"
    )


def _only_quaternion(out: FederateLog, cols: dict[str, np.ndarray], keep_matrix: bool) -> None:
    """A tool that logs a quaternion and no attitude matrix (the comparison then uses q)."""
    if not keep_matrix:
        for c in _mcols("T_j2000_body"):
            cols.pop(c, None)
        out.meta["injected_faults"][-1] += "; no attitude matrix logged"


def inject_quaternion_conjugate(
    log: FederateLog, scenario: Scenario, keep_matrix: bool = False
) -> FederateLog:
    out, cols = _copy(log, "quaternion_conjugate: Hamilton quaternion of the same attitude")
    for c in QUAT[1:]:
        if c in cols:
            cols[c] = -cols[c]
    _only_quaternion(out, cols, keep_matrix)
    return out


def inject_quaternion_scalar_last(
    log: FederateLog, scenario: Scenario, keep_matrix: bool = False
) -> FederateLog:
    out, cols = _copy(log, "quaternion_scalar_last: [x, y, z, s] in the [s, x, y, z] columns")
    if log.has(*QUAT):
        s, x, y, z = (log.columns[c] for c in QUAT)
        for c, v in zip(QUAT, (x, y, z, s), strict=True):
            cols[c] = np.array(v, copy=True)
    _only_quaternion(out, cols, keep_matrix)
    return out


def _other_sequence(seq: str) -> str:
    return {"roll_pitch_yaw": "yaw_pitch_roll", "pitch_yaw_roll": "roll_pitch_yaw"}.get(
        seq, "roll_pitch_yaw"
    )


def _only_euler(out: FederateLog, cols: dict[str, np.ndarray], keep_others: bool) -> None:
    """A tool that logs Euler angles and neither matrix nor quaternion (compared on them)."""
    if not keep_others:
        for c in (*_mcols("T_j2000_body"), *QUAT):
            cols.pop(c, None)
        out.meta["injected_faults"][-1] += "; only Euler angles logged"


def inject_euler_sequence(
    log: FederateLog, scenario: Scenario, keep_others: bool = False
) -> FederateLog:
    """Angles of another sequence written while the metadata names the scenario's."""
    out, cols = _copy(log, "euler_sequence: angles of another sequence than the metadata names")
    T = _get_m(log, "T_j2000_body")
    seq = (log.meta.get("euler_sequences") or {}).get("j2000")
    if T is not None and seq:
        other = _other_sequence(seq)
        out.meta["injected_faults"][-1] += f" ({other} instead of {seq})"
        _set_v(
            cols,
            ("euler_j2000_1_rad", "euler_j2000_2_rad", "euler_j2000_3_rad"),
            mat_to_euler(T, other),
        )
    _only_euler(out, cols, keep_others)
    return out


def inject_degrees(log: FederateLog, scenario: Scenario, keep_others: bool = False) -> FederateLog:
    out, cols = _copy(log, "degrees: Euler angles in degrees in the *_rad columns")
    for c in list(cols):
        if c.startswith("euler_") and c.endswith("_rad"):
            cols[c] = np.degrees(cols[c])
    _only_euler(out, cols, keep_others)
    return out


def inject_km(log: FederateLog, scenario: Scenario) -> FederateLog:
    out, cols = _copy(log, "km: positions in km in the *_m columns")
    for g in (POS, ECEF):
        for c in g:
            if c in cols:
                cols[c] = cols[c] / 1000.0
    return out


# ------------------------------------------------------------------------------ reruns
def _rerun(
    scenario: Scenario, change: Callable[[dict[str, Any]], None], note: str, mode: str = "reference"
) -> tuple[FederateLog, FederateLog]:
    """(reference log, log of the engine configuration after ``change``), the second with the
    reference's metadata: a tool's log claims the scenario's settings."""
    from dyncomp import _core
    from dyncomp.federates import run_reference

    ref = run_reference(scenario, mode)
    cfg = scenario.to_engine_config(mode)
    change(cfg)
    out = _core.run_scenario(json.dumps(cfg))
    cols = {k: np.asarray(v, dtype=float) for k, v in out["columns"].items()}
    meta = copy.deepcopy(ref.meta)
    meta.setdefault("injected_faults", []).append(note)
    return ref, FederateLog(columns=cols, meta=meta)


def rerun_tai_utc_33(scenario: Scenario) -> tuple[FederateLog, FederateLog]:
    """The UTC epoch given to a tool that knows the real 33 s TAI−UTC of 2007 (the scenario
    fixes 32 s), UT1−UTC typed as the scenario's: TAI and TT start 1 s later, UT1 unchanged."""

    def change(cfg: dict[str, Any]) -> None:
        cfg["time"]["tai_minus_utc_s"] += 1.0
        cfg["time"]["ut1_minus_tai_s"] -= 1.0

    return _rerun(scenario, change, "tai_utc_33: TAI−UTC 33 s with the UTC epoch, UT1−UTC kept")


def rerun_ut1_not_reexpressed(scenario: Scenario) -> tuple[FederateLog, FederateLog]:
    """The epoch built in TAI correctly, but UT1−UTC typed as the scenario's −0.469 s against a
    UTC that is 33 s behind TAI: UT1 1 s early."""

    def change(cfg: dict[str, Any]) -> None:
        cfg["time"]["ut1_minus_tai_s"] -= 1.0

    return _rerun(
        scenario, change, "ut1_not_reexpressed: UT1−UTC not re-expressed against the tool's UTC"
    )


def rerun_switch_late(scenario: Scenario, dt_s: float = 1.0) -> tuple[FederateLog, FederateLog]:
    """Force/torque windows switched ``dt_s`` late (a tool whose steps do not land on the
    switch times)."""

    def change(cfg: dict[str, Any]) -> None:
        for w in cfg.get("wrenches", []):
            w["t_on_s"] += dt_s
            w["t_off_s"] += dt_s

    return _rerun(scenario, change, f"switch_late: every wrench window {dt_s:g} s late")


# ------------------------------------------------------------------------------ estimates
def _rnp_of(log: FederateLog, stems=("P", "N", "R", "T_j2000_to_ecef")) -> dict[str, np.ndarray]:
    return {s: m for s in stems if (m := _get_m(log, s)) is not None}


def est_frame_bias(log: FederateLog, scenario: Scenario) -> dict[str, float]:
    B = _frame_bias_matrix()
    r = _get_v(log, POS)
    out = {
        "rnp_elements": float(np.max(np.abs(_get_m(log, "T_j2000_to_ecef") @ (B.T - np.eye(3)))))
    }
    out["pos_j2000"] = float(np.max(np.linalg.norm(r @ (B.T - np.eye(3)).T, axis=1)))
    out["pos_ecef"] = 0.0
    return out


def est_eqeq(log: FederateLog, scenario: Scenario) -> dict[str, float]:
    """Independent of the injection: erfa.eect00 (IERS 2003 complementary terms), whose
    leading terms are the IERS 1996 ones; mean-vs-true obliquity adds < 1e-13 rad."""
    tc = _tt_centuries(log, scenario)
    d = np.array([erfa.eect00(2451545.0, x * 36525.0) for x in tc])
    rho = np.hypot(log.columns[ECEF[0]], log.columns[ECEF[1]])
    return {
        "rnp_elements": float(np.max(np.abs(d))),
        "pos_ecef": float(np.max(np.abs(d) * rho)),
        "pos_j2000": 0.0,
    }


def est_ut1_1s(log: FederateLog, scenario: Scenario) -> dict[str, float]:
    """GMST 1982 (erfa.gmst82) one UT1 second apart; planet-fixed error = Δθ × distance from
    the spin axis."""
    d = abs(erfa.gmst82(2454424.5, 1.0 / 86400.0) - erfa.gmst82(2454424.5, 0.0))
    rho = np.hypot(log.columns[ECEF[0]], log.columns[ECEF[1]])
    return {"rnp_elements": d, "pos_ecef": float(np.max(d * rho))}


def est_tai_utc(log: FederateLog, scenario: Scenario) -> dict[str, float]:
    """Sun and Moon evaluated 1 s later: |v| × 1 s, with the velocity from jplephem's DE405
    (independent of dyncomp's DE405 reader)."""
    import warnings

    import de405

    with warnings.catch_warnings():  # jplephem's module for the de405 layout is deprecated
        warnings.simplefilter("ignore")
        from jplephem.ephem import Ephemeris  # a dev dependency, imported only here

    eph = Ephemeris(de405)
    tc = _tt_centuries(log, scenario)
    jd = 2451545.0 + tc * 36525.0
    emrat = 1.0 / (1.0 + eph.EMRAT)
    _, v_emb = eph.position_and_velocity("earthmoon", jd)
    _, v_moon = eph.position_and_velocity("moon", jd)
    _, v_sun = eph.position_and_velocity("sun", jd)
    v_earth = v_emb - v_moon * emrat
    km_per_day = 1000.0 / 86400.0
    vs = np.linalg.norm((v_sun - v_earth).T, axis=1) * km_per_day
    vm = np.linalg.norm(v_moon.T, axis=1) * km_per_day
    return {"sun_pos": float(np.max(vs)), "moon_pos": float(np.max(vm))}


def est_quaternion_conjugate(log: FederateLog, scenario: Scenario) -> dict[str, float]:
    """The conjugate is the inverse attitude: the error is the rotation from T to Tᵀ, twice
    the attitude's rotation angle (mod 360°), from the attitude matrix (not the quaternion)."""
    T = _get_m(log, "T_j2000_body")
    ang = np.arccos(np.clip((np.trace(T, axis1=1, axis2=2) - 1.0) / 2.0, -1.0, 1.0))
    two = np.degrees(2 * ang)
    return {"rotation_angle": float(np.max(np.minimum(two, 360.0 - two)))}


def est_km(log: FederateLog, scenario: Scenario) -> dict[str, float]:
    r = np.linalg.norm(_get_v(log, POS), axis=1)
    return {"pos_j2000": float(np.max(r) * 0.999)}


def est_switch_late(log: FederateLog, scenario: Scenario, dt_s: float = 1.0) -> dict[str, float]:
    """A torque τ on [t_on, t_off) switched dt late leaves the body turned by ω·dt at the end,
    ω = τ/I the spin the window gives about a principal axis (small-angle, torque about a
    principal axis, no other torque): ω dt in degrees."""
    cfg = scenario.to_engine_config("reference")
    inertia = np.asarray(cfg["mass"]["inertia_body_kgm2"], dtype=float)
    struct_to_body = np.asarray(cfg["mass"]["t_struct_to_body"], dtype=float)
    worst = 0.0
    for w in cfg.get("wrenches", []):
        tau = struct_to_body @ np.asarray(w["torque_struct_nm"], dtype=float)
        if not np.any(tau):
            continue
        alpha = np.linalg.solve(inertia, tau)
        omega = np.linalg.norm(alpha) * (w["t_off_s"] - w["t_on_s"])
        worst = max(worst, math.degrees(omega * dt_s))
    return {"rotation_angle": worst}


@dataclass(frozen=True)
class Trap:
    """One convention trap of the guide."""

    id: str
    title: str
    convention: str
    pitfall: str
    check: str
    scenario: str
    inject: Callable[[FederateLog, Scenario], FederateLog] | None = None
    rerun: Callable[[Scenario], tuple[FederateLog, FederateLog]] | None = None
    estimate: Callable[[FederateLog, Scenario], dict[str, float]] | None = None
    seen_in: str = ""


TRAPS: tuple[Trap, ...] = (
    Trap(
        "frame_bias",
        "J2000 is not EME2000-with-frame-bias",
        "dyncomp's and JEOD's J2000 is the IAU-1976/1980 mean equator and equinox of J2000 with "
        "no frame bias: P (IAU 1976) maps it straight to mean-of-date. A chain attached to GCRF "
        "(Orekit's GCRF-based IERS 1996 MOD/TOD/GTOD with no EOP corrections) matches it.",
        "Taking a tool's 'EME2000' (GCRF rotated by the frame bias, ~23 mas) as the scenario's "
        "J2000 while its Earth chain starts from GCRF. Tools that take GCRF states (satkit, "
        "brahe) need the J2000 state rotated by the frame bias first.",
        "At t = 0 the logged T_j2000_to_ecef must equal the reference value below to 1e-12; a "
        "~1e-7 rotation that is not about Z is the frame bias.",
        "RUN_2",
        inject=inject_frame_bias,
        estimate=est_frame_bias,
        seen_in="Orekit EME2000: RUN_2 RNP 8.7e-8, planet-fixed 0.73 m; RUN_3B J2000 0.10 m",
    ),
    Trap(
        "eqeq_iers1996",
        "The equation of the equinoxes is Δψ cos ε (true obliquity), no complementary terms",
        "GAST = GMST(1982) + Δψ cos(ε̄ + Δε) (SCENARIOS.md sec. 3, as JEOD and dyncomp).",
        "IERS 1996 (Orekit, GMAT) adds 0.00264″ sin Ω + 0.000063″ sin 2Ω and uses the mean "
        "obliquity: GAST differs by ~6e-9 rad. Neither tool has a switch; the paper's 1e-9 on "
        "RNP cannot be met across the two conventions without a correction (GMAT: UT1−UTC "
        "+0.5310778 s instead of +0.531 s cancels it to 1.35e-11 over the run).",
        "At t = 0, R (or T) differs from the reference by a rotation about Z of ~-6e-9 rad.",
        "RUN_2",
        inject=inject_eqeq_iers1996,
        estimate=est_eqeq,
        seen_in="Orekit and GMAT: RUN_2 RNP 5.7e-9 (R only), planet-fixed 3.8 cm",
    ),
    Trap(
        "tai_utc_33",
        "Build the epoch in TAI: the scenario fixes TAI−UTC = 32 s",
        "t = 0 is 2007-11-20T00:00:00 UTC with TAI−UTC = 32 s (the value JEOD's runs use), "
        "i.e. 2007-11-20T00:00:32 TAI; TT = TAI + 32.184 s; UT1 = TAI − 32.469 s.",
        "A tool with a leap-second table knows the real 33 s of 2007: given the UTC epoch it "
        "starts 1 s later in TAI/TT (Sun and Moon 1 s off).",
        "Give the tool the TAI epoch; at t = 0 the Sun position must match the reference to "
        "metres (1 s shifts it by ~30 km, the Moon by ~1 km).",
        "RUN_4",
        rerun=rerun_tai_utc_33,
        estimate=est_tai_utc,
        seen_in="Orekit, GMAT (both have the real 33 s)",
    ),
    Trap(
        "ut1_not_reexpressed",
        "Re-express UT1−UTC against the tool's own UTC",
        "UT1 − TAI = −32.469 s is what matters; with TAI−UTC 32 s that is UT1−UTC = −0.469 s.",
        "In a tool whose UTC has 33 s, UT1−UTC must be +0.531 s; typing −0.469 s puts UT1 1 s "
        "early: the Earth is rotated by 7.3e-5 rad.",
        "At t = 0, GAST must match the reference to 1e-12 rad; a Z rotation of ~7.3e-5 rad is a "
        "1 s UT1 error.",
        "RUN_2",
        rerun=rerun_ut1_not_reexpressed,
        estimate=est_ut1_1s,
        seen_in="GMAT: UT1−UTC −0.469 s typed directly, 493 m planet-fixed",
    ),
    Trap(
        "rnp_transposed",
        "P, N, R and T are conventional (not transposed) matrices",
        "The log holds P (J2000 -> mean of date), N (mean -> true of date), R = R3(GAST) and "
        "T_j2000_to_ecef = R N P, each mapping vectors forward (v_out = M v_in).",
        "JEOD logs its RNP matrices transposed; a tool logging its rotation objects' inverse "
        "(e.g. a 'from ECEF to inertial' DCM) does the same.",
        "At t = 0, T·r_j2000 must equal the logged r_ecef; P must be close to the identity in "
        "2007 with P_01 ≈ −0.0016 (not +0.0016).",
        "RUN_2",
        inject=inject_rnp_transposed,
    ),
    Trap(
        "quaternion_conjugate",
        "The attitude quaternion is JEOD's left-transformation quaternion",
        "q = [cos(θ/2), −sin(θ/2) u] for a body frame rotated by θ about u from J2000 "
        "(LOG_SCHEMA.md); it equals the matrix T_j2000_body logged beside it.",
        "Hamilton-convention quaternions (Basilisk's Euler parameters β of σ_BN, most "
        "libraries) are the conjugate: logged unconverted they fail by up to 180°.",
        "At t = 0, quat_to_mat(q) must equal T_j2000_body (and the reference's) to 1e-12.",
        "RUN_8A",
        inject=inject_quaternion_conjugate,
        estimate=est_quaternion_conjugate,
        seen_in="Basilisk Euler parameters logged unconverted: 152–180°",
    ),
    Trap(
        "quaternion_scalar_last",
        "The quaternion is scalar first",
        "Columns q_j2000_body_s, _x, _y, _z in that order.",
        "Libraries that store [x, y, z, w] (scipy, Eigen's coefficient order, SPICE's C-matrix "
        "quaternions are scalar first but engineering quaternions often are not).",
        "At t = 0, |q_s| should be the largest component for a small attitude; the quaternion "
        "must reproduce T_j2000_body.",
        "RUN_8A",
        inject=inject_quaternion_scalar_last,
    ),
    Trap(
        "attitude_matrix_transposed",
        "T_j2000_body maps J2000 vectors to body axes",
        "v_body = T_j2000_body · v_j2000 (passive).",
        "A direction-cosine matrix body -> inertial (Basilisk's [BN]ᵀ, a rotation matrix "
        "applied to body vectors) logged without transposing.",
        "At t = 0, T_j2000_body·(r_j2000/|r|) must equal the reference's body-axis direction.",
        "RUN_8A",
        inject=inject_attitude_matrix_transposed,
        estimate=est_quaternion_conjugate,
    ),
    Trap(
        "euler_sequence",
        "Euler angles in the sequence the metadata names",
        "Passive rotations T = M3(a3)·M2(a2)·M1(a1) in the order of the sequence "
        "(SCENARIOS.md 10.3); the J2000 set is roll-pitch-yaw for TC8/9, pitch-yaw-roll for TC10.",
        "Angles of the tool's default sequence (often yaw-pitch-roll, 3-2-1) logged under the "
        "scenario's name; active instead of passive rotations.",
        "At t = 0, euler_to_mat(angles, sequence) must equal T_j2000_body to 1e-12.",
        "RUN_8A",
        inject=inject_euler_sequence,
    ),
    Trap(
        "degrees",
        "Angles in radians",
        "Every *_rad column is in radians; units are part of the column names.",
        "Degrees in a radian column (an engineering log converted by name only).",
        "dyncomp validate checks the Euler angles against the attitude matrix.",
        "RUN_8A",
        inject=inject_degrees,
    ),
    Trap(
        "km",
        "SI units: metres",
        "Every column name carries its SI unit (r_*_m in metres, v_*_mps in m/s).",
        "Positions in km (GMAT, OEM files) written under the metre names.",
        "At t = 0 the position must equal the scenario's initial state to 1e-6 m.",
        "RUN_2",
        inject=inject_km,
        estimate=est_km,
    ),
    Trap(
        "switch_late",
        "Steps must land on force/torque switch times",
        "A wrench acts on [t_on, t_off); the reference federate restarts its integrator at every "
        "switch time.",
        "A fixed task step that does not divide the switch times (Basilisk's 60 s step put the "
        "torque on [960, 1980) instead of [1000, 2000): 15.97° in RUN_9A); ±1 s gives ~0.08°.",
        "After the window, the body rate must equal the reference's: a rate error of τ/I·Δt "
        "reveals a window offset Δt.",
        "RUN_9A",
        rerun=rerun_switch_late,
        estimate=est_switch_late,
        seen_in="Basilisk 60 s task step: 15.97°; ±1 s: 0.076°",
    ),
)

TRAPS_BY_ID = {t.id: t for t in TRAPS}


@dataclass
class TrapMeasurement:
    """What one trap does to the criteria of its scenario, measured on the reference."""

    trap: str
    scenario: str
    criteria: dict[str, dict[str, Any]] = field(default_factory=dict)
    estimate: dict[str, float] = field(default_factory=dict)

    columns: dict[str, float] = field(default_factory=dict)

    def worst_failure(self) -> str | None:
        fails = [k for k, v in self.criteria.items() if v["status"] == "FAIL"]
        return fails[0] if fails else None


#: column groups reported by :func:`column_differences` (group -> columns)
COLUMN_GROUPS: dict[str, tuple[str, ...]] = {
    "r_j2000 [m]": POS,
    "r_ecef [m]": ECEF,
    "T_j2000_to_ecef [1]": _mcols("T_j2000_to_ecef"),
    "R [1]": _mcols("R"),
    "q_j2000_body [1]": QUAT,
    "T_j2000_body [1]": _mcols("T_j2000_body"),
    "euler_j2000 [rad]": ("euler_j2000_1_rad", "euler_j2000_2_rad", "euler_j2000_3_rad"),
    "a_nongrav_j2000 [m/s2]": _vcols("a_nongrav_j2000", "mps2"),
    "f_ext_struct [N]": _vcols("f_ext_struct", "N"),
    "r_sun_j2000 [m]": _vcols("r_sun_j2000", "m"),
    "r_moon_j2000 [m]": _vcols("r_moon_j2000", "m"),
}


def column_differences(a: FederateLog, b: FederateLog) -> dict[str, float]:
    """Max |a − b| per column group present in both (vector norm for 3-vectors), rows paired
    by index (both logs of one run on one grid)."""
    out: dict[str, float] = {}
    n = min(len(a), len(b))
    for name, cols in COLUMN_GROUPS.items():
        if not (a.has(*cols) and b.has(*cols)):
            continue
        d = np.column_stack([a.columns[c][:n] - b.columns[c][:n] for c in cols])
        v = np.linalg.norm(d, axis=1) if len(cols) == 3 else np.max(np.abs(d), axis=1)
        out[name] = float(np.max(v))
    return out


def faulty_log(trap: Trap, scenario: Scenario) -> tuple[FederateLog, FederateLog]:
    """(correct reference log, the log with the trap) for the trap's scenario."""
    if trap.rerun is not None:
        return trap.rerun(scenario)
    from dyncomp.federates import run_reference

    ref = run_reference(scenario, "reference")
    assert trap.inject is not None
    return ref, trap.inject(ref, scenario)


def _criteria_summary(result: Any) -> dict[str, dict[str, Any]]:
    doc = result.to_dict(with_series=False)
    return {
        c["id"]: {k: c.get(k) for k in ("status", "value", "unit", "tolerance", "kind")}
        for c in doc["criteria"]
    }


def measure(trap_id: str, scenario_id: str | None = None) -> TrapMeasurement:
    """Run the reference, apply the trap, compare under the scenario's criteria."""
    from dyncomp.compare import compare_logs

    trap = TRAPS_BY_ID[trap_id]
    sc = load_scenario(scenario_id or trap.scenario)
    ref, bad = faulty_log(trap, sc)
    res = compare_logs(ref, bad)
    m = TrapMeasurement(
        trap.id, sc.id, _criteria_summary(res), columns=column_differences(ref, bad)
    )
    if trap.estimate is not None:
        m.estimate = trap.estimate(ref, sc)
    return m


def measure_all() -> list[TrapMeasurement]:
    return [measure(t.id) for t in TRAPS]


def _fmt(v: Any) -> str:
    if isinstance(v, float):
        return "0" if v == 0 else f"{v:.3g}"
    return str(v)


def guide_markdown(measurements: list[TrapMeasurement] | None = None) -> list[str]:
    """The conventions guide as Markdown lines, with each trap's measured effect."""
    ms = {m.trap: m for m in (measurements if measurements is not None else measure_all())}
    out = [
        "Each trap below was met by a team joining with another tool. The measured effect is "
        "dyncomp's own reference run of the named scenario with the wrong convention (logged "
        "the other way, or rerun with the wrong setting while the metadata still states the "
        "scenario's), compared with the correct run under the scenario's criteria. "
        "`dyncomp validate LOG` detects each of them at t = 0 (or at the switch rows) and "
        "names it.",
        "",
    ]
    for t in TRAPS:
        m = ms.get(t.id)
        out += [
            f"### {t.title} (`{t.id}`)",
            "",
            f"* Convention: {t.convention}",
            f"* Trap: {t.pitfall}",
            f"* Check: {t.check}",
        ]
        if t.seen_in:
            out.append(f"* Seen with: {t.seen_in}.")
        if m is not None:
            crit = "; ".join(
                f"{k} {_fmt(v['value'])} {v['unit']} ({v['status']})"
                for k, v in m.criteria.items()
                if v["kind"] == "pass" and v["status"] != "NOT_COMPARABLE"
            )
            cols = ", ".join(f"{k} {_fmt(v)}" for k, v in m.columns.items() if v)
            out.append(f"* Measured on {m.scenario}: {crit or 'no pass criterion affected'}.")
            if cols:
                out.append(f"  Largest column differences: {cols}.")
        out.append("")
    out += [
        "### Also",
        "",
        "* Log time = step start: accelerations, forces and torques logged at t are those of "
        "the step [t, t + dt). No switch time of this catalogue (1000, 1048, 1093, 2000 s) "
        "falls on a 60 s log row, so the choice is invisible on the standard grid; a federate "
        "logging at a finer interval must log the step-start values.",
        "* Earth-orientation refresh: JEOD refreshes P, N and the equation of the equinoxes "
        "every 60 s (GAST at every evaluation); dyncomp's reference (fast mode) computes "
        "IAU-76/80 exactly at every evaluation, its parity mode uses JEOD's schedule. Either "
        "meets the criteria; the parity-vs-fast difference is in docs/verification.md.",
        "* DE405 at its TT label (not TDB): TDB − TT is below 1.7 ms, moving the Sun by ~35 m "
        "and the Moon by ~1.2 m and the vehicle by < 2.4e-6 m (GMAT team's measurement).",
        "",
    ]
    return out


def t0_reference_markdown(scenario_ids: list[str] | None = None) -> list[str]:
    """Reference values at t = 0 (and the state after the first 60 s) of each scenario, from
    the reference federate, so a team checks its set-up before propagating."""
    from dyncomp.catalogue import list_scenarios
    from dyncomp.federates import ModelNotAvailableError, run_federate

    ids = scenario_ids or [i.id for i in list_scenarios()]
    out = [
        "Values of the reference federate's first rows (`dyncomp run SCENARIO` writes them "
        "all). Matrices row by row; positions in m, velocities in m/s.",
        "",
    ]
    for sid in ids:
        try:
            log = run_federate(sid, "reference")
        except ModelNotAvailableError:
            continue
        c = log.columns
        out.append(f"#### {sid}")
        out.append("")
        for name, cols in (
            ("r_j2000(0)", POS),
            ("v_j2000(0)", _vcols("v_j2000", "mps")),
            ("r_ecef(0)", ECEF),
        ):
            if log.has(*cols):
                out.append(f"* {name} = [{', '.join(f'{c[k][0]:.10f}' for k in cols)}]")
        if "gast_rad" in c:
            out.append(f"* GAST(0) = {c['gast_rad'][0]:.17g} rad")
        for stem in ("P", "N", "R", "T_j2000_to_ecef", "T_j2000_body"):
            M = _get_m(log, stem)
            if M is not None:
                rows = "; ".join(", ".join(f"{x:.16g}" for x in row) for row in M[0])
                out.append(f"* {stem}(0) = [{rows}]")
        if log.has(*QUAT):
            out.append(f"* q_j2000_body(0) = [{', '.join(f'{c[k][0]:.16g}' for k in QUAT)}]")
        if len(log) > 1 and log.has(*POS):
            t1 = log.t[1]
            out.append(f"* r_j2000({t1:g} s) = [{', '.join(f'{c[k][1]:.6f}' for k in POS)}]")
        out.append("")
    return out


if __name__ == "__main__":  # pragma: no cover
    print("\n".join(guide_markdown()))
