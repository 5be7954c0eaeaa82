//! Kernels of the simulation loop that no physics crate provides: osculating elements and the
//! inertial body rate of an LVLH-relative initial rate. Attitude, LVLH, Euler-sequence,
//! rigid-body and gravity kernels come from dyncomp_frames, dyncomp_dynamics and
//! dyncomp_gravity (tested there against JEOD's rows and analytic references).
//!
//! Pure functions in SI units. Conventions are those of SCENARIOS.md
//! (sec. 10.2, 10.4) and the log schema (docs/log_schema.md).

use dyncomp_frames::lvlh_angular_velocity;
use dyncomp_math::{add, cross, dot, mat_vec, norm, scale, sub, Mat3, Vec3};

/// Osculating Keplerian elements [a, e, i, raan, argp, ta] of (r, v) about a body of mu
/// (classical two-body relations, e.g. Vallado, *Fundamentals of Astrodynamics*, alg. 9).
pub fn osculating_elements(mu: f64, r: Vec3, v: Vec3) -> [f64; 6] {
    let rm = norm(r);
    let v2 = dot(v, v);
    let h = cross(r, v);
    let hm = norm(h);
    let a = 1.0 / (2.0 / rm - v2 / mu);
    let e_vec = sub(scale((v2 - mu / rm) / mu, r), scale(dot(r, v) / mu, v));
    let e = norm(e_vec);
    let inc = (h[2] / hm).clamp(-1.0, 1.0).acos();
    let n = [-h[1], h[0], 0.0];
    let nm = norm(n);
    let two_pi = 2.0 * std::f64::consts::PI;
    let wrap = |x: f64| if x < 0.0 { x + two_pi } else { x };
    let raan = if nm > 0.0 {
        wrap(n[1].atan2(n[0]))
    } else {
        0.0
    };
    // Angles measured in the orbit plane with atan2 of (projection on h x n, projection on n).
    let argp = if nm > 0.0 && e > 0.0 {
        let p = cross(h, n);
        wrap((dot(e_vec, p) / (hm * nm)).atan2(dot(e_vec, n) / nm))
    } else {
        0.0
    };
    let ta = if e > 0.0 {
        let p = cross(h, e_vec);
        wrap((dot(r, p) / (hm * e)).atan2(dot(r, e_vec) / e))
    } else {
        0.0
    };
    [a, e, inc, raan, argp, ta]
}

/// Inertial body rate from a rate relative to LVLH: w = w_rel + T_lvlh_body [0, -|h|/r^2, 0]
/// (SCENARIOS.md 10.4).
pub fn w_inertial_from_lvlh_rate(t_lvlh_body: &Mat3, w_rel_body: Vec3, r: Vec3, v: Vec3) -> Vec3 {
    add(
        w_rel_body,
        mat_vec(t_lvlh_body, lvlh_angular_velocity(r, v)),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A circular equatorial orbit and an inclined ellipse at perigee: elements known exactly.
    #[test]
    fn osculating_elements_of_known_orbits() {
        let mu: f64 = 3.986004415e14;
        let r0: f64 = 7.0e6;
        let vc = (mu / r0).sqrt();
        let el = osculating_elements(mu, [r0, 0.0, 0.0], [0.0, vc, 0.0]);
        let e1 = ((el[0] - r0) / r0).abs().max(el[1]).max(el[2]);
        println!("circular equatorial: |da/a|, e, i max {e1:e}");
        assert!(e1 < 1e-15);
        // Perigee of a = 8000 km, e = 0.1, i = 30 deg, raan = 0, argp = 0 on the x axis.
        let (a, e, inc) = (8.0e6, 0.1, 30f64.to_radians());
        let rp = a * (1.0 - e);
        let vp = (mu * (1.0 + e) / rp).sqrt();
        let el = osculating_elements(mu, [rp, 0.0, 0.0], [0.0, vp * inc.cos(), vp * inc.sin()]);
        let errs = [
            (el[0] - a).abs() / a,
            (el[1] - e).abs(),
            (el[2] - inc).abs(),
            el[3].min(2.0 * std::f64::consts::PI - el[3]),
            el[4].min(2.0 * std::f64::consts::PI - el[4]),
            el[5].min(2.0 * std::f64::consts::PI - el[5]),
        ];
        let worst = errs.iter().copied().fold(0.0, f64::max);
        println!("inclined ellipse at perigee: element errors {errs:?}");
        assert!(worst < 1e-13);
    }
}
