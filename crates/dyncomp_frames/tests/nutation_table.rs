//! The IAU 1980 nutation table (src/nutation_table.rs) against checks independent of its
//! transcription: the tabulated periods against the rates of the fundamental arguments, and
//! the 106 terms, as a set, against JEOD's copy of the series (python/dyncomp/data/rnp), which lists
//! them in a different order and with some multipliers negated.

use std::collections::HashMap;

use dyncomp_frames::NUTATION_IAU1980;
use dyncomp_math::read_data;

/// Rates of l, l', F, D, Omega [arcsec per Julian century], the T terms of the IAU 1980
/// fundamental arguments (ESAA 1992 eq. 3.222-1, revolutions included).
const RATES_ARCSEC_PER_CENTURY: [f64; 5] = [
    1325.0 * 1_296_000.0 + 715_922.633,
    99.0 * 1_296_000.0 + 1_292_581.224,
    1342.0 * 1_296_000.0 + 295_263.137,
    1236.0 * 1_296_000.0 + 1_105_601.328,
    -5.0 * 1_296_000.0 - 482_890.539,
];

#[test]
fn periods_follow_from_the_multipliers() {
    let mut worst: f64 = 0.0;
    for (row, term) in NUTATION_IAU1980.iter().enumerate() {
        let rate: f64 = term
            .mult
            .iter()
            .zip(RATES_ARCSEC_PER_CENTURY)
            .map(|(&m, r)| m as f64 * r)
            .sum();
        let period_days = 1_296_000.0 / rate * 36525.0;
        let err = (period_days - term.period_days).abs();
        worst = worst.max(err);
        // Periods are printed to 0.1 d: half a unit of rounding.
        assert!(
            err <= 0.05,
            "row {}: multipliers {:?} give a period of {period_days:.3} d, table {} d",
            row + 1,
            term.mult,
            term.period_days
        );
    }
    println!("106 periods vs the argument rates: max |difference| {worst:.4} d (printed to 0.1 d)");
}

#[test]
fn terms_match_jeods_table_as_a_set() {
    let text = read_data("rnp/nutation_iau1980_106terms.txt");
    let mut jeod: HashMap<[i8; 5], [f64; 4]> = HashMap::new();
    for line in text
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
    {
        let f: Vec<&str> = line.split_whitespace().collect();
        assert_eq!(f.len(), 10, "unexpected row in JEOD's table: {line}");
        let mult: [i8; 5] = std::array::from_fn(|k| f[1 + k].parse().unwrap());
        let amp: [f64; 4] = std::array::from_fn(|k| f[6 + k].parse().unwrap());
        assert!(jeod.insert(mult, amp).is_none(), "duplicate term {mult:?}");
    }
    assert_eq!(jeod.len(), 106, "JEOD's table must hold 106 distinct terms");
    let mut matched = 0;
    let mut negated = 0;
    for (row, term) in NUTATION_IAU1980.iter().enumerate() {
        let ours = [term.dpsi_a, term.dpsi_b, term.deps_a, term.deps_b];
        // sin(-x) = -sin(x), cos(-x) = cos(x): a negated argument negates the dpsi amplitudes.
        let (want, got) = match jeod.remove(&term.mult) {
            Some(amp) => (amp, ours),
            None => {
                let neg = term.mult.map(|m| -m);
                let amp = jeod.remove(&neg).unwrap_or_else(|| {
                    panic!(
                        "row {}: term {:?} is not in JEOD's table",
                        row + 1,
                        term.mult
                    )
                });
                negated += 1;
                (amp, [-ours[0], -ours[1], ours[2], ours[3]])
            }
        };
        assert_eq!(got, want, "row {}: term {:?}", row + 1, term.mult);
        matched += 1;
    }
    assert!(
        jeod.is_empty(),
        "JEOD terms missing from ours: {:?}",
        jeod.keys()
    );
    println!(
        "nutation table: {matched} of 106 terms equal to JEOD's (matched by multipliers, \
         {negated} with negated arguments), 0 coefficient differences"
    );
}
