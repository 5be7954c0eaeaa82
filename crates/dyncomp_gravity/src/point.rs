//! Point-mass gravity, its gradient, and third-body perturbations.

use dyncomp_math::{Mat3, Vec3};

/// Point-mass acceleration a = -mu r / |r|^3 (Newton; e.g. Montenbruck & Gill 2000, eq. 3.1).
#[inline]
pub fn accel_point_mass(r: Vec3, mu: f64) -> Vec3 {
    let r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    let k = -mu / (r2 * r2.sqrt());
    [k * r[0], k * r[1], k * r[2]]
}

/// Point-mass gravity gradient d a / d r = mu / r^5 (3 r r^T - r^2 I) (Montenbruck & Gill 2000,
/// eq. 7.43).
#[inline]
pub fn gradient_point_mass(r: Vec3, mu: f64) -> Mat3 {
    let r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    let k = mu / (r2 * r2 * r2.sqrt());
    let mut g = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            g[i][j] = k * (3.0 * r[i] * r[j] - if i == j { r2 } else { 0.0 });
        }
    }
    g
}

/// Battin's f(q) = (1+q)^{3/2} - 1 written without cancellation, q (3 + 3q + q^2) / (1 + (1+q)^{3/2})
/// (Battin 1999, "An Introduction to the Mathematics and Methods of Astrodynamics", eq. 8.61).
#[inline]
pub fn battin_f(q: f64) -> f64 {
    let p = 1.0 + q;
    q * (3.0 + q * (3.0 + q)) / (1.0 + p * p.sqrt())
}

/// Third-body perturbation on a vehicle, geocentric: a = -mu (d/|d|^3 + s/|s|^3), d = r - s,
/// in Battin's cancellation-free form a = -mu/|d|^3 (r + f(q) s), q = r.(r - 2s)/s.s
/// (Battin 1999, eqs. 8.60-8.61). `r_vehicle`, `r_body`: positions relative to the central body
/// (e.g. Earth-centred J2000) [m]; `mu_body` [m^3/s^2].
#[inline]
pub fn accel_third_body(r_vehicle: Vec3, r_body: Vec3, mu_body: f64) -> Vec3 {
    let r = r_vehicle;
    let s = r_body;
    let d = [r[0] - s[0], r[1] - s[1], r[2] - s[2]];
    let d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    let s2 = s[0] * s[0] + s[1] * s[1] + s[2] * s[2];
    // r.(r - 2s) = r.r - 2 r.s, formed as r.(d - s) to keep it a single dot product.
    let q = (r[0] * (d[0] - s[0]) + r[1] * (d[1] - s[1]) + r[2] * (d[2] - s[2])) / s2;
    let f = battin_f(q);
    let k = -mu_body / (d2 * d2.sqrt());
    [
        k * (r[0] + f * s[0]),
        k * (r[1] + f * s[1]),
        k * (r[2] + f * s[2]),
    ]
}

/// Third-body perturbation by direct minus indirect term, a = -mu d/|d|^3 - mu s/|s|^3 with
/// d = r - s (JEOD "original method", SCENARIOS.md sec. 5). Loses ~|r|/|s| relative digits to
/// cancellation (about 5e-5 of its size for the Sun seen from LEO); kept for comparison.
#[inline]
pub fn accel_third_body_direct(r_vehicle: Vec3, r_body: Vec3, mu_body: f64) -> Vec3 {
    let d = [
        r_vehicle[0] - r_body[0],
        r_vehicle[1] - r_body[1],
        r_vehicle[2] - r_body[2],
    ];
    let a = accel_point_mass(d, mu_body);
    let b = accel_point_mass(r_body, mu_body);
    // direct term -mu d/|d|^3 minus the central body's own acceleration +mu s/|s|^3.
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// Third-body gravity gradient (the indirect term is uniform): mu/|d|^5 (3 d d^T - d^2 I),
/// d = r_vehicle - r_body (Montenbruck & Gill 2000, eq. 7.43 applied to d).
#[inline]
pub fn gradient_third_body(r_vehicle: Vec3, r_body: Vec3, mu_body: f64) -> Mat3 {
    let d = [
        r_vehicle[0] - r_body[0],
        r_vehicle[1] - r_body[1],
        r_vehicle[2] - r_body[2],
    ];
    gradient_point_mass(d, mu_body)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn point_mass_matches_newton() {
        let mu = 3.986004415e14;
        let r = [7.0e6, 0.0, 0.0];
        let a = accel_point_mass(r, mu);
        let want = -mu / 4.9e13;
        let err = ((a[0] - want) / want).abs();
        println!("point mass rel err {err:.2e}");
        assert!(err < 1e-15 && a[1] == 0.0 && a[2] == 0.0);
        let g = gradient_point_mass(r, mu);
        let want = 2.0 * mu / 3.43e20;
        let err = ((g[0][0] - want) / want).abs();
        println!("point mass gradient xx rel err {err:.2e}");
        assert!(err < 1e-15);
        assert!((g[1][1] + mu / 3.43e20).abs() / (mu / 3.43e20) < 1e-15);
    }

    #[test]
    fn battin_and_direct_agree_for_the_moon() {
        // Moon at ~384,400 km: the cancellation is mild, both forms agree to ~1e-12.
        let r = [6.778e6, 1.2e5, -3.4e5];
        let s = [-2.1e8, 3.0e8, 1.1e8];
        let mu = 4.902801076e12;
        let a = accel_third_body(r, s, mu);
        let b = accel_third_body_direct(r, s, mu);
        let na = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
        let diff = ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
        println!(
            "Moon third body |a| = {na:.6e}, Battin vs direct rel diff {:.2e}",
            diff / na
        );
        assert!(diff / na < 1e-10);
        // Tidal magnitude check: ~ 2 mu r / s^3 order of magnitude.
        let s_norm = (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]).sqrt();
        let scale = mu * 6.78e6 / s_norm.powi(3);
        assert!(na > 0.5 * scale && na < 2.5 * scale);
    }
}
