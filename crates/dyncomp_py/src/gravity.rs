//! Bindings of the gravity area: .gfc reader, spherical harmonics, point mass, third body.

use std::path::PathBuf;

use dyncomp_gravity as g;
use dyncomp_math::{Mat3, Vec3};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::to_py_err;

/// A spherical-harmonic gravity model (full field, central term included) of a .gfc file
/// truncated to `degree` x `order`. Positions and results are Earth-fixed, SI units.
#[pyclass(name = "SphericalHarmonics", module = "dyncomp._core", frozen)]
pub struct PySphericalHarmonics {
    inner: g::SphericalHarmonics,
    name: String,
}

#[pymethods]
impl PySphericalHarmonics {
    #[new]
    fn new(path: PathBuf, degree: usize, order: usize) -> PyResult<Self> {
        let field = g::GravityField::from_gfc_file(&path).map_err(to_py_err)?;
        let inner = g::SphericalHarmonics::new(&field, degree, order).map_err(to_py_err)?;
        Ok(Self {
            inner,
            name: field.name,
        })
    }

    #[getter]
    fn name(&self) -> String {
        self.name.clone()
    }
    #[getter]
    fn degree(&self) -> usize {
        self.inner.degree()
    }
    #[getter]
    fn order(&self) -> usize {
        self.inner.order()
    }
    #[getter]
    fn mu_m3ps2(&self) -> f64 {
        self.inner.mu_m3ps2()
    }
    #[getter]
    fn r_ref_m(&self) -> f64 {
        self.inner.r_ref_m()
    }

    /// Acceleration [m/s^2] at `r_ecef` [m].
    fn accel(&self, r_ecef: Vec3) -> Vec3 {
        self.inner.accel_ecef(r_ecef)
    }

    /// (acceleration [m/s^2], gradient d a/d r [1/s^2] as 3x3 nested list) at `r_ecef` [m].
    fn accel_gradient(&self, r_ecef: Vec3) -> (Vec3, Mat3) {
        self.inner.accel_and_gradient_ecef(r_ecef)
    }

    /// Accelerations at many points (sequence of [x, y, z]).
    fn accel_many(&self, py: Python<'_>, points: Vec<Vec3>) -> Vec<Vec3> {
        py.allow_threads(|| points.iter().map(|&r| self.inner.accel_ecef(r)).collect())
    }

    /// (accelerations, gradients) at many points.
    fn accel_gradient_many(&self, py: Python<'_>, points: Vec<Vec3>) -> (Vec<Vec3>, Vec<Mat3>) {
        py.allow_threads(|| {
            points
                .iter()
                .map(|&r| self.inner.accel_and_gradient_ecef(r))
                .unzip()
        })
    }

    fn __repr__(&self) -> String {
        format!(
            "SphericalHarmonics({:?}, degree={}, order={})",
            self.name,
            self.inner.degree(),
            self.inner.order()
        )
    }
}

/// Run `f` on the model named by `path_or_handle` (a path, or a `SphericalHarmonics` whose
/// degree/order must equal the requested ones).
fn with_model<T>(
    path_or_handle: &Bound<'_, PyAny>,
    degree: usize,
    order: usize,
    f: impl FnOnce(&g::SphericalHarmonics) -> T,
) -> PyResult<T> {
    if let Ok(h) = path_or_handle.downcast::<PySphericalHarmonics>() {
        let m = &h.get().inner;
        if m.degree() != degree || m.order() != order {
            return Err(to_py_err(format!(
                "the SphericalHarmonics handle is {}x{}, but degree {degree} order {order} was \
                 requested: build a handle of that size or pass the .gfc path",
                m.degree(),
                m.order()
            )));
        }
        return Ok(f(m));
    }
    let path: PathBuf = path_or_handle.extract().map_err(|_| {
        to_py_err("expected a .gfc path (str or os.PathLike) or a dyncomp._core.SphericalHarmonics")
    })?;
    let field = g::GravityField::from_gfc_file(&path).map_err(to_py_err)?;
    let m = g::SphericalHarmonics::new(&field, degree, order).map_err(to_py_err)?;
    Ok(f(&m))
}

/// Read a .gfc file: header values and fully normalised C, S as (N+1)x(N+1) nested lists
/// (zero for m > n, and for an (n, m) the file does not list: `SphericalHarmonics` refuses
/// those at the degree and order it uses). N is bounded by the data (the reader refuses a
/// `max_degree` the data does not fill), so the lists are never larger than the file.
#[pyfunction]
fn load_gfc<'py>(py: Python<'py>, path: PathBuf) -> PyResult<Bound<'py, PyDict>> {
    let f = g::GravityField::from_gfc_file(&path).map_err(to_py_err)?;
    let n = f.max_degree;
    let mut c = vec![vec![0.0; n + 1]; n + 1];
    let mut s = vec![vec![0.0; n + 1]; n + 1];
    for i in 0..=n {
        for j in 0..=i {
            c[i][j] = f.c(i, j);
            s[i][j] = f.s(i, j);
        }
    }
    let d = PyDict::new(py);
    d.set_item("name", &f.name)?;
    d.set_item("mu_m3ps2", f.mu_m3ps2)?;
    d.set_item("r_ref_m", f.r_ref_m)?;
    d.set_item("max_degree", n)?;
    d.set_item("tide_system", &f.tide_system)?;
    d.set_item(
        "norm_in_file",
        match f.norm_in_file {
            g::Normalization::FullyNormalized => "fully_normalized",
            g::Normalization::Unnormalized => "unnormalized",
        },
    )?;
    d.set_item("c", c)?;
    d.set_item("s", s)?;
    Ok(d)
}

/// Full-field acceleration [m/s^2] at `r_ecef` [m].
#[pyfunction]
fn sph_accel(
    path_or_handle: &Bound<'_, PyAny>,
    degree: usize,
    order: usize,
    r_ecef: Vec3,
) -> PyResult<Vec3> {
    with_model(path_or_handle, degree, order, |m| m.accel_ecef(r_ecef))
}

/// (acceleration, gradient) at `r_ecef`.
#[pyfunction]
fn sph_accel_gradient(
    path_or_handle: &Bound<'_, PyAny>,
    degree: usize,
    order: usize,
    r_ecef: Vec3,
) -> PyResult<(Vec3, Mat3)> {
    with_model(path_or_handle, degree, order, |m| {
        m.accel_and_gradient_ecef(r_ecef)
    })
}

/// Accelerations at many points.
#[pyfunction]
fn sph_accel_many(
    path_or_handle: &Bound<'_, PyAny>,
    degree: usize,
    order: usize,
    points: Vec<Vec3>,
) -> PyResult<Vec<Vec3>> {
    with_model(path_or_handle, degree, order, |m| {
        points.iter().map(|&r| m.accel_ecef(r)).collect()
    })
}

/// (accelerations, gradients) at many points.
#[pyfunction]
fn sph_accel_gradient_many(
    path_or_handle: &Bound<'_, PyAny>,
    degree: usize,
    order: usize,
    points: Vec<Vec3>,
) -> PyResult<(Vec<Vec3>, Vec<Mat3>)> {
    with_model(path_or_handle, degree, order, |m| {
        points.iter().map(|&r| m.accel_and_gradient_ecef(r)).unzip()
    })
}

/// Point-mass acceleration -mu r/|r|^3.
#[pyfunction]
fn accel_point_mass(r: Vec3, mu: f64) -> Vec3 {
    g::accel_point_mass(r, mu)
}

/// Point-mass gradient mu/r^5 (3 r r^T - r^2 I).
#[pyfunction]
fn gradient_point_mass(r: Vec3, mu: f64) -> Mat3 {
    g::gradient_point_mass(r, mu)
}

/// Third-body perturbation (Battin f(q) form), positions relative to the central body.
#[pyfunction]
fn accel_third_body(r_vehicle: Vec3, r_body: Vec3, mu_body: f64) -> Vec3 {
    g::accel_third_body(r_vehicle, r_body, mu_body)
}

/// Third-body perturbation by direct subtraction (direct minus indirect term).
#[pyfunction]
fn accel_third_body_direct(r_vehicle: Vec3, r_body: Vec3, mu_body: f64) -> Vec3 {
    g::accel_third_body_direct(r_vehicle, r_body, mu_body)
}

/// Third-body gravity gradient mu/|d|^5 (3 d d^T - d^2 I), d = r_vehicle - r_body.
#[pyfunction]
fn gradient_third_body(r_vehicle: Vec3, r_body: Vec3, mu_body: f64) -> Mat3 {
    g::gradient_third_body(r_vehicle, r_body, mu_body)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    // The .gfc plausibility limits, for the catalogue's header check (one source of truth).
    m.add(
        "GFC_SURFACE_GRAVITY_RANGE_MPS2",
        g::SURFACE_GRAVITY_RANGE_MPS2,
    )?;
    m.add("GFC_MAX_ABS_COEFFICIENT", g::MAX_ABS_COEFFICIENT)?;
    m.add("GFC_MAX_C00_DEVIATION", g::MAX_C00_DEVIATION)?;
    m.add_class::<PySphericalHarmonics>()?;
    m.add_function(wrap_pyfunction!(load_gfc, m)?)?;
    m.add_function(wrap_pyfunction!(sph_accel, m)?)?;
    m.add_function(wrap_pyfunction!(sph_accel_gradient, m)?)?;
    m.add_function(wrap_pyfunction!(sph_accel_many, m)?)?;
    m.add_function(wrap_pyfunction!(sph_accel_gradient_many, m)?)?;
    m.add_function(wrap_pyfunction!(accel_point_mass, m)?)?;
    m.add_function(wrap_pyfunction!(gradient_point_mass, m)?)?;
    m.add_function(wrap_pyfunction!(accel_third_body, m)?)?;
    m.add_function(wrap_pyfunction!(accel_third_body_direct, m)?)?;
    m.add_function(wrap_pyfunction!(gradient_third_body, m)?)?;
    Ok(())
}
