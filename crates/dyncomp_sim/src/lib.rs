//! The dyncomp reference federate: scenario configuration, simulation loop and log columns.
//!
//! Entry point: [`run`] takes a resolved [`config::ScenarioConfig`] and returns the log as
//! named columns (names and units of the interchange format, `docs/log_schema.md`).

pub mod config;
mod kernels;
mod model;
mod run;

pub use config::ScenarioConfig;
pub use run::run;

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
