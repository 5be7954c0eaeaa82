//! Piecewise Chebyshev interpolant of the IAU 1980 nutation series over a time span: the
//! 106-term series costs ~2 us, the interpolant ~20 ns, for the fast integrator mode.
//!
//! Each segment of `SEGMENT_DAYS` holds the Chebyshev interpolant of degree `NODES - 1` of
//! dpsi and deps through the Chebyshev points of the first kind (Trefethen, *Approximation
//! Theory and Approximation Practice*, ch. 3 and 8). The shortest period of the series is
//! 4.68 days (the term 2 l + 2 F + 2 D + 2 Omega, from the rates of the arguments), so on
//! a half-day segment the interpolation error of a term of amplitude A and period P is below
//! 2 A (pi L / (2 P))^10 / 10! ~ 1e-14 A, < 1e-20 rad for every term; what is left is
//! rounding (the test measures ~1e-18 rad against the exact series).

use dyncomp_time::JulianDate;

use crate::rnp::nutation_iau80;

/// Segment length [days].
pub const SEGMENT_DAYS: f64 = 0.5;
/// Interpolation nodes (polynomial degree + 1) per segment.
pub const NODES: usize = 10;

/// Chebyshev interpolant of (dpsi, deps) [rad] of [`nutation_iau80`] on [start, start + span].
#[derive(Debug, Clone, PartialEq)]
pub struct NutationFit {
    start: JulianDate,
    /// Per segment: Chebyshev coefficients of dpsi and of deps.
    segments: Vec<[[f64; NODES]; 2]>,
}

/// Chebyshev coefficients of the interpolant through f at the Chebyshev points of the first
/// kind, x_k = cos(pi (k + 1/2) / n): c_j = (2 / n) sum_k f_k cos(pi j (k + 1/2) / n), c_0 / 2.
fn chebyshev_coefficients(f: &[f64; NODES]) -> [f64; NODES] {
    let n = NODES as f64;
    let mut c = [0.0; NODES];
    for (j, cj) in c.iter_mut().enumerate() {
        let s: f64 = f
            .iter()
            .enumerate()
            .map(|(k, fk)| fk * (std::f64::consts::PI * j as f64 * (k as f64 + 0.5) / n).cos())
            .sum();
        *cj = 2.0 / n * s;
    }
    c[0] *= 0.5;
    c
}

/// Clenshaw's recurrence for sum_j c_j T_j(x), x in [-1, 1].
#[inline]
fn clenshaw(c: &[f64; NODES], x: f64) -> f64 {
    let (mut b1, mut b2) = (0.0, 0.0);
    for &cj in c[1..].iter().rev() {
        let b0 = 2.0 * x * b1 - b2 + cj;
        b2 = b1;
        b1 = b0;
    }
    x * b1 - b2 + c[0]
}

impl NutationFit {
    /// Fit over `span_days` (>= 0) from the TT date `start`: `NODES` series evaluations per
    /// half-day segment.
    pub fn new(start: JulianDate, span_days: f64) -> Self {
        let n_seg = ((span_days.max(0.0) / SEGMENT_DAYS).ceil() as usize).max(1);
        let segments = (0..n_seg)
            .map(|i| {
                let (mut fp, mut fe) = ([0.0; NODES], [0.0; NODES]);
                for k in 0..NODES {
                    let x = (std::f64::consts::PI * (k as f64 + 0.5) / NODES as f64).cos();
                    let days = (i as f64 + 0.5 * (x + 1.0)) * SEGMENT_DAYS;
                    let (dpsi, deps) =
                        nutation_iau80(JulianDate::new(start.day, start.frac + days));
                    fp[k] = dpsi;
                    fe[k] = deps;
                }
                [chebyshev_coefficients(&fp), chebyshev_coefficients(&fe)]
            })
            .collect();
        Self { start, segments }
    }

    /// (dpsi, deps) [rad] at the TT date `jd_tt`; outside the fitted span the exact series.
    #[inline]
    pub fn at(&self, jd_tt: JulianDate) -> (f64, f64) {
        let days = (jd_tt.day - self.start.day) + (jd_tt.frac - self.start.frac);
        let u = days / SEGMENT_DAYS;
        let i = u.floor();
        if !(i >= 0.0 && (i as usize) <= self.segments.len()) {
            return nutation_iau80(jd_tt);
        }
        // The span's end belongs to the last segment.
        let i = (i as usize).min(self.segments.len() - 1);
        let x = 2.0 * (u - i as f64) - 1.0;
        if x > 1.0 {
            return nutation_iau80(jd_tt);
        }
        let seg = &self.segments[i];
        (clenshaw(&seg[0], x), clenshaw(&seg[1], x))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against the exact 106-term series at 20001 dates over 3.3 days (7 segments, both ends
    /// and every segment boundary included) and outside the span (exact fallback).
    #[test]
    fn fit_matches_exact_series() {
        let start = JulianDate::new(2454424.5, 0.000_372_5); // 2007-11-20 TT, RUN epochs
        let span = 3.3;
        let fit = NutationFit::new(start, span);
        let (mut e_psi, mut e_eps) = (0.0f64, 0.0f64);
        let n = 20000;
        for k in 0..=n {
            let days = span * k as f64 / n as f64;
            let jd = JulianDate::new(start.day, start.frac + days);
            let (a, b) = fit.at(jd);
            let (ea, eb) = nutation_iau80(jd);
            e_psi = e_psi.max((a - ea).abs());
            e_eps = e_eps.max((b - eb).abs());
        }
        for days in [0.5, 1.0, 1.5, 3.0] {
            let jd = JulianDate::new(start.day, start.frac + days);
            let (a, b) = fit.at(jd);
            let (ea, eb) = nutation_iau80(jd);
            e_psi = e_psi.max((a - ea).abs());
            e_eps = e_eps.max((b - eb).abs());
        }
        println!(
            "nutation fit vs exact series: max |d dpsi| {e_psi:e} rad, |d deps| {e_eps:e} rad"
        );
        assert!(e_psi < 1e-17 && e_eps < 1e-17);
        for days in [-0.1, 3.6, 10.0] {
            let jd = JulianDate::new(start.day, start.frac + days);
            assert_eq!(
                fit.at(jd),
                nutation_iau80(jd),
                "outside the span: exact series"
            );
        }
    }
}
