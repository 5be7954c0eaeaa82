//! MET V2.0 against independent references: JEOD's MET verification tables
//! (python/dyncomp/data/met, every row) and the TM's sample calculation
//! (python/dyncomp/data/met, NASA/TM-2002-211786 sec. 4.3).

use dyncomp_atmos::{
    met_atmosphere, met_atmosphere_with, AtmosError, MetFlavor, MetInputs, MetOptions,
};
use dyncomp_math::read_data;

mod common;
use common::{jeod_rows, verif_inputs, JEOD_TABLES, TJT_VERIF};

#[test]
fn jeod_verification_tables_every_row() {
    let mut worst_rel_rho: f64 = 0.0;
    let mut worst_abs_rho: f64 = 0.0;
    let mut worst_rel_t: f64 = 0.0;
    let mut count = 0;
    for name in JEOD_TABLES {
        let rows = jeod_rows(name);
        assert!(!rows.is_empty(), "{name} has no rows");
        let (mut tr, mut ta, mut tt): (f64, f64, f64) = (0.0, 0.0, 0.0);
        for r in &rows {
            let inp = verif_inputs(r);
            let o = met_atmosphere(&inp).unwrap();
            let rel_rho = (o.density_kgpm3 / r[1] - 1.0).abs();
            let abs_rho = (o.density_kgpm3 - r[1]).abs();
            let rel_t = (o.temperature_k / r[2] - 1.0).abs();
            tr = tr.max(rel_rho);
            ta = ta.max(abs_rho);
            tt = tt.max(rel_t);
            // Required: 1e-6 relative and 1e-13 kg/m3 on density, 1e-6 on temperature. The
            // JEOD flavour reproduces JEOD's arithmetic, so hold it 100x tighter.
            assert!(
                rel_rho <= 1e-8 && abs_rho <= 1e-13 && rel_t <= 1e-8,
                "{name} t={} alt={} lat={}: rho {} vs {} (rel {rel_rho:e}), T {} vs {} (rel {rel_t:e})",
                r[0],
                r[3],
                r[4],
                o.density_kgpm3,
                r[1],
                o.temperature_k,
                r[2]
            );
            count += 1;
        }
        println!(
            "{name}: {} rows, max rel rho err {tr:.3e}, max abs rho err {ta:.3e} kg/m3, \
             max rel T err {tt:.3e}",
            rows.len()
        );
        worst_rel_rho = worst_rel_rho.max(tr);
        worst_abs_rho = worst_abs_rho.max(ta);
        worst_rel_t = worst_rel_t.max(tt);
    }
    println!(
        "all {count} JEOD rows: max rel rho {worst_rel_rho:.3e}, max abs rho \
         {worst_abs_rho:.3e} kg/m3, max rel T {worst_rel_t:.3e}"
    );
}

/// Value and number of printed significant digits / decimals of a TM sample output.
fn sample_values() -> std::collections::HashMap<String, String> {
    let text = read_data("met/MET_V2_TM_sample_calculation.txt");
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .filter_map(|l| {
            let mut it = l.split_whitespace();
            Some((it.next()?.to_string(), it.next()?.to_string()))
        })
        .collect()
}

/// Half a unit in the last printed place of `s` (e.g. "0.9123E-11" -> 0.00005e-11).
fn half_ulp(s: &str) -> f64 {
    let (mant, exp) = match s.find(['E', 'e']) {
        Some(i) => (&s[..i], s[i + 1..].parse::<i32>().unwrap()),
        None => (s, 0),
    };
    let decimals = mant.find('.').map(|i| mant.len() - i - 1).unwrap_or(0) as i32;
    0.5 * 10f64.powi(exp - decimals)
}

#[test]
fn tm_sample_calculation() {
    let v = sample_values();
    let num = |k: &str| -> f64 {
        v.get(k)
            .unwrap_or_else(|| panic!("{k} missing in the TM sample file"))
            .parse()
            .unwrap()
    };
    // 1969-01-20 19:11 UTC -> TJT (JD 2440241.5 is 1969-01-20 0h).
    let tjt = 241.0 + (num("hour_utc") * 60.0 + num("minute_utc")) / 1440.0;
    let inp = MetInputs {
        alt_geodetic_m: num("altitude_km") * 1000.0,
        lat_geodetic_rad: num("latitude_deg").to_radians(),
        lon_rad: num("longitude_deg").to_radians(),
        tjt_utc: tjt,
        f107: num("f10_7_previous_day"),
        f107_avg: num("f10_7_average_162day"),
        ap: num("geomagnetic_activity_index"),
    };
    let o = met_atmosphere_with(
        &inp,
        MetOptions {
            flavor: MetFlavor::TmV2,
            ..Default::default()
        },
    )
    .unwrap();
    let checks: [(&str, f64); 17] = [
        ("exospheric_temperature_K", o.exospheric_temp_k),
        ("temperature_K", o.temperature_k),
        ("N2_number_density_m-3", o.n_n2_m3),
        ("O2_number_density_m-3", o.n_o2_m3),
        ("O_number_density_m-3", o.n_o_m3),
        ("A_number_density_m-3", o.n_ar_m3),
        ("He_number_density_m-3", o.n_he_m3),
        ("H_number_density_m-3", o.n_h_m3),
        ("average_molecular_weight", o.mean_molecular_weight),
        ("total_mass_density_kg_m-3", o.density_kgpm3),
        ("log10_mass_density", o.log10_density),
        ("total_pressure_Pa", o.pressure_pa),
        ("local_gravity_m_s-2", o.gravity_mps2),
        ("ratio_specific_heats", o.ratio_specific_heats),
        ("pressure_scale_height_m", o.pressure_scale_height_m),
        ("specific_heat_cp", o.cp),
        ("specific_heat_cv", o.cv),
    ];
    let mut fails = Vec::new();
    for (key, got) in checks {
        let s = &v[key];
        let want: f64 = s.parse().unwrap();
        let tol = half_ulp(s);
        let err = got - want;
        println!(
            "TM sample {key:28}: printed {s:>11}, ours {got:.7e}, diff {err:+.3e} \
             (print half-ulp {tol:.1e}, {:.2} of it)",
            err.abs() / tol
        );
        // The TM program is REAL*4: allow one unit in the last printed place.
        if err.abs() > 2.0 * tol {
            fails.push(key);
        }
    }
    assert!(fails.is_empty(), "TM sample mismatches: {fails:?}");
}

#[test]
fn jeod_flavor_differs_from_tm_only_slightly() {
    // The JEOD (1988 solar position) and TM (sec. 3.4) choices describe the same model:
    // at the verification epoch they must agree to well under the model's 15 % accuracy.
    let inp = MetInputs {
        alt_geodetic_m: 400e3,
        lat_geodetic_rad: 0.3,
        lon_rad: 1.0,
        tjt_utc: TJT_VERIF,
        f107: 150.0,
        f107_avg: 150.0,
        ap: 15.0,
    };
    let a = met_atmosphere(&inp).unwrap();
    let b = met_atmosphere_with(
        &inp,
        MetOptions {
            flavor: MetFlavor::TmV2,
            ..Default::default()
        },
    )
    .unwrap();
    let d_dec = (a.sun.declination_rad - b.sun.declination_rad).abs();
    let d_ha = (a.sun.hour_angle_rad - b.sun.hour_angle_rad).abs();
    let d_rho = (a.density_kgpm3 / b.density_kgpm3 - 1.0).abs();
    println!("JEOD vs TM solar position: d_dec {d_dec:.3e} rad, d_ha {d_ha:.3e} rad, rho rel {d_rho:.3e}");
    assert!(d_dec < 1e-4 && d_ha < 1e-4 && d_rho < 1e-4);
}

#[test]
fn out_of_range_inputs_are_errors_naming_the_input() {
    let ok = MetInputs {
        alt_geodetic_m: 400e3,
        lat_geodetic_rad: 0.3,
        lon_rad: 1.0,
        tjt_utc: TJT_VERIF,
        f107: 150.0,
        f107_avg: 150.0,
        ap: 15.0,
    };
    assert!(met_atmosphere(&ok).is_ok());
    let cases: [(MetInputs, &str); 7] = [
        (
            MetInputs {
                alt_geodetic_m: 80e3,
                ..ok
            },
            "alt_geodetic_m",
        ),
        (
            MetInputs {
                alt_geodetic_m: 2600e3,
                ..ok
            },
            "alt_geodetic_m",
        ),
        (
            MetInputs {
                lat_geodetic_rad: 1.6,
                ..ok
            },
            "lat_geodetic_rad",
        ),
        (MetInputs { f107: 450.0, ..ok }, "f107"),
        (
            MetInputs {
                f107_avg: 260.0,
                ..ok
            },
            "f107_avg",
        ),
        (MetInputs { ap: -1.0, ..ok }, "ap"),
        (
            MetInputs {
                tjt_utc: 40000.0,
                ..ok
            },
            "tjt_utc (year)",
        ),
    ];
    for (inp, want) in cases {
        let e = met_atmosphere(&inp).unwrap_err();
        println!("{e}");
        match e {
            AtmosError::OutOfRange { name, .. } => assert_eq!(name, want),
            other => panic!("unexpected error {other}"),
        }
    }
    let e = met_atmosphere(&MetInputs {
        f107: f64::NAN,
        ..ok
    })
    .unwrap_err();
    assert!(
        matches!(e, AtmosError::NotFinite { name: "f107", .. }),
        "{e}"
    );
}
