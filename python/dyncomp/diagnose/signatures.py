"""Signature fits: each models one physical cause of a difference B − A, fits its parameters
by least squares on the paired rows and returns the :class:`Cause` with the estimate, its
1-σ uncertainty (from the fit residual) and the residual of every group after removing it.

Equations (docs/diagnosis.md): time-tag offset Δr = vΔt + aΔt²/2 + jΔt³/6 (Taylor);
two-body sensitivities ∂r/∂μ and state-transition columns by finite differences of Kepler's
equation (dyncomp.analytic.kepler); Clohessy–Wiltshire homogeneous solution for the six
initial components and its forced response (RK4) to a perturbing acceleration for drag and
third-body scale; Earth rotation as a rotation about Z of T_j2000_to_ecef (constant, linear,
or the IERS 1996 equation-of-the-equinoxes change of dyncomp.conventions); frame bias as the
constant rotation of erfa.bp06; window offsets by the impulse pair −a(t_on)Δt, +a(t_off)Δt.
"""

from __future__ import annotations

import itertools
import math
from typing import Any

import numpy as np

from dyncomp.analytic.kepler import propagate
from dyncomp.compare.rotations import passive_rot
from dyncomp.conventions import (
    ECEF,
    GMST_RATE_RADPS,
    POS,
    _earth_spin,
    _frame_bias_matrix,
    _get_m,
    _get_v,
    _rotate_inertial,
    _vcols,
    iers1996_eqeq_change,
)
from dyncomp.diagnose.cause import Cause
from dyncomp.diagnose.common import (
    ACC,
    MOON,
    SUN,
    VEL,
    W_BODY,
    Pair,
    apply,
    attitude_T,
    cross_matrix,
    group_max,
    group_series,
    ric_matrix,
    rotvec,
    score,
)

MU_DEFAULT = 3.986004415e14
EARTH_GROUPS = ("T_j2000_to_ecef", "R")
ATT_GROUPS = ("att_T", "att_q", "att_euler")


class Context:
    """What the fits may use besides the two logs: μ, the scenario (if the log names one)."""

    def __init__(self, pair: Pair, raw: dict[str, np.ndarray]) -> None:
        self.p = pair
        self.raw = raw
        self.mu = float((pair.a.meta.get("constants") or {}).get("mu_earth_m3ps2", MU_DEFAULT))
        self.scenario = None
        sid = pair.a.meta.get("scenario") or pair.b.meta.get("scenario")
        if sid:
            try:
                from dyncomp.catalogue import load_scenario

                self.scenario = load_scenario(sid)
            except Exception:
                self.scenario = None
        self._cfg: dict[str, Any] | None = None

    @property
    def cfg(self) -> dict[str, Any] | None:
        if self._cfg is None and self.scenario is not None:
            self._cfg = self.scenario.to_engine_config("reference")
        return self._cfg

    def cause(
        self,
        kind: str,
        estimate: float | str,
        unit: str,
        corrected: dict[str, np.ndarray],
        evidence: str,
        uncertainty: float | None = None,
        nparams: int = 1,
        **details: Any,
    ) -> Cause:
        corrected = dict(corrected)
        if "r_j2000" in corrected and "r_ecef" in self.raw and "r_ecef" not in corrected:
            T = _get_m(self.p.a, "T_j2000_to_ecef")
            if T is not None:  # the same trajectory correction seen in Earth-fixed axes
                model = self.raw["r_j2000"] - corrected["r_j2000"]
                corrected["r_ecef"] = self.raw["r_ecef"] - apply(T, model)
        after = {**self.raw, **{k: v for k, v in corrected.items() if k in self.raw}}
        return Cause(
            kind,
            estimate,
            unit,
            group_max(after),
            score(after),
            evidence,
            uncertainty,
            nparams,
            details,
        )


def _lsq(Ab: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """x, 1-σ of x, residual of y ≈ A x (A (m, k), y (m,))."""
    x, *_ = np.linalg.lstsq(Ab, y, rcond=None)
    res = y - Ab @ x
    dof = max(len(y) - Ab.shape[1], 1)
    s2 = float(res @ res) / dof
    try:
        cov = np.linalg.inv(Ab.T @ Ab) * s2
        sig = np.sqrt(np.abs(np.diag(cov)))
    except np.linalg.LinAlgError:
        sig = np.full(Ab.shape[1], np.nan)
    return x, sig, res


def _fit_r(c: Context, basis: np.ndarray) -> tuple[float, float, dict[str, np.ndarray]]:
    """One-parameter fit Δr_j2000 ≈ x · basis (n, 3): x, 1-σ, the corrected group."""
    x, sig, res = _lsq(basis.reshape(-1, 1), c.raw["r_j2000"].reshape(-1))
    return float(x[0]), float(sig[0]), {"r_j2000": res.reshape(-1, 3)}


def _state(log, mu: float) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    r, v = _get_v(log, POS), _get_v(log, VEL)
    if r is None or v is None:
        return None
    a = _get_v(log, ACC)
    if a is None:
        a = -mu * r / np.linalg.norm(r, axis=1)[:, None] ** 3
    return r, v, a


# --------------------------------------------------------------------- translational fits
def fit_time_tag(c: Context) -> Cause | None:
    st = _state(c.p.a, c.mu)
    if st is None or "r_j2000" not in c.raw:
        return None
    r, v, a = st
    rn = np.linalg.norm(r, axis=1)[:, None]
    j = -c.mu / rn**3 * (v - 3.0 * np.sum(r * v, axis=1)[:, None] * r / rn**2)
    d = c.raw["r_j2000"]
    tau = float(np.sum(d * v) / np.sum(v * v))
    for _ in range(5):
        m = v * tau + a * tau**2 / 2 + j * tau**3 / 6
        dm = v + a * tau + j * tau**2 / 2
        tau += float(np.sum((d - m) * dm) / np.sum(dm * dm))
    m = v * tau + a * tau**2 / 2 + j * tau**3 / 6
    res = d - m
    sig = math.sqrt(float(np.sum(res**2)) / max(res.size - 1, 1) / float(np.sum(dm * dm)))
    corr = {"r_j2000": res}
    if "v_j2000" in c.raw:
        corr["v_j2000"] = c.raw["v_j2000"] - (a * tau + j * tau**2 / 2)
    for g in EARTH_GROUPS:
        if g in c.raw:
            corr[g] = c.raw[g] - np.array([0.0, 0.0, GMST_RATE_RADPS * tau])
    return c.cause(
        "time_tag_offset",
        tau,
        "s",
        corr,
        f"Δr fitted by v·Δt + a·Δt²/2 + j·Δt³/6 with Δt = {tau:.6g} s over {len(d)} rows",
        sig,
    )


def _kepler_r(mu: float, r0, v0, t) -> np.ndarray:
    """Two-body positions at t (Kepler's equation for an ellipse, else DOP853 on r̈ = −μr/r³)."""
    if float(np.dot(v0, v0)) / 2 - mu / float(np.linalg.norm(r0)) < 0:
        cols = propagate(mu, r0, v0, t)
        return np.column_stack([cols[k] for k in POS])
    from scipy.integrate import solve_ivp

    def f(_t, s):
        r = s[:3]
        return np.concatenate([s[3:], -mu * r / np.linalg.norm(r) ** 3])

    sol = solve_ivp(
        f,
        (0.0, float(t[-1])),
        np.concatenate([r0, v0]),
        "DOP853",
        t_eval=t,
        rtol=1e-12,
        atol=1e-6,
    )
    return sol.y[:3].T


def fit_mu(c: Context) -> Cause | None:
    st = _state(c.p.a, c.mu)
    if st is None or "r_j2000" not in c.raw:
        return None
    r, v, _ = st
    tau = c.p.t - c.p.t[0]
    eps = 1e-7
    S = (_kepler_r(c.mu * (1 + eps), r[0], v[0], tau) - _kepler_r(c.mu, r[0], v[0], tau)) / (
        eps * c.mu
    )
    dmu, sig, corr = _fit_r(c, S)
    return c.cause(
        "mu_difference",
        dmu,
        "m^3/s^2",
        corr,
        f"Δr fitted by Δμ·∂r/∂μ (two-body sensitivity from A's initial state): Δμ = {dmu:.6g} "
        f"m³/s² (Δμ/μ = {dmu / c.mu:.3g})",
        sig,
    )


def _cw_basis(n: float, tau: np.ndarray) -> np.ndarray:
    """(len(tau), 3, 6) Clohessy–Wiltshire position basis for [x0, y0, z0, ẋ0, ẏ0, ż0]
    (x radial, y in-track, z cross-track; Clohessy & Wiltshire 1960)."""
    nt = n * tau
    cs, sn = np.cos(nt), np.sin(nt)
    B = np.zeros((len(tau), 3, 6))
    B[:, 0, 0] = 4 - 3 * cs
    B[:, 0, 3] = sn / n
    B[:, 0, 4] = 2 / n * (1 - cs)
    B[:, 1, 0] = 6 * (sn - nt)
    B[:, 1, 1] = 1.0
    B[:, 1, 3] = -2 / n * (1 - cs)
    B[:, 1, 4] = (4 * sn - 3 * nt) / n
    B[:, 2, 2] = cs
    B[:, 2, 5] = sn / n
    return B


def _orbit_rate(r: np.ndarray, v: np.ndarray) -> tuple[float, float]:
    """Mean angular rate |h|/r² [rad/s] and the eccentricity proxy (r_max − r_min)/(r_max + r_min)."""
    rn = np.linalg.norm(r, axis=1)
    n = float(np.mean(np.linalg.norm(np.cross(r, v), axis=1) / rn**2))
    return n, float((rn.max() - rn.min()) / (rn.max() + rn.min()))


def fit_initial_state(c: Context) -> Cause | None:
    st = _state(c.p.a, c.mu)
    if st is None or "r_j2000" not in c.raw or len(c.p.t) < 4:
        return None
    r, v, _ = st
    L = ric_matrix(r, v)
    rho = apply(L, c.raw["r_j2000"])
    n, ecc = _orbit_rate(r, v)
    tau = c.p.t - c.p.t[0]
    B = _cw_basis(n, tau)
    x, sig, res = _lsq(B.reshape(-1, 6), rho.reshape(-1))
    dr0 = L[0].T @ x[:3]
    w = np.array([0.0, 0.0, n])
    dv0 = L[0].T @ (x[3:] + np.cross(w, x[:3]))
    res_i = apply(np.swapaxes(L, 1, 2), res.reshape(-1, 3))
    big = float(np.max(np.linalg.norm(rho, axis=1)) / np.linalg.norm(r[0]))
    valid = ecc < 0.01 and big < 1e-3
    use_v = np.linalg.norm(dv0) / n > np.linalg.norm(dr0)
    est = float(np.linalg.norm(dv0) if use_v else np.linalg.norm(dr0))
    sig_est = float(np.linalg.norm(sig[3:] if use_v else sig[:3]))
    return c.cause(
        "initial_state_error",
        est,
        "m/s" if use_v else "m",
        {"r_j2000": res_i},
        f"CW fit of the six initial components in A's RIC axes: Δr0 = "
        f"[{', '.join(f'{e:.4g}' for e in x[:3])}] m, Δv0 (rotating) = "
        f"[{', '.join(f'{e:.4g}' for e in x[3:])}] m/s (radial, in-track, cross-track); "
        f"validity: (r_max−r_min)/(r_max+r_min) = {ecc:.2g}, |Δr|/r = {big:.2g} "
        f"({'valid' if valid else 'outside CW validity: e < 0.01 and |Δr|/r < 1e-3'})",
        sig_est,
        nparams=6,
        dr0_j2000_m=dr0.tolist(),
        dv0_j2000_mps=dv0.tolist(),
        cw_valid=valid,
    )


def cw_forced(n: float, tau: np.ndarray, f_ric: np.ndarray, substeps: int = 6) -> np.ndarray:
    """Response (len(tau), 3) from rest of the CW equations ẍ = 3n²x + 2nẏ + fx, ÿ = −2nẋ + fy,
    z̈ = −n²z + fz to the forcing f_ric (linear between rows), classical RK4 on each row step."""

    def rhs(s, f):
        x, _y, z, dx, dy, dz = s
        return np.array(
            [dx, dy, dz, 3 * n * n * x + 2 * n * dy + f[0], -2 * n * dx + f[1], -n * n * z + f[2]]
        )

    out = np.zeros((len(tau), 3))
    s = np.zeros(6)
    for k in range(1, len(tau)):
        h = (tau[k] - tau[k - 1]) / substeps
        f0, f1 = f_ric[k - 1], f_ric[k]
        for i in range(substeps):
            u0 = i / substeps
            fa = f0 + (f1 - f0) * u0
            fm = f0 + (f1 - f0) * (u0 + 0.5 / substeps)
            fb = f0 + (f1 - f0) * (u0 + 1.0 / substeps)
            k1 = rhs(s, fa)
            k2 = rhs(s + h / 2 * k1, fm)
            k3 = rhs(s + h / 2 * k2, fm)
            k4 = rhs(s + h * k3, fb)
            s = s + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        out[k] = s[:3]
    return out


def _fit_forced(c: Context, stem: str, kind: str, what: str) -> Cause | None:
    cols = _vcols(stem, "mps2")
    st = _state(c.p.a, c.mu)
    if st is None or "r_j2000" not in c.raw:
        return None
    f = _get_v(c.p.a, cols)
    sign = 1.0
    if f is None or not np.any(f):
        f = _get_v(c.p.b, cols)
        sign = -1.0  # the force is B's: B − A responds to +f, A lacks it
        if f is None or not np.any(f):
            return None
    if stem == "a_nongrav_j2000" and c.cfg is not None and c.cfg.get("wrenches"):
        return None  # the non-gravitational acceleration includes burns: not drag alone
    r, v, _ = st
    L = ric_matrix(r, v)
    n, _ = _orbit_rate(r, v)
    tau = c.p.t - c.p.t[0]
    resp = apply(np.swapaxes(L, 1, 2), cw_forced(n, tau, apply(L, f)))
    x, sig, corr = _fit_r(c, resp)
    ratio = 1.0 + x * sign
    who = ("B", "A") if sign > 0 else ("A", "B")  # the force of the log that has it
    return c.cause(
        kind,
        ratio,
        "1",
        corr,
        f"Δr fitted by the CW response to {what} ({stem} of {who[1]}): "
        f"{what} of {who[0]} = {ratio:.4g} × {who[1]}'s",
        sig,
        ratio_of=f"{who[0]}/{who[1]}",
    )


def fit_drag(c: Context) -> Cause | None:
    return _fit_forced(c, "a_nongrav_j2000", "drag_scale", "the drag acceleration")


def fit_third_body(c: Context) -> Cause | None:
    return _fit_forced(c, "a_grav_3body_j2000", "third_body", "the Sun/Moon acceleration")


def _windows(c: Context) -> list[dict[str, Any]]:
    return list((c.cfg or {}).get("wrenches", []))


def _two_body_burn(
    mu: float, t0: float, r0, v0, windows: list[tuple[float, float, np.ndarray]], t: np.ndarray
) -> np.ndarray:
    """Positions at t (all ≥ t0) of r̈ = −μr/r³ + a_k(t) on each window [on, off) (DOP853,
    restarted at every switch)."""
    from scipy.integrate import solve_ivp

    edges = sorted({t0, float(t[-1]), *[x for w in windows for x in w[:2] if t0 < x < t[-1]]})
    s = np.concatenate([r0, v0])
    out = np.zeros((len(t), 3))
    for lo, hi in itertools.pairwise(edges):
        mid = 0.5 * (lo + hi)
        on = [w[2] for w in windows if w[0] <= mid < w[1]]

        def f(tk, y, on=on):
            r = y[:3]
            acc = sum((a(tk) for a in on), np.zeros(3))
            return np.concatenate([y[3:], -mu * r / np.linalg.norm(r) ** 3 + acc])

        m = (t >= lo) & ((t < hi) | (hi == edges[-1]))
        sol = solve_ivp(f, (lo, hi), s, "DOP853", rtol=1e-12, atol=1e-7, dense_output=True)
        if np.any(m):
            out[m] = sol.sol(t[m])[:3].T
        s = sol.y[:, -1]
    return out


def _thrust(t: np.ndarray, T: np.ndarray, w_b: np.ndarray, a_body: np.ndarray):
    """J2000 acceleration of a body-fixed thrust a_body at time tk: attitude propagated from
    the last row before tk at that row's body rate (torque-free spin, constant over a row)."""
    from dyncomp.diagnose.common import rot_from_vec

    def a(tk: float) -> np.ndarray:
        k = max(int(np.searchsorted(t, tk, side="right")) - 1, 0)
        Tk = rot_from_vec((w_b[k] * (tk - t[k]))[None])[0] @ T[k]
        return Tk.T @ a_body

    return a


def fit_switch_translation(c: Context) -> Cause | None:
    """B's windows shifted by Δt: the basis is the two-body trajectory from A's last row
    before the first window with the windows shifted by h, minus the unshifted one, over h."""
    st = _state(c.p.a, c.mu)
    ws = [w for w in _windows(c) if np.any(w["force_struct_n"])]
    if st is None or "r_j2000" not in c.raw or not ws:
        return None
    r, v, _ = st
    t = c.p.t
    fa = _get_v(c.p.a, _vcols("a_nongrav_j2000", "mps2"))
    if fa is None:
        return None
    wins = []
    T = attitude_T(c.p.a)
    w_b = _get_v(c.p.a, W_BODY)
    cfg = c.cfg
    for w in ws:
        inside = (t >= w["t_on_s"]) & (t < w["t_off_s"])
        if T is not None and w_b is not None and cfg is not None:
            f_body = np.asarray(cfg["mass"]["t_struct_to_body"]) @ np.asarray(w["force_struct_n"])
            wins.append(
                (w["t_on_s"], w["t_off_s"], _thrust(t, T, w_b, f_body / cfg["mass"]["mass_kg"]))
            )
        elif np.any(inside):
            a = fa[inside].mean(axis=0)
            wins.append((w["t_on_s"], w["t_off_s"], lambda _t, a=a: a))
        else:
            return None
    k0 = int(np.nonzero(t < min(w[0] for w in wins))[0][-1])
    tt = t[k0:]
    h = 0.01
    base = _two_body_burn(c.mu, t[k0], r[k0], v[k0], wins, tt)
    shifted = [(on + h, off + h, a) for on, off, a in wins]
    basis = np.zeros_like(r)
    basis[k0:] = (_two_body_burn(c.mu, t[k0], r[k0], v[k0], shifted, tt) - base) / h
    dt, sig, corr = _fit_r(c, basis)
    return c.cause(
        "switch_time_offset",
        dt,
        "s",
        corr,
        f"Δr fitted by the two-body trajectory (from A's state at {t[k0]:g} s, burn "
        f"acceleration from A's a_nongrav rows) with the window(s) "
        f"{', '.join(w['name'] for w in ws)} shifted: Δt = {dt:+.4g} s",
        sig,
    )


def fit_switch_rotation(c: Context) -> Cause | None:
    ws = [w for w in _windows(c) if np.any(w["torque_struct_nm"])]
    groups = [g for g in ATT_GROUPS if g in c.raw]
    w_a = _get_v(c.p.a, W_BODY)
    if not ws or not groups or w_a is None:
        return None
    t = c.p.t
    t_on = min(w["t_on_s"] for w in ws)
    on = (t >= t_on)[:, None]
    basis = -w_a * on  # B(t) = A(t − Δt) after the first window opens (body at rest before)
    ys = np.concatenate([c.raw[g].reshape(-1) for g in groups])
    Ab = np.concatenate([basis.reshape(-1) for _ in groups])[:, None]
    x, sig, _ = _lsq(Ab, ys)
    dt = float(x[0])
    corr = {g: c.raw[g] - dt * basis for g in groups}
    cfg = c.cfg
    if "w_body" in c.raw and cfg is not None:
        inertia = np.asarray(cfg["mass"]["inertia_body_kgm2"], dtype=float)
        s2b = np.asarray(cfg["mass"]["t_struct_to_body"], dtype=float)
        tau = np.zeros_like(w_a)
        for w in ws:
            m = (t >= w["t_on_s"]) & (t < w["t_off_s"])
            tau[m] += s2b @ np.asarray(w["torque_struct_nm"], dtype=float)
        wdot = np.linalg.solve(inertia, (tau - np.cross(w_a, w_a @ inertia.T)).T).T
        corr["w_body"] = c.raw["w_body"] + dt * wdot * on
    rest = float(np.linalg.norm(w_a[t < t_on], axis=1).max()) if np.any(t < t_on) else 0.0
    return c.cause(
        "switch_time_offset",
        dt,
        "s",
        corr,
        f"attitude difference fitted by −Δt·ω_A(t) after the torque window opens at {t_on:g} s "
        f"(B(t) = A(t − Δt); valid for a body at rest before it: |ω| before = {rest:.2g} "
        f"rad/s): Δt = {dt:+.4g} s",
        float(sig[0]),
    )


# ------------------------------------------------------------------ Earth orientation fits
def _earth_group(c: Context) -> str | None:
    return next((g for g in EARTH_GROUPS if g in c.raw), None)


def _earth_fix(c: Context, dtheta: np.ndarray) -> dict[str, np.ndarray]:
    fixed = _earth_spin(c.p.b, -dtheta, "diagnosis: Earth rotation removed")
    s = group_series(c.p.a, fixed)
    return {k: s[k] for k in (*EARTH_GROUPS, "r_ecef", "T_j2000_to_ecef") if k in s}


def _z_fit(c: Context, basis: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    g = _earth_group(c)
    if g is None:
        return None
    return _lsq(basis, c.raw[g][:, 2])


def fit_ut1(c: Context) -> Cause | None:
    f = _z_fit(c, np.ones((len(c.p.t), 1)))
    if f is None:
        return None
    x, sig, _ = f
    dth = float(x[0])
    dut1 = dth / GMST_RATE_RADPS
    return c.cause(
        "ut1_offset",
        dut1,
        "s",
        _earth_fix(c, np.full(len(c.p.t), dth)),
        f"constant rotation about Z of T_j2000_to_ecef Δθ = {dth:.6g} rad = ΔUT1 {dut1:.6g} s "
        f"at the GMST rate",
        float(sig[0]) / GMST_RATE_RADPS,
        dtheta_rad=dth,
    )


def fit_gmst_rate(c: Context) -> Cause | None:
    tau = c.p.t - c.p.t[0]
    f = _z_fit(c, np.column_stack([np.ones_like(tau), tau]))
    if f is None:
        return None
    x, sig, _ = f
    return c.cause(
        "gmst_rate",
        float(x[1]),
        "rad/s",
        _earth_fix(c, x[0] + x[1] * tau),
        f"rotation about Z growing as Δθ = {x[0]:.4g} rad + {x[1]:.4g} rad/s · t",
        float(sig[1]),
        nparams=2,
        dtheta0_rad=float(x[0]),
    )


def fit_eqeq(c: Context) -> Cause | None:
    if c.scenario is None or _earth_group(c) is None:
        return None
    ch = iers1996_eqeq_change(c.p.a, c.scenario)
    f = _z_fit(c, ch[:, None])
    if f is None:
        return None
    x, sig, _ = f
    k = float(x[0])
    if not 0.5 < k < 1.5:
        return None
    return c.cause(
        "eqeq_iers1996",
        k * float(ch[0]),
        "rad",
        _earth_fix(c, k * ch),
        f"rotation about Z = {k:.4f} × (GAST IERS 1996 − GAST of dyncomp) (complementary terms "
        f"0.00264″ sin Ω + 0.000063″ sin 2Ω, mean obliquity); Δθ(t0) = {k * ch[0]:.4g} rad",
        float(sig[0]) * abs(float(ch[0])),
        scale=k,
    )


def fit_earth_frame_rotation(c: Context) -> Cause | None:
    """Another Earth-fixed frame: a spin δθ about the Earth-fixed Z axis and a tilt φ of the pole
    fixed in inertial axes (e.g. SPICE IAU_EARTH against IAU-76/80 + GAST):
    rotvec(T_B T_Aᵀ) ≈ δθ ẑ + T_A (φx x̂ + φy ŷ), linear least squares for (δθ, φx, φy)."""
    g = "T_j2000_to_ecef" if "T_j2000_to_ecef" in c.raw else None
    Ta = _get_m(c.p.a, "T_j2000_to_ecef")
    if g is None or Ta is None:
        return None
    n = len(c.p.t)
    B = np.zeros((n, 3, 3))
    B[:, 2, 0] = 1.0
    B[:, :, 1] = Ta[:, :, 0]
    B[:, :, 2] = Ta[:, :, 1]
    Tb0 = _get_m(c.p.b, "T_j2000_to_ecef")
    spin, phi, y = 0.0, np.zeros(3), c.raw[g]
    for _ in range(3):  # the linear model is first order in (δθ, φ): iterate on the rest
        x, sig, _ = _lsq(B.reshape(-1, 3), y.reshape(-1))
        spin, phi = spin + float(x[0]), phi + np.array([x[1], x[2], 0.0])
        M_spin, M_tilt = passive_rot(2, np.full(n, spin)), _rot(phi)
        y = rotvec(np.swapaxes(M_spin, 1, 2) @ Tb0 @ M_tilt.T @ np.swapaxes(Ta, 1, 2))
    b = c.p.b
    cols = dict(b.columns)
    for stem in ("T_j2000_to_ecef", "R"):
        m = _get_m(b, stem)
        if m is None:
            continue
        # undo: T_B = M_spin T_A M_tilt -> T_A = M_spinᵀ T_B M_tiltᵀ (R: M_spinᵀ R_B, tilt in N P)
        fixed = (
            np.swapaxes(M_spin, 1, 2) @ m @ (M_tilt.T if stem == "T_j2000_to_ecef" else np.eye(3))
        )
        flat = fixed.reshape(-1, 9)
        for k in range(9):
            cols[f"{stem}_{k // 3}{k % 3}"] = flat[:, k]
    re = _get_v(b, ECEF)
    Tb = _get_m(b, "T_j2000_to_ecef")
    if re is not None and Tb is not None:
        fixedT = np.swapaxes(M_spin, 1, 2) @ Tb @ M_tilt.T
        re_fixed = apply(fixedT @ np.swapaxes(Tb, 1, 2), re)
        for k, col in enumerate(ECEF):
            cols[col] = re_fixed[:, k]
    from dyncomp.logio import FederateLog

    s = group_series(c.p.a, FederateLog(columns=cols, meta=b.meta))
    arc = math.pi / 648000.0
    tilt = float(np.hypot(phi[0], phi[1]))
    return c.cause(
        "earth_frame_rotation",
        float(math.hypot(spin, tilt)),
        "rad",
        {k: s[k] for k in ("T_j2000_to_ecef", "R", "r_ecef") if k in s},
        f"another Earth-fixed frame: spin {spin / arc:.4g}″ about Earth-fixed Z, pole tilt "
        f"{tilt / arc:.3g}″ (inertial [{phi[0] / arc:.3g}, {phi[1] / arc:.3g}]″); a trajectory "
        "difference that follows from the field evaluated in that frame is not modelled",
        float(np.linalg.norm(sig)),
        nparams=3,
        tilt_rad=tilt,
        spin_rad=spin,
        tilt_inertial_rad=phi[:2].tolist(),
    )


def fit_inertial_rotation(c: Context) -> Cause | None:
    a, b = c.p.a, c.p.b
    Ta, Tb = _get_m(a, "T_j2000_to_ecef"), _get_m(b, "T_j2000_to_ecef")
    if Ta is not None and Tb is not None:
        phis = rotvec(np.swapaxes(Tb, 1, 2) @ Ta)
        phi = phis.mean(axis=0)
        sig = phis.std(axis=0) / math.sqrt(len(phis))
    elif "r_j2000" in c.raw:
        ra = _get_v(a, POS)
        x, sig, _ = _lsq(cross_matrix(ra).reshape(-1, 3), c.raw["r_j2000"].reshape(-1))
        phi = x
    else:
        return None
    Bfit = _rot(phi)
    fixed = _rotate_inertial(b, Bfit.T, "diagnosis: inertial rotation removed")
    s = group_series(a, fixed)
    bias = rotvec(_frame_bias_matrix()[None])[0]
    ang = float(np.linalg.norm(phi))
    match = min(np.linalg.norm(phi - bias), np.linalg.norm(phi + bias)) < 0.1 * np.linalg.norm(bias)
    return c.cause(
        "frame_bias" if match else "inertial_frame_rotation",
        ang,
        "rad",
        s,
        f"constant inertial rotation φ = [{', '.join(f'{e:.4g}' for e in phi)}] rad "
        f"(|φ| = {ang:.4g}); erfa.bp06 frame bias [{', '.join(f'{e:.4g}' for e in bias)}] rad"
        + (" (matches: EME2000 with the frame bias taken as J2000)" if match else ""),
        float(np.linalg.norm(sig)),
        nparams=3,
        phi_rad=phi.tolist(),
    )


def _rot(phi: np.ndarray) -> np.ndarray:
    from dyncomp.diagnose.common import rot_from_vec

    return rot_from_vec(np.asarray(phi)[None])[0]


# --------------------------------------------------------------------------- ephemeris fits
def fit_ephemeris_time(c: Context) -> Cause | None:
    cols = [(g, s) for g, s in (("r_sun", SUN), ("r_moon", MOON)) if g in c.raw]
    if not cols or len(c.p.t) < 3:
        return None
    vs = [np.gradient(_get_v(c.p.a, s), c.p.t, axis=0) for _, s in cols]
    ys = np.concatenate([c.raw[g].reshape(-1) for g, _ in cols])
    Ab = np.concatenate([v.reshape(-1) for v in vs])[:, None]
    x, sig, _ = _lsq(Ab, ys)
    dt = float(x[0])
    whole = abs(dt - round(dt)) < 0.05 and round(dt) != 0
    return c.cause(
        "tai_utc_offset" if whole else "ephemeris_time_offset",
        dt,
        "s",
        {g: c.raw[g] - dt * v for (g, _), v in zip(cols, vs, strict=True)},
        f"Sun/Moon differences fitted by v·Δt: the ephemeris read {dt:+.5g} s "
        + ("late (a whole second: TAI−UTC / leap second)" if whole else "off"),
        float(sig[0]),
    )


FITS = (
    fit_time_tag,
    fit_mu,
    fit_initial_state,
    fit_drag,
    fit_third_body,
    fit_switch_translation,
    fit_switch_rotation,
    fit_ut1,
    fit_gmst_rate,
    fit_eqeq,
    fit_earth_frame_rotation,
    fit_inertial_rotation,
    fit_ephemeris_time,
)

__all__ = ["ECEF", "FITS", "Context", "cw_forced", "passive_rot"]
