"""Keplerian two-body propagation: the analytic reference of test case 2.

The state is propagated with the Lagrange f and g functions written in the eccentric-anomaly
difference dE (Battin, *An Introduction to the Mathematics and Methods of Astrodynamics*,
1999, sec. 4.3-4.4): Kepler's equation in the form

    n dt = dE + (sigma0 / sqrt(a)) (1 - cos dE) - (1 - r0 / a) sin dE,   sigma0 = r0.v0 / sqrt(mu)

is solved by Newton's method to machine precision (its derivative is r / a > 0, so the
iteration converges monotonically from a good start). Only elliptic orbits are supported.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dyncomp import DyncompInputError


@dataclass(frozen=True)
class KeplerOrbit:
    """An elliptic two-body orbit given by its state at t = 0 (J2000, SI)."""

    mu_m3ps2: float
    r0_m: np.ndarray
    v0_mps: np.ndarray

    def __post_init__(self) -> None:
        r0 = np.asarray(self.r0_m, dtype=float)
        v0 = np.asarray(self.v0_mps, dtype=float)
        object.__setattr__(self, "r0_m", r0)
        object.__setattr__(self, "v0_mps", v0)
        if self.semi_major_axis_m <= 0.0:
            raise DyncompInputError(
                f"analytic Kepler federate: the orbit is not elliptic (energy >= 0, "
                f"a = {self.semi_major_axis_m} m); only elliptic orbits are supported"
            )

    @property
    def semi_major_axis_m(self) -> float:
        """Vis-viva: a = 1 / (2/r - v^2/mu)."""
        r = float(np.linalg.norm(self.r0_m))
        v2 = float(self.v0_mps @ self.v0_mps)
        return 1.0 / (2.0 / r - v2 / self.mu_m3ps2)

    @property
    def mean_motion_radps(self) -> float:
        a = self.semi_major_axis_m
        return float(np.sqrt(self.mu_m3ps2 / a**3))

    def solve_delta_e(self, dt_s: float) -> float:
        """Eccentric-anomaly change dE over dt_s, from Kepler's equation (Battin eq. 4.43)."""
        a = self.semi_major_axis_m
        r0 = float(np.linalg.norm(self.r0_m))
        sigma0 = float(self.r0_m @ self.v0_mps) / np.sqrt(self.mu_m3ps2)
        c1 = sigma0 / np.sqrt(a)  # e sin E0
        c2 = 1.0 - r0 / a  # e cos E0
        m = self.mean_motion_radps * dt_s
        e = float(np.hypot(c1, c2))
        de = m + e * np.sin(m) if e < 0.8 else m + np.sign(np.sin(m)) * e
        for _ in range(60):
            f = de + c1 * (1.0 - np.cos(de)) - c2 * np.sin(de) - m
            fp = 1.0 + c1 * np.sin(de) - c2 * np.cos(de)
            step = f / fp
            de -= step
            if abs(step) <= 4.0 * np.finfo(float).eps * max(1.0, abs(de)):
                break
        else:  # pragma: no cover - Newton on Kepler's equation does not stall for e < 1
            raise RuntimeError(f"Kepler's equation did not converge for dt = {dt_s} s")
        return float(de)

    def state_at(self, dt_s: float) -> tuple[np.ndarray, np.ndarray]:
        """Position [m] and velocity [m/s] at dt_s after t = 0 (f and g functions)."""
        mu = self.mu_m3ps2
        a = self.semi_major_axis_m
        r0v = self.r0_m
        v0v = self.v0_mps
        r0 = float(np.linalg.norm(r0v))
        sigma0 = float(r0v @ v0v) / np.sqrt(mu)
        de = self.solve_delta_e(dt_s)
        s, c = np.sin(de), np.cos(de)
        r = a + (r0 - a) * c + sigma0 * np.sqrt(a) * s
        f = 1.0 - a / r0 * (1.0 - c)
        g = dt_s - np.sqrt(a**3 / mu) * (de - s)
        fdot = -np.sqrt(mu * a) / (r * r0) * s
        gdot = 1.0 - a / r * (1.0 - c)
        return f * r0v + g * v0v, fdot * r0v + gdot * v0v


def osculating_elements(r: np.ndarray, v: np.ndarray, mu: float) -> dict[str, np.ndarray]:
    """Classical elements of (n, 3) states: a, e, i, RAAN, argument of periapsis, true anomaly.

    Vallado, *Fundamentals of Astrodynamics and Applications*, 4th ed., algorithm 9 (RV2COE).
    """
    r = np.atleast_2d(r)
    v = np.atleast_2d(v)
    rn = np.linalg.norm(r, axis=1)
    v2 = np.einsum("ij,ij->i", v, v)
    h = np.cross(r, v)
    hn = np.linalg.norm(h, axis=1)
    node = np.cross(np.array([0.0, 0.0, 1.0]), h)
    nn = np.linalg.norm(node, axis=1)
    ecc_vec = ((v2 - mu / rn)[:, None] * r - np.einsum("ij,ij->i", r, v)[:, None] * v) / mu
    e = np.linalg.norm(ecc_vec, axis=1)
    a = 1.0 / (2.0 / rn - v2 / mu)
    inc = np.arccos(np.clip(h[:, 2] / hn, -1.0, 1.0))
    raan = np.arctan2(node[:, 1], node[:, 0]) % (2 * np.pi)
    argp = np.arccos(np.clip(np.einsum("ij,ij->i", node, ecc_vec) / (nn * e), -1.0, 1.0))
    argp = np.where(ecc_vec[:, 2] < 0.0, 2 * np.pi - argp, argp)
    ta = np.arccos(np.clip(np.einsum("ij,ij->i", ecc_vec, r) / (e * rn), -1.0, 1.0))
    ta = np.where(np.einsum("ij,ij->i", r, v) < 0.0, 2 * np.pi - ta, ta)
    return {"sma_m": a, "ecc": e, "inc_rad": inc, "raan_rad": raan, "argp_rad": argp, "ta_rad": ta}


def propagate(
    mu: float, r0: np.ndarray, v0: np.ndarray, times_s: np.ndarray
) -> dict[str, np.ndarray]:
    """Log columns (interchange names) of the two-body orbit at times_s."""
    orbit = KeplerOrbit(mu, np.asarray(r0, float), np.asarray(v0, float))
    t = np.asarray(times_s, dtype=float)
    rs = np.empty((t.size, 3))
    vs = np.empty((t.size, 3))
    for k, tk in enumerate(t):
        rs[k], vs[k] = orbit.state_at(float(tk))
    rn = np.linalg.norm(rs, axis=1)
    acc = -mu * rs / rn[:, None] ** 3
    cols: dict[str, np.ndarray] = {"t_s": t}
    for i, ax in enumerate("xyz"):
        cols[f"r_j2000_{ax}_m"] = rs[:, i]
        cols[f"v_j2000_{ax}_mps"] = vs[:, i]
        cols[f"a_j2000_{ax}_mps2"] = acc[:, i]
        cols[f"a_grav_earth_j2000_{ax}_mps2"] = acc[:, i]
        cols[f"a_nongrav_j2000_{ax}_mps2"] = np.zeros(t.size)
    cols.update(osculating_elements(rs, vs, mu))
    # The semi-major axis of a two-body orbit is a constant of the motion: log the exact value.
    cols["sma_m"] = np.full(t.size, orbit.semi_major_axis_m)
    return cols
