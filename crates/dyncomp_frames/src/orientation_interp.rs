//! Earth orientation interpolated within fixed time windows, for the fast integrator mode:
//! the exact IAU-76/80 orientation (or any other, supplied by the caller) is evaluated at the
//! `ORIENTATION_NODES` Chebyshev points of a window, and P N (9 elements) and GAST are
//! interpolated there (Chebyshev interpolation, Trefethen ATAP ch. 8); R3(GAST), the polar
//! matrix and the product are then formed exactly. The windows are fixed in time
//! ([`dyncomp_math::cheb::Windowed`]), so a result depends on the time only. Measured
//! against the exact evaluation in `tests/orientation_interp.rs` (<= 1e-15 rad required).

use dyncomp_math::cheb::Windowed;
use dyncomp_math::{mat_mul, rot3, Mat3};

use crate::rnp::{wrap_two_pi, EarthOrientation};

/// Chebyshev nodes per window: over 600 s the neglected degree-6 term of P N (nutation,
/// shortest period 4.68 d) and of GAST (a cubic in UT1 plus the equation of the equinoxes)
/// is far below 1e-18 rad; what is left is rounding.
pub const ORIENTATION_NODES: usize = 6;

/// Interpolated Earth orientation at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrientationAt {
    /// Nutation times precession, J2000 -> true of date.
    pub np: Mat3,
    /// Greenwich apparent sidereal time [rad, 0..2pi).
    pub gast: f64,
    /// J2000 -> Earth-fixed: W R3(GAST) N P.
    pub t_j2000_to_ecef: Mat3,
}

/// P N and GAST of an exact orientation as 10 numbers, GAST continued from `gast_ref`
/// (within pi of it) so that no window sees the 2 pi wrap.
fn pack(eo: &EarthOrientation, gast_ref: Option<f64>) -> [f64; 10] {
    let np = mat_mul(&eo.n, &eo.p);
    let mut g = eo.gast;
    if let Some(r) = gast_ref {
        g -= std::f64::consts::TAU * ((g - r) / std::f64::consts::TAU).round();
    }
    let mut v = [0.0; 10];
    for i in 0..3 {
        for j in 0..3 {
            v[3 * i + j] = np[i][j];
        }
    }
    v[9] = g;
    v
}

/// Earth orientation interpolated in fixed windows of simulation time (seconds from the
/// caller's origin, e.g. the run's epoch); see the module doc.
#[derive(Debug, Clone, PartialEq)]
pub struct OrientationInterp {
    windows: Windowed<ORIENTATION_NODES, 10>,
    /// Polar-motion matrix of the last exact evaluation (None when it is the identity).
    w: Option<Mat3>,
}

impl OrientationInterp {
    /// Windows of `window_s` seconds (60-3600 s measured) starting at `origin_s`.
    pub fn new(origin_s: f64, window_s: f64) -> Self {
        Self {
            windows: Windowed::new(origin_s, window_s),
            w: None,
        }
    }

    /// The orientation at `t_s`, interpolated in its window; `exact(t)` gives the exact
    /// orientation at time t [s] and is called `ORIENTATION_NODES` times per new window.
    /// The polar-motion matrix is taken from the exact evaluations (constant in time).
    pub fn at<E>(
        &mut self,
        t_s: f64,
        mut exact: impl FnMut(f64) -> Result<EarthOrientation, E>,
    ) -> Result<OrientationAt, E> {
        let mut gast_ref = None;
        let mut w = self.w;
        let v = self.windows.eval(t_s, |t| {
            let eo = exact(t)?;
            let v = pack(&eo, gast_ref);
            gast_ref.get_or_insert(v[9]);
            w = (eo.w != dyncomp_math::IDENTITY).then_some(eo.w);
            Ok(v)
        })?;
        self.w = w;
        let np = [[v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]]];
        let gast = wrap_two_pi(v[9]);
        let rnp = mat_mul(&rot3(gast), &np);
        let t_j2000_to_ecef = match &self.w {
            Some(w) => mat_mul(w, &rnp),
            None => rnp,
        };
        Ok(OrientationAt {
            np,
            gast,
            t_j2000_to_ecef,
        })
    }
}
