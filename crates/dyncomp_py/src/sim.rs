//! Bindings of the sim area: `run_scenario(config_json, profile=False) -> dict` and
//! `available_models()`.

use pyo3::prelude::*;
use pyo3::types::PyDict;

use dyncomp_sim::ScenarioConfig;

/// Parse the resolved scenario; a type error names the JSON key it happened at.
fn parse_config(config_json: &str) -> Result<ScenarioConfig, String> {
    let value: serde_json::Value = serde_json::from_str(config_json)
        .map_err(|e| format!("scenario JSON is not valid JSON: {e}"))?;
    // Pretty-printing puts one key per line, so the error's line number identifies the key.
    let pretty = serde_json::to_string_pretty(&value).map_err(|e| e.to_string())?;
    serde_json::from_str::<ScenarioConfig>(&pretty).map_err(|e| {
        let line = pretty
            .lines()
            .nth(e.line().saturating_sub(1))
            .unwrap_or("")
            .trim();
        let key = line.split('"').nth(1).unwrap_or("?");
        format!("scenario config: {e} (near key \"{key}\": {line})")
    })
}

/// Run a resolved scenario (JSON of `dyncomp_sim::config::ScenarioConfig`) and return
/// {"columns", "constants_start", "constants_end", "models", "stats"}. With `profile=True`,
/// "stats" also holds per-model wall times `time_<model>_s` and call counts `calls_<model>`
/// (models: gravity, ephemeris, atmosphere, earth_orientation; `time_rest_s` is the rest,
/// `time_total_s` the whole run, `time_log_s` the part spent forming log rows).
#[pyfunction]
#[pyo3(signature = (config_json, profile = false))]
fn run_scenario<'py>(
    py: Python<'py>,
    config_json: &str,
    profile: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let cfg = parse_config(config_json).map_err(crate::to_py_err)?;
    let t0 = std::time::Instant::now();
    let out = py
        .allow_threads(|| dyncomp_sim::run_profiled(&cfg, profile))
        .map_err(|e| match e {
            dyncomp_sim::SimError::Integration { .. } => {
                crate::DyncompRunError::new_err(e.to_string())
            }
            other => crate::to_py_err(other),
        })?;
    let wall = t0.elapsed().as_secs_f64();
    let d = PyDict::new(py);
    let cols = PyDict::new(py);
    for (name, v) in &out.columns {
        cols.set_item(name, v.clone())?;
    }
    d.set_item("columns", cols)?;
    for (key, list) in [
        ("constants_start", &out.constants_start),
        ("constants_end", &out.constants_end),
    ] {
        let c = PyDict::new(py);
        for (name, v) in list {
            c.set_item(name, *v)?;
        }
        d.set_item(key, c)?;
    }
    let m = PyDict::new(py);
    for (k, v) in &out.models {
        m.set_item(k, v)?;
    }
    d.set_item("models", m)?;
    let s = PyDict::new(py);
    s.set_item("steps", out.stats.steps)?;
    s.set_item("derivative_evaluations", out.stats.derivative_evaluations)?;
    s.set_item("rejected_steps", out.stats.rejected_steps)?;
    s.set_item("wall_time_s", wall)?;
    if let Some(p) = &out.stats.profile {
        for (k, v) in [
            ("time_total_s", p.total_s),
            ("time_gravity_s", p.gravity_s),
            ("time_ephemeris_s", p.ephemeris_s),
            ("time_atmosphere_s", p.atmosphere_s),
            ("time_earth_orientation_s", p.earth_orientation_s),
            ("time_rest_s", p.rest_s),
            ("time_log_s", p.log_s),
        ] {
            s.set_item(k, v)?;
        }
        for (k, v) in [
            ("calls_gravity", p.gravity_calls),
            ("calls_ephemeris", p.ephemeris_calls),
            ("calls_atmosphere", p.atmosphere_calls),
            ("calls_earth_orientation", p.earth_orientation_calls),
        ] {
            s.set_item(k, v)?;
        }
    }
    d.set_item("stats", s)?;
    Ok(d)
}

/// Models wired into the reference federate and working in this build.
#[pyfunction]
fn available_models() -> Vec<String> {
    dyncomp_sim::available_models()
        .iter()
        .map(|s| s.to_string())
        .collect()
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(run_scenario, m)?)?;
    m.add_function(wrap_pyfunction!(available_models, m)?)?;
    Ok(())
}
