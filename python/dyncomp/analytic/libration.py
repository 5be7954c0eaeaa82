"""Gravity-gradient libration of an axisymmetric body (test case 10): what to expect and how
to measure it from a log.

Angles. The libration angles are those of the body X axis (the cylinder's symmetry axis) in
the LVLH frame of SCENARIOS.md 10.2 (z nadir, y = -orbit normal): with u = T_j2000_lvlh
T_j2000_body^T e_x = [u_x, u_y, u_z],

    pitch (in plane)   = atan2(-u_z, u_x) - 90 deg   (0 when X points to the zenith),
    out of plane       = asin(u_y)                   (the angle between X and the orbit plane).

These are exactly the LVLH pitch-yaw-roll angles 1 (minus 90 deg) and 2 of the log (for a PYR
sequence, T = M1(roll) M3(yaw) M2(pitch), the first row of T is [cos y cos p, sin y,
-cos y sin p]); they are computed here from the attitude matrix and the state, independently of
the engine's Euler routine. Rotation about the symmetry axis (PYR roll) is irrelevant to an
axisymmetric body's libration.

Expectations, with n the mean motion and k = (I_t - I_a) / I_t:

* linear pitch: T_orb / sqrt(3 k) (Hughes, *Spacecraft Attitude Dynamics*, 1986, ch. 9,
  gravitational stabilisation: linearised pitch and roll-yaw equations in LVLH);
* linear out of plane, uncoupled (the paper's and CRITERIA.md's figure): T_orb / (2 sqrt(k));
* linear out of plane with the roll-yaw coupling kept (Hughes' linearised roll-yaw equations
  with I_x = I_y = I_t, I_z = I_a about the local vertical: the yaw equation integrates to
  psi' + n phi = const, and the roll equation becomes phi'' + n^2 (4 k + I_a / I_t) phi =
  const, i.e. omega^2 = n^2 (1 + 3 k)): T_orb / sqrt(1 + 3 k);
* exact pitch for a circular orbit: theta'' = -(3/2) n^2 k sin(2 theta), a pendulum in
  2 theta; amplitude from the energy, period 4 K(sin^2 theta_max) / sqrt(3 k n^2) with K the
  complete elliptic integral of the first kind (the simple pendulum's exact period,
  T = 4 K(m) / w0 with m = sin^2(phi_max / 2));
* exact, for any orbit: :func:`integrate_libration`, an independent integration (scipy DOP853,
  rtol 1e-12) of the two-body orbit and Euler's rigid-body equations with the torque
  3 mu / r^5 (r_b x I r_b), measured with the same estimator as the log.

Measurement: :func:`fit_oscillation`, a least-squares sinusoid whose frequency is found by
variable projection (for each trial frequency the offset, cosine and sine coefficients, and
those of optional known-frequency terms, are a linear least-squares problem; the residual is
then minimised over the frequency), started from the mean spacing of the zero crossings
(linearly interpolated between samples). In an eccentric orbit the LVLH frame's rate varies
at the orbit rate, which drives the pitch at the orbit frequency (a forced term of amplitude
about 2 e / (3 k - 1) rad); the fit then carries a known term at the anomalistic frequency n
(and 2 n) so that the free libration is measured apart from the forced motion.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from dyncomp import DyncompInputError


# ----------------------------------------------------------------------------- measurement
@dataclass(frozen=True)
class OscillationFit:
    """A fitted y(t) = c + A cos(w t + phase) [+ known-frequency terms]; SI units."""

    period_s: float
    amplitude: float
    offset: float
    phase_rad: float
    rms_residual: float
    n_zero_crossings: int
    zero_crossing_period_s: float
    peak_amplitude: float  # half the peak-to-peak range of the samples

    def to_dict(self) -> dict:
        return asdict(self)


def zero_crossings(t: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Times where y changes sign, linearly interpolated between the bracketing samples."""
    t = np.asarray(t, float)
    y = np.asarray(y, float)
    s = np.signbit(y)
    idx = np.flatnonzero(s[1:] != s[:-1])
    y0, y1 = y[idx], y[idx + 1]
    frac = np.where(y1 != y0, y0 / (y0 - y1), 0.0)
    return t[idx] + frac * (t[idx + 1] - t[idx])


def _design(t: np.ndarray, w: float, known_w: tuple[float, ...]) -> np.ndarray:
    cols = [np.ones_like(t), np.cos(w * t), np.sin(w * t)]
    for wk in known_w:
        cols += [np.cos(wk * t), np.sin(wk * t)]
    return np.column_stack(cols)


def fit_oscillation(
    t: np.ndarray,
    y: np.ndarray,
    period_guess_s: float | None = None,
    known_periods_s: tuple[float, ...] = (),
) -> OscillationFit:
    """Period and amplitude of the dominant oscillation of y(t) (least squares, see module)."""
    from scipy.optimize import minimize_scalar

    t = np.asarray(t, float)
    y = np.asarray(y, float)
    if t.size < 8 or not np.all(np.isfinite(y)):
        raise DyncompInputError(
            f"libration fit needs at least 8 finite samples (got {t.size}, "
            f"{int(np.sum(~np.isfinite(y)))} non-finite)"
        )
    yc = y - np.mean(y)
    zc = zero_crossings(t, yc)
    zc_period = float(2.0 * np.mean(np.diff(zc))) if zc.size >= 3 else math.nan
    guess = period_guess_s if period_guess_s is not None else zc_period
    if not math.isfinite(guess) or guess <= 0.0:
        raise DyncompInputError(
            "libration fit: the signal has fewer than 3 zero crossings and no period guess; "
            "the log is too short or the angle does not oscillate"
        )
    known_w = tuple(2.0 * math.pi / p for p in known_periods_s)
    tm = t - t[0]

    def resid(w: float) -> float:
        a = _design(tm, w, known_w)
        coef, *_ = np.linalg.lstsq(a, y, rcond=None)
        return float(np.sum((y - a @ coef) ** 2))

    w0 = 2.0 * math.pi / guess
    # a coarse scan over +-15 % finds the basin, then a bounded Brent search polishes it
    grid = w0 * np.linspace(0.85, 1.15, 121)
    best = grid[int(np.argmin([resid(w) for w in grid]))]
    dw = grid[1] - grid[0]
    res = minimize_scalar(
        resid, bounds=(best - dw, best + dw), method="bounded", options={"xatol": 1e-14}
    )
    w = float(res.x)
    a = _design(tm, w, known_w)
    coef, *_ = np.linalg.lstsq(a, y, rcond=None)
    rms = float(np.sqrt(np.mean((y - a @ coef) ** 2)))
    return OscillationFit(
        period_s=2.0 * math.pi / w,
        amplitude=float(np.hypot(coef[1], coef[2])),
        offset=float(coef[0]),
        phase_rad=float(np.arctan2(-coef[2], coef[1])),
        rms_residual=rms,
        n_zero_crossings=int(zc.size),
        zero_crossing_period_s=zc_period,
        peak_amplitude=float(0.5 * (np.max(y) - np.min(y))),
    )


# ----------------------------------------------------------------------------- angles
def lvlh_rows(r_j2000: np.ndarray, v_j2000: np.ndarray) -> np.ndarray:
    """T_j2000_to_lvlh (n, 3, 3), rows x = y cross z, y = -h/|h|, z = -r/|r| (SCENARIOS 10.2)."""
    r = np.atleast_2d(r_j2000)
    v = np.atleast_2d(v_j2000)
    z = -r / np.linalg.norm(r, axis=1)[:, None]
    h = np.cross(r, v)
    y = -h / np.linalg.norm(h, axis=1)[:, None]
    x = np.cross(y, z)
    return np.stack([x, y, z], axis=1)


def libration_angles(
    r_j2000: np.ndarray, v_j2000: np.ndarray, t_j2000_body: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """(pitch, out-of-plane) [rad] of the body X axis in LVLH (module docstring)."""
    t_lvlh = lvlh_rows(r_j2000, v_j2000)
    x_body_j2000 = np.asarray(t_j2000_body)[:, 0, :]  # first row of T = body X in J2000
    u = np.einsum("nij,nj->ni", t_lvlh, x_body_j2000)
    pitch = np.arctan2(-u[:, 2], u[:, 0]) - 0.5 * math.pi
    pitch = (pitch + math.pi) % (2.0 * math.pi) - math.pi
    oop = np.arcsin(np.clip(u[:, 1], -1.0, 1.0))
    return pitch, oop


def log_libration_angles(log) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(t, pitch, out-of-plane) of a FederateLog; raises naming the missing columns."""
    need = (
        [f"r_j2000_{a}_m" for a in "xyz"]
        + [f"v_j2000_{a}_mps" for a in "xyz"]
        + [f"T_j2000_body_{i}{j}" for i in range(3) for j in range(3)]
    )
    missing = [c for c in need if c not in log.columns]
    if missing:
        raise DyncompInputError(
            f"libration check: the log of {log.meta.get('scenario', '?')} lacks the columns "
            f"{', '.join(missing)}"
        )
    p, o = libration_angles(
        log.vec("r_j2000", "m"), log.vec("v_j2000", "mps"), log.mat("T_j2000_body")
    )
    return np.asarray(log.t, float), p, o


# ----------------------------------------------------------------------------- theory
def inertia_ratio_k(inertia_body: np.ndarray) -> tuple[float, float, float]:
    """(k, I_a, I_t) of an axisymmetric inertia with its symmetry axis along body X."""
    inertia = np.asarray(inertia_body, float)
    if np.max(np.abs(inertia - np.diag(np.diag(inertia)))) > 0.0 or not math.isclose(
        inertia[1, 1], inertia[2, 2], rel_tol=1e-12
    ):
        raise DyncompInputError(
            "the libration theory needs a diagonal inertia with I_yy = I_zz (axisymmetric "
            f"about body X); got {inertia.tolist()}"
        )
    i_a, i_t = float(inertia[0, 0]), float(inertia[1, 1])
    return (i_t - i_a) / i_t, i_a, i_t


def linear_periods(t_orb_s: float, k: float) -> dict[str, float]:
    """Linear-theory libration periods [s] (module docstring)."""
    return {
        "pitch_s": t_orb_s / math.sqrt(3.0 * k),
        "out_of_plane_uncoupled_s": t_orb_s / (2.0 * math.sqrt(k)),
        "out_of_plane_coupled_s": t_orb_s / math.sqrt(1.0 + 3.0 * k),
    }


def pendulum_pitch(n_radps: float, k: float, theta0_rad: float, thetadot0_radps: float):
    """(period [s], amplitude [rad]) of theta'' = -(3/2) n^2 k sin(2 theta) from (theta0,
    theta0'): with phi = 2 theta a simple pendulum of w0^2 = 3 k n^2; energy gives
    cos(phi_max) = cos(phi0) - phi0'^2 / (2 w0^2); T = 4 K(m) / w0, m = sin^2(phi_max / 2)."""
    from scipy.special import ellipk

    w0 = math.sqrt(3.0 * k) * n_radps
    phi0, phidot0 = 2.0 * theta0_rad, 2.0 * thetadot0_radps
    c = math.cos(phi0) - phidot0**2 / (2.0 * w0**2)
    if c <= -1.0:
        raise DyncompInputError("pendulum pitch: the body tumbles (energy above the separatrix)")
    phi_max = math.acos(c)
    m = math.sin(0.5 * phi_max) ** 2
    return 4.0 * float(ellipk(m)) / w0, 0.5 * phi_max


# ----------------------------------------------------------------------------- integration
def initial_rotation(cfg: dict) -> tuple[np.ndarray, np.ndarray]:
    """(T_j2000_body, inertial angular velocity in body axes [rad/s]) at t = 0 from the resolved
    engine config (SCENARIOS.md 10.2-10.4; LVLH references only)."""
    from dyncomp.rotations import euler_to_mat

    st = cfg["initial_state"]
    if st["attitude_reference"] != "lvlh" or st["rate_reference"] != "lvlh":
        raise DyncompInputError(
            "the libration expectation needs the attitude and rate given w.r.t. LVLH "
            f"(got {st['attitude_reference']!r} / {st['rate_reference']!r})"
        )
    r0 = np.asarray(st["r_j2000_m"], float)
    v0 = np.asarray(st["v_j2000_mps"], float)
    t_lvlh = lvlh_rows(r0, v0)[0]
    t_lvlh_body = euler_to_mat(
        np.asarray(st["attitude_angles_rad"], float), st["attitude_sequence"]
    )[0]
    h = np.cross(r0, v0)
    w_lvlh = np.array([0.0, -np.linalg.norm(h) / (r0 @ r0), 0.0])
    w_body = t_lvlh_body @ w_lvlh + np.asarray(st["rate_body_radps"], float)
    return t_lvlh_body @ t_lvlh, w_body


def initial_pitch_rate(cfg: dict) -> tuple[float, float]:
    """(theta0, theta0') of the pitch angle relative to LVLH at t = 0, from the config."""
    from dyncomp.rotations import euler_to_mat

    st = cfg["initial_state"]
    t_lvlh_body = euler_to_mat(
        np.asarray(st["attitude_angles_rad"], float), st["attitude_sequence"]
    )[0]
    u = t_lvlh_body[0]  # body X in LVLH
    w_rel_lvlh = t_lvlh_body.T @ np.asarray(st["rate_body_radps"], float)
    udot = np.cross(w_rel_lvlh, u)  # relative to LVLH, LVLH axes
    theta0 = math.atan2(-u[2], u[0]) - 0.5 * math.pi
    thetadot0 = (u[0] * (-udot[2]) - (-u[2]) * udot[0]) / (u[0] ** 2 + u[2] ** 2)
    return theta0, float(thetadot0)


def linear_out_of_plane(cfg: dict, k: float, n_radps: float) -> dict[str, float]:
    """Linear roll-yaw (coupled) out-of-plane motion of the axisymmetric body from t = 0.

    Hughes' linearised roll-yaw equations with I_x = I_y = I_t, I_z = I_a (module docstring):
    the spin s = w . u about the symmetry axis is conserved, and the out-of-plane angle obeys
    phi'' + w^2 phi = w^2 phi_c with w^2 = n^2 (1 + 3 k) and the mean
    phi_c = -n I_a s / (I_t w^2) = -(1 - k) s / (n (1 + 3 k)); the amplitude about that mean
    is sqrt((phi0 - phi_c)^2 + (phi0' / w)^2)."""
    from dyncomp.rotations import euler_to_mat

    st = cfg["initial_state"]
    t_lvlh_body = euler_to_mat(
        np.asarray(st["attitude_angles_rad"], float), st["attitude_sequence"]
    )[0]
    u = t_lvlh_body[0]
    _t0, w_body = initial_rotation(cfg)
    spin = float(w_body[0])  # w . u in body axes (u = body X)
    w_rel_lvlh = t_lvlh_body.T @ np.asarray(st["rate_body_radps"], float)
    udot = np.cross(w_rel_lvlh, u)
    phi0 = math.asin(float(np.clip(u[1], -1.0, 1.0)))
    phidot0 = float(udot[1]) / math.cos(phi0)
    w = n_radps * math.sqrt(1.0 + 3.0 * k)
    phi_c = -(1.0 - k) * spin / (n_radps * (1.0 + 3.0 * k))
    return {
        "phi0_rad": phi0,
        "phidot0_radps": phidot0,
        "spin_radps": spin,
        "mean_rad": phi_c,
        "amplitude_rad": math.hypot(phi0 - phi_c, phidot0 / w),
    }


def integrate_libration(
    cfg: dict, times_s: np.ndarray, rtol: float = 1e-12
) -> dict[str, np.ndarray]:
    """Independent integration (scipy DOP853) of the two-body orbit and the rigid body under
    the point-mass gravity-gradient torque tau = 3 mu / r^5 (r_b x I r_b) (SCENARIOS.md sec. 9,
    the spherical-field form); the attitude is carried as the 9 elements of T_j2000_body with T' = -[w]x T.
    Returns r (n,3), v (n,3), T (n,3,3), w (n,3) at times_s."""
    from scipy.integrate import solve_ivp

    mu = float(cfg["gravity"]["mu_earth_m3ps2"])
    inertia = np.asarray(cfg["mass"]["inertia_body_kgm2"], float)
    if np.max(np.abs(np.asarray(cfg["mass"]["t_struct_to_body"]) - np.eye(3))) > 0.0:
        raise DyncompInputError("integrate_libration: structure-to-body must be the identity")
    inertia_inv = np.linalg.inv(inertia)
    st = cfg["initial_state"]
    t0_body, w0 = initial_rotation(cfg)
    y0 = np.concatenate([st["r_j2000_m"], st["v_j2000_mps"], t0_body.ravel(), w0])

    def rhs(_t, y):
        r = y[0:3]
        tm = y[6:15].reshape(3, 3)
        w = y[15:18]
        rn = math.sqrt(r @ r)
        acc = -mu * r / rn**3
        rb = tm @ r
        tau = 3.0 * mu / rn**5 * np.cross(rb, inertia @ rb)
        wdot = inertia_inv @ (tau - np.cross(w, inertia @ w))
        wx = np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])
        tdot = -wx @ tm
        return np.concatenate([y[3:6], acc, tdot.ravel(), wdot])

    times = np.asarray(times_s, float)
    sol = solve_ivp(
        rhs, (times[0], times[-1]), y0, method="DOP853", t_eval=times, rtol=rtol, atol=rtol * 1e-3
    )
    if not sol.success:  # pragma: no cover - a smooth problem
        raise RuntimeError(f"libration integration failed: {sol.message}")
    y = sol.y.T
    return {"r": y[:, 0:3], "v": y[:, 3:6], "T": y[:, 6:15].reshape(-1, 3, 3), "w": y[:, 15:18]}


# ----------------------------------------------------------------------------- analysis
@dataclass
class LibrationAnalysis:
    """Measured, linear and exact libration periods and amplitudes of one TC10 run."""

    scenario: str
    t_orb_s: float
    ecc: float
    k: float
    measured_pitch: OscillationFit
    measured_oop: OscillationFit
    exact_pitch: OscillationFit  # the independent integration, same estimator
    exact_oop: OscillationFit
    linear: dict[str, float]
    pendulum_period_s: float
    pendulum_amplitude_rad: float
    linear_pitch_amplitude_rad: float
    linear_oop_amplitude_rad: float  # the initial offset (the paper's amplitude)
    linear_coupled_oop: dict
    forced_pitch_amplitude_rad: float
    times_s: np.ndarray
    pitch_rad: np.ndarray
    oop_rad: np.ndarray
    #: the integration's attitude series, for the row-by-row attitude check
    exact_t_j2000_body: np.ndarray | None = None
    #: angle of the rotation between the log's and the integration's attitude, per row [rad]
    attitude_error_rad: np.ndarray | None = None

    def summary(self) -> dict:
        d = {
            "t_orb_s": self.t_orb_s,
            "ecc": self.ecc,
            "k": self.k,
            "pitch_period_measured_s": self.measured_pitch.period_s,
            "pitch_period_exact_integration_s": self.exact_pitch.period_s,
            "pitch_period_pendulum_s": self.pendulum_period_s,
            "pitch_period_linear_s": self.linear["pitch_s"],
            "pitch_amplitude_measured_deg": math.degrees(self.measured_pitch.amplitude),
            "pitch_amplitude_exact_integration_deg": math.degrees(self.exact_pitch.amplitude),
            "pitch_amplitude_pendulum_deg": math.degrees(self.pendulum_amplitude_rad),
            "pitch_amplitude_linear_deg": math.degrees(self.linear_pitch_amplitude_rad),
            "pitch_forced_amplitude_estimate_deg": math.degrees(self.forced_pitch_amplitude_rad),
            "oop_period_measured_s": self.measured_oop.period_s,
            "oop_period_exact_integration_s": self.exact_oop.period_s,
            "oop_period_linear_coupled_s": self.linear["out_of_plane_coupled_s"],
            "oop_period_linear_uncoupled_s": self.linear["out_of_plane_uncoupled_s"],
            "oop_amplitude_measured_deg": math.degrees(self.measured_oop.amplitude),
            "oop_amplitude_exact_integration_deg": math.degrees(self.exact_oop.amplitude),
            "oop_amplitude_linear_deg": math.degrees(self.linear_oop_amplitude_rad),
            "oop_amplitude_linear_coupled_deg": math.degrees(
                self.linear_coupled_oop["amplitude_rad"]
            ),
            "oop_offset_linear_coupled_deg": math.degrees(self.linear_coupled_oop["mean_rad"]),
            "oop_offset_measured_deg": math.degrees(self.measured_oop.offset),
        }
        if self.attitude_error_rad is not None:
            d["attitude_vs_integration_max_deg"] = math.degrees(
                float(np.max(self.attitude_error_rad))
            )
        return d


def orbit_period(cfg: dict) -> tuple[float, float, float]:
    """(T_orb [s], mean motion [rad/s], eccentricity) of the initial two-body orbit."""
    mu = float(cfg["gravity"]["mu_earth_m3ps2"])
    r0 = np.asarray(cfg["initial_state"]["r_j2000_m"], float)
    v0 = np.asarray(cfg["initial_state"]["v_j2000_mps"], float)
    a = 1.0 / (2.0 / np.linalg.norm(r0) - (v0 @ v0) / mu)
    h = np.cross(r0, v0)
    ecc = np.linalg.norm(np.cross(v0, h) / mu - r0 / np.linalg.norm(r0))
    n = math.sqrt(mu / a**3)
    return 2.0 * math.pi / n, n, float(ecc)


def analyse_libration(log, cfg: dict) -> LibrationAnalysis:
    """Measure a TC10 log and compute every expectation (module docstring)."""
    from dyncomp.rotations import rotation_angle

    t, pitch, oop = log_libration_angles(log)
    t_orb, n, ecc = orbit_period(cfg)
    k, _i_a, _i_t = inertia_ratio_k(cfg["mass"]["inertia_body_kgm2"])
    lin = linear_periods(t_orb, k)
    theta0, thetadot0 = initial_pitch_rate(cfg)
    p_pend, a_pend = pendulum_pitch(n, k, theta0, thetadot0)
    w_p = math.sqrt(3.0 * k) * n
    a_lin = math.hypot(theta0, thetadot0 / w_p)
    oop_lin = linear_out_of_plane(cfg, k, n)
    # forcing at the orbit rate in an eccentric orbit; the fit removes it
    known = (t_orb, 0.5 * t_orb) if ecc > 1e-4 else ()
    meas_p = fit_oscillation(t, pitch, lin["pitch_s"], known)
    meas_o = fit_oscillation(t, oop, lin["out_of_plane_coupled_s"])
    ref = integrate_libration(cfg, t)
    pe, oe = libration_angles(ref["r"], ref["v"], ref["T"])
    ex_p = fit_oscillation(t, pe, lin["pitch_s"], known)
    ex_o = fit_oscillation(t, oe, lin["out_of_plane_coupled_s"])
    return LibrationAnalysis(
        exact_t_j2000_body=ref["T"],
        attitude_error_rad=rotation_angle(log.mat("T_j2000_body"), ref["T"]),
        scenario=str(log.meta.get("scenario", cfg.get("id", "?"))),
        t_orb_s=t_orb,
        ecc=ecc,
        k=k,
        measured_pitch=meas_p,
        measured_oop=meas_o,
        exact_pitch=ex_p,
        exact_oop=ex_o,
        linear=lin,
        pendulum_period_s=p_pend,
        pendulum_amplitude_rad=a_pend,
        linear_pitch_amplitude_rad=a_lin,
        linear_oop_amplitude_rad=abs(oop_lin["phi0_rad"]),
        linear_coupled_oop=oop_lin,
        forced_pitch_amplitude_rad=2.0 * ecc / (3.0 * k - 1.0),
        times_s=t,
        pitch_rad=pitch,
        oop_rad=oop,
    )
