//! The equations of motion of the reference federate: the 13-element state derivative and the
//! auxiliary quantities (accelerations, torques, forces) that the log reports.
//!
//! State layout (`State = [f64; 13]`): r_j2000 [m] (0..3), v_j2000 [m/s] (3..6), left-
//! transformation quaternion J2000->body, scalar first (6..10), body rate wrt inertial in
//! body axes [rad/s] (10..13).

use dyncomp_atmos::{met_atmosphere_with, MetInputs, MetOptions, MetOutput};
use dyncomp_dynamics::{
    euler_rigid_body, gravity_gradient_torque, quat_derivative, quat_normalize, quat_to_transform,
};
use dyncomp_ephem::De405;
use dyncomp_frames::{
    earth_orientation_with_nutation, geodetic_from_ecef, gmst_seconds_jeod, jeod_ut1_tjt,
    polar_motion, wrap_two_pi, EarthOrientation, NutationFit, ParityEarthOrientation,
};
use dyncomp_gravity::{
    accel_point_mass, accel_third_body, accel_third_body_direct, gradient_point_mass,
    SphericalHarmonics,
};
use dyncomp_math::{
    add, mat_mul, mat_t_vec, mat_vec, norm, rot3, scale, sub, transpose, Mat3, Vec3, ZERO3,
};
use dyncomp_time::TimeModel;
use std::cell::Cell;
use std::time::Instant;

/// Number of state components.
pub const N: usize = 13;
/// The integrated state.
pub type State = [f64; N];

/// Parts of the work that the optional profile times separately.
#[derive(Debug, Clone, Copy)]
pub enum Slot {
    /// Earth field (point mass or spherical harmonics), third-body formulas, gradient.
    Gravity = 0,
    /// DE405 Sun and Moon positions.
    Ephemeris = 1,
    /// MET V2.0 (with its geodetic conversion).
    Atmosphere = 2,
    /// Precession, nutation, sidereal time (J2000 -> Earth-fixed).
    EarthOrientation = 3,
}

/// Accumulated wall time and call count per [`Slot`]; does nothing unless `enabled` (the hot
/// path then pays one predictable branch per model call and never reads the clock).
#[derive(Debug, Clone, Default)]
pub struct Profiler {
    pub enabled: bool,
    pub seconds: Cell<[f64; 4]>,
    pub calls: Cell<[u64; 4]>,
}

impl Profiler {
    /// Clock reading when profiling, else nothing.
    #[inline(always)]
    pub fn start(&self) -> Option<Instant> {
        if self.enabled {
            Some(Instant::now())
        } else {
            None
        }
    }

    /// Add the time since `t0` (from [`Profiler::start`]) to `slot`.
    #[inline(always)]
    pub fn stop(&self, t0: Option<Instant>, slot: Slot) {
        if let Some(t0) = t0 {
            self.add(slot, t0.elapsed().as_secs_f64());
        }
    }

    #[cold]
    fn add(&self, slot: Slot, dt_s: f64) {
        let (mut s, mut c) = (self.seconds.get(), self.calls.get());
        s[slot as usize] += dt_s;
        c[slot as usize] += 1;
        self.seconds.set(s);
        self.calls.set(c);
    }
}

/// r, v, q, w of a state.
pub fn split(y: &State) -> (Vec3, Vec3, [f64; 4], Vec3) {
    (
        [y[0], y[1], y[2]],
        [y[3], y[4], y[5]],
        [y[6], y[7], y[8], y[9]],
        [y[10], y[11], y[12]],
    )
}

/// Quantities held constant over one integration step (JEOD's once-per-step jobs and the
/// wrench schedule) or over one integration segment (dop853).
#[derive(Debug, Clone, Copy, Default)]
pub struct Held {
    /// Sum of the scheduled forces active on the step, structural frame [N].
    pub f_wrench_struct: Vec3,
    /// Sum of the scheduled torques active on the step, structural frame [N m].
    pub tau_wrench_struct: Vec3,
    /// Density used by the drag law [kg/m^3] (0 when drag is off).
    pub rho_drag: f64,
    /// Atmosphere wind at the step start (J2000) [m/s]; `None`: evaluated at every stage.
    pub wind_j2000: Option<Vec3>,
    /// MET (density [kg/m^3], temperature [K]) at the step start when the drag density
    /// comes from it (reused by the log row instead of a second MET call).
    pub met_rho_temp: Option<(f64, f64)>,
}

/// Derived quantities of one derivative evaluation.
#[derive(Debug, Clone, Copy, Default)]
pub struct Aux {
    pub a_total_j2000: Vec3,
    pub a_nongrav_j2000: Vec3,
    pub a_grav_earth_j2000: Vec3,
    pub a_grav_3body_j2000: Vec3,
    pub wdot_body: Vec3,
    pub tau_gg_struct: Vec3,
    pub f_aero_struct: Vec3,
    /// All non-gravitational external forces fed to the dynamics (wrenches + aero), structural.
    pub f_ext_struct: Vec3,
    /// All non-gravitational external torques (wrenches; aero torque is zero), structural.
    pub tau_ext_struct: Vec3,
    /// MET (density [kg/m^3], temperature [K]) of this evaluation when drag evaluated it.
    pub met_rho_temp: Option<(f64, f64)>,
}

/// Where the drag law takes its density from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DragDensity {
    /// A fixed value [kg/m^3] (RUN_6A).
    Constant(f64),
    /// MET at the start of each step, held over the RK4 stages (JEOD parity).
    MetHeld,
    /// MET at every derivative evaluation (dop853).
    MetEachEval,
}

/// Solar and geomagnetic inputs of MET.
#[derive(Debug, Clone, Copy)]
pub struct MetSettings {
    pub f107: f64,
    pub f107_avg: f64,
    pub ap: f64,
}

/// Drag settings resolved for the loop.
#[derive(Debug, Clone, Copy)]
pub struct Drag {
    pub density: DragDensity,
    pub cd: f64,
    pub area_m2: f64,
    /// Co-rotation rate of the atmosphere about J2000 Z [rad/s].
    pub wind_omega_radps: f64,
}

/// How the Earth orientation is formed at an evaluation.
#[allow(clippy::large_enum_variant)] // one per run, never moved in the loop
pub enum EarthMode {
    /// JEOD parity: P, N, EqEq cached (refreshed by the loop every `rnp_update_interval_s`),
    /// GAST from JEOD's GMST at every call.
    Parity(ParityEarthOrientation),
    /// Every quantity evaluated at the instant (IAU-76/80), the nutation angles from a
    /// Chebyshev fit of the 106-term series over the run (error ~1e-18 rad, measured by
    /// dyncomp_frames' test), precession, obliquity and GMST exact.
    Exact(NutationFit),
}

/// Time scales and the Earth, Sun and Moon models of a run.
pub struct Env {
    pub time: TimeModel,
    pub earth: EarthMode,
    pub polar: Option<[f64; 2]>,
    /// Spherical-harmonic Earth field (None: point mass).
    pub field: Option<SphericalHarmonics>,
    pub ephem: Option<De405>,
    /// Gravitational parameters of the Sun and Moon when their perturbation is on.
    pub mu_sun: Option<f64>,
    pub mu_moon: Option<f64>,
    /// MET inputs when the atmosphere is modelled.
    pub met: Option<MetSettings>,
    /// Ellipsoid of the geodetic coordinates.
    pub r_eq_m: f64,
    pub flattening_inv: f64,
    /// Optional per-model timings (off: no clock reads).
    pub prof: Profiler,
    /// Last J2000 -> Earth-fixed matrix of a derivative evaluation, by simulation time: RK4's
    /// stages 2 and 3 share a time, and its stage 4 is the next step's stage 1. Cleared by
    /// [`Env::clear_time_caches`] whenever the parity model's slow part is refreshed.
    pub t_ecef_cache: Cell<Option<(f64, Mat3)>>,
    /// Parity mode: N P of the current slow part and its EqEq (cleared with the time caches).
    pub np_cache: Cell<Option<(Mat3, f64)>>,
    /// Last Sun and Moon positions, by simulation time (a pure function of time).
    pub sun_moon_cache: Cell<Option<(f64, SunMoonPos)>>,
}

/// Geocentric Sun and Moon positions [m], J2000.
#[derive(Debug, Clone, Copy, Default)]
pub struct SunMoonPos {
    pub r_sun: Vec3,
    pub r_moon: Vec3,
}

impl Env {
    /// Earth orientation at simulation time `t_s` (parity cache or exact).
    pub fn orientation(&self, t_s: f64) -> EarthOrientation {
        let t0 = self.prof.start();
        let eo = self.orientation_untimed(t_s);
        self.prof.stop(t0, Slot::EarthOrientation);
        eo
    }

    fn orientation_untimed(&self, t_s: f64) -> EarthOrientation {
        match &self.earth {
            EarthMode::Parity(p) => p.at_sim_time(&self.time, t_s),
            EarthMode::Exact(fit) => {
                let jd_tt = self.time.jd_tt(t_s);
                let (dpsi, deps) = fit.at(jd_tt);
                earth_orientation_with_nutation(
                    jd_tt,
                    self.time.jd_ut1(t_s),
                    self.polar,
                    dpsi,
                    deps,
                )
            }
        }
    }

    /// Earth orientation used inside a derivative evaluation. Parity mode: JEOD's per-evaluation
    /// axial-rotation update, GAST = GMST + EqEq added as angles with GMST from the sidereal
    /// seconds reduced modulo one day (measured: reproduces JEOD's RUN_3B trajectory to 1.5e-6 m,
    /// where the seconds-domain GAST of the logged 60-s update gives 1.8e-5 m).
    pub fn orientation_deriv(&self, t_s: f64) -> EarthOrientation {
        let t0 = self.prof.start();
        let mut eo = self.orientation_untimed(t_s);
        if matches!(self.earth, EarthMode::Parity(_)) {
            let (gmst, gast) = self.parity_gmst_gast(t_s, eo.eqeq);
            eo.gmst = gmst;
            eo.gast = gast;
            eo.r = rot3(gast);
            let rnp = mat_mul(&eo.r, &mat_mul(&eo.n, &eo.p));
            eo.t_j2000_to_ecef = if self.polar.is_some() {
                mat_mul(&eo.w, &rnp)
            } else {
                rnp
            };
        }
        self.prof.stop(t0, Slot::EarthOrientation);
        eo
    }

    /// GMST and GAST [rad] of the parity per-evaluation update (see [`Env::orientation_deriv`]).
    fn parity_gmst_gast(&self, t_s: f64, eqeq: f64) -> (f64, f64) {
        let secs = gmst_seconds_jeod(jeod_ut1_tjt(&self.time, t_s));
        let gmst = (secs % 86400.0) / 240.0 * (std::f64::consts::PI / 180.0);
        (gmst, wrap_two_pi(gmst + eqeq))
    }

    /// `orientation_deriv(t_s).t_j2000_to_ecef`, reused when asked again for the same time; in
    /// parity mode formed from the cached N P product of the current slow part (same arithmetic).
    pub fn t_ecef_deriv(&self, t_s: f64) -> Mat3 {
        if let Some((t, m)) = self.t_ecef_cache.get() {
            if t == t_s {
                return m;
            }
        }
        let m = match &self.earth {
            EarthMode::Parity(par) => {
                let t0 = self.prof.start();
                let (np, eqeq) = match self.np_cache.get() {
                    Some(c) => c,
                    None => {
                        let (p, n, eqeq) = par.slow_matrices();
                        let c = (mat_mul(&n, &p), eqeq);
                        self.np_cache.set(Some(c));
                        c
                    }
                };
                let (_, gast) = self.parity_gmst_gast(t_s, eqeq);
                let rnp = mat_mul(&rot3(gast), &np);
                let m = match self.polar {
                    Some([xp, yp]) => mat_mul(&polar_motion(xp, yp), &rnp),
                    None => rnp,
                };
                self.prof.stop(t0, Slot::EarthOrientation);
                m
            }
            EarthMode::Exact(_) => self.orientation_deriv(t_s).t_j2000_to_ecef,
        };
        self.t_ecef_cache.set(Some((t_s, m)));
        m
    }

    /// Forget the time-keyed values (the Earth orientation model changed).
    pub fn clear_time_caches(&self) {
        self.t_ecef_cache.set(None);
        self.np_cache.set(None);
    }

    /// [`Env::sun_moon`], reused when asked again for the same time.
    pub fn sun_moon_deriv(&self, t_s: f64) -> Result<Option<SunMoonPos>, String> {
        if let Some((t, sm)) = self.sun_moon_cache.get() {
            if t == t_s {
                return Ok(Some(sm));
            }
        }
        let sm = self.sun_moon(t_s)?;
        if let Some(sm) = sm {
            self.sun_moon_cache.set(Some((t_s, sm)));
        }
        Ok(sm)
    }

    /// MET V2.0 at the vehicle: geodetic coordinates in the Earth-fixed frame of the current
    /// orientation, UTC truncated Julian date (SCENARIOS.md sec. 6).
    pub fn met_at(&self, t_s: f64, r_j2000: Vec3) -> Result<MetOutput, String> {
        self.met_with(t_s, r_j2000, false)
    }

    /// MET for a density that is only logged (drag off): above the model's 2500 km top the
    /// equations are evaluated anyway (an extrapolation, recorded in the log metadata) rather
    /// than stopping a run whose dynamics do not depend on it.
    pub fn met_logged_only(&self, t_s: f64, r_j2000: Vec3) -> Result<MetOutput, String> {
        self.met_with(t_s, r_j2000, true)
    }

    fn met_with(&self, t_s: f64, r_j2000: Vec3, extrapolate: bool) -> Result<MetOutput, String> {
        if self.met.is_none() {
            return Err("atmosphere model is \"none\" but MET was requested".into());
        }
        let t_ecef = self.orientation(t_s).t_j2000_to_ecef;
        self.met_in_frame(t_s, &t_ecef, r_j2000, extrapolate)
    }

    /// MET at the vehicle with the J2000 -> Earth-fixed matrix already formed for `t_s`.
    pub fn met_in_frame(
        &self,
        t_s: f64,
        t_j2000_to_ecef: &Mat3,
        r_j2000: Vec3,
        extrapolate: bool,
    ) -> Result<MetOutput, String> {
        let Some(m) = &self.met else {
            return Err("atmosphere model is \"none\" but MET was requested".into());
        };
        let t0 = self.prof.start();
        let r_ecef = mat_vec(t_j2000_to_ecef, r_j2000);
        let (lat, lon, alt) = geodetic_from_ecef(r_ecef, self.r_eq_m, self.flattening_inv);
        let inp = MetInputs {
            alt_geodetic_m: alt,
            lat_geodetic_rad: lat,
            lon_rad: lon,
            tjt_utc: self.time.tjt_utc(t_s),
            f107: m.f107,
            f107_avg: m.f107_avg,
            ap: m.ap,
        };
        let opt = MetOptions {
            extrapolate_above_top: extrapolate,
            ..MetOptions::default()
        };
        let out = met_atmosphere_with(&inp, opt).map_err(|e| format!("MET at t = {t_s} s: {e}"));
        self.prof.stop(t0, Slot::Atmosphere);
        out
    }

    /// Geocentric Sun and Moon from DE405 at TT (JEOD's ephemeris time argument).
    pub fn sun_moon(&self, t_s: f64) -> Result<Option<SunMoonPos>, String> {
        let Some(e) = &self.ephem else {
            return Ok(None);
        };
        let t0 = self.prof.start();
        let jd = self.time.jd_tt(t_s);
        let sm = e.sun_moon_positions_geocentric_j2000((jd.day, jd.frac));
        self.prof.stop(t0, Slot::Ephemeris);
        let (r_sun, r_moon) = sm.map_err(|e| e.to_string())?;
        Ok(Some(SunMoonPos { r_sun, r_moon }))
    }
}

/// Resolved, immutable physics of a run plus the evaluation counter.
pub struct Model {
    pub env: Env,
    /// Third body by JEOD's direct-minus-indirect form (parity) instead of Battin's.
    pub third_body_direct: bool,
    /// First failure inside a derivative evaluation (reported by the loop).
    pub failure: Option<String>,
    pub mu_earth: f64,
    pub mass_kg: f64,
    pub inertia: Mat3,
    pub inertia_inv: Mat3,
    pub t_struct_to_body: Mat3,
    pub rotation: bool,
    pub gg_torque: bool,
    pub drag: Option<Drag>,
    pub evaluations: u64,
}

impl Model {
    /// Translational and rotational state derivative (Newton's second law with point-mass Earth
    /// gravity, drag F = -1/2 rho |v_rel|^2 Cd A v_rel_hat, Euler's equation, quaternion kinematics).
    pub fn eval(&mut self, t_s: f64, y: &State, held: &Held) -> (State, Aux) {
        self.evaluations += 1;
        let (r, v, q, w) = split(y);
        // Attitude matrix of the unit quaternion (stage states are slightly off the unit sphere).
        let t_j2000_body = quat_to_transform(quat_normalize(q));
        let t_body_struct = transpose(&self.t_struct_to_body);

        // J2000 -> Earth-fixed of this evaluation, formed once (field and, in the fast mode,
        // the per-evaluation MET density use the same matrix).
        let t_ecef = match (&self.env.field, self.drag.map(|d| d.density)) {
            (Some(_), _) | (None, Some(DragDensity::MetEachEval)) => {
                Some(self.env.t_ecef_deriv(t_s))
            }
            _ => None,
        };
        let prof = &self.env.prof;
        let t0 = prof.start();
        let a_earth = match (&self.env.field, &t_ecef) {
            // Field evaluated in the Earth-fixed frame of the current orientation.
            (Some(f), Some(t_ecef)) => mat_t_vec(t_ecef, f.accel_ecef(mat_vec(t_ecef, r))),
            _ => accel_point_mass(r, self.mu_earth),
        };
        prof.stop(t0, Slot::Gravity);
        let mut a_3body = ZERO3;
        if self.env.mu_sun.is_some() || self.env.mu_moon.is_some() {
            match self.env.sun_moon_deriv(t_s) {
                Ok(Some(sm)) => {
                    let t0 = prof.start();
                    let tb = if self.third_body_direct {
                        accel_third_body_direct
                    } else {
                        accel_third_body
                    };
                    if let Some(mu) = self.env.mu_sun {
                        a_3body = add(a_3body, tb(r, sm.r_sun, mu));
                    }
                    if let Some(mu) = self.env.mu_moon {
                        a_3body = add(a_3body, tb(r, sm.r_moon, mu));
                    }
                    prof.stop(t0, Slot::Gravity);
                }
                Ok(None) => {}
                Err(e) => {
                    self.failure.get_or_insert(e);
                    a_3body = [f64::NAN; 3];
                }
            }
        }

        // Drag in J2000 with the co-rotating wind w = omega (-y, x, 0) (SCENARIOS.md sec. 7).
        let mut f_aero_j2000 = ZERO3;
        let mut met_rho_temp = None;
        if let Some(d) = self.drag {
            let wind = held.wind_j2000.unwrap_or([
                -d.wind_omega_radps * r[1],
                d.wind_omega_radps * r[0],
                0.0,
            ]);
            let v_rel = sub(v, wind);
            let vm = norm(v_rel);
            let rho = if let (DragDensity::MetEachEval, Some(t_ecef)) = (d.density, &t_ecef) {
                match self.env.met_in_frame(t_s, t_ecef, r, false) {
                    Ok(m) => {
                        met_rho_temp = Some((m.density_kgpm3, m.temperature_k));
                        m.density_kgpm3
                    }
                    Err(e) => {
                        self.failure.get_or_insert(e);
                        f64::NAN
                    }
                }
            } else {
                held.rho_drag
            };
            f_aero_j2000 = scale(-0.5 * rho * vm * d.cd * d.area_m2, v_rel);
        }
        let f_aero_body = mat_vec(&t_j2000_body, f_aero_j2000);
        let f_aero_struct = mat_vec(&t_body_struct, f_aero_body);

        let f_wrench_body = mat_vec(&self.t_struct_to_body, held.f_wrench_struct);
        let f_wrench_j2000 = mat_t_vec(&t_j2000_body, f_wrench_body);
        let a_nongrav = scale(1.0 / self.mass_kg, add(f_aero_j2000, f_wrench_j2000));
        let a_total = add(add(a_earth, a_3body), a_nongrav);

        let tau_wrench_body = mat_vec(&self.t_struct_to_body, held.tau_wrench_struct);
        let mut tau_gg_body = ZERO3;
        if self.gg_torque {
            let t0 = self.env.prof.start();
            let g_j2000 = gradient_point_mass(r, self.mu_earth);
            self.env.prof.stop(t0, Slot::Gravity);
            let g_body = mat_mul(&mat_mul(&t_j2000_body, &g_j2000), &transpose(&t_j2000_body));
            tau_gg_body = gravity_gradient_torque(&g_body, &self.inertia);
        }
        let (qdot, wdot) = if self.rotation {
            let tau = add(tau_wrench_body, tau_gg_body);
            (
                quat_derivative(q, w),
                euler_rigid_body(&self.inertia, &self.inertia_inv, w, tau),
            )
        } else {
            ([0.0; 4], ZERO3)
        };
        let dy = [
            v[0], v[1], v[2], a_total[0], a_total[1], a_total[2], qdot[0], qdot[1], qdot[2],
            qdot[3], wdot[0], wdot[1], wdot[2],
        ];
        let aux = Aux {
            a_total_j2000: a_total,
            a_nongrav_j2000: a_nongrav,
            a_grav_earth_j2000: a_earth,
            a_grav_3body_j2000: a_3body,
            wdot_body: wdot,
            tau_gg_struct: mat_vec(&t_body_struct, tau_gg_body),
            f_aero_struct,
            f_ext_struct: add(f_aero_struct, held.f_wrench_struct),
            tau_ext_struct: held.tau_wrench_struct,
            met_rho_temp,
        };
        (dy, aux)
    }
}
