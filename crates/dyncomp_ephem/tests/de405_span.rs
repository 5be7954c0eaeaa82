//! `De405::from_dir_span` (only the granules covering a span, read by seeking) and the
//! position-only evaluation against the full load and the full state evaluation: every
//! result bit-identical, at dense dates including granule boundaries and the span edges.
//! The package folder comes from `DYNCOMP_DE405_DIR` or the Python `de405` package; if
//! neither works the tests FAIL.

use std::time::Instant;

mod common;
use common::de405_dir;
use dyncomp_ephem::{De405, De405Body, EphemError};

/// JD (TT) of the SIM_dyncomp epoch 2007-11-20 00:00 UTC (TT = UTC + 65.184 s).
const JD_EPOCH_TT: (f64, f64) = (2454424.5, (32.0 + 32.184) / 86400.0);

fn bits(v: &[f64; 3]) -> [u64; 3] {
    v.map(f64::to_bits)
}

/// Dates in [a, b] (two-part, with sub-day parts) plus every 4-day granule boundary inside.
fn dates(a: f64, b: f64, n: usize) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = (0..=n)
        .map(|k| {
            let x = (b - a) * k as f64 / n as f64;
            let day = (a + x).floor();
            (day, (a + x) - day)
        })
        .collect();
    let mut g = (a / 4.0).ceil() * 4.0 + 0.5;
    while g <= b {
        for lo in [-1e-9, 0.0, 1e-9] {
            if (a..=b).contains(&(g + lo)) {
                out.push((g, lo));
            }
        }
        g += 4.0;
    }
    out.push((a, 0.0));
    out.push((b, 0.0));
    out
}

fn assert_same(full: &De405, part: &De405, dates: &[(f64, f64)], what: &str) -> usize {
    let mut n = 0;
    for &jd in dates {
        let f = full.sun_moon_geocentric_j2000(jd).unwrap();
        let p = part
            .sun_moon_geocentric_j2000(jd)
            .unwrap_or_else(|e| panic!("{what}: {jd:?}: {e}"));
        assert_eq!(bits(&f.r_sun_m), bits(&p.r_sun_m), "{what} {jd:?} r_sun");
        assert_eq!(
            bits(&f.v_sun_mps),
            bits(&p.v_sun_mps),
            "{what} {jd:?} v_sun"
        );
        assert_eq!(bits(&f.r_moon_m), bits(&p.r_moon_m), "{what} {jd:?} r_moon");
        assert_eq!(
            bits(&f.v_moon_mps),
            bits(&p.v_moon_mps),
            "{what} {jd:?} v_moon"
        );
        for body in [De405Body::Sun, De405Body::Moon, De405Body::EarthMoon] {
            let (rf, vf) = full.body_state_j2000_m(body, jd).unwrap();
            let (rp, vp) = part.body_state_j2000_m(body, jd).unwrap();
            assert_eq!(
                (bits(&rf), bits(&vf)),
                (bits(&rp), bits(&vp)),
                "{what} {body:?}"
            );
        }
        let (rs, rm) = part.sun_moon_positions_geocentric_j2000(jd).unwrap();
        assert_eq!(
            (bits(&rs), bits(&rm)),
            (bits(&f.r_sun_m), bits(&f.r_moon_m))
        );
        n += 1;
    }
    n
}

#[test]
fn span_load_is_bit_identical_to_full_load() {
    let dir = de405_dir();
    let t0 = Instant::now();
    let full = De405::from_dir(&dir).unwrap();
    let t_full = t0.elapsed().as_secs_f64() * 1e3;
    let (a0, b0) = full.jd_span();
    let epoch = JD_EPOCH_TT.0 + JD_EPOCH_TT.1;
    let mut total = 0;
    for (a, b, what) in [
        (
            epoch - 1.0,
            epoch + 1.0 + 8.0 / 24.0,
            "8-h run with a day of margin",
        ),
        (epoch, epoch, "a single date"),
        (epoch - 50.3, epoch + 49.9, "100 days"),
        (a0, a0 + 20.0, "the file's first 20 days"),
        (b0 - 20.0, b0, "the file's last 20 days"),
    ] {
        let t0 = Instant::now();
        let part = De405::from_dir_span(&dir, a, b).unwrap();
        let t_part = t0.elapsed().as_secs_f64() * 1e3;
        let (pa, pb) = part.jd_span();
        assert!(
            pa <= a && pb >= b,
            "{what}: held {pa}..{pb} misses {a}..{b}"
        );
        // Every held date, not only the requested ones, is identical.
        let n = assert_same(&full, &part, &dates(pa, pb.min(b0) - 1e-7, 400), what);
        total += n;
        println!(
            "{what}: JD {a}..{b} held {pa}..{pb}, {n} dates bit-identical; load {t_part:.2} ms \
             (full load {t_full:.1} ms)"
        );
        // Just outside the held granules: an error naming the held span.
        if pa > a0 {
            let err = part.sun_moon_geocentric_j2000((pa, -1e-6)).unwrap_err();
            println!("  {err}");
            assert!(matches!(err, EphemError::OutOfRange { start, end, .. }
                if start == pa && end == pb));
        }
        if pb < b0 {
            assert!(part.sun_moon_geocentric_j2000((pb, 0.0)).is_err());
            assert!(part.sun_moon_positions_geocentric_j2000((pb, 0.0)).is_err());
        }
    }
    println!("{total} dates compared, all bit-identical");
}

#[test]
fn position_only_matches_the_state_positions_over_the_whole_span() {
    let full = De405::from_dir(de405_dir()).unwrap();
    let (a, b) = full.jd_span();
    let ds = dates(a, b, 30_000);
    for &jd in &ds {
        let s = full.sun_moon_geocentric_j2000(jd).unwrap();
        let (rs, rm) = full.sun_moon_positions_geocentric_j2000(jd).unwrap();
        assert_eq!(bits(&rs), bits(&s.r_sun_m), "{jd:?}");
        assert_eq!(bits(&rm), bits(&s.r_moon_m), "{jd:?}");
    }
    // Cost of both entry points (printed; timings on shared cores are not asserted).
    let n = 20_000;
    let mut best = [f64::MAX; 2];
    let (mut acc, mut acc_pos) = (0.0, 0.0);
    for _ in 0..5 {
        let t0 = Instant::now();
        for k in 0..n {
            let s = full
                .sun_moon_geocentric_j2000((JD_EPOCH_TT.0, k as f64 * 1e-5))
                .unwrap();
            acc += s.r_sun_m[0] + s.r_moon_m[1];
        }
        best[0] = best[0].min(t0.elapsed().as_secs_f64() * 1e9 / n as f64);
        let t0 = Instant::now();
        for k in 0..n {
            let (rs, rm) = full
                .sun_moon_positions_geocentric_j2000((JD_EPOCH_TT.0, k as f64 * 1e-5))
                .unwrap();
            acc_pos += rs[0] + rm[1];
        }
        best[1] = best[1].min(t0.elapsed().as_secs_f64() * 1e9 / n as f64);
    }
    println!(
        "{} dates: positions bit-identical; state {:.0} ns, positions only {:.0} ns per call \
         (checksums {acc:e}, {acc_pos:e})",
        ds.len(),
        best[0],
        best[1]
    );
    assert_eq!(acc, acc_pos, "the two entry points disagree");
}

#[test]
fn bad_spans_are_errors() {
    let dir = de405_dir();
    let full = De405::from_dir(&dir).unwrap();
    let (a, b) = full.jd_span();
    for (x, y) in [(a - 1.0, a + 1.0), (b - 1.0, b + 1.0), (f64::NAN, a + 1.0)] {
        let err = De405::from_dir_span(&dir, x, y).unwrap_err();
        println!("{err}");
        assert!(matches!(err, EphemError::OutOfRange { .. }));
    }
    let err = De405::from_dir_span(&dir, a + 2.0, a + 1.0).unwrap_err();
    println!("{err}");
    assert!(matches!(err, EphemError::Format { .. }));
    let err = De405::from_dir_span(dir.join("no-such-dir"), a, a + 1.0).unwrap_err();
    println!("{err}");
    assert!(matches!(err, EphemError::Io { .. }));
}
