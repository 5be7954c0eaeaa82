//! Earth orientation vs the rows JEOD logged in RUN_6B (python/dyncomp/data/jeod).
//! P, N, R are logged transposed; Tpfix conventional; eq_equi in seconds of time.

use dyncomp_frames::{earth_orientation, ParityEarthOrientation};
use dyncomp_math::{read_data, Mat3};
use dyncomp_time::TimeModel;

const RNP_CSV: &str = "jeod/RUN_6B_log_Earth_RNP_ascii.csv";

struct Row {
    t: f64,
    dpsi: f64,
    deps: f64,
    eqeq_s: f64,
    gast: f64,
    tpfix: Mat3,
    r_t: Mat3,
    n_t: Mat3,
    p_t: Mat3,
}

fn rows() -> Vec<Row> {
    let text = read_data(RNP_CSV);
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let mat = |v: &[f64], p: &str| {
        let mut m = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                m[i][j] = v[col(&format!("{p}{i}{j}"))];
            }
        }
        m
    };
    lines
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            Row {
                t: v[col("t")],
                dpsi: v[col("nut_lon")],
                deps: v[col("nut_obl")],
                eqeq_s: v[col("eq_equi")],
                gast: v[col("theta_gast")],
                tpfix: mat(&v, "Tpfix"),
                r_t: mat(&v, "R"),
                n_t: mat(&v, "N"),
                p_t: mat(&v, "P"),
            }
        })
        .collect()
}

fn max_diff_t(conv: &Mat3, logged_t: &Mat3) -> f64 {
    let mut m = 0.0f64;
    for i in 0..3 {
        for j in 0..3 {
            m = m.max((conv[i][j] - logged_t[j][i]).abs());
        }
    }
    m
}

fn max_diff(a: &Mat3, b: &Mat3) -> f64 {
    max_diff_t(a, &dyncomp_math::transpose(b))
}

#[test]
fn exact_and_parity_vs_jeod_rows() {
    let rows = rows();
    assert!(rows.len() >= 80, "expected ~85 rows, got {}", rows.len());
    let tm = TimeModel::sim_dyncomp();
    let sec_to_rad = std::f64::consts::PI / 43200.0;
    let (mut e_pn, mut e_ang, mut e_r_exact, mut e_t_exact) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let (mut e_r_par, mut e_t_par, mut e_gast_par) = (0.0f64, 0.0f64, 0.0f64);
    let mut gast_digits_equal = 0;
    for row in &rows {
        let ex = earth_orientation(tm.jd_tt(row.t), tm.jd_ut1(row.t), None);
        e_pn = e_pn
            .max(max_diff_t(&ex.p, &row.p_t))
            .max(max_diff_t(&ex.n, &row.n_t));
        e_ang = e_ang
            .max((ex.dpsi - row.dpsi).abs())
            .max((ex.deps - row.deps).abs())
            .max((ex.eqeq - row.eqeq_s * sec_to_rad).abs());
        e_r_exact = e_r_exact.max(max_diff_t(&ex.r, &row.r_t));
        e_t_exact = e_t_exact.max(max_diff(&ex.t_j2000_to_ecef, &row.tpfix));
        // Rows are logged at the 60-s updates, so the slow part is fresh at each row.
        let par = ParityEarthOrientation::new(tm.jd_tt(row.t), None).at_sim_time(&tm, row.t);
        e_r_par = e_r_par.max(max_diff_t(&par.r, &row.r_t));
        e_t_par = e_t_par.max(max_diff(&par.t_j2000_to_ecef, &row.tpfix));
        e_gast_par = e_gast_par.max((par.gast - row.gast).abs());
        // JEOD printed %.16g: our GAST rounded to 16 significant digits must be its number.
        let printed: f64 = format!("{:.15e}", par.gast).parse().unwrap();
        if printed == row.gast {
            gast_digits_equal += 1;
        }
    }
    println!(
        "{} rows: P,N max element error {e_pn:.2e}; dpsi/deps/eqeq {e_ang:.2e} rad",
        rows.len()
    );
    println!("exact  mode: R {e_r_exact:.2e}, Tpfix {e_t_exact:.2e}");
    println!("parity mode: R {e_r_par:.2e}, Tpfix {e_t_par:.2e}, GAST {e_gast_par:.2e} rad");
    println!(
        "parity GAST equal to JEOD's printed 16 digits on {gast_digits_equal}/{} rows",
        rows.len()
    );
    assert!(e_pn < 1e-15);
    assert!(e_ang < 1e-17);
    assert!(e_r_exact < 1e-9 && e_t_exact < 1e-9);
    // JEOD printed 16 significant digits: 4.4e-16 is the printing resolution near 2 pi.
    assert!(e_r_par <= 5e-16 && e_t_par <= 5e-16 && e_gast_par <= 5e-16);
    assert_eq!(gast_digits_equal, rows.len());
}
