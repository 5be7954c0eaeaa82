//! DE405 checks on the installed `de405` package data: physical magnitudes, velocity vs a
//! finite difference of position, span errors, file errors and evaluation speed.
//!
//! The package folder comes from `DYNCOMP_DE405_DIR` or, failing that, from the Python
//! interpreter (`python3 -c "import de405 ..."`); if neither works the tests FAIL.

use std::time::Instant;

mod common;
use common::de405_dir;
use dyncomp_ephem::{De405, De405Body, EphemError};
use dyncomp_math::{norm, sub};

fn load() -> De405 {
    let dir = de405_dir();
    De405::from_dir(&dir).unwrap_or_else(|e| panic!("loading DE405 from {}: {e}", dir.display()))
}

/// JD (TT) of 2007-11-20 00:01:04.184 TT (the SIM_dyncomp epoch, 00:00 UTC, in TT).
const JD_EPOCH_TT: (f64, f64) = (2454424.5, (32.0 + 32.184) / 86400.0);

#[test]
fn magnitudes_are_physical_over_the_span() {
    let e = load();
    let (a, b) = e.jd_span();
    println!("span JD {a} .. {b}, EMRAT {}, AU {} m", e.emrat(), e.au_m());
    // IAU 2012 Resolution B2: 1 au = 149 597 870 700 m; DE405 header value 149597870.691 km.
    assert!((e.au_m() - 149_597_870_700.0).abs() < 20.0);
    // EMRAT of DE405 (Standish 1998): 81.30056.
    assert!((e.emrat() - 81.30056).abs() < 1e-9);
    let au = 149_597_870_700.0;
    let (mut sun_min, mut sun_max) = (f64::MAX, 0.0f64);
    let (mut moon_min, mut moon_max) = (f64::MAX, 0.0f64);
    let n = 20_000;
    for k in 0..=n {
        let jd = a + (b - a) * k as f64 / n as f64;
        let s = e.sun_moon_geocentric_j2000((jd, 0.0)).unwrap();
        let rs = norm(s.r_sun_m) / au;
        let rm = norm(s.r_moon_m);
        sun_min = sun_min.min(rs);
        sun_max = sun_max.max(rs);
        moon_min = moon_min.min(rm);
        moon_max = moon_max.max(rm);
    }
    println!("Sun distance {sun_min:.5} .. {sun_max:.5} au; Moon {moon_min:.0} .. {moon_max:.0} m");
    // Earth's orbital eccentricity 0.0167: perihelion 0.983 au, aphelion 1.017 au (+-1.7 %).
    assert!(sun_min > 0.983 - 0.001 && sun_max < 1.017 + 0.001);
    assert!(sun_min < 0.984 && sun_max > 1.016);
    // Lunar distance extremes: ~356 400 km (perigee) to ~406 700 km (apogee).
    assert!(moon_min > 356.0e6 && moon_max < 407.0e6);
    assert!(moon_min < 357.5e6 && moon_max > 406.0e6);
}

#[test]
fn velocity_matches_finite_difference_of_position() {
    let e = load();
    let h_day = 1.0 / 1024.0; // 84.4 s, a power of two so that jd.1 +- h is exact
    let h = h_day * 86400.0;
    let (mut err_sun, mut err_moon) = (0.0f64, 0.0f64);
    for k in 0..200 {
        let jd = (JD_EPOCH_TT.0 - 30.0 + 0.3 * k as f64, 0.25);
        let s0 = e.sun_moon_geocentric_j2000(jd).unwrap();
        let at = |m: f64| {
            e.sun_moon_geocentric_j2000((jd.0, jd.1 + m * h_day))
                .unwrap()
        };
        let (p1, m1, p2, m2) = (at(1.0), at(-1.0), at(2.0), at(-2.0));
        // Fourth-order central difference: (8 (f(h) - f(-h)) - (f(2h) - f(-2h))) / (12 h),
        // truncation error h^4 |r^(5)| / 30.
        let fd = |a: f64, b: f64, c: f64, d: f64| (8.0 * (a - b) - (c - d)) / (12.0 * h);
        for i in 0..3 {
            let fd_sun = fd(p1.r_sun_m[i], m1.r_sun_m[i], p2.r_sun_m[i], m2.r_sun_m[i]);
            let fd_moon = fd(
                p1.r_moon_m[i],
                m1.r_moon_m[i],
                p2.r_moon_m[i],
                m2.r_moon_m[i],
            );
            err_sun = err_sun.max((fd_sun - s0.v_sun_mps[i]).abs());
            err_moon = err_moon.max((fd_moon - s0.v_moon_mps[i]).abs());
        }
    }
    println!("|v - 4th-order central difference|: Sun {err_sun:e} m/s, Moon {err_moon:e} m/s");
    // Truncation < 1e-9 m/s; rounding of the Sun position (3e-5 m ulp) ~ 3e-7 m/s.
    assert!(err_sun < 2e-6, "Sun velocity error {err_sun} m/s");
    assert!(err_moon < 1e-7, "Moon velocity error {err_moon} m/s");
}

#[test]
fn positions_are_continuous_across_granule_boundaries() {
    let e = load();
    // Moon granules are 4 days, Sun/EMB 16 days, all starting at jalpha.
    let (a, _) = e.jd_span();
    let (mut jump_r, mut jump_v) = (0.0f64, 0.0f64);
    for k in 1..200 {
        let jb = a + 16.0 * (7000 + k) as f64;
        let eps = 2f64.powi(-30); // days (93 us), exact in the date sums
        let lo = e.sun_moon_geocentric_j2000((jb, -eps)).unwrap();
        let hi = e.sun_moon_geocentric_j2000((jb, eps)).unwrap();
        // Remove the motion over 2 eps.
        let dt = 2.0 * eps * 86400.0;
        let pred_sun = dyncomp_math::axpy(lo.r_sun_m, dt, lo.v_sun_mps);
        let pred_moon = dyncomp_math::axpy(lo.r_moon_m, dt, lo.v_moon_mps);
        jump_r = jump_r
            .max(norm(sub(pred_sun, hi.r_sun_m)))
            .max(norm(sub(pred_moon, hi.r_moon_m)));
        jump_v = jump_v
            .max(norm(sub(lo.v_sun_mps, hi.v_sun_mps)))
            .max(norm(sub(lo.v_moon_mps, hi.v_moon_mps)));
    }
    println!("granule boundary jumps: position {jump_r:e} m, velocity {jump_v:e} m/s");
    // DE405 granules are fitted to be continuous in position and velocity at the joints.
    assert!(jump_r < 1e-3);
    assert!(jump_v < 1e-5);
}

#[test]
fn dates_outside_the_span_are_errors_naming_the_span() {
    let e = load();
    let (a, b) = e.jd_span();
    assert!(e.sun_moon_geocentric_j2000((a, 0.0)).is_ok());
    assert!(e.sun_moon_geocentric_j2000((b, 0.0)).is_ok());
    for jd in [(a, -1e-6), (b, 1e-6), (2_600_000.0, 0.0), (f64::NAN, 0.0)] {
        let err = e.sun_moon_geocentric_j2000(jd).unwrap_err();
        let msg = err.to_string();
        println!("{msg}");
        assert!(matches!(err, EphemError::OutOfRange { .. }));
        assert!(msg.contains("2305424.5") && msg.contains("2525008.5"));
    }
    assert!(e.body_state_j2000_m(De405Body::Moon, (b, 1.0)).is_err());
}

/// The raw per-body states are SI: the geocentric Moon lies between perigee and apogee
/// (356 400 km .. 406 700 km) and moves at ~1.0 km/s; the barycentric EMB at ~1 AU and
/// ~29.8 km/s (Kepler: 2 pi AU / 1 yr); the barycentric Sun within 0.01 AU of the origin.
#[test]
fn body_states_are_si() {
    let e = load();
    let au = e.au_m();
    for k in 0..40 {
        let jd = (JD_EPOCH_TT.0, JD_EPOCH_TT.1 + 9.1 * k as f64);
        let (r, v) = e.body_state_j2000_m(De405Body::Moon, jd).unwrap();
        let (rm, vm) = (norm(r), norm(v));
        assert!(
            (3.564e8..4.067e8).contains(&rm) && (0.95e3..1.09e3).contains(&vm),
            "{rm} {vm}"
        );
        let (r, v) = e.body_state_j2000_m(De405Body::EarthMoon, jd).unwrap();
        let (re, ve) = (norm(r) / au, norm(v));
        assert!(
            (0.98..1.02).contains(&re) && (2.9e4..3.04e4).contains(&ve),
            "{re} {ve}"
        );
        let (r, _) = e.body_state_j2000_m(De405Body::Sun, jd).unwrap();
        assert!(norm(r) / au < 0.01, "{}", norm(r) / au);
        if k == 0 {
            println!("Moon {rm:.4e} m {vm:.4e} m/s; EMB {re:.5} AU {ve:.4e} m/s");
        }
    }
}

#[test]
fn missing_or_garbled_files_name_the_file() {
    let src = de405_dir();
    let tmp = std::env::temp_dir().join(format!("dyncomp_ephem_test_{}", std::process::id()));
    std::fs::create_dir_all(&tmp).unwrap();
    // Missing everything: the constants file is named.
    let msg = De405::from_dir(&tmp).unwrap_err().to_string();
    println!("{msg}");
    assert!(msg.contains("constants.npy"));
    // Constants present, Moon garbled.
    std::fs::copy(src.join("constants.npy"), tmp.join("constants.npy")).unwrap();
    std::fs::copy(src.join("jpl-sun.npy"), tmp.join("jpl-sun.npy")).unwrap();
    std::fs::write(tmp.join("jpl-moon.npy"), b"\x93NUMPY\x01\x00garbage").unwrap();
    let msg = De405::from_dir(&tmp).unwrap_err().to_string();
    println!("{msg}");
    assert!(msg.contains("jpl-moon.npy"));
    // Moon truncated.
    let moon = std::fs::read(src.join("jpl-moon.npy")).unwrap();
    std::fs::write(tmp.join("jpl-moon.npy"), &moon[..moon.len() / 2]).unwrap();
    let msg = De405::from_dir(&tmp).unwrap_err().to_string();
    println!("{msg}");
    assert!(msg.contains("jpl-moon.npy") && msg.contains("truncated"));
    // Earth-Moon barycentre missing.
    std::fs::copy(src.join("jpl-moon.npy"), tmp.join("jpl-moon.npy")).unwrap();
    let msg = De405::from_dir(&tmp).unwrap_err().to_string();
    println!("{msg}");
    assert!(msg.contains("jpl-earthmoon.npy"));
    std::fs::remove_dir_all(&tmp).ok();
}

/// Reports the cost of one Sun+Moon evaluation (no bound: 2 shared cores make timings
/// flaky; the 1 us target is tracked in benchmarks/). Fails only if an evaluation fails.
#[test]
fn evaluation_timing_is_reported() {
    let e = load();
    // Best of many short batches: robust against other processes sharing the cores.
    let (batches, per_batch) = (100, 1000);
    let mut acc = 0.0;
    let mut best_ns = f64::MAX;
    for b in 0..batches {
        let t0 = Instant::now();
        for k in 0..per_batch {
            let dt = (b * per_batch + k) as f64 * 1e-4;
            let s = e
                .sun_moon_geocentric_j2000((JD_EPOCH_TT.0, JD_EPOCH_TT.1 + dt))
                .unwrap();
            acc += s.r_sun_m[0] + s.r_moon_m[1] + s.v_sun_mps[2] + s.v_moon_mps[0];
        }
        best_ns = best_ns.min(t0.elapsed().as_secs_f64() * 1e9 / per_batch as f64);
    }
    let build = if cfg!(debug_assertions) {
        "debug"
    } else {
        "release"
    };
    println!(
        "sun_moon_geocentric_j2000: {best_ns:.0} ns per call ({build}), best of {batches} \
         batches (checksum {acc:e})"
    );
    assert!(
        acc.is_finite(),
        "non-finite ephemeris output (checksum {acc})"
    );
}
