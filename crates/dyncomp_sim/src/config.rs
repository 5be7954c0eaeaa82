//! The resolved scenario: what Python hands to the reference federate (as JSON).
//!
//! This is the *contract* between the Python catalogue (`dyncomp.catalogue`, which reads
//! the TOML scenario files, resolves fragments and validates them) and the Rust engine.
//! Every field is SI; angles are radians unless the name says `_deg`. Every field is
//! required (no serde defaults): a missing key is a catalogue bug and fails loudly.
//! `docs/scenario_format.md` documents the same structure from the TOML side.

use serde::{Deserialize, Serialize};

/// A complete, resolved scenario.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioConfig {
    /// Scenario id, e.g. "RUN_2".
    pub id: String,
    pub time: TimeConfig,
    /// Simulated duration [s].
    pub duration_s: f64,
    /// Log interval [s]; rows at 0, dt, 2 dt, ... up to and including `duration_s`.
    pub log_interval_s: f64,
    pub earth: EarthConfig,
    pub gravity: GravityConfig,
    /// Directory of the DE405 coefficient files (the `de405` package's data); `None` when
    /// no model of the scenario needs the Sun or Moon.
    pub ephemeris_dir: Option<String>,
    /// What the ephemeris is, for the log metadata, without machine paths (e.g.
    /// "de405 1997.1"); empty when not given.
    #[serde(default)]
    pub ephemeris_provenance: String,
    pub atmosphere: AtmosphereConfig,
    pub drag: DragConfig,
    pub mass: MassConfig,
    pub initial_state: InitialState,
    /// Propagate the rotational state (false: attitude held, only translation).
    pub rotation: bool,
    /// Gravity-gradient torque from the Earth field's gradient.
    pub gravity_gradient_torque: bool,
    /// Scheduled forces/torques in the structural frame, active on [t_on_s, t_off_s).
    pub wrenches: Vec<Wrench>,
    pub integrator: IntegratorConfig,
    pub euler_sequences: EulerSequences,
}

/// Epoch and fixed time-scale offsets.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimeConfig {
    /// UTC calendar date of t = 0: [year, month, day, hour, minute] and seconds.
    pub epoch_utc_ymdhm: [i32; 5],
    pub epoch_utc_sec: f64,
    /// TAI - UTC [s] (constant over the run).
    pub tai_minus_utc_s: f64,
    /// UT1 - TAI [s] (constant over the run; SIM_dyncomp: -32.469).
    pub ut1_minus_tai_s: f64,
    /// TT - TAI [s] (32.184).
    pub tt_minus_tai_s: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EarthConfig {
    /// Ellipsoid equatorial radius [m] (geodetic coordinates).
    pub r_eq_m: f64,
    /// Ellipsoid inverse flattening.
    pub flattening_inv: f64,
    /// Nominal rotation rate [rad/s] (planet-fixed frame rate, atmosphere co-rotation).
    pub omega_radps: f64,
    /// Polar motion x_p, y_p [rad]; `None` = no polar motion.
    pub polar_motion_rad: Option<[f64; 2]>,
    /// Interval of the full P, N, equation-of-equinoxes update [s] (JEOD: 60).
    /// Only the JEOD-parity integrator honours it; the fast mode evaluates RNP exactly.
    pub rnp_update_interval_s: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GravityConfig {
    /// Earth gravitational parameter [m^3/s^2] (that of the field in use).
    pub mu_earth_m3ps2: f64,
    /// Reference radius of the field [m].
    pub r_ref_m: f64,
    /// Spherical-harmonic field; `None` = point mass only.
    pub field: Option<FieldConfig>,
    /// Compute the Earth gravity-gradient matrix (feeds the gravity-gradient torque).
    pub gradient: bool,
    pub sun: ThirdBody,
    pub moon: ThirdBody,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FieldConfig {
    /// Field name as in the catalogue, e.g. "GGM05C".
    pub name: String,
    /// Resolved path of the ICGEM .gfc file (found by Python on the data search path).
    pub path: String,
    /// What the file is, for the log metadata, without machine paths (e.g.
    /// "GGM05C_8x8_truncated.gfc sha256:0e9d..."); empty when not given.
    #[serde(default)]
    pub provenance: String,
    pub degree: usize,
    pub order: usize,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThirdBody {
    /// Apply this body's point-mass perturbation (direct minus indirect term).
    pub enabled: bool,
    pub mu_m3ps2: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AtmosphereConfig {
    /// "met2" (MET V2.0) or "none".
    pub model: String,
    pub f107: f64,
    pub f107_avg: f64,
    pub ap: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DragConfig {
    pub enabled: bool,
    pub cd: f64,
    pub area_m2: f64,
    /// Density used by the drag law instead of the atmosphere model [kg/m^3].
    pub constant_density_kgpm3: Option<f64>,
    /// Co-rotation rate of the atmosphere about the J2000 Z axis [rad/s].
    pub wind_omega_radps: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MassConfig {
    pub name: String,
    pub mass_kg: f64,
    /// Centre of mass in the structural frame [m].
    pub cm_struct_m: [f64; 3],
    /// Inertia tensor about the CM in body axes [kg m^2], used exactly as given.
    pub inertia_body_kgm2: [[f64; 3]; 3],
    /// Structure-to-body transformation (v_body = T v_struct).
    pub t_struct_to_body: [[f64; 3]; 3],
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InitialState {
    /// Centre-of-mass position and velocity, Earth-centred J2000 [m, m/s].
    pub r_j2000_m: [f64; 3],
    pub v_j2000_mps: [f64; 3],
    /// Reference frame of the initial attitude: "lvlh" or "j2000".
    pub attitude_reference: String,
    /// "yaw_pitch_roll", "roll_pitch_yaw" or "pitch_yaw_roll".
    pub attitude_sequence: String,
    /// Angles in the order of the sequence [rad].
    pub attitude_angles_rad: [f64; 3],
    /// Frame the initial body rate is relative to: "lvlh" or "j2000" (inertial).
    pub rate_reference: String,
    /// Body rate relative to `rate_reference`, in body axes [rad/s].
    pub rate_body_radps: [f64; 3],
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Wrench {
    pub name: String,
    /// Force through the centre of mass, structural frame [N].
    pub force_struct_n: [f64; 3],
    /// Torque about the centre of mass, structural frame [N m].
    pub torque_struct_nm: [f64; 3],
    pub t_on_s: f64,
    pub t_off_s: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IntegratorConfig {
    /// "rk4_parity" (JEOD-parity fixed-step RK4 and JEOD's update schedule) or "dop853".
    pub method: String,
    /// Fixed step for rk4_parity [s]; initial step guess for dop853.
    pub step_s: f64,
    /// Relative and absolute tolerance (dop853 only).
    pub rtol: f64,
    pub atol: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EulerSequences {
    /// Sequence of the logged LVLH->body Euler angles (JEOD: "pitch_yaw_roll").
    pub lvlh: String,
    /// Sequence of the logged J2000->body Euler angles (JEOD: "roll_pitch_yaw").
    pub j2000: String,
}
