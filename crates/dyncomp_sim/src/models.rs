//! Acceleration, force and torque models behind traits. Each model evaluates from the
//! evaluation input ([`EvalInput`]) and the run's [`Environment`], returns a `Result`, and
//! describes itself: the log metadata's `models` entries are assembled from these descriptions.
//!
//! - [`AccelerationModel`]: gravitational accelerations (Earth field, third bodies), J2000.
//! - [`ForceModel`]: non-gravitational forces and their torques (drag, scheduled wrenches),
//!   added into the evaluation's [`ForceSum`] in place.
//! - [`TorqueModel`]: torques without a force (gravity gradient).

use dyncomp_dynamics::gravity_gradient_torque;
use dyncomp_gravity::{
    accel_point_mass, accel_third_body, accel_third_body_direct, gradient_point_mass,
    SphericalHarmonics,
};
use dyncomp_math::{add, mat_mul, mat_t_vec, mat_vec, norm, scale, sub, transpose, Mat3, Vec3};

use crate::config::ThirdBodyFormula;
use crate::environment::{Environment, Slot};
use crate::ModelError;

/// One entry of the log metadata's `models` table: (key, description).
pub type Description = (String, String);

/// Quantities held constant over one integration step (JEOD's once-per-step jobs and the
/// wrench schedule) or over one integration segment (adaptive integrator).
#[derive(Debug, Clone, Copy, Default)]
pub struct Held {
    /// Sum of the scheduled forces active on the step, structural frame [N].
    pub f_wrench_struct: Vec3,
    /// Sum of the scheduled torques active on the step, structural frame [N m].
    pub tau_wrench_struct: Vec3,
    /// The same force and torque in body axes (`t_struct_to_body` applied once per step).
    pub f_wrench_body: Vec3,
    pub tau_wrench_body: Vec3,
    /// Density used by the drag law [kg/m^3] (0 when drag is off or evaluated per call).
    pub rho_drag: f64,
    /// Atmosphere wind at the step start (J2000) [m/s]; `None`: evaluated at every stage.
    pub wind_j2000: Option<Vec3>,
    /// MET (density [kg/m^3], temperature [K]) at the step start when the drag density
    /// comes from it (reused by the log row instead of a second MET call).
    pub met_rho_temp: Option<(f64, f64)>,
}

/// What every model of one derivative evaluation sees.
pub struct EvalInput<'a> {
    pub t_s: f64,
    pub r_j2000: Vec3,
    pub v_j2000: Vec3,
    /// Attitude of the (normalised) state quaternion.
    pub t_j2000_body: &'a Mat3,
    pub t_struct_to_body: &'a Mat3,
    pub t_body_struct: &'a Mat3,
    /// J2000 -> Earth-fixed of this evaluation, formed once when a model needs it.
    pub t_j2000_to_ecef: Option<&'a Mat3>,
    pub held: &'a Held,
}

/// A gravitational acceleration [m/s^2], J2000.
pub trait AccelerationModel: Send {
    /// Log-metadata entries of the model.
    fn describe(&self) -> Vec<Description>;
    /// The model evaluates in the Earth-fixed frame (the evaluation forms T_j2000_to_ecef).
    fn needs_earth_fixed(&self) -> bool {
        false
    }
    fn acceleration(&self, x: &EvalInput, env: &Environment) -> Result<Vec3, ModelError>;
}

/// The running sums of the force models of one evaluation (each model adds its part).
#[derive(Debug, Clone, Copy, Default)]
pub struct ForceSum {
    /// Forces fed to the translational dynamics, J2000 [N].
    pub f_j2000: Vec3,
    /// All non-gravitational forces, structural frame [N] (log `f_ext_struct`).
    pub f_ext_struct: Vec3,
    /// Aerodynamic forces, structural frame [N] (log `f_aero_struct`).
    pub f_aero_struct: Vec3,
    /// Torques fed to Euler's equations, body axes [N m] (None: no model has one; summed from
    /// the first one on, so the sign of a zero component stays that of its model).
    pub tau_body: Option<Vec3>,
    /// The same torques in the structural frame [N m] (log `tau_ext_struct`).
    pub tau_ext_struct: Option<Vec3>,
    /// MET (density, temperature) this evaluation formed, for the log row.
    pub met_rho_temp: Option<(f64, f64)>,
}

/// a + b where both exist, else the one that does.
#[inline(always)]
pub fn sum_opt(a: Option<Vec3>, b: Vec3) -> Option<Vec3> {
    Some(match a {
        Some(a) => add(a, b),
        None => b,
    })
}

/// A non-gravitational force model (with the torque of the force about the centre of mass).
pub trait ForceModel: Send {
    fn describe(&self) -> Vec<Description>;
    fn needs_earth_fixed(&self) -> bool {
        false
    }
    /// Add this model's force (and torque) to the evaluation's sums.
    fn add_to(
        &self,
        x: &EvalInput,
        env: &Environment,
        sum: &mut ForceSum,
    ) -> Result<(), ModelError>;
}

/// A torque without a force, body axes [N m].
pub trait TorqueModel: Send {
    fn describe(&self) -> Vec<Description>;
    fn torque_body(
        &self,
        x: &EvalInput,
        env: &Environment,
        inertia: &Mat3,
    ) -> Result<Vec3, ModelError>;
}

// ------------------------------------------------------------------------------ gravity

/// Earth gravity: point mass, or a spherical-harmonic field evaluated in the Earth-fixed frame
/// of the current orientation.
pub struct EarthGravity {
    pub mu_m3ps2: f64,
    pub r_ref_m: f64,
    /// Spherical-harmonic field (None: point mass) with its name, file label (provenance or
    /// file name), degree and order.
    pub field: Option<(SphericalHarmonics, String, String, usize, usize)>,
}

impl AccelerationModel for EarthGravity {
    fn describe(&self) -> Vec<Description> {
        let d = match &self.field {
            None => format!("point mass, mu = {:e} m^3/s^2", self.mu_m3ps2),
            Some((_, name, label, n, m)) => format!(
                "{name} {n}x{m} spherical harmonics ({label}), mu = {:e} m^3/s^2, r_ref = {} m, \
                 Earth-fixed frame of earth_orientation",
                self.mu_m3ps2, self.r_ref_m
            ),
        };
        vec![("gravity_earth".into(), d)]
    }
    fn needs_earth_fixed(&self) -> bool {
        self.field.is_some()
    }
    #[inline]
    fn acceleration(&self, x: &EvalInput, env: &Environment) -> Result<Vec3, ModelError> {
        let t0 = env.prof.start();
        let a = match (&self.field, x.t_j2000_to_ecef) {
            (Some((f, ..)), Some(t_ecef)) => {
                mat_t_vec(t_ecef, f.accel_ecef(mat_vec(t_ecef, x.r_j2000)))
            }
            _ => accel_point_mass(x.r_j2000, self.mu_m3ps2),
        };
        env.prof.stop(t0, Slot::Gravity);
        Ok(a)
    }
}

/// Sun or Moon.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Body {
    Sun,
    Moon,
}

/// Point-mass perturbation of a third body (DE405 position at TT).
pub struct ThirdBody {
    pub body: Body,
    pub mu_m3ps2: f64,
    pub formula: ThirdBodyFormula,
}

impl ThirdBody {
    /// The description of a body whether or not it is on (the log lists both).
    pub fn describe_body(body: Body, on: Option<(f64, ThirdBodyFormula)>) -> Description {
        let name = match body {
            Body::Sun => "sun",
            Body::Moon => "moon",
        };
        let d = match on {
            Some((mu, formula)) => format!(
                "point mass mu = {mu:e} m^3/s^2, DE405 at TT, {}",
                match formula {
                    ThirdBodyFormula::DirectMinusIndirect =>
                        "direct minus indirect (JEOD original method)",
                    ThirdBodyFormula::Battin => "Battin f(q) form",
                }
            ),
            None => "off".into(),
        };
        (format!("third_body_{name}"), d)
    }
}

impl AccelerationModel for ThirdBody {
    fn describe(&self) -> Vec<Description> {
        vec![Self::describe_body(
            self.body,
            Some((self.mu_m3ps2, self.formula)),
        )]
    }
    #[inline]
    fn acceleration(&self, x: &EvalInput, env: &Environment) -> Result<Vec3, ModelError> {
        let Some(sm) = env.sun_moon_deriv(x.t_s)? else {
            return Err(ModelError::NoEphemeris);
        };
        let t0 = env.prof.start();
        let rb = match self.body {
            Body::Sun => sm.r_sun,
            Body::Moon => sm.r_moon,
        };
        let a = match self.formula {
            ThirdBodyFormula::DirectMinusIndirect => {
                accel_third_body_direct(x.r_j2000, rb, self.mu_m3ps2)
            }
            ThirdBodyFormula::Battin => accel_third_body(x.r_j2000, rb, self.mu_m3ps2),
        };
        env.prof.stop(t0, Slot::Gravity);
        Ok(a)
    }
}

// ------------------------------------------------------------------------------ forces

/// Where the drag law takes its density from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DragDensity {
    /// A fixed value [kg/m^3] (RUN_6A).
    Constant(f64),
    /// MET at the start of each step, held over the stages (drag-input hold policy).
    MetHeld,
    /// MET at every derivative evaluation.
    MetEachEval,
}

/// Drag F = -1/2 rho |v_rel|^2 Cd A v_rel_hat with the co-rotating wind w = omega (-y, x, 0)
/// (SCENARIOS.md sec. 7).
#[derive(Debug, Clone, Copy)]
pub struct Drag {
    pub density: DragDensity,
    pub cd: f64,
    pub area_m2: f64,
    /// Co-rotation rate of the atmosphere about J2000 Z [rad/s].
    pub wind_omega_radps: f64,
}

impl ForceModel for Drag {
    fn describe(&self) -> Vec<Description> {
        let rho = match self.density {
            DragDensity::Constant(r) => format!("constant {r}"),
            _ => "MET".to_string(),
        };
        vec![(
            "drag".into(),
            format!(
                "F = -1/2 rho |v_rel|^2 Cd A v_rel_hat, Cd {}, A {} m^2, rho {rho} kg/m^3, wind \
                 omega {} rad/s about J2000 Z",
                self.cd, self.area_m2, self.wind_omega_radps
            ),
        )]
    }
    fn needs_earth_fixed(&self) -> bool {
        self.density == DragDensity::MetEachEval
    }
    #[inline]
    fn add_to(
        &self,
        x: &EvalInput,
        env: &Environment,
        sum: &mut ForceSum,
    ) -> Result<(), ModelError> {
        let r = x.r_j2000;
        let w = self.wind_omega_radps;
        let wind = x.held.wind_j2000.unwrap_or([-w * r[1], w * r[0], 0.0]);
        let v_rel = sub(x.v_j2000, wind);
        let vm = norm(v_rel);
        let rho = match (self.density, x.t_j2000_to_ecef) {
            (DragDensity::MetEachEval, Some(t_ecef)) => {
                let m = env.met_in_frame(x.t_s, t_ecef, r, false)?;
                sum.met_rho_temp = sum
                    .met_rho_temp
                    .or(Some((m.density_kgpm3, m.temperature_k)));
                m.density_kgpm3
            }
            _ => x.held.rho_drag,
        };
        let f_j2000 = scale(-0.5 * rho * vm * self.cd * self.area_m2, v_rel);
        let f_struct = mat_vec(x.t_body_struct, mat_vec(x.t_j2000_body, f_j2000));
        sum.f_j2000 = add(sum.f_j2000, f_j2000);
        sum.f_ext_struct = add(sum.f_ext_struct, f_struct);
        sum.f_aero_struct = add(sum.f_aero_struct, f_struct);
        Ok(())
    }
}

/// Scheduled forces and torques in the structural frame (the sums active on a step are held
/// in [`Held`]), force through the centre of mass.
pub struct Wrenches {
    pub count: usize,
}

impl ForceModel for Wrenches {
    fn describe(&self) -> Vec<Description> {
        vec![(
            "wrenches".into(),
            format!(
                "{} scheduled (structural frame, force through CM), active on [t_on, t_off)",
                self.count
            ),
        )]
    }
    #[inline]
    fn add_to(
        &self,
        x: &EvalInput,
        _env: &Environment,
        sum: &mut ForceSum,
    ) -> Result<(), ModelError> {
        let h = x.held;
        sum.f_j2000 = add(sum.f_j2000, mat_t_vec(x.t_j2000_body, h.f_wrench_body));
        sum.f_ext_struct = add(sum.f_ext_struct, h.f_wrench_struct);
        sum.tau_body = sum_opt(sum.tau_body, h.tau_wrench_body);
        sum.tau_ext_struct = sum_opt(sum.tau_ext_struct, h.tau_wrench_struct);
        Ok(())
    }
}

// ------------------------------------------------------------------------------ torques

/// Gravity-gradient torque of the point-mass Earth gradient on the body inertia.
pub struct GravityGradientTorque {
    pub mu_earth_m3ps2: f64,
}

impl TorqueModel for GravityGradientTorque {
    fn describe(&self) -> Vec<Description> {
        vec![(
            "gravity_gradient_torque".into(),
            "point-mass Earth gradient (JEOD gradient degree 0), body inertia".into(),
        )]
    }
    #[inline]
    fn torque_body(
        &self,
        x: &EvalInput,
        env: &Environment,
        inertia: &Mat3,
    ) -> Result<Vec3, ModelError> {
        let t0 = env.prof.start();
        let g_j2000 = gradient_point_mass(x.r_j2000, self.mu_earth_m3ps2);
        env.prof.stop(t0, Slot::Gravity);
        let tb = x.t_j2000_body;
        let g_body = mat_mul(&mat_mul(tb, &g_j2000), &transpose(tb));
        Ok(gravity_gradient_torque(&g_body, inertia))
    }
}
