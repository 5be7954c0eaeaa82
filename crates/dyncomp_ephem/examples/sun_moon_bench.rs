//! ns per evaluation of the exact DE405 geocentric Sun and Moon positions and of
//! `SunMoonInterp` (600-s and 60-s windows, window fits included) over an 8-h run sampled
//! like the fast integrator (5,761 evaluations), best of interleaved rounds, and the ratio.
//!
//! `DYNCOMP_DE405_DIR=<de405 package folder> cargo run --release -p dyncomp_ephem --example sun_moon_bench`

use dyncomp_ephem::{De405, SunMoonInterp};
use dyncomp_time::TimeModel;
use std::hint::black_box;
use std::time::Instant;

fn main() {
    let dir = std::env::var("DYNCOMP_DE405_DIR")
        .expect("set DYNCOMP_DE405_DIR to the `de405` Python package folder");
    let de = De405::from_dir(dir).expect("DE405 data");
    let rounds = 15;
    let tm = TimeModel::sim_dyncomp();
    let n = 5761;
    let times: Vec<f64> = (0..n).map(|k| 28800.0 * k as f64 / n as f64).collect();
    let exact = |t: f64| {
        let jd = tm.jd_tt(t);
        de.sun_moon_positions_geocentric_j2000((jd.day, jd.frac))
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
    for _ in 0..rounds {
        b_exact = b_exact.min(time(&mut |t| exact(t).unwrap().1[0]));
        let mut w600 = SunMoonInterp::new(0.0, 600.0);
        b600 = b600.min(time(&mut |t| w600.positions(t, exact).unwrap().1[0]));
        let mut w60 = SunMoonInterp::new(0.0, 60.0);
        b60 = b60.min(time(&mut |t| w60.positions(t, exact).unwrap().1[0]));
    }
    println!("Sun + Moon positions ns per evaluation, best of {rounds} ({n} evaluations in 8 h)");
    println!("exact De405 positions            {b_exact:>8.1}");
    println!(
        "SunMoonInterp, 600-s windows     {b600:>8.1}   ratio {:.2}",
        b_exact / b600
    );
    println!(
        "SunMoonInterp,  60-s windows     {b60:>8.1}   ratio {:.2}",
        b_exact / b60
    );
}
