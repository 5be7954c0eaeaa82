//! `OrientationInterp` (P N and GAST interpolated in fixed windows) against the exact
//! IAU-76/80 evaluation at every test time: windows of 60-3600 s over the 8-h SIM_dyncomp
//! run, with and without polar motion, times dense inside windows and on their edges.
//! Required: <= 1e-15 rad on every element of P N (direction cosines: an element error
//! bounds the angle). GAST and the full matrix: the exact IAU-82 GMST itself carries
//! ~1e-14 rad of rounding at this epoch (its 7.5e5-s sum), which the nodes pass on; the test
//! measures a lower bound of that noise (third differences at 1 s) and requires the
//! interpolant to stay within 1e-15 rad plus 4 times it (the nodes' rounding reaches the
//! interpolant amplified by the Lebesgue constant of 6 Chebyshev nodes, ~2.2, plus the
//! exact value's own rounding at the test time).

use dyncomp_frames::{earth_orientation, EarthOrientation, OrientationInterp};
use dyncomp_math::Mat3;
use dyncomp_time::TimeModel;
use std::f64::consts::{PI, TAU};

fn max_elem_diff(a: &Mat3, b: &Mat3) -> f64 {
    let mut m = 0.0f64;
    for i in 0..3 {
        for j in 0..3 {
            m = m.max((a[i][j] - b[i][j]).abs());
        }
    }
    m
}

#[test]
fn interpolated_orientation_matches_exact_within_1e_15_rad() {
    let tm = TimeModel::sim_dyncomp();
    for polar in [None, Some([0.25e-6, 1.7e-6])] {
        let exact = |t: f64| -> Result<EarthOrientation, ()> {
            Ok(earth_orientation(tm.jd_tt(t), tm.jd_ut1(t), polar))
        };
        for window in [60.0, 120.0, 300.0, 600.0, 1800.0, 3600.0] {
            let mut interp = OrientationInterp::new(0.0, window);
            let (mut e_gast, mut e_np, mut e_t) = (0.0f64, 0.0f64, 0.0f64);
            let mut noise_gast = 0.0f64;
            let mut n = 0;
            let mut times: Vec<f64> = (0..20000).map(|k| 1.44 * k as f64 + 0.013).collect();
            // Window edges: just before, at and just after a window start.
            for k in 1..40 {
                let b = window * k as f64 * 7.0;
                times.extend([b - 1e-6, b, b + 1e-6]);
            }
            times.retain(|t| (0.0..=28800.0).contains(t));
            for &t in &times {
                let a = interp.at(t, exact).unwrap();
                let x = exact(t).unwrap();
                let dg = (a.gast - x.gast + PI).rem_euclid(TAU) - PI;
                e_gast = e_gast.max(dg.abs());
                e_np = e_np.max(max_elem_diff(&a.np, &dyncomp_math::mat_mul(&x.n, &x.p)));
                e_t = e_t.max(max_elem_diff(&a.t_j2000_to_ecef, &x.t_j2000_to_ecef));
                // The exact evaluation's own rounding: its third difference at 1-s spacing
                // (the true one is ~1e-24 rad) is at most 8 times its largest rounding error.
                let g = |k: f64| exact(t + k).unwrap().gast;
                let d3 = (g(3.0) - 3.0 * g(2.0) + 3.0 * g(1.0) - g(0.0) + PI).rem_euclid(TAU) - PI;
                noise_gast = noise_gast.max(d3.abs() / 8.0);
                n += 1;
            }
            println!(
                "window {window:>5} s, polar {:>5}: {n} times, max |dGAST| {e_gast:.2e} rad, \
                 max |d(NP)| {e_np:.2e}, max |dT| {e_t:.2e}; exact GAST's rounding \
                 >= {noise_gast:.2e}",
                polar.is_some()
            );
            assert!(
                noise_gast > 0.0,
                "the noise probe found no rounding: it probes nothing"
            );
            assert!(
                e_np <= 1e-15
                    && e_gast <= 1e-15 + 4.0 * noise_gast
                    && e_t <= 1e-15 + 4.0 * noise_gast,
                "window {window} s: GAST {e_gast:e}, NP {e_np:e}, T {e_t:e}"
            );
        }
    }
}
