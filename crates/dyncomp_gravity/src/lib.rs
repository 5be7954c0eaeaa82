//! Point-mass, spherical-harmonic and third-body gravity; gravity-gradient matrix; ICGEM .gfc reader.
//!
//! * [`GravityField`]: a static Earth field read from an ICGEM `.gfc` file, always held fully
//!   normalised (unnormalised files are converted on load).
//! * [`SphericalHarmonics`]: the full-field acceleration (central term included) and its
//!   gradient `d a / d r` in the Earth-fixed frame, by a Cartesian recursion of fully
//!   normalised solid harmonics that is regular at the poles.
//! * [`accel_point_mass`], [`gradient_point_mass`], [`accel_third_body`] (Battin's f(q) form),
//!   [`accel_third_body_direct`] (direct minus indirect, as JEOD's "original method").
//!
//! Units are SI throughout (m, s, m^3/s^2).

mod error;
mod gfc;
mod point;
mod sph;

pub use error::GravityError;
pub use gfc::{
    GravityField, Normalization, MAX_ABS_COEFFICIENT, MAX_C00_DEVIATION, SURFACE_GRAVITY_RANGE_MPS2,
};
pub use point::{
    accel_point_mass, accel_third_body, accel_third_body_direct, battin_f, gradient_point_mass,
    gradient_third_body,
};
pub use sph::SphericalHarmonics;
