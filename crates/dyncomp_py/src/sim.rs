//! Bindings of the sim area: `run_scenario(config_json, profile=False) -> dict`, the stepping
//! class `Simulation(config_json)`, `available_models()` and `contract_schema()`.

use std::sync::Mutex;

use pyo3::prelude::*;
use pyo3::sync::GILOnceCell;
use pyo3::types::{PyByteArray, PyDict, PySlice};

use dyncomp_sim::{ScenarioConfig, SimError};

/// Parse the resolved scenario; an error names the path of the key it happened at.
fn parse_config(config_json: &str) -> PyResult<ScenarioConfig> {
    dyncomp_sim::parse_contract(config_json).map_err(sim_err)
}

/// The Python exception of an engine error, with the whole chain of causes in its message:
/// `DyncompRunError` for a failed integration, `DyncompError` for anything else.
fn sim_err(e: SimError) -> PyErr {
    let msg = dyncomp_sim::error_chain(&e);
    match e {
        SimError::Integration { .. } => crate::DyncompRunError::new_err(msg),
        _ => crate::DyncompError::new_err(msg),
    }
}

/// The log columns as {name: 1-D float64 NumPy array}: every value is copied once into one
/// `bytearray` (native byte order) viewed by `numpy.frombuffer`, and each column is a
/// contiguous, writeable slice of it (the same bits as the engine's `f64`s; ~60x cheaper than
/// Python lists of floats for a 481-row, 119-column log).
fn columns_to_numpy<'py>(
    py: Python<'py>,
    columns: &[(String, Vec<f64>)],
) -> PyResult<Bound<'py, PyDict>> {
    static FROMBUFFER: GILOnceCell<Py<PyAny>> = GILOnceCell::new();
    let frombuffer = FROMBUFFER.get_or_try_init(py, || {
        py.import("numpy")?.getattr("frombuffer").map(Bound::unbind)
    })?;
    const W: usize = std::mem::size_of::<f64>();
    let n: usize = columns.iter().map(|(_, v)| v.len()).sum();
    let block = PyByteArray::new_with(py, n * W, |buf| {
        let values = columns.iter().flat_map(|(_, v)| v.iter());
        for (dst, x) in buf.chunks_exact_mut(W).zip(values) {
            dst.copy_from_slice(&x.to_ne_bytes());
        }
        Ok(())
    })?;
    let all = frombuffer.bind(py).call1((block, "float64"))?;
    let cols = PyDict::new(py);
    let mut start = 0;
    for (name, v) in columns {
        let stop = start + v.len();
        let slice = PySlice::new(py, start as isize, stop as isize, 1);
        cols.set_item(name, all.get_item(slice)?)?;
        start = stop;
    }
    Ok(cols)
}

/// Run a resolved scenario (JSON of `dyncomp_sim::config::ScenarioConfig`) and return
/// {"columns", "constants_start", "constants_end", "models", "stats"}; "columns" maps each
/// column name to a 1-D float64 NumPy array. With `profile=True`, "stats" also holds per-model
/// wall times `time_<model>_s` and call counts `calls_<model>` (models: gravity, ephemeris,
/// atmosphere, earth_orientation; `time_rest_s` is the rest, `time_total_s` the integration
/// and log rows, `time_log_s` the part spent forming log rows) and the engine call's phases:
/// `time_parse_s` (the contract JSON), `time_setup_s` (`Simulation::new`), `time_finish_s`
/// and `time_convert_s` (the output to Python objects).
#[pyfunction]
#[pyo3(signature = (config_json, profile = false))]
fn run_scenario<'py>(
    py: Python<'py>,
    config_json: &str,
    profile: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let t_parse = std::time::Instant::now();
    let cfg = parse_config(config_json)?;
    let parse_s = t_parse.elapsed().as_secs_f64();
    let t0 = std::time::Instant::now();
    let out = py
        .allow_threads(|| dyncomp_sim::run_profiled(&cfg, profile))
        .map_err(sim_err)?;
    let wall = t0.elapsed().as_secs_f64();
    let t_convert = std::time::Instant::now();
    let d = PyDict::new(py);
    d.set_item("columns", columns_to_numpy(py, &out.columns)?)?;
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
    let convert_s = t_convert.elapsed().as_secs_f64();
    let s = stats_dict(py, &out.stats)?;
    s.set_item("wall_time_s", wall)?;
    if let Some(p) = &out.stats.profile {
        for (k, v) in [
            ("time_parse_s", parse_s),
            ("time_setup_s", p.setup_s),
            ("time_finish_s", (wall - p.setup_s - p.total_s).max(0.0)),
            ("time_convert_s", convert_s),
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

fn stats_dict<'py>(py: Python<'py>, st: &dyncomp_sim::RunStats) -> PyResult<Bound<'py, PyDict>> {
    let s = PyDict::new(py);
    s.set_item("steps", st.steps)?;
    s.set_item("derivative_evaluations", st.derivative_evaluations)?;
    s.set_item("rejected_steps", st.rejected_steps)?;
    Ok(s)
}

/// A stepping simulation of one resolved scenario (JSON of the contract):
/// `advance_to(t)`, `state()`, `log_row()`, `t`, `t_end`, `log_times()`, `models()`,
/// `stats()`. The GIL is released while it steps.
#[pyclass(name = "Simulation", module = "dyncomp._core")]
struct PySimulation {
    inner: Mutex<dyncomp_sim::Simulation>,
}

impl PySimulation {
    fn with<T>(&self, f: impl FnOnce(&mut dyncomp_sim::Simulation) -> T) -> T {
        let mut g = self.inner.lock().unwrap_or_else(|p| p.into_inner());
        f(&mut g)
    }
}

#[pymethods]
impl PySimulation {
    #[new]
    fn new(py: Python<'_>, config_json: &str) -> PyResult<Self> {
        let cfg = parse_config(config_json)?;
        let sim = py
            .allow_threads(|| dyncomp_sim::Simulation::new(&cfg))
            .map_err(sim_err)?;
        Ok(Self {
            inner: Mutex::new(sim),
        })
    }

    /// Integrate to `t_s` (from the current time up to the end of the scenario; on the step
    /// grid for RK4). Stepping to the log times reproduces `run_scenario` bit for bit.
    fn advance_to(&self, py: Python<'_>, t_s: f64) -> PyResult<()> {
        self.with(|sim| py.allow_threads(|| sim.advance_to(t_s)))
            .map_err(sim_err)
    }

    /// The state at the current time: r_j2000 [m] (3), v_j2000 [m/s] (3), quaternion
    /// J2000->body scalar first (4), body rate [rad/s] (3).
    fn state(&self) -> Vec<f64> {
        self.with(|sim| sim.state().to_vec())
    }

    /// The log row of the current time as {column: value} (also kept in the run's log).
    fn log_row<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let row = self.with(|sim| {
            sim.log_row().map(|r| {
                r.into_iter()
                    .map(|(k, v)| (k.to_string(), v))
                    .collect::<Vec<_>>()
            })
        });
        let row = row.map_err(sim_err)?;
        let d = PyDict::new(py);
        for (k, v) in row {
            d.set_item(k, v)?;
        }
        Ok(d)
    }

    /// Current simulation time [s].
    #[getter]
    fn t(&self) -> f64 {
        self.with(|sim| sim.t())
    }

    /// End of the scenario [s].
    #[getter]
    fn t_end(&self) -> f64 {
        self.with(|sim| sim.t_end())
    }

    /// The scenario's log times [s].
    fn log_times(&self) -> Vec<f64> {
        self.with(|sim| sim.log_times())
    }

    /// What the run uses, {key: description} (the log metadata's models).
    fn models<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (k, v) in self.with(|sim| sim.describe()) {
            d.set_item(k, v)?;
        }
        Ok(d)
    }

    /// Work counters so far: steps, derivative_evaluations, rejected_steps.
    fn stats<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let st = self.with(|sim| sim.stats());
        stats_dict(py, &st)
    }
}

/// The JSON Schema of the contract (`ScenarioConfig`), as JSON text.
#[pyfunction]
fn contract_schema() -> String {
    dyncomp_sim::contract_schema_text()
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
    m.add_function(wrap_pyfunction!(contract_schema, m)?)?;
    m.add_class::<PySimulation>()?;
    Ok(())
}
