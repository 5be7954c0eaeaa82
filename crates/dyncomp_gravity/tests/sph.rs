//! Spherical-harmonic gravity against closed-form references (J2, C22/S22, point mass),
//! finite differences for the gradient, and the repository's .gfc files.

use dyncomp_gravity::{accel_point_mass, gradient_point_mass, GravityField, SphericalHarmonics};

use dyncomp_math::data_path;

const GEMT1: &str = "gravity/GEMT1.gfc";
const GGM05C: &str = "gravity/GGM05C_8x8_truncated.gfc";

/// A .gfc field of the repository; a missing file fails with the path tried.
fn repo_field(rel: &str) -> GravityField {
    let path = data_path(rel);
    GravityField::from_gfc_file(&path).unwrap_or_else(|e| {
        panic!(
            "reference field {}: {e} (the repository's python/dyncomp/data folder holds it)",
            path.display()
        )
    })
}

const MU: f64 = 3.986004415e14;
const RE: f64 = 6378136.3;

fn norm(a: [f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

fn diff(a: [f64; 3], b: [f64; 3]) -> f64 {
    norm([a[0] - b[0], a[1] - b[1], a[2] - b[2]])
}

/// A field with only the listed (n, m, C, S) terms besides C00 = 1.
fn synthetic(nmax: usize, terms: &[(usize, usize, f64, f64)]) -> GravityField {
    let len = (nmax + 1) * (nmax + 2) / 2;
    let mut c = vec![0.0; len];
    let mut s = vec![0.0; len];
    c[0] = 1.0;
    for &(n, m, cv, sv) in terms {
        c[n * (n + 1) / 2 + m] = cv;
        s[n * (n + 1) / 2 + m] = sv;
    }
    GravityField::from_coefficients("synthetic", MU, RE, nmax, c, s).unwrap()
}

/// Test points: equator, both poles exactly, near-polar, mid-latitudes, several altitudes.
fn points() -> Vec<[f64; 3]> {
    let mut v = Vec::new();
    for &r in &[6.6e6, 7.0e6, 1.2e7, 4.2164e7] {
        for &(lat, lon) in &[
            (0.0f64, 0.0f64),
            (90.0, 0.0),
            (-90.0, 0.0),
            (89.999, 37.0),
            (-89.9999, -120.0),
            (51.6, 123.4),
            (-33.0, -75.0),
            (12.0, 181.0),
        ] {
            let (la, lo) = (lat.to_radians(), lon.to_radians());
            if lat.abs() == 90.0 {
                v.push([0.0, 0.0, r * lat.signum()]);
            } else {
                v.push([
                    r * la.cos() * lo.cos(),
                    r * la.cos() * lo.sin(),
                    r * la.sin(),
                ]);
            }
        }
    }
    v
}

#[test]
fn central_term_equals_point_mass() {
    let f = synthetic(2, &[]);
    let sh = SphericalHarmonics::new(&f, 2, 2).unwrap();
    let mut worst: f64 = 0.0;
    let mut worst_g: f64 = 0.0;
    for r in points() {
        let (a, g) = sh.accel_and_gradient_ecef(r);
        let want = accel_point_mass(r, MU);
        worst = worst.max(diff(a, want) / norm(want));
        let gw = gradient_point_mass(r, MU);
        let scale = MU / norm(r).powi(3);
        for i in 0..3 {
            for j in 0..3 {
                worst_g = worst_g.max((g[i][j] - gw[i][j]).abs() / scale);
            }
        }
    }
    println!(
        "C00-only field vs point mass: accel rel err {worst:.2e}, gradient rel err {worst_g:.2e}"
    );
    assert!(worst < 1e-15 && worst_g < 1e-14);
}

#[test]
fn j2_field_matches_analytic_formula() {
    let c20 = -4.84169457e-4;
    let j2 = -(5f64.sqrt()) * c20;
    let f = synthetic(2, &[(2, 0, c20, 0.0)]);
    let sh = SphericalHarmonics::new(&f, 2, 0).unwrap();
    let mut worst: f64 = 0.0;
    for r in points() {
        let a = sh.accel_ecef(r);
        let rn = norm(r);
        let z2 = (r[2] / rn).powi(2);
        let k = -1.5 * j2 * MU * RE * RE / rn.powi(5);
        let c = -MU / rn.powi(3);
        let want = [
            c * r[0] + k * r[0] * (1.0 - 5.0 * z2),
            c * r[1] + k * r[1] * (1.0 - 5.0 * z2),
            c * r[2] + k * r[2] * (3.0 - 5.0 * z2),
        ];
        worst = worst.max(diff(a, want) / norm(want));
    }
    println!("J2 field vs analytic J2 acceleration: max rel err {worst:.2e}");
    assert!(worst <= 1e-14);
}

#[test]
fn sectoral_c22_s22_matches_closed_form() {
    // U22 = K (C22 (x^2 - y^2) + 2 S22 x y) / r^5, K = 3 sqrt(5/12) mu R^2
    // (Pbar22 = sqrt(5/12) * 3 cos^2(phi); Heiskanen & Moritz 1967, eq. 1-73).
    let (c22, s22) = (2.43937e-6, -1.40029e-6);
    let f = synthetic(2, &[(2, 2, c22, s22)]);
    let sh = SphericalHarmonics::new(&f, 2, 2).unwrap();
    let kk = 3.0 * (5.0f64 / 12.0).sqrt() * MU * RE * RE;
    let mut worst: f64 = 0.0;
    for r in points() {
        let a = sh.accel_ecef(r);
        let (x, y, z) = (r[0], r[1], r[2]);
        let rn = norm(r);
        let q = c22 * (x * x - y * y) + 2.0 * s22 * x * y;
        let r5 = rn.powi(5);
        let r7 = rn.powi(7);
        let c = -MU / rn.powi(3);
        let want = [
            c * x + kk * (2.0 * c22 * x + 2.0 * s22 * y) / r5 - 5.0 * kk * q * x / r7,
            c * y + kk * (-2.0 * c22 * y + 2.0 * s22 * x) / r5 - 5.0 * kk * q * y / r7,
            c * z - 5.0 * kk * q * z / r7,
        ];
        worst = worst.max(diff(a, want) / norm(want));
    }
    println!("C22/S22 field vs closed form: max rel err {worst:.2e}");
    assert!(worst <= 1e-14);
}

#[test]
fn gradient_matches_finite_differences_and_is_symmetric_tracefree() {
    let f = repo_field(GEMT1);
    let sh = SphericalHarmonics::new(&f, 36, 36).unwrap();
    let mut worst_fd: f64 = 0.0;
    let mut worst_sym: f64 = 0.0;
    let mut worst_tr: f64 = 0.0;
    let mut worst_acc: f64 = 0.0;
    for r in points() {
        let (a0, g) = sh.accel_and_gradient_ecef(r);
        worst_acc = worst_acc.max(diff(a0, sh.accel_ecef(r)) / norm(a0));
        let gscale = f.mu_m3ps2 / norm(r).powi(3);
        let h = 1e-6 * norm(r);
        for j in 0..3 {
            let mut rp = r;
            let mut rm = r;
            rp[j] += h;
            rm[j] -= h;
            let ap = sh.accel_ecef(rp);
            let am = sh.accel_ecef(rm);
            for i in 0..3 {
                let fd = (ap[i] - am[i]) / (2.0 * h);
                worst_fd = worst_fd.max((fd - g[i][j]).abs() / gscale);
            }
        }
        for i in 0..3 {
            for j in 0..3 {
                worst_sym = worst_sym.max((g[i][j] - g[j][i]).abs() / gscale);
            }
        }
        worst_tr = worst_tr.max((g[0][0] + g[1][1] + g[2][2]).abs() / gscale);
    }
    println!(
        "GEM-T1 36x36 gradient: vs central FD of accel max rel err {worst_fd:.2e}, asymmetry \
         {worst_sym:.2e}, trace {worst_tr:.2e}; accel from both entry points differ {worst_acc:.2e}"
    );
    assert!(worst_fd < 1e-8);
    assert!(worst_sym < 1e-15 && worst_tr < 1e-14 && worst_acc < 1e-15);
}

#[test]
fn repo_gfc_files_load_with_spec_header_values() {
    let g = repo_field(GEMT1);
    assert_eq!(g.mu_m3ps2, 3.98600436e14);
    assert_eq!(g.r_ref_m, 6378137.0);
    assert_eq!(g.max_degree, 36);
    assert_eq!(g.c(2, 0), -4.84164990600e-04);
    assert_eq!(g.c(36, 36), 1.48368460000e-10);
    assert_eq!(g.s(36, 36), 4.19666900000e-10);
    let m = repo_field(GGM05C);
    assert_eq!(m.mu_m3ps2, 3.986004415e14);
    assert_eq!(m.r_ref_m, 6378136.3);
    assert_eq!(m.max_degree, 8);
    assert_eq!(m.c(2, 0), -4.8416945732000e-04);
    assert_eq!(m.s(8, 8), 1.2054023904735e-07);
    println!(
        "GEM-T1 mu {} R {} C20 {:e}; GGM05C mu {} R {} C20 {:e}",
        g.mu_m3ps2,
        g.r_ref_m,
        g.c(2, 0),
        m.mu_m3ps2,
        m.r_ref_m,
        m.c(2, 0)
    );
    let e = SphericalHarmonics::new(&m, 9, 9).unwrap_err().to_string();
    assert!(e.contains("max_degree 8"), "{e}");
}

#[test]
fn missing_file_error_names_the_path() {
    let e = GravityField::from_gfc_file("no/such/field.gfc")
        .unwrap_err()
        .to_string();
    println!("{e}");
    assert!(e.contains("no/such/field.gfc"));
}

#[test]
fn timing_print_8x8() {
    let f = repo_field(GGM05C);
    let sh = SphericalHarmonics::new(&f, 8, 8).unwrap();
    let n = 20_000;
    let mut acc = [0.0; 3];
    let t0 = std::time::Instant::now();
    for i in 0..n {
        let a = sh.accel_ecef([6.8e6 + i as f64, 1.0e5, 2.0e6]);
        acc[0] += a[0];
    }
    let t1 = t0.elapsed().as_secs_f64() / n as f64;
    let t0 = std::time::Instant::now();
    for i in 0..n {
        let (a, g) = sh.accel_and_gradient_ecef([6.8e6 + i as f64, 1.0e5, 2.0e6]);
        acc[1] += a[1] + g[0][1];
    }
    let t2 = t0.elapsed().as_secs_f64() / n as f64;
    println!(
        "8x8 accel: {:.0} ns/eval, accel+gradient: {:.0} ns/eval (build profile dependent) {}",
        t1 * 1e9,
        t2 * 1e9,
        acc[0].is_finite()
    );
}

#[test]
fn degree_zero_truncation_is_the_point_mass() {
    let f = repo_field(GGM05C);
    let sh = SphericalHarmonics::new(&f, 0, 0).unwrap();
    let mut worst: f64 = 0.0;
    for r in points() {
        let (a, g) = sh.accel_and_gradient_ecef(r);
        let want = accel_point_mass(r, f.mu_m3ps2);
        let gw = gradient_point_mass(r, f.mu_m3ps2);
        let gs = f.mu_m3ps2 / norm(r).powi(3);
        worst = worst.max(diff(a, want) / norm(want));
        for i in 0..3 {
            worst = worst.max(diff(g[i], gw[i]) / gs);
        }
    }
    println!("GGM05C truncated to 0x0 vs point mass (accel and gradient): max rel err {worst:.2e}");
    assert!(worst < 1e-14);
}
