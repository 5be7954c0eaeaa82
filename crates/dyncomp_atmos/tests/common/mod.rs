//! Helpers shared by the MET integration tests: JEOD's MET verification tables
//! (python/dyncomp/data/met) and the inputs of the SIM_MET runs that produced them.
#![allow(dead_code)]

use dyncomp_atmos::MetInputs;
use dyncomp_math::read_data;

/// TJT of the JEOD verification runs' UTC 2000-01-01 01:31:48.0 (TJT = MJD - 40000).
pub const TJT_VERIF: f64 = 11544.0 + (1.0 * 3600.0 + 31.0 * 60.0 + 48.0) / 86400.0;

/// The four JEOD MET verification tables.
pub const JEOD_TABLES: [&str; 4] = ["met_t01_gram", "met_t01_jac", "met_t02_gram", "met_t02_jac"];

/// Rows `[t, rho, temp, alt, lat, lon]` of one JEOD MET table.
pub fn jeod_rows(name: &str) -> Vec<[f64; 6]> {
    let text = read_data(&format!("met/{name}.csv"));
    let mut lines = text.lines();
    let header = lines.next().expect("empty table");
    assert_eq!(
        header.trim(),
        "t,rho,temp,alt,lat,lon",
        "unexpected columns in {name}"
    );
    lines
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|s| s.trim().parse().unwrap()).collect();
            [v[0], v[1], v[2], v[3], v[4], v[5]]
        })
        .collect()
}

/// The MET inputs of a table row: its geodetic point with SIM_MET's date and solar inputs
/// (F10.7 = F10.7avg = 230, Ap = 20.3).
pub fn verif_inputs(row: &[f64; 6]) -> MetInputs {
    MetInputs {
        alt_geodetic_m: row[3],
        lat_geodetic_rad: row[4],
        lon_rad: row[5],
        tjt_utc: TJT_VERIF,
        f107: 230.0,
        f107_avg: 230.0,
        ap: 20.3,
    }
}
