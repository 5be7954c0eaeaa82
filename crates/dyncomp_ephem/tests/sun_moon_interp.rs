//! `SunMoonInterp` (geocentric Sun and Moon interpolated in fixed windows) against the exact
//! DE405 evaluation at every test time: windows of 60-3600 s over the 8-h SIM_dyncomp run,
//! window grids aligned with and offset from the epoch (which is a 4-day Moon granule
//! boundary, so offset windows straddle it), times dense inside windows and on their edges.
//! Required: Moon <= 1e-6 m; Sun <= 1e-6 m plus one unit in the last place of its coordinates
//! (1.5e-5 m at 1 AU: the exact value itself is only representable to that spacing).

mod common;
use common::de405_dir;
use dyncomp_ephem::{De405, SunMoonInterp};
use dyncomp_time::TimeModel;

#[test]
fn interpolated_sun_moon_match_de405() {
    let de = De405::from_dir(de405_dir()).expect("DE405 package data");
    let tm = TimeModel::sim_dyncomp();
    let exact = |t: f64| {
        let jd = tm.jd_tt(t);
        de.sun_moon_positions_geocentric_j2000((jd.day, jd.frac))
    };
    for origin in [0.0, -137.0] {
        for window in [60.0, 120.0, 300.0, 600.0, 1800.0, 3600.0] {
            let mut interp = SunMoonInterp::new(origin, window);
            let (mut e_sun, mut e_moon, mut ulp_sun) = (0.0f64, 0.0f64, 0.0f64);
            let mut times: Vec<f64> = (0..12000)
                .map(|k| 2.4 * k as f64 - 1800.0 + 0.013)
                .collect();
            for k in -3..40 {
                let b = origin + window * k as f64 * 7.0;
                times.extend([b - 1e-6, b, b + 1e-6]);
            }
            times.extend([-1e-6, 0.0, 1e-6]);
            times.retain(|t| (-1800.0..=28800.0).contains(t));
            for &t in &times {
                let (s, m) = interp.positions(t, exact).unwrap();
                let (sx, mx) = exact(t).unwrap();
                for i in 0..3 {
                    e_sun = e_sun.max((s[i] - sx[i]).abs());
                    e_moon = e_moon.max((m[i] - mx[i]).abs());
                    let u = f64::from_bits(sx[i].abs().to_bits() + 1) - sx[i].abs();
                    ulp_sun = ulp_sun.max(u);
                }
            }
            println!(
                "origin {origin:>6} s, window {window:>5} s: {} times, max |dr_sun| {e_sun:.2e} m \
                 (ulp {ulp_sun:.2e} m), max |dr_moon| {e_moon:.2e} m",
                times.len()
            );
            assert!(e_moon <= 1e-6, "Moon: {e_moon:e} m");
            assert!(e_sun <= 1e-6 + ulp_sun, "Sun: {e_sun:e} m");
        }
    }
}
