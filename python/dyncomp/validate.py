"""``dyncomp validate``: check a federate log before comparing it.

Schema, units and metadata types (the reader's validation layer); the metadata against the
catalogue (scenario hash, time offsets, Euler sequences); the time grid and coverage; norms and
orthonormality; the consistency of each log with itself (quaternion vs matrix, Euler angles vs
matrix, T = R N P, r_ecef = T r_j2000); and the values at t = 0 (and at the force/torque switch
rows) against dyncomp's reference federate, naming the convention trap of the guide
(:mod:`dyncomp.conventions`) that explains a difference. Last, which criteria of the scenario
the log can be compared on.

Exit codes as ``compare``: 0 every check passed, 1 a check failed, 2 bad input.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from dyncomp import DyncompInputError
from dyncomp.catalogue import Scenario, list_scenarios, load_scenario
from dyncomp.compare.rotations import (
    SEQUENCE_AXES,
    euler_to_mat,
    mat_to_euler,
    quat_to_mat,
    rotation_angle,
)
from dyncomp.conventions import (
    ECEF,
    GMST_RATE_RADPS,
    POS,
    QUAT,
    _frame_bias_matrix,
    _get_m,
    _get_v,
    _vcols,
    iers1996_eqeq_change,
)
from dyncomp.logio import FederateLog, read_log

PASS, FAIL, INFO = "PASS", "FAIL", "INFO"
#: bounds of the self-consistency and t = 0 checks
GRID_TOL_S = 1e-9
NORM_TOL = 1e-9
ANGLE_TOL_RAD = 1e-9
RNP_TOL = 1e-12
#: a t = 0 Earth-orientation difference up to this is a model-level difference (another IAU
#: 1976/1980 implementation: Orekit's P and N differ from pyerfa's by ~2e-11), reported as INFO;
#: a set-up error (frame bias, EqEq terms, a UT1 or TAI offset) is far larger
RNP_SETUP_TOL = 1e-10
POS_TOL_M = 1e-6
ECEF_TOL_M = 1e-5
SUN_TOL_M = 1.0


@dataclass
class Check:
    name: str
    status: str
    message: str
    trap: str | None = None

    def to_dict(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "status": self.status,
            "message": self.message,
            "trap": self.trap,
        }


@dataclass
class ValidationReport:
    path: str
    scenario: str
    checks: list[Check] = field(default_factory=list)
    comparable: dict[str, str] = field(default_factory=dict)

    def add(self, name: str, ok: bool, message: str, trap: str | None = None) -> None:
        self.checks.append(Check(name, PASS if ok else FAIL, message, None if ok else trap))

    def info(self, name: str, message: str) -> None:
        self.checks.append(Check(name, INFO, message))

    @property
    def failed(self) -> list[Check]:
        return [c for c in self.checks if c.status == FAIL]

    @property
    def traps(self) -> list[str]:
        return [c.trap for c in self.failed if c.trap]

    def exit_code(self) -> int:
        return 1 if self.failed else 0

    def to_dict(self) -> dict[str, Any]:
        return {
            "path": self.path,
            "scenario": self.scenario,
            "passed": not self.failed,
            "checks": [c.to_dict() for c in self.checks],
            "traps": self.traps,
            "comparable": self.comparable,
        }

    def render(self) -> str:
        lines = [f"validate {self.path} (scenario {self.scenario})"]
        for c in self.checks:
            trap = f"  [likely trap: {c.trap}; see the conventions guide]" if c.trap else ""
            lines.append(f"  {c.status:<4} {c.name}: {c.message}{trap}")
        lines.append("  comparable on:")
        for k, v in self.comparable.items():
            lines.append(f"    {k}: {v}")
        n = len(self.failed)
        lines.append(
            f"{'FAIL' if n else 'PASS'}: {n} check(s) failed" if n else "PASS: every check passed"
        )
        return "\n".join(lines)


# ------------------------------------------------------------------------------ helpers
def _angle_vector(D: np.ndarray) -> np.ndarray:
    """Small-angle rotation vector of D ≈ I − [θ]ₓ (passive), rad."""
    return np.array([D[1, 2] - D[2, 1], D[2, 0] - D[0, 2], D[0, 1] - D[1, 0]]) / 2.0


def _scenario_of(log: FederateLog, given: str | None) -> Scenario:
    sid = given or log.meta.get("scenario")
    known = {i.id for i in list_scenarios()}
    if sid not in known:
        raise DyncompInputError(
            f"unknown scenario {sid!r} (give --scenario; known: {', '.join(sorted(known))})"
        )
    return load_scenario(sid)


def _check_meta(rep: ValidationReport, log: FederateLog, sc: Scenario) -> None:
    m = log.meta
    want = sc.sha256()
    got = m.get("scenario_sha256")
    if got is None:
        rep.info("scenario_sha256", "not given (optional for imports)")
    else:
        rep.add(
            "scenario_sha256",
            got == want,
            f"{got[:16]}… {'equals' if got == want else 'is not'} the catalogue's {want[:16]}…",
        )
    t = sc.settings["time"]
    tai = t["tai_minus_utc_s"]
    ut1 = t["tai_minus_utc_s"] + t["ut1_minus_tai_s"]
    for key, w in (("tai_minus_utc_s", tai), ("ut1_minus_utc_s", ut1)):
        v = m.get(key)
        ok = isinstance(v, int | float) and abs(v - w) <= 1e-9
        rep.add(key, ok, f"{v!r} (scenario: {w:.6g}, compared to 1e-9 s)")
    rep.add(
        "epoch_utc",
        m.get("epoch_utc") == t["epoch_utc"],
        f"{m.get('epoch_utc')!r} (scenario: {t['epoch_utc']})",
    )
    seqs = m.get("euler_sequences") or {}
    for frame, seq in sc.settings.get("euler_sequences", {}).items():
        if f"euler_{frame}_1_rad" in log.columns:
            rep.add(
                f"euler_sequences.{frame}",
                seqs.get(frame) == seq,
                f"{seqs.get(frame)!r} (scenario: {seq})",
            )


def _check_grid(rep: ValidationReport, log: FederateLog, sc: Scenario) -> None:
    lg = sc.settings["logging"]
    dt, dur = lg["log_interval_s"], lg["duration_s"]
    t = log.t
    k = np.round(t / dt)
    off = np.abs(t - k * dt)
    n_off = int(np.sum(off > GRID_TOL_S))
    rep.add(
        "time_grid",
        n_off == 0,
        f"{len(t)} rows; {n_off} off the {dt:g} s grid by more than {GRID_TOL_S:g} s"
        + (
            f" (max {off.max():.3g} s at t = {t[int(np.argmax(off))]:.9g} s: snap or interpolate)"
            if n_off
            else ""
        ),
    )
    rep.add(
        "coverage",
        t[0] <= GRID_TOL_S and t[-1] >= dur - GRID_TOL_S,
        f"{t[0]:g} to {t[-1]:g} s (the run: 0 to {dur:g} s)",
    )


def _check_norms(rep: ValidationReport, log: FederateLog) -> None:
    q = _get_v(log, QUAT)
    if q is not None:
        e = float(np.max(np.abs(np.linalg.norm(q, axis=1) - 1.0)))
        rep.add("quaternion_norm", e <= NORM_TOL, f"max ||q| − 1| = {e:.3g} (bound {NORM_TOL:g})")
    for stem in ("T_j2000_body", "P", "N", "R", "T_j2000_to_ecef"):
        M = _get_m(log, stem)
        if M is None:
            continue
        e = float(np.max(np.abs(M @ np.swapaxes(M, 1, 2) - np.eye(3))))
        det = float(np.min(np.linalg.det(M)))
        rep.add(
            f"{stem}_orthonormal",
            e <= NORM_TOL and det > 0,
            f"max |M Mᵀ − I| = {e:.3g}, min det {det:.15g}",
        )


def _check_consistency(rep: ValidationReport, log: FederateLog) -> None:
    T = _get_m(log, "T_j2000_body")
    q = _get_v(log, QUAT)
    if T is not None and q is not None:
        ang = rotation_angle(T, quat_to_mat(q / np.linalg.norm(q, axis=1)[:, None]))
        a = float(np.max(ang))
        trap = None
        if a > ANGLE_TOL_RAD:
            qc = q * np.array([1, -1, -1, -1])
            qs = q[:, [3, 0, 1, 2]]
            if np.max(rotation_angle(T, quat_to_mat(qc))) < 1e-6:
                trap = "quaternion_conjugate"
            elif (
                np.max(rotation_angle(T, quat_to_mat(qs / np.linalg.norm(qs, axis=1)[:, None])))
                < 1e-6
            ):
                trap = "quaternion_scalar_last"
        rep.add(
            "quaternion_vs_matrix",
            a <= ANGLE_TOL_RAD,
            f"max angle {math.degrees(a):.3g}° between q and T_j2000_body",
            trap,
        )
    seq = (log.meta.get("euler_sequences") or {}).get("j2000")
    e_cols = ("euler_j2000_1_rad", "euler_j2000_2_rad", "euler_j2000_3_rad")
    att = T if T is not None else (quat_to_mat(q) if q is not None else None)
    if att is not None and log.has(*e_cols) and seq in SEQUENCE_AXES:
        e = _get_v(log, e_cols)
        ang = float(np.max(rotation_angle(att, euler_to_mat(e, seq))))
        trap = None
        if ang > ANGLE_TOL_RAD:
            if np.max(rotation_angle(att, euler_to_mat(np.radians(e), seq))) < 1e-6:
                trap = "degrees"
            else:
                for other in SEQUENCE_AXES:
                    if other != seq and np.max(rotation_angle(att, euler_to_mat(e, other))) < 1e-6:
                        trap = "euler_sequence"
                        break
        rep.add(
            "euler_vs_attitude",
            ang <= ANGLE_TOL_RAD,
            f"max angle {math.degrees(ang):.3g}° between the {seq} angles and the attitude",
            trap,
        )
    P, N, R, Te = (_get_m(log, s) for s in ("P", "N", "R", "T_j2000_to_ecef"))
    if all(x is not None for x in (P, N, R, Te)):
        e = float(np.max(np.abs(R @ N @ P - Te)))
        trap = None
        if e > RNP_TOL:
            Pt, Nt, Rt = (np.swapaxes(x, 1, 2) for x in (P, N, R))
            if np.max(np.abs(Rt @ Nt @ Pt - np.swapaxes(Te, 1, 2))) < 1e-9:
                trap = "rnp_transposed"
        rep.add("T_equals_RNP", e <= RNP_TOL, f"max |R N P − T_j2000_to_ecef| = {e:.3g}", trap)
    r, re = _get_v(log, POS), _get_v(log, ECEF)
    if Te is not None and r is not None and re is not None:
        e = float(np.max(np.linalg.norm(np.einsum("nij,nj->ni", Te, r) - re, axis=1)))
        trap = None
        if (
            e > ECEF_TOL_M
            and np.max(np.linalg.norm(np.einsum("nji,nj->ni", Te, r) - re, axis=1)) < 1e-3
        ):
            trap = "rnp_transposed"
        rep.add("r_ecef_equals_T_r", e <= ECEF_TOL_M, f"max |T r_j2000 − r_ecef| = {e:.3g} m", trap)


def _t0_row(log: FederateLog) -> int | None:
    k = int(np.argmin(np.abs(log.t)))
    return k if abs(log.t[k]) <= GRID_TOL_S else None


def _identify_earth_rotation(D: np.ndarray, log: FederateLog, sc: Scenario, k: int) -> str | None:
    """Name the trap a t = 0 Earth-orientation difference D = T_log T_refᵀ looks like."""
    th = _angle_vector(D)
    B = _frame_bias_matrix()
    for cand in (B, B.T):
        if np.max(np.abs(D - cand)) < 1e-11:
            return "frame_bias"
    if np.hypot(th[0], th[1]) < 1e-11 * max(1.0, abs(th[2]) * 1e3):
        dz = th[2]
        eq = float(iers1996_eqeq_change(log, sc)[k])
        if abs(dz - eq) < 1e-11:
            return "eqeq_iers1996"
        seconds = dz / GMST_RATE_RADPS
        if abs(seconds - round(seconds)) < 1e-3 and round(seconds) != 0:
            return "ut1_not_reexpressed"
    return None


def _rnp_t0(rep: ValidationReport, name: str, e: float, trap: str | None) -> None:
    msg = f"max element difference {e:.3g} at t = 0"
    if RNP_TOL < e <= RNP_SETUP_TOL:
        rep.info(
            name,
            msg + f" (above {RNP_TOL:g} but within {RNP_SETUP_TOL:g}: a model-level "
            "difference, not a set-up error; the criterion is 1e-9)",
        )
    else:
        rep.add(name, e <= RNP_TOL, msg, trap)


def _check_t0(rep: ValidationReport, log: FederateLog, ref: FederateLog, sc: Scenario) -> None:
    k = _t0_row(log)
    if k is None:
        rep.add(
            "t0_row", False, "no row at t = 0: the set-up cannot be checked against the reference"
        )
        return
    r, rr = _get_v(log, POS), _get_v(ref, POS)
    if r is not None:
        e = float(np.linalg.norm(r[k] - rr[0]))
        ratio = np.linalg.norm(r[k]) / np.linalg.norm(rr[0])
        trap = "km" if abs(ratio - 1e-3) < 1e-6 else None
        rep.add(
            "t0.r_j2000", e <= POS_TOL_M, f"|Δr| = {e:.3g} m against the reference at t = 0", trap
        )
        if trap is None and e > POS_TOL_M:
            D = np.eye(3)
            B = _frame_bias_matrix()
            if np.linalg.norm(r[k] - B @ rr[0]) < 1e-3:
                rep.checks[-1].trap = "frame_bias"
            del D
    v, vr = _get_v(log, _vcols("v_j2000", "mps")), _get_v(ref, _vcols("v_j2000", "mps"))
    if v is not None:
        e = float(np.linalg.norm(v[k] - vr[0]))
        rep.add("t0.v_j2000", e <= 1e-9, f"|Δv| = {e:.3g} m/s against the reference at t = 0")
    Te, Tr = _get_m(log, "T_j2000_to_ecef"), _get_m(ref, "T_j2000_to_ecef")
    if Te is not None:
        D = Te[k] @ Tr[0].T
        e = float(np.max(np.abs(Te[k] - Tr[0])))
        trap = None
        if e > RNP_TOL:
            trap = _identify_earth_rotation(D, log, sc, k)
            if trap is None and np.max(np.abs(Te[k].T - Tr[0])) < 1e-12:
                trap = "rnp_transposed"
            if trap is None and np.max(np.abs(Te[k] - Tr[0] @ _frame_bias_matrix().T)) < 1e-12:
                trap = "frame_bias"
        _rnp_t0(rep, "t0.T_j2000_to_ecef", e, trap)
    for stem in ("P", "N", "R"):
        M, Mr = _get_m(log, stem), _get_m(ref, stem)
        if M is None:
            continue
        e = float(np.max(np.abs(M[k] - Mr[0])))
        trap = None
        if e > RNP_TOL:
            if np.max(np.abs(M[k].T - Mr[0])) < 1e-12:
                trap = "rnp_transposed"
            elif stem == "R":
                trap = _identify_earth_rotation(M[k] @ Mr[0].T, log, sc, k)
            elif stem == "P" and np.max(np.abs(M[k] - Mr[0] @ _frame_bias_matrix().T)) < 1e-12:
                trap = "frame_bias"
        _rnp_t0(rep, f"t0.{stem}", e, trap)
    re, rre = _get_v(log, ECEF), _get_v(ref, ECEF)
    if re is not None:
        e = float(np.linalg.norm(re[k] - rre[0]))
        rep.add(
            "t0.r_ecef",
            e <= ECEF_TOL_M,
            f"|Δr_ecef| = {e:.3g} m at t = 0",
            "km" if abs(np.linalg.norm(re[k]) / np.linalg.norm(rre[0]) - 1e-3) < 1e-6 else None,
        )
    T, Tref = _get_m(log, "T_j2000_body"), _get_m(ref, "T_j2000_body")
    if T is not None and Tref is not None:
        a = float(rotation_angle(T[k : k + 1], Tref[:1])[0])
        trap = None
        if (
            a > ANGLE_TOL_RAD
            and float(rotation_angle(T[k : k + 1].transpose(0, 2, 1), Tref[:1])[0]) < 1e-9
        ):
            trap = "attitude_matrix_transposed"
        rep.add(
            "t0.T_j2000_body",
            a <= ANGLE_TOL_RAD,
            f"{math.degrees(a):.3g}° from the reference attitude at t = 0",
            trap,
        )
    q = _get_v(log, QUAT)
    if q is not None and Tref is not None:
        a = float(rotation_angle(quat_to_mat(q[k : k + 1] / np.linalg.norm(q[k])), Tref[:1])[0])
        trap = None
        if a > ANGLE_TOL_RAD:
            qc = q[k : k + 1] * np.array([1, -1, -1, -1])
            qs = q[k : k + 1, [3, 0, 1, 2]]
            if float(rotation_angle(quat_to_mat(qc), Tref[:1])[0]) < 1e-9:
                trap = "quaternion_conjugate"
            elif float(rotation_angle(quat_to_mat(qs), Tref[:1])[0]) < 1e-9:
                trap = "quaternion_scalar_last"
        rep.add(
            "t0.q_j2000_body",
            a <= ANGLE_TOL_RAD,
            f"{math.degrees(a):.3g}° from the reference attitude at t = 0",
            trap,
        )
    seq = (log.meta.get("euler_sequences") or {}).get("j2000")
    e_cols = ("euler_j2000_1_rad", "euler_j2000_2_rad", "euler_j2000_3_rad")
    if log.has(*e_cols) and Tref is not None and seq in SEQUENCE_AXES:
        e = _get_v(log, e_cols)[k]
        want = mat_to_euler(Tref[:1], seq)[0]
        d = float(np.max(np.abs((e - want + np.pi) % (2 * np.pi) - np.pi)))
        trap = None
        if d > ANGLE_TOL_RAD:
            if np.max(np.abs(np.radians(e) - want)) < 1e-9:
                trap = "degrees"
            elif any(
                np.max(np.abs(e - mat_to_euler(Tref[:1], o)[0])) < 1e-9
                for o in SEQUENCE_AXES
                if o != seq
            ):
                trap = "euler_sequence"
        rep.add(
            "t0.euler_j2000",
            d <= ANGLE_TOL_RAD,
            f"max |Δangle| = {d:.3g} rad at t = 0 ({seq})",
            trap,
        )
    s, sr = _get_v(log, _vcols("r_sun_j2000", "m")), _get_v(ref, _vcols("r_sun_j2000", "m"))
    if s is not None and sr is not None:
        e = float(np.linalg.norm(s[k] - sr[0]))
        trap = None
        if e > SUN_TOL_M and len(sr) > 2:
            v_sun = (sr[1] - sr[0]) / (ref.t[1] - ref.t[0])
            dt = float(np.dot(s[k] - sr[0], v_sun) / np.dot(v_sun, v_sun))
            if abs(dt - round(dt)) < 0.05 and round(dt) != 0:
                trap = "tai_utc_33"
        rep.add("t0.r_sun_j2000", e <= SUN_TOL_M, f"|Δr_sun| = {e:.3g} m at t = 0", trap)


def _check_switch_rows(
    rep: ValidationReport, log: FederateLog, ref: FederateLog, sc: Scenario
) -> None:
    """At every wrench switch time: the external force must be the reference's (log time =
    step start), and after the window the body rate must be the reference's."""
    ws = sc.to_engine_config("reference").get("wrenches", [])
    if not ws:
        return
    f_cols = _vcols("f_ext_struct", "N")
    tau_cols = _vcols("tau_ext_struct", "Nm")
    w_cols = _vcols("w_body", "radps")
    for w in ws:
        for t_sw in (w["t_on_s"], w["t_off_s"]):
            i = int(np.argmin(np.abs(log.t - t_sw)))
            j = int(np.argmin(np.abs(ref.t - t_sw)))
            if abs(log.t[i] - t_sw) > GRID_TOL_S or abs(ref.t[j] - t_sw) > GRID_TOL_S:
                continue
            for cols in (f_cols, tau_cols):
                if log.has(*cols) and ref.has(*cols):
                    d = float(np.linalg.norm(_get_v(log, cols)[i] - _get_v(ref, cols)[j]))
                    rep.add(
                        f"switch.{cols[0][:-5]}@{t_sw:g}s",
                        d <= 1e-9,
                        f"|Δ| = {d:.3g} at the {t_sw:g} s row",
                        "log_time_step_end",
                    )
    # inside each torque window the body rate grows as alpha t: a window switched dt late
    # shows |dw| = |alpha| dt at its middle row
    inertia = np.asarray(sc.to_engine_config("reference")["mass"]["inertia_body_kgm2"])
    for w in ws:
        if not np.any(w["torque_struct_nm"]) or not (log.has(*w_cols) and ref.has(*w_cols)):
            continue
        mid = 0.5 * (w["t_on_s"] + w["t_off_s"])
        i = int(np.argmin(np.abs(log.t - mid)))
        j = int(np.argmin(np.abs(ref.t - log.t[i])))
        if abs(ref.t[j] - log.t[i]) > GRID_TOL_S:
            continue
        d = _get_v(log, w_cols)[i] - _get_v(ref, w_cols)[j]
        alpha = np.linalg.solve(inertia, np.asarray(w["torque_struct_nm"], dtype=float))
        dt = -float(np.dot(d, alpha) / np.dot(alpha, alpha))
        rep.add(
            f"switch.w_body_in_{w['name']}",
            float(np.linalg.norm(d)) <= 1e-9,
            f"|Δω| = {np.linalg.norm(d):.3g} rad/s at t = {log.t[i]:g} s inside the window "
            f"(as if switched {dt:+.3g} s off)",
            "switch_late",
        )


def _comparable(rep: ValidationReport, log: FederateLog, ref: FederateLog, sc: Scenario) -> None:
    from dyncomp.compare import compare_logs

    res = compare_logs(ref, log).to_dict(with_series=False)
    for c in res["criteria"]:
        ok = c["status"] != "NOT_COMPARABLE"
        rep.comparable[f"{c['id']} ({c['kind']})"] = "yes" if ok else f"no: {c['reason']}"


def validate(path: str | Path | FederateLog, scenario: str | None = None) -> ValidationReport:
    """Validate a log (file or :class:`FederateLog`); :class:`DyncompInputError` for a file
    that cannot be read as a log."""
    from dyncomp.federates import run_federate

    log = path if isinstance(path, FederateLog) else read_log(path)
    sc = _scenario_of(log, scenario)
    rep = ValidationReport(str(path if not isinstance(path, FederateLog) else log.label), sc.id)
    _check_meta(rep, log, sc)
    _check_grid(rep, log, sc)
    _check_norms(rep, log)
    _check_consistency(rep, log)
    ref = run_federate(sc.id, "reference")
    _check_t0(rep, log, ref, sc)
    _check_switch_rows(rep, log, ref, sc)
    _attribute_attitude(rep)
    _inherit(
        rep,
        {
            "t0.r_ecef": "t0.T_j2000_to_ecef",
            "t0.v_j2000": "t0.r_j2000",
            "t0.q_j2000_body": "t0.T_j2000_body",
            "t0.euler_j2000": "t0.T_j2000_body",
        },
    )
    _comparable(rep, log, ref, sc)
    return rep


def _inherit(rep: ValidationReport, parents: dict[str, str]) -> None:
    """A failed check with no trap of its own takes the one of the check it follows from."""
    by = {c.name: c for c in rep.checks}
    for child, parent in parents.items():
        c, p = by.get(child), by.get(parent)
        if c is not None and p is not None and c.status == FAIL and c.trap is None and p.trap:
            c.trap = p.trap


def _attribute_attitude(rep: ValidationReport) -> None:
    """A quaternion/matrix (or Euler/attitude) mismatch blames the representation that
    disagrees with the reference at t = 0."""
    by = {c.name: c for c in rep.checks}
    tq, tT = by.get("t0.q_j2000_body"), by.get("t0.T_j2000_body")
    wrong = None
    if tT is not None and tT.status == FAIL and (tq is None or tq.status == PASS):
        wrong = tT
    elif tq is not None and tq.status == FAIL and (tT is None or tT.status == PASS):
        wrong = tq
    if wrong is None:
        return
    for name in ("quaternion_vs_matrix", "euler_vs_attitude"):
        c = by.get(name)
        if c is not None and c.status == FAIL:
            c.trap = wrong.trap
            c.message += f" ({wrong.name.split('.')[1]} is the one off the reference)"
