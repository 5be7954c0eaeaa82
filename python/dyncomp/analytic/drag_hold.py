"""Linear-perturbation estimate of the parity - fast difference a density/wind hold makes.

JEOD (and so the parity mode) holds atmospheric density and wind at the start of each RK4
step; RK4's stage weights 1/6, 2/3, 1/6 at tau = 0, h/2, h give a mean lag of tau = h/2. The
mean perturbing acceleration of that hold, to first order in tau, is

    da = -k [(rho_n - rho) |u| u + rho tau (|u| e + u (u.e) / |u|)],  rho_n - rho = -tau rho',

with u = v - w x r, e = w x v (d/dtau of the held wind), k = Cd A / (2 m). It is propagated by
the linearised two-body equation dr'' = G(r(t)) dr + da, G = mu / r^3 (3 r^ r^T - I), along a
logged trajectory (first-order variational equation, e.g. Battin 1999, sec. 9.2).
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp
from scipy.interpolate import CubicSpline


def hold_perturbations(
    t_s: np.ndarray,
    r_j2000_m: np.ndarray,
    v_j2000_mps: np.ndarray,
    rho_kgpm3: np.ndarray,
    k_m2pkg: float,
    wind_omega_radps: float,
    tau_s: float,
) -> tuple[np.ndarray, np.ndarray]:
    """Mean perturbing accelerations [m/s^2] (N x 3) of a density hold and of a wind hold
    lagging by `tau_s` (module docstring); `k_m2pkg` = Cd A / (2 m)."""
    t, r, v, rho = t_s, r_j2000_m, v_j2000_mps, rho_kgpm3
    w = np.array([0.0, 0.0, wind_omega_radps])
    rho_dot = CubicSpline(t, np.log(rho)).derivative()(t) * rho
    u = v - np.cross(w, r)
    un = np.linalg.norm(u, axis=1)[:, None]
    e = np.cross(w, v)
    da_rho = -k_m2pkg * (-tau_s * rho_dot)[:, None] * un * u
    da_wind = -k_m2pkg * rho[:, None] * tau_s * (un * e + u * np.sum(u * e, axis=1)[:, None] / un)
    return da_rho, da_wind


def propagate_linearised(
    t_s: np.ndarray,
    r_j2000_m: np.ndarray,
    mu_m3ps2: float,
    da_mps2: np.ndarray,
    t_eval_s: np.ndarray,
) -> np.ndarray:
    """Position deviation [m] (len(t_eval_s) x 3) from zero initial deviation, driven by `da_mps2`
    along the point-mass trajectory `r_j2000_m(t_s)` (linearised two-body equation)."""
    r_spline = CubicSpline(t_s, r_j2000_m)
    da_spline = CubicSpline(t_s, da_mps2)

    def rhs(tt, y):
        x = r_spline(tt)
        xn = np.linalg.norm(x)
        G = mu_m3ps2 / xn**3 * (3.0 * np.outer(x, x) / xn**2 - np.eye(3))
        return np.concatenate([y[3:], G @ y[:3] + da_spline(tt)])

    sol = solve_ivp(
        rhs,
        (0.0, t_s[-1]),
        np.zeros(6),
        method="DOP853",
        rtol=1e-10,
        atol=1e-14,
        t_eval=t_eval_s,
        max_step=30.0,
    )
    if not sol.success:
        raise RuntimeError(f"linearised propagation failed: {sol.message}")
    return sol.y[:3].T
