//! The dyncomp reference federate: scenario contract, environment, models, policies,
//! propagator, stepping engine and log columns.
//!
//! - [`config`]: the contract ([`ScenarioConfig`]) with its serde enums and policies;
//!   [`parse_contract`] reads it from JSON naming the path of a bad key.
//! - [`environment`]: time, Earth orientation, ephemeris and atmosphere, built once per run.
//! - [`models`]: acceleration, force and torque models behind traits, each describing itself.
//! - [`dynamics`]: the state derivative from the models.
//! - [`simulation`]: [`Simulation`] (`new`, `advance_to`, `state`, `log_row`, `finish`); the
//!   batch [`run`] is a loop over the log times, [`run_profiled`] adds per-model timings.

mod cache;
pub mod config;
pub mod dynamics;
pub mod environment;
mod kernels;
mod lookahead;
pub mod models;
pub mod simulation;

pub use config::{contract_schema, ScenarioConfig};

/// [`contract_schema`] as pretty-printed JSON text (the committed
/// `python/dyncomp/contract.schema.json`, without its final newline).
pub fn contract_schema_text() -> String {
    serde_json::to_string_pretty(&contract_schema()).expect("the schema serialises")
}
pub use simulation::{run, run_profiled, LookaheadMode, Simulation};

/// Read the contract from JSON; an error names the path of the offending key
/// (e.g. `integrator.method`).
pub fn parse_contract(json: &str) -> Result<ScenarioConfig, SimError> {
    // The plain parser first (~3x faster); only a bad contract is read again to find the key.
    if let Ok(cfg) = serde_json::from_str(json) {
        return Ok(cfg);
    }
    let de = &mut serde_json::Deserializer::from_str(json);
    serde_path_to_error::deserialize(de).map_err(|e| SimError::Contract {
        path: e.path().to_string(),
        source: e.into_inner(),
    })
}

/// The messages of an error and of its chain of sources, joined by ": " (a source whose text
/// its parent already shows is not repeated).
pub fn error_chain(e: &(dyn std::error::Error + 'static)) -> String {
    let mut msg = e.to_string();
    let mut cur = e.source();
    while let Some(s) = cur {
        let t = s.to_string();
        if !msg.contains(&t) {
            msg.push_str(": ");
            msg.push_str(&t);
        }
        cur = s.source();
    }
    msg
}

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

/// A boxed error of another crate kept as a source.
pub type BoxError = Box<dyn std::error::Error + Send + Sync + 'static>;

/// Failures of a model evaluation.
#[derive(Debug, thiserror::Error)]
pub enum ModelError {
    #[error("MET V2.0 at t = {t_s} s")]
    Atmosphere {
        t_s: f64,
        #[source]
        source: dyncomp_atmos::AtmosError,
    },
    #[error("DE405 Sun and Moon at t = {t_s} s")]
    Ephemeris {
        t_s: f64,
        #[source]
        source: dyncomp_ephem::EphemError,
    },
    #[error("atmosphere model is \"none\" but MET was requested")]
    NoAtmosphere,
    #[error("a third body is on but no ephemeris is loaded")]
    NoEphemeris,
}

/// Why an integration failed.
#[derive(Debug, thiserror::Error)]
pub enum StepFailure {
    #[error("non-finite state")]
    NonFinite,
    #[error(transparent)]
    Model(#[from] ModelError),
    #[error(transparent)]
    Integrator(#[from] dyncomp_dynamics::DynamicsError),
}

/// Errors of the reference federate. Errors of other crates are kept as sources
/// ([`error_chain`] formats the whole chain).
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// The contract JSON does not match [`ScenarioConfig`].
    #[error("scenario config: {path}")]
    Contract {
        path: String,
        #[source]
        source: serde_json::Error,
    },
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
    /// A configuration value is rejected by the crate that uses it.
    #[error("scenario {scenario}: invalid setting {key}")]
    InvalidValue {
        scenario: String,
        key: String,
        #[source]
        source: BoxError,
    },
    /// A data file could not be read or parsed.
    #[error("data file {path}")]
    Data {
        path: String,
        #[source]
        source: BoxError,
    },
    /// The integration failed (a model failed, step size underflow, non-finite state).
    #[error("scenario {scenario}: integration failed at t = {t_s} s")]
    Integration {
        scenario: String,
        t_s: f64,
        #[source]
        source: StepFailure,
    },
    /// The stepping API was used out of order (e.g. a time in the past).
    #[error("scenario {scenario}: {reason}")]
    Usage { scenario: String, reason: String },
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
    /// `Simulation::new` (contract checks, environment, models, propagator).
    pub setup_s: f64,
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
    /// Models actually used, as (key, description) pairs for the log metadata (assembled from
    /// the models' own descriptions).
    pub models: Vec<(String, String)>,
    pub stats: RunStats,
}
