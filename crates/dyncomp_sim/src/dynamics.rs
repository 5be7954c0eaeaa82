//! The equations of motion of the reference federate: the 13-element state derivative from the
//! run's acceleration, force and torque models, and the auxiliary quantities (accelerations,
//! torques, forces) that the log reports.
//!
//! State layout (`State = [f64; 13]`): r_j2000 [m] (0..3), v_j2000 [m/s] (3..6), left-
//! transformation quaternion J2000->body, scalar first (6..10), body rate wrt inertial in
//! body axes [rad/s] (10..13).

use dyncomp_dynamics::{euler_rigid_body, quat_derivative, quat_normalize, quat_to_transform};
use dyncomp_math::{add, scale, Mat3, Vec3, ZERO3};

use crate::environment::Environment;
use crate::models::{
    sum_opt, AccelerationModel, Description, EvalInput, ForceModel, ForceSum, Held, TorqueModel,
};
use crate::ModelError;

/// Number of state components.
pub const N: usize = 13;
/// The integrated state.
pub type State = [f64; N];

/// r, v, q, w of a state.
pub fn split(y: &State) -> (Vec3, Vec3, [f64; 4], Vec3) {
    (
        [y[0], y[1], y[2]],
        [y[3], y[4], y[5]],
        [y[6], y[7], y[8], y[9]],
        [y[10], y[11], y[12]],
    )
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
    /// All torques of force models (wrenches; aero torque is zero), structural.
    pub tau_ext_struct: Vec3,
    /// MET (density [kg/m^3], temperature [K]) of this evaluation when drag evaluated it.
    pub met_rho_temp: Option<(f64, f64)>,
}

/// Mass properties of the vehicle.
#[derive(Debug, Clone, Copy)]
pub struct MassProperties {
    pub mass_kg: f64,
    /// Inertia about the CM in body axes [kg m^2] and its inverse.
    pub inertia: Mat3,
    pub inertia_inv: Mat3,
    pub t_struct_to_body: Mat3,
    pub t_body_struct: Mat3,
}

/// The models of a run, the vehicle, and the evaluation counter.
pub struct Dynamics {
    pub env: Environment,
    /// Earth gravity (accounted as `a_grav_earth`).
    pub earth: Box<dyn AccelerationModel>,
    /// Third bodies (summed into `a_grav_3body`).
    pub perturbations: Vec<Box<dyn AccelerationModel>>,
    pub forces: Vec<Box<dyn ForceModel>>,
    pub torques: Vec<Box<dyn TorqueModel>>,
    pub mass: MassProperties,
    /// Propagate the rotational state (false: attitude held).
    pub rotation: bool,
    /// Some model needs the J2000 -> Earth-fixed matrix of each evaluation.
    pub need_earth_fixed: bool,
    pub evaluations: u64,
    /// Remember the last evaluation (gauss_jackson: its log rows reuse the corrector's).
    pub remember_last: bool,
    last: Option<LastEval>,
}

/// The inputs and auxiliary outputs of one derivative evaluation.
#[derive(Debug, Clone, Copy)]
struct LastEval {
    t_s: f64,
    y: State,
    held: Held,
    aux: Aux,
}

/// The bits of the held quantities (with the `Option` tags), for an exact comparison.
fn held_bits(h: &Held) -> [u64; 20] {
    let mut b = [0u64; 20];
    let vecs = [
        h.f_wrench_struct,
        h.tau_wrench_struct,
        h.f_wrench_body,
        h.tau_wrench_body,
        h.wind_j2000.unwrap_or(ZERO3),
    ];
    for (i, x) in vecs.iter().flatten().enumerate() {
        b[i] = x.to_bits();
    }
    let (rho, temp) = h.met_rho_temp.unwrap_or((0.0, 0.0));
    b[15] = h.rho_drag.to_bits();
    b[16] = u64::from(h.wind_j2000.is_some());
    b[17] = u64::from(h.met_rho_temp.is_some());
    b[18] = rho.to_bits();
    b[19] = temp.to_bits();
    b
}

impl Dynamics {
    /// The models of a run (no evaluation remembered).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        env: Environment,
        earth: Box<dyn AccelerationModel>,
        perturbations: Vec<Box<dyn AccelerationModel>>,
        forces: Vec<Box<dyn ForceModel>>,
        torques: Vec<Box<dyn TorqueModel>>,
        mass: MassProperties,
        rotation: bool,
        need_earth_fixed: bool,
    ) -> Self {
        Self {
            env,
            earth,
            perturbations,
            forces,
            torques,
            mass,
            rotation,
            need_earth_fixed,
            evaluations: 0,
            remember_last: false,
            last: None,
        }
    }

    /// The auxiliary outputs of the last evaluation when it was at exactly (bit for bit) this
    /// time, state and held quantities since the environment last changed (`remember_last`).
    pub fn last_aux(&self, t_s: f64, y: &State, held: &Held) -> Option<Aux> {
        let l = self.last.as_ref()?;
        let same = l.t_s.to_bits() == t_s.to_bits()
            && l.y.iter().zip(y).all(|(a, b)| a.to_bits() == b.to_bits())
            && held_bits(&l.held) == held_bits(held);
        same.then_some(l.aux)
    }

    /// Refresh the Earth orientation at `t_s` (see [`Environment::refresh_earth_orientation`]);
    /// a remembered evaluation no longer holds.
    pub fn refresh_earth_orientation(&mut self, t_s: f64) {
        self.last = None;
        self.env.refresh_earth_orientation(t_s);
    }

    /// Translational and rotational state derivative: Newton's second law with the sum of the
    /// acceleration and force models, Euler's equation with the sum of the torques, quaternion
    /// kinematics (dyncomp_dynamics).
    #[inline]
    pub fn eval(&mut self, t_s: f64, y: &State, held: &Held) -> Result<(State, Aux), ModelError> {
        self.evaluations += 1;
        let (r, v, q, w) = split(y);
        // Attitude matrix of the unit quaternion (stage states are slightly off the unit sphere).
        let t_j2000_body = quat_to_transform(quat_normalize(q));
        let env = &self.env;
        // J2000 -> Earth-fixed of this evaluation, formed once for every model that needs it.
        let t_ecef = self.need_earth_fixed.then(|| env.t_ecef_deriv(t_s));
        let x = EvalInput {
            t_s,
            r_j2000: r,
            v_j2000: v,
            t_j2000_body: &t_j2000_body,
            t_struct_to_body: &self.mass.t_struct_to_body,
            t_body_struct: &self.mass.t_body_struct,
            t_j2000_to_ecef: t_ecef.as_ref(),
            held,
        };
        let a_earth = self.earth.acceleration(&x, env)?;
        let mut a_3body = ZERO3;
        for m in &self.perturbations {
            a_3body = add(a_3body, m.acceleration(&x, env)?);
        }
        let mut forces = ForceSum::default();
        for m in &self.forces {
            m.add_to(&x, env, &mut forces)?;
        }
        let mut tau_gg_body = None;
        for m in &self.torques {
            tau_gg_body = sum_opt(tau_gg_body, m.torque_body(&x, env, &self.mass.inertia)?);
        }
        let tau_gg_body = tau_gg_body.unwrap_or(ZERO3);
        let tau_body = forces.tau_body.unwrap_or(ZERO3);
        let f_j2000 = forces.f_j2000;
        let a_nongrav = scale(1.0 / self.mass.mass_kg, f_j2000);
        let a_total = add(add(a_earth, a_3body), a_nongrav);
        let (qdot, wdot) = if self.rotation {
            let tau = add(tau_body, tau_gg_body);
            (
                quat_derivative(q, w),
                euler_rigid_body(&self.mass.inertia, &self.mass.inertia_inv, w, tau),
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
            tau_gg_struct: dyncomp_math::mat_vec(&self.mass.t_body_struct, tau_gg_body),
            f_aero_struct: forces.f_aero_struct,
            f_ext_struct: forces.f_ext_struct,
            tau_ext_struct: forces.tau_ext_struct.unwrap_or(ZERO3),
            met_rho_temp: forces.met_rho_temp,
        };
        if self.remember_last {
            self.last = Some(LastEval {
                t_s,
                y: *y,
                held: *held,
                aux,
            });
        }
        Ok((dy, aux))
    }

    /// The descriptions of every model, in evaluation order.
    pub fn describe(&self) -> Vec<Description> {
        let mut d = self.earth.describe();
        for m in &self.perturbations {
            d.extend(m.describe());
        }
        for m in &self.forces {
            d.extend(m.describe());
        }
        for m in &self.torques {
            d.extend(m.describe());
        }
        d
    }
}
