//! The dyncomp reference federate: scenario configuration, simulation loop and log columns.
//!
//! Entry point: [`run`] takes a resolved [`config::ScenarioConfig`] and returns the log as
//! named columns (names and units of the interchange format, `docs/log_schema.md`).
//! [`run_profiled`] is the same run with optional per-model timings in [`RunStats::profile`].

mod cache;
pub mod config;
mod kernels;
mod model;
mod run;

pub use config::ScenarioConfig;
pub use run::{run, run_profiled};

/// Models wired into the simulation loop and working in this build (vocabulary of the binding's
/// `available_models`).
pub fn available_models() -> &'static [&'static str] {
    &[
        "point_mass_gravity",
        "earth_orientation",
        "spherical_harmonics",
        "ephemeris_de405",
        "third_body",
        "atmosphere_met2",
        "drag",
        "rotation",
        "wrenches",
        "gravity_gradient_torque",
    ]
}

/// Errors of the reference federate.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// The scenario asks for a model that this build does not have.
    #[error("scenario {scenario}: model not built yet: {model}")]
    ModelNotBuilt { scenario: String, model: String },
    /// A configuration value is out of range or inconsistent.
    #[error("scenario {scenario}: invalid setting {key}: {reason}")]
    InvalidConfig {
        scenario: String,
        key: String,
        reason: String,
    },
    /// A data file could not be read or parsed.
    #[error("data file {path}: {reason}")]
    Data { path: String, reason: String },
    /// The integration failed (step size underflow, non-finite state).
    #[error("scenario {scenario}: integration failed at t = {t_s} s: {reason}")]
    Integration {
        scenario: String,
        t_s: f64,
        reason: String,
    },
}

/// Work counters of one run.
#[derive(Debug, Clone, Default)]
pub struct RunStats {
    pub steps: u64,
    pub derivative_evaluations: u64,
    pub rejected_steps: u64,
    /// Per-model timings; `Some` only for [`run_profiled`] with `profile = true`.
    pub profile: Option<ModelProfile>,
}

/// Wall time [s] and calls per model of one profiled run. Model times include the calls made
/// for log rows; `rest_s` is everything else (integrator, attitude and drag algebra, torques,
/// log bookkeeping). Reading the clock costs ~25 ns a call, included in the figures.
#[derive(Debug, Clone, Default)]
pub struct ModelProfile {
    /// Whole run after setup (integration and log rows).
    pub total_s: f64,
    /// Earth field, third-body formulas, gravity gradient.
    pub gravity_s: f64,
    /// DE405 Sun and Moon positions.
    pub ephemeris_s: f64,
    /// MET V2.0 with its geodetic conversion.
    pub atmosphere_s: f64,
    /// Precession, nutation, sidereal time.
    pub earth_orientation_s: f64,
    /// total - the four models.
    pub rest_s: f64,
    /// Of the total, the part spent forming log rows (their model calls included).
    pub log_s: f64,
    pub gravity_calls: u64,
    pub ephemeris_calls: u64,
    pub atmosphere_calls: u64,
    pub earth_orientation_calls: u64,
}

/// The log of one run: named columns of equal length, plus the constants of test case 1.
#[derive(Debug, Clone, Default)]
pub struct RunOutput {
    pub columns: Vec<(String, Vec<f64>)>,
    /// Constants at the start and at the end of the run (name, value).
    pub constants_start: Vec<(String, f64)>,
    pub constants_end: Vec<(String, f64)>,
    /// Models actually used, as (key, description) pairs for the log metadata.
    pub models: Vec<(String, String)>,
    pub stats: RunStats,
}
