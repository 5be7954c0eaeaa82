"""The analytic checks of CRITERIA.md ("Analytic references"): properties one federate's logs
must have on their own, each measured against an expectation computed here independently of
the engine (Kepler's equation, rigid-body kinematics, the libration theory of
:mod:`dyncomp.analytic.libration`).

Every check returns :class:`~dyncomp.results.Finding`\\ s (``origin = "check"``). A check with
a tolerance is a pass check (PASS / FAIL on |value - expected| <= tolerance); one without is
informational (INFO).
:func:`run_checks` runs every check whose scenarios are among the logs given. The choices and
the justification of each tolerance are in docs/models/analytic_checks.md.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass

import numpy as np

from dyncomp.analytic import libration as lib
from dyncomp.analytic.kepler import KeplerOrbit, osculating_elements, propagate
from dyncomp.logio import FederateLog
from dyncomp.results import Finding, Verdict
from dyncomp.rotations import lvlh_matrix, rotation_angle

PASS, FAIL, INFO = Verdict.PASS, Verdict.FAIL, Verdict.INFO

#: TC5: the paper's position tolerance [m]
TC5_TOL_M = 1e-3
#: TC8A: inertial attitude constant to [rad]
TC8_TOL_RAD = 1e-10
#: TC9: 9C vs 9A and 9D vs 9B, attitude [rad] and body rate [rad/s]
TC9_TOL_RAD = 1e-12
#: TC10: relative tolerances on libration periods and amplitudes vs the theory (nonlinear
#: pendulum, coupled linear roll-yaw): the issue's 0.2 % and 2 %
TC10_PERIOD_REL = 2e-3
TC10_AMPLITUDE_REL = 2e-2
#: TC10: relative tolerance on periods and amplitudes vs the independent integration (the same
#: estimator on scipy DOP853 at rtol 1e-12). Measured agreement <= 1.6e-11 on every TC10 run,
#: reference and parity; 1e-9 leaves a factor 60 and still sees a 1e-9 clock or scale error.
TC10_INTEGRATION_REL = 1e-9
#: TC10: attitude vs the independent integration, max angle over the run [deg]. Measured
#: <= 6.4e-10 deg (the integration's own error: |T T^T - I| reaches 4e-12 over 8 h);
#: 1e-7 deg leaves a factor 150 and is 1e6 times tighter than the paper's 0.1 deg.
TC10_ATTITUDE_DEG = 1e-7
#: TC6: the paper's ideal end states
TC6_IDEAL = {
    "RUN_6C": ("inc", 31.4, 51.6),
    "RUN_6C_VAL": ("inc", 31.4, 51.6),
    "RUN_6D": ("speed", 10800.0, 7673.0),
}


#: one analytic check's result: a :class:`~dyncomp.results.Finding` with ``origin = "check"``
CheckResult = Finding


def make_result(
    id: str,
    scenarios: Iterable[str],
    federate: str,
    description: str,
    value: float | None,
    expected: float | None,
    tolerance: float | None,
    unit: str,
    details: dict | None = None,
    times_s: np.ndarray | None = None,
    traces: dict | None = None,
) -> Finding:
    """A check's finding with its verdict: INFO without a tolerance, else PASS iff the value
    is finite and |value - expected| <= tolerance."""
    if tolerance is None:
        status = INFO
    elif value is None or expected is None or not math.isfinite(value):
        status = FAIL
    else:
        status = PASS if abs(value - expected) <= tolerance else FAIL
    return Finding(
        id=id,
        description=description,
        verdict=status,
        unit=unit,
        value=None if value is None else float(value),
        expected=None if expected is None else float(expected),
        tolerance=tolerance,
        binding=tolerance is not None,
        origin="check",
        scenarios=tuple(scenarios),
        federate=federate,
        details=details or {},
        times_s=times_s,
        traces=dict(traces or {}),
    )


def engine_config(scenario_id: str) -> dict:
    """The resolved physical settings of a scenario (the integrator part is not used)."""
    from dyncomp.catalogue import load_scenario

    return load_scenario(scenario_id).to_engine_config("reference")


def _r(log: FederateLog) -> np.ndarray:
    return log.vec("r_j2000", "m")


def _v(log: FederateLog) -> np.ndarray:
    return log.vec("v_j2000", "mps")


def _kepler_positions(cfg: dict, t: np.ndarray) -> np.ndarray:
    st = cfg["initial_state"]
    cols = propagate(cfg["gravity"]["mu_earth_m3ps2"], st["r_j2000_m"], st["v_j2000_mps"], t)
    return np.column_stack([cols[f"r_j2000_{a}_m"] for a in "xyz"])


# ----------------------------------------------------------------------------- TC5
TC5_IDS = ("RUN_5A", "RUN_5B", "RUN_5C")


def check_tc5(federate: str, logs: Mapping[str, FederateLog]) -> list[CheckResult]:
    """5A-5C (drag off): J2000 positions equal across the three solar-activity levels, and
    equal to the Kepler propagation of the elliptical orbit (1e-3 m, the paper's tolerance)."""
    present = [s for s in TC5_IDS if s in logs]
    out = []
    for sid in present:
        log = logs[sid]
        cfg = engine_config(sid)
        d = np.linalg.norm(_r(log) - _kepler_positions(cfg, log.t), axis=1)
        k = int(np.argmax(d))
        out.append(
            make_result(
                "TC5.kepler",
                [sid],
                federate,
                "J2000 position vs Kepler propagation of the initial state (drag off)",
                float(d[k]),
                0.0,
                TC5_TOL_M,
                "m",
                {"t_of_max_s": float(log.t[k])},
                log.t,
                {"|r - r_kepler| [m]": d},
            )
        )
    if len(present) >= 2:
        base = logs[present[0]]
        worst, where, pair = 0.0, 0.0, ""
        per_pair = {}
        for sid in present[1:]:
            other = logs[sid]
            if other.t.shape != base.t.shape or np.any(other.t != base.t):
                out.append(
                    make_result(
                        "TC5.equal",
                        present,
                        federate,
                        "J2000 positions equal across 5A-5C",
                        math.inf,
                        0.0,
                        TC5_TOL_M,
                        "m",
                        {"reason": f"{sid} is not logged at the times of {present[0]}"},
                    )
                )
                return out
            d = np.linalg.norm(_r(other) - _r(base), axis=1)
            per_pair[f"{present[0]} vs {sid}"] = float(d.max())
            if d.max() >= worst:
                worst, where, pair = float(d.max()), float(base.t[int(np.argmax(d))]), sid
        out.append(
            make_result(
                "TC5.equal",
                present,
                federate,
                "J2000 positions equal across 5A-5C (drag off: solar activity must not matter)",
                worst,
                0.0,
                TC5_TOL_M,
                "m",
                {
                    "max_per_pair_m": per_pair,
                    "worst_pair": f"{present[0]} vs {pair}",
                    "t_of_max_s": where,
                },
            )
        )
    return out


# ----------------------------------------------------------------------------- TC6
def _rotation_after(w_body: np.ndarray, t: float) -> np.ndarray:
    """exp(-[w]x t): the passive transformation of a frame turning at constant w (body axes)."""
    wn = float(np.linalg.norm(w_body))
    if wn == 0.0:
        return np.eye(3)
    a = w_body / wn
    th = wn * t
    ax = np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])
    return np.eye(3) - math.sin(th) * ax + (1.0 - math.cos(th)) * (ax @ ax)


def tc6_impulsive(cfg: dict) -> dict[str, float]:
    """The impulsive-burn expectation of a TC6 burn: the Kepler state at mid-burn plus
    dv = F tau / m along the thrust direction at mid-burn, then two-body motion to the burn's
    end (the 6D departure burn reaches escape speed: that orbit is hyperbolic).

    The body is torque-free (force through the CM, no gravity-gradient torque) and starts with
    its angular velocity along a principal axis, so it turns at that constant rate and the
    thrust direction at time t is T(t)^T f_body with T(t) = exp(-[w]x t) T(0)."""
    burns = [w for w in cfg["wrenches"] if np.linalg.norm(w["force_struct_n"]) > 0.0]
    if len(burns) != 1:
        raise ValueError(f"{cfg['id']}: expected one burn, found {len(burns)}")
    burn = burns[0]
    mu = float(cfg["gravity"]["mu_earth_m3ps2"])
    m = float(cfg["mass"]["mass_kg"])
    inertia = np.asarray(cfg["mass"]["inertia_body_kgm2"], float)
    t_on, t_off = float(burn["t_on_s"]), float(burn["t_off_s"])
    tau = t_off - t_on
    f_struct = np.asarray(burn["force_struct_n"], float)
    f_body = np.asarray(cfg["mass"]["t_struct_to_body"], float) @ f_struct
    dv = float(np.linalg.norm(f_struct)) * tau / m
    t_mid = 0.5 * (t_on + t_off)
    st = cfg["initial_state"]
    t0_body, w_body = lib.initial_rotation(cfg)
    if np.linalg.norm(np.cross(w_body, inertia @ w_body)) > 1e-12 * np.linalg.norm(
        inertia @ w_body
    ) * max(np.linalg.norm(w_body), 1e-300):
        raise ValueError(f"{cfg['id']}: the initial rate is not about a principal axis")
    t_mid_body = _rotation_after(w_body, t_mid) @ t0_body
    u = t_mid_body.T @ (f_body / np.linalg.norm(f_body))
    orbit0 = KeplerOrbit(
        mu, np.asarray(st["r_j2000_m"], float), np.asarray(st["v_j2000_mps"], float)
    )
    r_mid, v_mid = orbit0.state_at(t_mid)
    v_plus = v_mid + dv * u
    r_end, v_end = two_body_state(mu, r_mid, v_plus, t_off - t_mid)
    el = osculating_elements(r_end, v_end, mu)
    el0 = osculating_elements(orbit0.r0_m, orbit0.v0_mps, mu)
    n0 = orbit0.mean_motion_radps
    return {
        "dv_mps": dv,
        "burn_s": tau,
        "t_on_s": t_on,
        "t_off_s": t_off,
        "t_mid_s": t_mid,
        "inc_deg": math.degrees(float(el["inc_rad"][0])),
        "speed_mps": float(np.linalg.norm(v_end)),
        "inc0_deg": math.degrees(float(el0["inc_rad"][0])),
        "speed0_mps": float(np.linalg.norm(orbit0.v0_mps)),
        "speed_before_mps": float(np.linalg.norm(v_mid)),
        "n_radps": n0,
        "w_body_radps": float(np.linalg.norm(w_body)),
        "mu_m3ps2": mu,
    }


def tc6_tolerances(imp: dict[str, float]) -> tuple[float, float]:
    """(speed [m/s], inclination [deg]) tolerances of finite vs centred impulsive burn.

    The centred impulse cancels the first-order term of the burn's duration; the remainder is
    second order, dv tau^2 / 24 times the second time-derivative of the final-state sensitivity,
    whose size is set by the gravity gradient (up to 2 n^2), the thrust direction's turn rate
    (w^2) and the orbit's change during the burn (same order): we allow dv (n tau)^2 / 2,
    i.e. a factor 12 over dv tau^2 n^2 / 24 to cover these terms with margin."""
    n = imp["n_radps"]
    tol_v = imp["dv_mps"] * (n * imp["burn_s"]) ** 2 / 2.0
    tol_inc = math.degrees(tol_v / imp["speed_mps"])
    return tol_v, tol_inc


def two_body_state(mu: float, r0: np.ndarray, v0: np.ndarray, dt_s: float):
    """Two-body state after dt_s (either sign, any conic): scipy DOP853 at rtol 1e-13 over the
    short arcs (< 1 min) this module needs; used where the orbit may be hyperbolic (6D)."""
    from scipy.integrate import solve_ivp

    if dt_s == 0.0:
        return np.array(r0, float), np.array(v0, float)

    def rhs(_t, y):
        r = y[:3]
        return np.concatenate([y[3:], -mu * r / (r @ r) ** 1.5])

    sol = solve_ivp(
        rhs, (0.0, dt_s), np.concatenate([r0, v0]), method="DOP853", rtol=1e-13, atol=1e-9
    )
    return sol.y[:3, -1], sol.y[3:, -1]


def _post_burn_state(log: FederateLog, cfg: dict, t_off: float):
    """The log's state at the end of the burn: the first logged row at or after t_off carried
    back to t_off by two-body motion (which holds after the burn)."""
    t = log.t
    idx = np.flatnonzero(t >= t_off)
    if idx.size == 0:
        raise ValueError("the log ends before the burn does")
    j = int(idx[0])
    mu = float(cfg["gravity"]["mu_earth_m3ps2"])
    r, v = two_body_state(mu, _r(log)[j], _v(log)[j], t_off - float(t[j]))
    return r, v, float(t[j])


def check_tc6(federate: str, logs: Mapping[str, FederateLog]) -> list[CheckResult]:
    """6C / 6D burns: achieved inclination and speed vs the paper's ideal end states
    (informational) and vs the impulsive-burn expectation of the scenario's own burn."""
    out = []
    for sid in ("RUN_6C", "RUN_6C_VAL", "RUN_6D"):
        if sid not in logs:
            continue
        try:
            out += _tc6_one(sid, federate, logs[sid])
        except Exception as exc:
            out.append(_error_result("TC6", [sid], federate, exc))
    return out


def _tc6_one(sid: str, federate: str, log: FederateLog) -> list[CheckResult]:
    out = []
    cfg = engine_config(sid)
    imp = tc6_impulsive(cfg)
    tol_v, tol_inc = tc6_tolerances(imp)
    r, v, t_row = _post_burn_state(log, cfg, imp["t_off_s"])
    el = osculating_elements(r, v, imp["mu_m3ps2"])
    inc = math.degrees(float(el["inc_rad"][0]))
    speed = float(np.linalg.norm(v))
    det = {
        "delta_v_mps": imp["dv_mps"],
        "burn_s": imp["burn_s"],
        "t_on_s": imp["t_on_s"],
        "t_off_s": imp["t_off_s"],
        "post_burn_row_t_s": t_row,
        "initial_inc_deg": imp["inc0_deg"],
        "initial_speed_mps": imp["speed0_mps"],
        "impulsive_inc_deg": imp["inc_deg"],
        "impulsive_speed_mps": imp["speed_mps"],
        "method": "impulse dv = F tau / m at mid-burn on the Kepler state, along the "
        "thrust direction of the torque-free body at mid-burn; two-body to t_off; "
        "achieved = first logged row after the burn carried back to t_off (two-body)",
    }
    goal, ideal, ideal0 = TC6_IDEAL[sid]
    achieved = inc if goal == "inc" else speed
    unit_goal = "deg" if goal == "inc" else "m/s"
    out.append(
        make_result(
            "TC6.ideal_" + ("inclination" if goal == "inc" else "speed"),
            [sid],
            federate,
            f"achieved {'inclination' if goal == 'inc' else 'speed'} after the burn vs the "
            f"paper's ideal {ideal0:g} -> {ideal:g} {unit_goal} (JEOD's burn is shorter "
            "than ideal)",
            achieved,
            ideal,
            None,
            unit_goal,
            det,
        )
    )
    out.append(
        make_result(
            "TC6.impulsive_inclination",
            [sid],
            federate,
            "inclination at burn end vs the impulsive-burn expectation of the same dv",
            inc,
            imp["inc_deg"],
            tol_inc,
            "deg",
            det,
        )
    )
    out.append(
        make_result(
            "TC6.impulsive_speed",
            [sid],
            federate,
            "speed at burn end vs the impulsive-burn expectation of the same dv",
            speed,
            imp["speed_mps"],
            tol_v,
            "m/s",
            det,
        )
    )
    return out


# ----------------------------------------------------------------------------- TC8
def _rotation_from_first(tm: np.ndarray) -> np.ndarray:
    """Rotation angle [rad] of each attitude from the first one."""
    return rotation_angle(tm, np.repeat(tm[:1], len(tm), axis=0))


def check_tc8(federate: str, logs: Mapping[str, FederateLog]) -> list[CheckResult]:
    """8A: inertial attitude constant; 8B: attitude w.r.t. LVLH nearly constant (the range is
    informational; its expectation is the drift of a constant inertial rate h0/r0^2 against
    the true anomaly of the Kepler orbit, nu(t) - nu0 - (h0/r0^2) t)."""
    out = []
    if "RUN_8A" in logs:
        log = logs["RUN_8A"]
        ang = _rotation_from_first(log.mat("T_j2000_body"))
        mx = float(ang.max())
        out.append(
            make_result(
                "TC8.inertial_constant",
                ["RUN_8A"],
                federate,
                "8A: max rotation of the J2000 attitude from its t = 0 value (zero rate)",
                mx,
                0.0,
                TC8_TOL_RAD,
                "rad",
                {"t_of_max_s": float(log.t[int(np.argmax(ang))])},
                log.t,
                {"rotation from t=0 [rad]": ang},
            )
        )
    if "RUN_8B" in logs:
        log = logs["RUN_8B"]
        cfg = engine_config("RUN_8B")
        t_l = lvlh_matrix(_r(log), _v(log))
        t_lb = log.mat("T_j2000_body") @ np.swapaxes(t_l, 1, 2)
        ang = _rotation_from_first(t_lb)
        st = cfg["initial_state"]
        mu = cfg["gravity"]["mu_earth_m3ps2"]
        cols = propagate(mu, st["r_j2000_m"], st["v_j2000_mps"], log.t)
        r0 = np.asarray(st["r_j2000_m"], float)
        h0 = np.linalg.norm(np.cross(r0, st["v_j2000_mps"]))
        ta = np.unwrap(cols["ta_rad"])
        drift = np.abs((ta - ta[0]) - h0 / (r0 @ r0) * log.t)
        out.append(
            make_result(
                "TC8.lvlh_nearly_constant",
                ["RUN_8B"],
                federate,
                "8B: max rotation of the LVLH attitude from its t = 0 value (LVLH rate; the "
                "orbit's eccentricity makes LVLH turn non-uniformly); expected: Kepler drift",
                math.degrees(float(ang.max())),
                math.degrees(float(drift.max())),
                None,
                "deg",
                {
                    "t_of_max_s": float(log.t[int(np.argmax(ang))]),
                    "max_abs_difference_from_kepler_drift_deg": math.degrees(
                        float(np.max(np.abs(ang - drift)))
                    ),
                },
                log.t,
                {
                    "rotation from t=0 [deg]": np.degrees(ang),
                    "Kepler drift [deg]": np.degrees(drift),
                },
            )
        )
    return out


# ----------------------------------------------------------------------------- TC9
def check_tc9(federate: str, logs: Mapping[str, FederateLog]) -> list[CheckResult]:
    """9C equals 9A in rotation and 9D equals 9B (a force through the CM must not change the
    rotation); their translations differ (reported)."""
    out = []
    for a, b in (("RUN_9A", "RUN_9C"), ("RUN_9B", "RUN_9D")):
        if a not in logs or b not in logs:
            continue
        la, lb = logs[a], logs[b]
        if la.t.shape != lb.t.shape or np.any(la.t != lb.t):
            out.append(
                make_result(
                    "TC9.rotation_equal",
                    [a, b],
                    federate,
                    "rotation equal",
                    math.inf,
                    0.0,
                    TC9_TOL_RAD,
                    "rad",
                    {"reason": f"{a} and {b} are not logged at the same times"},
                )
            )
            continue
        ang = rotation_angle(la.mat("T_j2000_body"), lb.mat("T_j2000_body"))
        dw = np.linalg.norm(la.vec("w_body", "radps") - lb.vec("w_body", "radps"), axis=1)
        dr = np.linalg.norm(_r(la) - _r(lb), axis=1)
        out.append(
            make_result(
                "TC9.attitude_equal",
                [a, b],
                federate,
                f"{b} vs {a}: max rotation angle between the J2000 attitudes",
                float(ang.max()),
                0.0,
                TC9_TOL_RAD,
                "rad",
                {"t_of_max_s": float(la.t[int(np.argmax(ang))])},
                la.t,
                {"attitude difference [rad]": ang},
            )
        )
        out.append(
            make_result(
                "TC9.rate_equal",
                [a, b],
                federate,
                f"{b} vs {a}: max |w_body difference|",
                float(dw.max()),
                0.0,
                TC9_TOL_RAD,
                "rad/s",
                {"t_of_max_s": float(la.t[int(np.argmax(dw))])},
            )
        )
        out.append(
            make_result(
                "TC9.translation_differs",
                [a, b],
                federate,
                f"{b} vs {a}: max J2000 position difference (the 10 N force moves {b})",
                float(dr.max()),
                None,
                None,
                "m",
                {"final_difference_m": float(dr[-1])},
            )
        )
    return out


# ----------------------------------------------------------------------------- TC10
TC10_IDS = ("PAPER_10A", "RUN_10A", "RUN_10B", "RUN_10C", "RUN_10D")


def tc10_results(sid: str, federate: str, an: lib.LibrationAnalysis) -> list[CheckResult]:
    """The TC10 checks of one analysed run (see docs/models/analytic_checks.md)."""
    s = an.summary()
    series = {"pitch [deg]": np.degrees(an.pitch_rad), "out of plane [deg]": np.degrees(an.oop_rad)}
    # the orbit-rate forcing of an eccentric orbit moves the free amplitude away from the
    # pendulum's (which knows only the initial offset) by at most the forced amplitude
    forced_rel = an.forced_pitch_amplitude_rad / an.pendulum_amplitude_rad
    amp_tol_pend = TC10_AMPLITUDE_REL + forced_rel
    common = {k: v for k, v in s.items()}
    mp, mo, ep, eo = an.measured_pitch, an.measured_oop, an.exact_pitch, an.exact_oop
    deg = math.degrees
    out = [
        make_result(
            "TC10.pitch_period",
            [sid],
            federate,
            "pitch libration period vs the nonlinear pendulum (elliptic integral); linear "
            f"theory T/sqrt(3k) = {an.linear['pitch_s']:.2f} s",
            mp.period_s,
            an.pendulum_period_s,
            TC10_PERIOD_REL * an.pendulum_period_s,
            "s",
            common,
            an.times_s,
            series,
        ),
        make_result(
            "TC10.pitch_amplitude",
            [sid],
            federate,
            "pitch libration amplitude vs the nonlinear pendulum"
            + (f" (tolerance 2 % + forced {100 * forced_rel:.1f} %)" if forced_rel > 0 else ""),
            deg(mp.amplitude),
            deg(an.pendulum_amplitude_rad),
            deg(amp_tol_pend * an.pendulum_amplitude_rad),
            "deg",
            common,
        ),
        make_result(
            "TC10.pitch_period_integration",
            [sid],
            federate,
            "pitch libration period vs an independent integration (scipy, 1e-12)",
            mp.period_s,
            ep.period_s,
            TC10_INTEGRATION_REL * ep.period_s,
            "s",
            common,
        ),
        make_result(
            "TC10.pitch_amplitude_integration",
            [sid],
            federate,
            "pitch libration amplitude vs an independent integration (scipy, 1e-12)",
            deg(mp.amplitude),
            deg(ep.amplitude),
            TC10_INTEGRATION_REL * deg(ep.amplitude),
            "deg",
            common,
        ),
        make_result(
            "TC10.oop_period",
            [sid],
            federate,
            "out-of-plane libration period vs an independent integration (scipy, 1e-12); "
            f"linear {an.linear['out_of_plane_coupled_s']:.2f} s (roll-yaw coupled), "
            f"{an.linear['out_of_plane_uncoupled_s']:.2f} s (T/(2 sqrt k))",
            mo.period_s,
            eo.period_s,
            TC10_INTEGRATION_REL * eo.period_s,
            "s",
            common,
        ),
        make_result(
            "TC10.oop_amplitude",
            [sid],
            federate,
            "out-of-plane libration amplitude vs an independent integration (scipy, 1e-12); "
            "linear: the initial 1 deg",
            deg(mo.amplitude),
            deg(eo.amplitude),
            TC10_INTEGRATION_REL * deg(eo.amplitude),
            "deg",
            common,
        ),
        make_result(
            "TC10.oop_period_linear",
            [sid],
            federate,
            "out-of-plane libration period vs the roll-yaw coupled linear theory "
            "T/sqrt(1 + 3k) (0.2 %)",
            mo.period_s,
            an.linear["out_of_plane_coupled_s"],
            TC10_PERIOD_REL * an.linear["out_of_plane_coupled_s"],
            "s",
            common,
        ),
        make_result(
            "TC10.attitude_integration",
            [sid],
            federate,
            "attitude vs the independent integration: max angle of T_log T_int^T over the run",
            s["attitude_vs_integration_max_deg"],
            0.0,
            TC10_ATTITUDE_DEG,
            "deg",
            common,
        ),
    ]
    return out


def check_tc10(federate: str, logs: Mapping[str, FederateLog]) -> list[CheckResult]:
    """TC10: libration periods and amplitudes, measured vs linear and exact expectations."""
    out = []
    for sid in TC10_IDS:
        if sid not in logs:
            continue
        try:
            an = lib.analyse_libration(logs[sid], engine_config(sid))
        except Exception as exc:
            out.append(_error_result("TC10", [sid], federate, exc))
            continue
        out += tc10_results(sid, federate, an)
    return out


# ----------------------------------------------------------------------------- registry
@dataclass(frozen=True)
class Check:
    name: str
    scenarios: tuple[str, ...]
    run: Callable[[str, Mapping[str, FederateLog]], list[CheckResult]]


CHECKS: tuple[Check, ...] = (
    Check("TC5", TC5_IDS, check_tc5),
    Check("TC6", ("RUN_6C", "RUN_6C_VAL", "RUN_6D"), check_tc6),
    Check("TC8", ("RUN_8A", "RUN_8B"), check_tc8),
    Check("TC9", ("RUN_9A", "RUN_9B", "RUN_9C", "RUN_9D"), check_tc9),
    Check("TC10", TC10_IDS, check_tc10),
)

#: scenarios any check uses
CHECK_SCENARIOS = tuple(s for c in CHECKS for s in c.scenarios)


def run_checks(
    scenario_ids: Iterable[str],
    federate: str,
    logs: Mapping[tuple[str, str], FederateLog],
) -> list[CheckResult]:
    """Every check whose scenarios are among ``scenario_ids`` and have a log of ``federate``
    in ``logs`` (keyed by (scenario_id, federate)). A check that cannot be evaluated (a log
    lacks a column, a fit does not converge...) is a FAIL naming the reason."""
    ids = set(scenario_ids)
    mine = {sid: log for (sid, fed), log in logs.items() if fed == federate and sid in ids}
    out: list[CheckResult] = []
    for chk in CHECKS:
        sub = {s: mine[s] for s in chk.scenarios if s in mine}
        if not sub:
            continue
        try:
            out += chk.run(federate, sub)
        except Exception as exc:  # a check that cannot be evaluated has not passed
            out.append(_error_result(chk.name, sorted(sub), federate, exc))
    return out


def _error_result(name: str, scenarios: list[str], federate: str, exc: Exception) -> CheckResult:
    return make_result(
        f"{name}.error",
        scenarios,
        federate,
        f"{name} could not be evaluated: {type(exc).__name__}: {exc}",
        math.nan,
        0.0,
        0.0,
        "-",
        {"error": f"{type(exc).__name__}: {exc}"},
    )
