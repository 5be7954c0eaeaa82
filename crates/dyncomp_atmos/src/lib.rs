//! MET V2.0 (Marshall Engineering Thermosphere) atmosphere.
//!
//! The model is written from J.K. Owens, "NASA Marshall Engineering Thermosphere
//! Model - Version 2.0", NASA/TM-2002-211786 (2002), cited below as "TM" with its section,
//! equation and table numbers. Where JEOD's implementation (the reference federate this
//! project compares against) makes a different choice than the TM, the choice is a
//! [`MetFlavor`] switch; the default [`MetFlavor::Jeod`] reproduces JEOD's logged rows.
//! See `docs/models/atmosphere.md` for what differs and how it was established.

mod met;

pub use met::{
    met_atmosphere, met_atmosphere_cached, met_atmosphere_fast, met_atmosphere_with,
    met_temperature_profile_k, GeomagneticIndex, MetCache, MetFastCache, MetFlavor, MetInputs,
    MetOptions, MetOutput, SolarAngles, MET_TOP_ALTITUDE_M,
};

/// The one error type of the atmosphere crate.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AtmosError {
    /// An input lies outside the range the MET model is defined for (TM table 1).
    #[error(
        "MET input `{name}` = {value} {unit} is outside the model range [{min}, {max}] {unit} \
         (NASA/TM-2002-211786 table 1)"
    )]
    OutOfRange {
        name: &'static str,
        value: f64,
        min: f64,
        max: f64,
        unit: &'static str,
    },
    /// An input is NaN or infinite.
    #[error("MET input `{name}` is not a finite number ({value}); pass a finite value")]
    NotFinite { name: &'static str, value: f64 },
}
