//! Bindings of the ephem area: DE405 geocentric Sun and Moon.

use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::{Arc, Mutex, OnceLock};

use dyncomp_ephem::De405;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::to_py_err;

/// Loaded ephemerides by directory (loading reads ~25 MB; do it once per process).
fn cached(dir: &str) -> Result<Arc<De405>, dyncomp_ephem::EphemError> {
    static CACHE: OnceLock<Mutex<HashMap<PathBuf, Arc<De405>>>> = OnceLock::new();
    let key = PathBuf::from(dir);
    let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
    if let Some(e) = cache.lock().unwrap_or_else(|p| p.into_inner()).get(&key) {
        return Ok(e.clone());
    }
    let e = Arc::new(De405::from_dir(&key)?);
    cache
        .lock()
        .unwrap_or_else(|p| p.into_inner())
        .insert(key, e.clone());
    Ok(e)
}

/// A float or a sequence of floats (e.g. a 1-D numpy array).
#[derive(FromPyObject)]
enum Dates {
    One(f64),
    Many(Vec<f64>),
}

/// Geocentric DE405 Sun and Moon, ICRF/J2000 axes, at TT Julian dates `jd_tt1 + jd_tt2`.
///
/// `jd_tt1`, `jd_tt2`: floats or 1-D arrays (an array and a float broadcast). Returns a dict
/// with `r_sun_m`, `v_sun_mps`, `r_moon_m`, `v_moon_mps`, each a 3-list for scalar dates or
/// an n-list of 3-lists for arrays, plus `emrat` and `au_m` from the file header.
#[pyfunction]
#[pyo3(signature = (dir, jd_tt1, jd_tt2=Dates::One(0.0)))]
fn de405_sun_moon<'py>(
    py: Python<'py>,
    dir: &str,
    jd_tt1: Dates,
    jd_tt2: Dates,
) -> PyResult<Bound<'py, PyDict>> {
    let eph = cached(dir).map_err(to_py_err)?;
    let d = PyDict::new(py);
    d.set_item("emrat", eph.emrat())?;
    d.set_item("au_m", eph.au_m())?;
    let (a, b, scalar) = match (jd_tt1, jd_tt2) {
        (Dates::One(a), Dates::One(b)) => (vec![a], vec![b], true),
        (Dates::Many(a), Dates::One(b)) => {
            let n = a.len();
            (a, vec![b; n], false)
        }
        (Dates::One(a), Dates::Many(b)) => (vec![a; b.len()], b, false),
        (Dates::Many(a), Dates::Many(b)) => {
            if a.len() != b.len() {
                return Err(pyo3::exceptions::PyValueError::new_err(format!(
                    "jd_tt1 has {} dates but jd_tt2 has {}",
                    a.len(),
                    b.len()
                )));
            }
            (a, b, false)
        }
    };
    let n = a.len();
    let mut r_sun = Vec::with_capacity(n);
    let mut v_sun = Vec::with_capacity(n);
    let mut r_moon = Vec::with_capacity(n);
    let mut v_moon = Vec::with_capacity(n);
    for (x, y) in a.iter().zip(&b) {
        let s = eph.sun_moon_geocentric_j2000((*x, *y)).map_err(to_py_err)?;
        r_sun.push(s.r_sun_m);
        v_sun.push(s.v_sun_mps);
        r_moon.push(s.r_moon_m);
        v_moon.push(s.v_moon_mps);
    }
    if scalar {
        d.set_item("r_sun_m", r_sun[0])?;
        d.set_item("v_sun_mps", v_sun[0])?;
        d.set_item("r_moon_m", r_moon[0])?;
        d.set_item("v_moon_mps", v_moon[0])?;
    } else {
        d.set_item("r_sun_m", r_sun)?;
        d.set_item("v_sun_mps", v_sun)?;
        d.set_item("r_moon_m", r_moon)?;
        d.set_item("v_moon_mps", v_moon)?;
    }
    Ok(d)
}

/// Covered span (first JD, last JD) of the DE405 files in `dir`.
#[pyfunction]
fn de405_span(dir: &str) -> PyResult<(f64, f64)> {
    Ok(cached(dir).map_err(to_py_err)?.jd_span())
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(de405_sun_moon, m)?)?;
    m.add_function(wrap_pyfunction!(de405_span, m)?)?;
    Ok(())
}
