//! Geocentric Sun and Moon positions interpolated within fixed time windows, for the fast
//! integrator mode: DE405 (or any caller-supplied exact evaluation) at the `SUN_MOON_NODES`
//! Chebyshev points of a window, Chebyshev interpolation of the six coordinates held as
//! offsets from their node-0 values ([`dyncomp_math::cheb::Fit`]; Trefethen ATAP ch. 8).
//! Over 600 s the neglected degree-8 term is ~(300 s n)^8 r / (2^7 8!) with the Moon's
//! n = 2.7e-6 rad/s: < 1e-15 m. Measured in `tests/sun_moon_interp.rs`.

use dyncomp_math::cheb::Windowed;
use dyncomp_math::Vec3;

/// Chebyshev nodes per window.
pub const SUN_MOON_NODES: usize = 8;

/// Sun and Moon positions interpolated in fixed windows of simulation time (seconds from
/// the caller's origin); see the module doc.
#[derive(Debug, Clone, PartialEq)]
pub struct SunMoonInterp {
    windows: Windowed<SUN_MOON_NODES, 6>,
}

impl SunMoonInterp {
    /// Windows of `window_s` seconds (60-3600 s measured) starting at `origin_s`.
    pub fn new(origin_s: f64, window_s: f64) -> Self {
        Self {
            windows: Windowed::new(origin_s, window_s),
        }
    }

    /// (r_sun_m, r_moon_m) at `t_s`, interpolated in its window; `exact(t)` gives the exact
    /// positions at time t [s] (e.g. `De405::sun_moon_positions_geocentric_j2000` of the
    /// TT date of t) and is called `SUN_MOON_NODES` times per new window.
    pub fn positions<E>(
        &mut self,
        t_s: f64,
        mut exact: impl FnMut(f64) -> Result<(Vec3, Vec3), E>,
    ) -> Result<(Vec3, Vec3), E> {
        let v = self.windows.eval(t_s, |t| {
            let (s, m) = exact(t)?;
            Ok([s[0], s[1], s[2], m[0], m[1], m[2]])
        })?;
        Ok(([v[0], v[1], v[2]], [v[3], v[4], v[5]]))
    }
}
