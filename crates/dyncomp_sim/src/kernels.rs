//! Small kernels of the simulation loop: attitude representations, LVLH, Euler sequences,
//! osculating elements, point-mass and gravity-gradient physics, rigid-body equations.
//!
//! Pure functions in SI units. Conventions are those of `shared/spec/SCENARIOS.md`
//! (sec. 9, 10.2, 10.3) and `shared/spec/LOG_SCHEMA.md`.

use dyncomp_math::{
    add, cross, dot, mat_mul, mat_vec, norm, rot1, rot2, rot3, scale, skew, sub, unit, Mat3, Vec3,
};

/// A named Euler sequence of passive rotations: T = M(a3) M(a2) M(a1) (SCENARIOS.md 10.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EulerSeq {
    /// Z-Y-X, angles [yaw, pitch, roll].
    YawPitchRoll,
    /// X-Y-Z, angles [roll, pitch, yaw].
    RollPitchYaw,
    /// Y-Z-X, angles [pitch, yaw, roll].
    PitchYawRoll,
}

impl EulerSeq {
    /// Parse the contract's sequence name; `None` for an unknown name.
    pub fn parse(name: &str) -> Option<Self> {
        match name {
            "yaw_pitch_roll" => Some(Self::YawPitchRoll),
            "roll_pitch_yaw" => Some(Self::RollPitchYaw),
            "pitch_yaw_roll" => Some(Self::PitchYawRoll),
            _ => None,
        }
    }
}

/// Parent->body matrix of an Euler sequence, T = M(a3) M(a2) M(a1) (SCENARIOS.md 10.3).
pub fn euler_to_matrix(seq: EulerSeq, a: [f64; 3]) -> Mat3 {
    match seq {
        EulerSeq::YawPitchRoll => mat_mul(&rot1(a[2]), &mat_mul(&rot2(a[1]), &rot3(a[0]))),
        EulerSeq::RollPitchYaw => mat_mul(&rot3(a[2]), &mat_mul(&rot2(a[1]), &rot1(a[0]))),
        EulerSeq::PitchYawRoll => mat_mul(&rot1(a[2]), &mat_mul(&rot3(a[1]), &rot2(a[0]))),
    }
}

/// Euler angles (order of the sequence) of a parent->body matrix; middle angle in [-pi/2, pi/2].
pub fn matrix_to_euler(seq: EulerSeq, t: &Mat3) -> [f64; 3] {
    let clamp = |x: f64| x.clamp(-1.0, 1.0);
    match seq {
        EulerSeq::YawPitchRoll => [
            t[0][1].atan2(t[0][0]),
            clamp(-t[0][2]).asin(),
            t[1][2].atan2(t[2][2]),
        ],
        EulerSeq::RollPitchYaw => [
            (-t[2][1]).atan2(t[2][2]),
            clamp(t[2][0]).asin(),
            (-t[1][0]).atan2(t[0][0]),
        ],
        EulerSeq::PitchYawRoll => [
            (-t[0][2]).atan2(t[0][0]),
            clamp(t[0][1]).asin(),
            (-t[2][1]).atan2(t[1][1]),
        ],
    }
}

/// Matrix of a left-transformation quaternion q = [s, v]: T = (s^2 - v.v) I + 2 v v^T + 2 s [v x]
/// (shared/reference/jeod/COLUMNS.md; JEOD quaternion convention).
pub fn quat_to_matrix(q: [f64; 4]) -> Mat3 {
    let (s, v) = (q[0], [q[1], q[2], q[3]]);
    let d = s * s - dot(v, v);
    let k = skew(v);
    let mut t = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            t[i][j] = 2.0 * v[i] * v[j] + 2.0 * s * k[i][j] + if i == j { d } else { 0.0 };
        }
    }
    t
}

/// Left-transformation quaternion (scalar first, s >= 0) of a rotation matrix (inverse of
/// [`quat_to_matrix`]); Shepperd's choice of the largest component for accuracy.
pub fn matrix_to_quat(t: &Mat3) -> [f64; 4] {
    let tr = t[0][0] + t[1][1] + t[2][2];
    let c = [tr, t[0][0], t[1][1], t[2][2]];
    let mut k = 0;
    for i in 1..4 {
        if c[i] > c[k] {
            k = i;
        }
    }
    let q = match k {
        0 => {
            let s = 0.5 * (1.0 + tr).sqrt();
            let f = 0.25 / s;
            [
                s,
                f * (t[2][1] - t[1][2]),
                f * (t[0][2] - t[2][0]),
                f * (t[1][0] - t[0][1]),
            ]
        }
        1 => {
            let x = 0.5 * (1.0 + t[0][0] - t[1][1] - t[2][2]).sqrt();
            let f = 0.25 / x;
            [
                f * (t[2][1] - t[1][2]),
                x,
                f * (t[0][1] + t[1][0]),
                f * (t[0][2] + t[2][0]),
            ]
        }
        2 => {
            let y = 0.5 * (1.0 - t[0][0] + t[1][1] - t[2][2]).sqrt();
            let f = 0.25 / y;
            [
                f * (t[0][2] - t[2][0]),
                f * (t[0][1] + t[1][0]),
                y,
                f * (t[1][2] + t[2][1]),
            ]
        }
        _ => {
            let z = 0.5 * (1.0 - t[0][0] - t[1][1] + t[2][2]).sqrt();
            let f = 0.25 / z;
            [
                f * (t[1][0] - t[0][1]),
                f * (t[0][2] + t[2][0]),
                f * (t[1][2] + t[2][1]),
                z,
            ]
        }
    };
    if q[0] < 0.0 {
        [-q[0], -q[1], -q[2], -q[3]]
    } else {
        q
    }
}

/// Rate of a left-transformation quaternion: q_dot = -1/2 [0, w] (x) q (Hamilton product), w the
/// body rate wrt the parent in body axes (from T_dot = -[w x] T).
pub fn quat_rate(q: [f64; 4], w_body: Vec3) -> [f64; 4] {
    let v = [q[1], q[2], q[3]];
    let wxv = cross(w_body, v);
    [
        0.5 * dot(w_body, v),
        -0.5 * (q[0] * w_body[0] + wxv[0]),
        -0.5 * (q[0] * w_body[1] + wxv[1]),
        -0.5 * (q[0] * w_body[2] + wxv[2]),
    ]
}

/// q / |q|
pub fn quat_normalize(q: [f64; 4]) -> [f64; 4] {
    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    [q[0] / n, q[1] / n, q[2] / n, q[3] / n]
}

/// J2000->LVLH matrix: z = -r/|r|, y = -h/|h|, x = y x z (SCENARIOS.md 10.2); rows are the axes.
pub fn t_j2000_to_lvlh(r: Vec3, v: Vec3) -> Mat3 {
    let z = scale(-1.0, unit(r));
    let y = scale(-1.0, unit(cross(r, v)));
    let x = cross(y, z);
    [x, y, z]
}

/// Angular velocity of LVLH wrt inertial, in LVLH axes: [0, -|h|/r^2, 0] (SCENARIOS.md 10.2).
pub fn w_lvlh_in_lvlh(r: Vec3, v: Vec3) -> Vec3 {
    [0.0, -norm(cross(r, v)) / dot(r, r), 0.0]
}

/// Point-mass gravity a = -mu r / |r|^3 (Newton).
pub fn point_mass_accel(mu: f64, r: Vec3) -> Vec3 {
    let r2 = dot(r, r);
    scale(-mu / (r2 * r2.sqrt()), r)
}

/// Point-mass gravity-gradient matrix G = mu/r^5 (3 r r^T - r^2 I) (SCENARIOS.md sec. 9).
pub fn point_mass_gradient(mu: f64, r: Vec3) -> Mat3 {
    let r2 = dot(r, r);
    let k = mu / (r2 * r2 * r2.sqrt());
    let mut g = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            g[i][j] = k * (3.0 * r[i] * r[j] - if i == j { r2 } else { 0.0 });
        }
    }
    g
}

/// Gravity-gradient torque from the body-axes gradient G and inertia I: tau_i = eps_ijk (G I)_jk,
/// the component form of SCENARIOS.md sec. 9 (= 3 mu/r^5 r x I r for a point mass).
pub fn gravity_gradient_torque(g_body: &Mat3, inertia: &Mat3) -> Vec3 {
    let gi = mat_mul(g_body, inertia);
    [
        gi[1][2] - gi[2][1],
        gi[2][0] - gi[0][2],
        gi[0][1] - gi[1][0],
    ]
}

/// Euler's rigid-body equation: w_dot = I^-1 (tau - w x I w), body axes.
pub fn euler_wdot(inertia: &Mat3, inertia_inv: &Mat3, w: Vec3, tau: Vec3) -> Vec3 {
    let h = mat_vec(inertia, w);
    mat_vec(inertia_inv, sub(tau, cross(w, h)))
}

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
    add(w_rel_body, mat_vec(t_lvlh_body, w_lvlh_in_lvlh(r, v)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quaternion_matrix_round_trip_and_rate() {
        let t = euler_to_matrix(EulerSeq::RollPitchYaw, [0.3, -1.2, 2.5]);
        let q = matrix_to_quat(&t);
        let t2 = quat_to_matrix(q);
        let mut err: f64 = 0.0;
        for i in 0..3 {
            for j in 0..3 {
                err = err.max((t[i][j] - t2[i][j]).abs());
            }
        }
        println!("quaternion round trip max error {err:e}");
        assert!(err < 1e-15);
        // q_dot must reproduce T_dot = -[w x] T (finite difference of the matrix).
        let w = [0.01, -0.02, 0.03];
        let qd = quat_rate(q, w);
        let h = 1e-6;
        let qp = quat_to_matrix([
            q[0] + h * qd[0],
            q[1] + h * qd[1],
            q[2] + h * qd[2],
            q[3] + h * qd[3],
        ]);
        let qm = quat_to_matrix([
            q[0] - h * qd[0],
            q[1] - h * qd[1],
            q[2] - h * qd[2],
            q[3] - h * qd[3],
        ]);
        let expect = mat_mul(&skew(w), &t);
        let mut err2: f64 = 0.0;
        for i in 0..3 {
            for j in 0..3 {
                err2 = err2.max(((qp[i][j] - qm[i][j]) / (2.0 * h) + expect[i][j]).abs());
            }
        }
        println!("T_dot = -[w x] T max error {err2:e}");
        assert!(err2 < 1e-9);
    }

    #[test]
    fn euler_round_trip_all_sequences() {
        for seq in [
            EulerSeq::YawPitchRoll,
            EulerSeq::RollPitchYaw,
            EulerSeq::PitchYawRoll,
        ] {
            let a = [0.4, -0.7, 1.9];
            let b = matrix_to_euler(seq, &euler_to_matrix(seq, a));
            let err = (0..3).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max);
            println!("{seq:?} Euler round trip error {err:e}");
            assert!(err < 1e-14);
        }
    }

    #[test]
    fn gravity_gradient_torque_matches_point_mass_formula() {
        let i = [
            [1.02e8, -6.96e6, -5.48e6],
            [-6.96e6, 0.91e8, 5.90e5],
            [-5.48e6, 5.90e5, 1.64e8],
        ];
        let r = [-4292653.41, 955168.47, 5139356.57];
        let mu = 3.986004415e14;
        let tau = gravity_gradient_torque(&point_mass_gradient(mu, r), &i);
        let rm = norm(r);
        let expect = scale(3.0 * mu / rm.powi(5), cross(r, mat_vec(&i, r)));
        let err = norm(sub(tau, expect)) / norm(expect);
        println!("gravity-gradient torque relative error {err:e}");
        assert!(err < 1e-14);
    }
}
