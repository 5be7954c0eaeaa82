//! ns per evaluation of the exact IAU-76/80 Earth orientation and of `OrientationInterp`
//! (600-s and 60-s windows, window fits included) over an 8-h run sampled like the fast
//! integrator (5,761 evaluations), best of several interleaved rounds, and their ratio.
//!
//! `cargo run --release -p dyncomp_frames --example orientation_bench [-- ROUNDS]`

use dyncomp_frames::{
    earth_orientation, earth_orientation_with_nutation, NutationFit, OrientationInterp,
};
use dyncomp_time::TimeModel;
use std::hint::black_box;
use std::time::Instant;

fn main() {
    let rounds: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(15);
    let tm = TimeModel::sim_dyncomp();
    let n = 5761;
    let times: Vec<f64> = (0..n).map(|k| 28800.0 * k as f64 / n as f64).collect();
    let exact =
        |t: f64| -> Result<_, ()> { Ok(earth_orientation(tm.jd_tt(t), tm.jd_ut1(t), None)) };
    // The fast mode's exact path today: the nutation from its Chebyshev fit.
    let fit = NutationFit::new(tm.jd_tt(0.0), 28800.0 / 86400.0 + 0.01);
    let exact_fit = |t: f64| -> Result<_, ()> {
        let tt = tm.jd_tt(t);
        let (dpsi, deps) = fit.at(tt);
        Ok(earth_orientation_with_nutation(
            tt,
            tm.jd_ut1(t),
            None,
            dpsi,
            deps,
        ))
    };
    let time = |f: &mut dyn FnMut(f64) -> f64| {
        let t0 = Instant::now();
        let mut acc = 0.0;
        for &t in &times {
            acc += f(black_box(t));
        }
        black_box(acc);
        t0.elapsed().as_nanos() as f64 / n as f64
    };
    let (mut b_exact, mut b600, mut b60) = (f64::INFINITY, f64::INFINITY, f64::INFINITY);
    let (mut b_fit, mut b600f) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..rounds {
        b_exact = b_exact.min(time(&mut |t| exact(t).unwrap().t_j2000_to_ecef[0][1]));
        b_fit = b_fit.min(time(&mut |t| exact_fit(t).unwrap().t_j2000_to_ecef[0][1]));
        let mut w = OrientationInterp::new(0.0, 600.0);
        b600f = b600f.min(time(&mut |t| {
            w.at(t, exact_fit).unwrap().t_j2000_to_ecef[0][1]
        }));
        let mut w600 = OrientationInterp::new(0.0, 600.0);
        b600 = b600.min(time(&mut |t| {
            w600.at(t, exact).unwrap().t_j2000_to_ecef[0][1]
        }));
        let mut w60 = OrientationInterp::new(0.0, 60.0);
        b60 = b60.min(time(&mut |t| {
            w60.at(t, exact).unwrap().t_j2000_to_ecef[0][1]
        }));
    }
    println!("Earth orientation ns per evaluation, best of {rounds} ({n} evaluations in 8 h)");
    println!("exact earth_orientation             {b_exact:>8.1}");
    println!(
        "OrientationInterp, 600-s windows    {b600:>8.1}   ratio {:.2}",
        b_exact / b600
    );
    println!(
        "OrientationInterp,  60-s windows    {b60:>8.1}   ratio {:.2}",
        b_exact / b60
    );
    println!("with NutationFit (fast mode today)  {b_fit:>8.1}");
    println!(
        "OrientationInterp over it, 600 s    {b600f:>8.1}   ratio {:.2}",
        b_fit / b600f
    );
}
