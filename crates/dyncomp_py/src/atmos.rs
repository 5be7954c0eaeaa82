//! Bindings of the atmos area: MET V2.0 (`dyncomp_atmos`).

use dyncomp_atmos::{
    met_atmosphere_with, GeomagneticIndex, MetFlavor, MetInputs, MetOptions, MetOutput,
};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::to_py_err;

/// Output keys, in the order of `MetOutput`'s fields (SI units).
const KEYS: [&str; 19] = [
    "density_kgpm3",
    "log10_density",
    "temperature_k",
    "exospheric_temp_k",
    "mean_molecular_weight",
    "pressure_pa",
    "n_n2_m3",
    "n_o2_m3",
    "n_o_m3",
    "n_ar_m3",
    "n_he_m3",
    "n_h_m3",
    "gravity_mps2",
    "ratio_specific_heats",
    "pressure_scale_height_m",
    "cp",
    "cv",
    "solar_declination_rad",
    "solar_hour_angle_rad",
];

fn values(o: &MetOutput) -> [f64; 19] {
    [
        o.density_kgpm3,
        o.log10_density,
        o.temperature_k,
        o.exospheric_temp_k,
        o.mean_molecular_weight,
        o.pressure_pa,
        o.n_n2_m3,
        o.n_o2_m3,
        o.n_o_m3,
        o.n_ar_m3,
        o.n_he_m3,
        o.n_h_m3,
        o.gravity_mps2,
        o.ratio_specific_heats,
        o.pressure_scale_height_m,
        o.cp,
        o.cv,
        o.sun.declination_rad,
        o.sun.hour_angle_rad,
    ]
}

fn options(flavor: &str, index: &str) -> PyResult<MetOptions> {
    let flavor = match flavor {
        "jeod" => MetFlavor::Jeod,
        "tm" => MetFlavor::TmV2,
        other => {
            return Err(to_py_err(format!(
                "unknown MET flavor {other:?}: use \"jeod\" (JEOD parity) or \"tm\" (TM-2002-211786 as printed)"
            )))
        }
    };
    let index = match index {
        "ap" => GeomagneticIndex::Ap,
        "kp" => GeomagneticIndex::Kp,
        other => {
            return Err(to_py_err(format!(
                "unknown geomagnetic index type {other:?}: use \"ap\" or \"kp\""
            )))
        }
    };
    Ok(MetOptions {
        flavor,
        index,
        extrapolate_above_top: false,
    })
}

/// MET V2.0 at one point: geodetic altitude [m], geodetic latitude [rad], east longitude
/// [rad], UTC truncated Julian date [d], F10.7, its 162-day average, ap (or Kp).
/// Returns a dict of SI outputs (density_kgpm3, temperature_k, exospheric_temp_k, ...).
#[pyfunction]
#[pyo3(signature = (alt_m, lat_rad, lon_rad, tjt_utc, f107, f107_avg, ap, flavor = "jeod", index = "ap"))]
fn met_atmosphere<'py>(
    py: Python<'py>,
    alt_m: f64,
    lat_rad: f64,
    lon_rad: f64,
    tjt_utc: f64,
    f107: f64,
    f107_avg: f64,
    ap: f64,
    flavor: &str,
    index: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let opt = options(flavor, index)?;
    let inp = MetInputs {
        alt_geodetic_m: alt_m,
        lat_geodetic_rad: lat_rad,
        lon_rad,
        tjt_utc,
        f107,
        f107_avg,
        ap,
    };
    let o = met_atmosphere_with(&inp, opt).map_err(to_py_err)?;
    let d = PyDict::new(py);
    for (k, v) in KEYS.iter().zip(values(&o)) {
        d.set_item(*k, v)?;
    }
    Ok(d)
}

/// Vectorised MET V2.0: sequences of altitude [m], latitude [rad], longitude [rad] and
/// UTC TJT [d] (each of length N or 1, broadcast), scalar solar/geomagnetic indices.
/// Returns a dict of lists of length N with the keys of `met_atmosphere`.
#[pyfunction]
#[pyo3(signature = (alt_m, lat_rad, lon_rad, tjt_utc, f107, f107_avg, ap, flavor = "jeod", index = "ap"))]
fn met_atmosphere_vec<'py>(
    py: Python<'py>,
    alt_m: Vec<f64>,
    lat_rad: Vec<f64>,
    lon_rad: Vec<f64>,
    tjt_utc: Vec<f64>,
    f107: f64,
    f107_avg: f64,
    ap: f64,
    flavor: &str,
    index: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let opt = options(flavor, index)?;
    let n = [alt_m.len(), lat_rad.len(), lon_rad.len(), tjt_utc.len()]
        .into_iter()
        .max()
        .unwrap_or(0);
    for (name, len) in [
        ("alt_m", alt_m.len()),
        ("lat_rad", lat_rad.len()),
        ("lon_rad", lon_rad.len()),
        ("tjt_utc", tjt_utc.len()),
    ] {
        if len != n && len != 1 {
            return Err(to_py_err(format!(
                "{name} has length {len}; every array must have length {n} or 1"
            )));
        }
    }
    let at = |v: &Vec<f64>, i: usize| if v.len() == 1 { v[0] } else { v[i] };
    let mut cols: Vec<Vec<f64>> = (0..KEYS.len()).map(|_| Vec::with_capacity(n)).collect();
    let result: Result<(), String> = py.allow_threads(|| {
        for i in 0..n {
            let inp = MetInputs {
                alt_geodetic_m: at(&alt_m, i),
                lat_geodetic_rad: at(&lat_rad, i),
                lon_rad: at(&lon_rad, i),
                tjt_utc: at(&tjt_utc, i),
                f107,
                f107_avg,
                ap,
            };
            let o = met_atmosphere_with(&inp, opt).map_err(|e| format!("element {i}: {e}"))?;
            for (c, v) in cols.iter_mut().zip(values(&o)) {
                c.push(v);
            }
        }
        Ok(())
    });
    result.map_err(to_py_err)?;
    let d = PyDict::new(py);
    for (k, c) in KEYS.iter().zip(cols) {
        d.set_item(*k, c)?;
    }
    Ok(d)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(met_atmosphere, m)?)?;
    m.add_function(wrap_pyfunction!(met_atmosphere_vec, m)?)?;
    Ok(())
}
