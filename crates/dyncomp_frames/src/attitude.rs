//! Attitude conventions of SIM_dyncomp (SCENARIOS.md 10.2/10.3, LOG_SCHEMA.md): LVLH frame,
//! passive Euler sequences and the left-transformation quaternion.
//!
//! Every matrix is a passive transformation `v_to = T v_from` (`T_from_to`).

use dyncomp_math::{cross, dot, mat_mul, norm, rot1, rot2, rot3, scale, transpose, Mat3, Vec3};

use crate::FramesError;

/// T_j2000_to_lvlh of a position/velocity pair (any inertial frame): z = -r/|r| (nadir),
/// y = -h/|h| (negative orbit normal), x = y x z (JEOD lvlh_frame.cc, SCENARIOS.md 10.2).
pub fn lvlh_from_rv(r: Vec3, v: Vec3) -> Mat3 {
    let h = cross(r, v);
    let z = scale(-1.0 / norm(r), r);
    let y = scale(-1.0 / norm(h), h);
    let x = cross(y, z);
    [x, y, z]
}

/// Angular velocity of LVLH w.r.t. inertial, in LVLH axes: [0, -|r x v| / |r|^2, 0]
/// (SCENARIOS.md 10.2; exact for the instantaneous rectilinear LVLH frame's y rate).
pub fn lvlh_angular_velocity(r: Vec3, v: Vec3) -> Vec3 {
    let h = norm(cross(r, v));
    [0.0, -h / dot(r, r), 0.0]
}

/// Euler sequences (JEOD orientation.hh names). Angles are given in sequence order
/// [a1, a2, a3] and T = M_k(a3) M_j(a2) M_i(a1) for the axes (i, j, k) of the name.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EulerSequence {
    RollPitchYaw,
    RollYawPitch,
    PitchYawRoll,
    PitchRollYaw,
    YawRollPitch,
    YawPitchRoll,
    RollPitchRoll,
    RollYawRoll,
    PitchYawPitch,
    PitchRollPitch,
    YawRollYaw,
    YawPitchYaw,
}

impl EulerSequence {
    /// All twelve sequences.
    pub const ALL: [EulerSequence; 12] = [
        Self::RollPitchYaw,
        Self::RollYawPitch,
        Self::PitchYawRoll,
        Self::PitchRollYaw,
        Self::YawRollPitch,
        Self::YawPitchRoll,
        Self::RollPitchRoll,
        Self::RollYawRoll,
        Self::PitchYawPitch,
        Self::PitchRollPitch,
        Self::YawRollYaw,
        Self::YawPitchYaw,
    ];

    /// The snake-case name, e.g. "roll_pitch_yaw".
    pub fn name(self) -> &'static str {
        match self {
            Self::RollPitchYaw => "roll_pitch_yaw",
            Self::RollYawPitch => "roll_yaw_pitch",
            Self::PitchYawRoll => "pitch_yaw_roll",
            Self::PitchRollYaw => "pitch_roll_yaw",
            Self::YawRollPitch => "yaw_roll_pitch",
            Self::YawPitchRoll => "yaw_pitch_roll",
            Self::RollPitchRoll => "roll_pitch_roll",
            Self::RollYawRoll => "roll_yaw_roll",
            Self::PitchYawPitch => "pitch_yaw_pitch",
            Self::PitchRollPitch => "pitch_roll_pitch",
            Self::YawRollYaw => "yaw_roll_yaw",
            Self::YawPitchYaw => "yaw_pitch_yaw",
        }
    }

    /// Parse a sequence name (case-insensitive, "roll_pitch_yaw" or JEOD's "Roll_Pitch_Yaw").
    pub fn from_name(name: &str) -> Result<Self, FramesError> {
        let lower = name.trim().to_ascii_lowercase();
        Self::ALL
            .iter()
            .copied()
            .find(|s| s.name() == lower)
            .ok_or_else(|| FramesError::UnknownEulerSequence(name.to_string()))
    }

    /// Axis indices (0 = X roll, 1 = Y pitch, 2 = Z yaw) of the three rotations, in order.
    pub fn axes(self) -> [usize; 3] {
        match self {
            Self::RollPitchYaw => [0, 1, 2],
            Self::RollYawPitch => [0, 2, 1],
            Self::PitchYawRoll => [1, 2, 0],
            Self::PitchRollYaw => [1, 0, 2],
            Self::YawRollPitch => [2, 0, 1],
            Self::YawPitchRoll => [2, 1, 0],
            Self::RollPitchRoll => [0, 1, 0],
            Self::RollYawRoll => [0, 2, 0],
            Self::PitchYawPitch => [1, 2, 1],
            Self::PitchRollPitch => [1, 0, 1],
            Self::YawRollYaw => [2, 0, 2],
            Self::YawPitchYaw => [2, 1, 2],
        }
    }
}

fn passive_rot(axis: usize, a: f64) -> Mat3 {
    match axis {
        0 => rot1(a),
        1 => rot2(a),
        _ => rot3(a),
    }
}

/// Passive Euler transformation T = M_k(a3) M_j(a2) M_i(a1), angles in sequence order
/// (JEOD euler_angles.cc; SCENARIOS.md 10.3).
pub fn euler_to_matrix(seq: EulerSequence, angles: [f64; 3]) -> Mat3 {
    let [i, j, k] = seq.axes();
    mat_mul(
        &passive_rot(k, angles[2]),
        &mat_mul(&passive_rot(j, angles[1]), &passive_rot(i, angles[0])),
    )
}

/// Euler angles [a1, a2, a3] of a transformation matrix for `seq` (inverse of
/// [`euler_to_matrix`]); middle angle by atan2 of a cosine-side norm (accurate near
/// gimbal lock), last angle from the residual rotation (matrix reproduced to ~1e-16 everywhere).
/// Ranges: a1, a3 in (-pi, pi]; a2 in [-pi/2, pi/2] (Tait-Bryan) or [0, pi] (proper Euler).
pub fn matrix_to_euler(seq: EulerSequence, t: &Mat3) -> [f64; 3] {
    let [i, j, k_seq] = seq.axes();
    // Active form: R = T^T = R_i(a1) R_j(a2) R_k(a3), R_n(x) = active rotation about n.
    let r = transpose(t);
    let proper = i == k_seq;
    let k = if proper { 3 - i - j } else { k_seq };
    // s = +1 when (i, j, k) is a cyclic permutation of (0, 1, 2).
    let s = if (j + 3 - i) % 3 == 1 { 1.0 } else { -1.0 };
    // a2 and a1 in closed form; a3 from the residual rotation, so that the three angles
    // reproduce the matrix even where a1 is ill-conditioned (gimbal lock: the error of a1,
    // ~eps/|cos a2|, is absorbed by a3 and the reconstruction error stays O(eps)).
    let (a1, a2) = if proper {
        let sb = r[i][j].hypot(r[i][k]);
        (r[j][i].atan2(-s * r[k][i]), sb.atan2(r[i][i]))
    } else {
        let cb = r[i][i].hypot(r[i][j]);
        ((-s * r[j][k]).atan2(r[k][k]), (s * r[i][k]).atan2(cb))
    };
    // R_k(a3) = (R_i(a1) R_j(a2))^T R = M_j(a2) M_i(a1) R  (R_n(x)^T = M_n(x)).
    let m = mat_mul(&passive_rot(j, a2), &mat_mul(&passive_rot(i, a1), &r));
    let (p, q) = ((k_seq + 1) % 3, (k_seq + 2) % 3);
    [a1, a2, m[q][p].atan2(m[p][p])]
}

/// Left-transformation quaternion, scalar first (JEOD Q_parent_this): a frame rotated by
/// angle th about unit axis u has q = [cos(th/2), -sin(th/2) u], and
/// T = (s^2 - v.v) I + 2 v v^T + 2 s [v x] (COLUMNS.md, LOG_SCHEMA.md).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quat {
    pub s: f64,
    pub v: Vec3,
}

impl Quat {
    /// The identity quaternion.
    pub const IDENTITY: Quat = Quat {
        s: 1.0,
        v: [0.0, 0.0, 0.0],
    };

    /// Quaternion of the frame rotated by `angle` [rad] about unit `axis`.
    pub fn from_axis_angle(axis: Vec3, angle: f64) -> Self {
        let u = scale(1.0 / norm(axis), axis);
        let (sh, ch) = (0.5 * angle).sin_cos();
        Quat {
            s: ch,
            v: scale(-sh, u),
        }
    }

    /// Quaternion of a transformation matrix (Shepperd 1978, J. Guidance 1, 223: the largest
    /// of 4s^2, 4v_i^2 chosen as pivot), normalised, with s >= 0.
    pub fn from_matrix(t: &Mat3) -> Self {
        let tr = t[0][0] + t[1][1] + t[2][2];
        let cands = [
            1.0 + tr,
            1.0 + 2.0 * t[0][0] - tr,
            1.0 + 2.0 * t[1][1] - tr,
            1.0 + 2.0 * t[2][2] - tr,
        ];
        let mut piv = 0;
        for n in 1..4 {
            if cands[n] > cands[piv] {
                piv = n;
            }
        }
        // T - T^T = 4 s [v x]; T + T^T off-diagonals = 4 v_i v_j.
        let (d0, d1, d2) = (t[2][1] - t[1][2], t[0][2] - t[2][0], t[1][0] - t[0][1]);
        let (s01, s02, s12) = (t[0][1] + t[1][0], t[0][2] + t[2][0], t[1][2] + t[2][1]);
        let w = 0.5 * cands[piv].max(0.0).sqrt(); // the pivot component's magnitude
        let f = 0.25 / w;
        let q = match piv {
            0 => Quat {
                s: w,
                v: [d0 * f, d1 * f, d2 * f],
            },
            1 => Quat {
                s: d0 * f,
                v: [w, s01 * f, s02 * f],
            },
            2 => Quat {
                s: d1 * f,
                v: [s01 * f, w, s12 * f],
            },
            _ => Quat {
                s: d2 * f,
                v: [s02 * f, s12 * f, w],
            },
        };
        let q = q.normalize();
        if q.s < 0.0 {
            q.neg()
        } else {
            q
        }
    }

    /// The transformation matrix T = (s^2 - v.v) I + 2 v v^T + 2 s [v x].
    pub fn to_matrix(&self) -> Mat3 {
        let (s, v) = (self.s, self.v);
        let d = s * s - dot(v, v);
        let mut t = [[0.0; 3]; 3];
        for a in 0..3 {
            for b in 0..3 {
                t[a][b] = 2.0 * v[a] * v[b];
            }
            t[a][a] += d;
        }
        // 2 s [v x] with [v x] = [[0,-v2,v1],[v2,0,-v0],[-v1,v0,0]].
        t[0][1] -= 2.0 * s * v[2];
        t[0][2] += 2.0 * s * v[1];
        t[1][0] += 2.0 * s * v[2];
        t[1][2] -= 2.0 * s * v[0];
        t[2][0] -= 2.0 * s * v[1];
        t[2][1] += 2.0 * s * v[0];
        t
    }

    /// Composition matching matrix products: (a.mul(b)).to_matrix() = a.to_matrix() b.to_matrix()
    /// (the Hamilton product a b).
    pub fn mul(&self, other: &Quat) -> Quat {
        let (a, b) = (self, other);
        let c = cross(a.v, b.v);
        Quat {
            s: a.s * b.s - dot(a.v, b.v),
            v: [
                a.s * b.v[0] + b.s * a.v[0] + c[0],
                a.s * b.v[1] + b.s * a.v[1] + c[1],
                a.s * b.v[2] + b.s * a.v[2] + c[2],
            ],
        }
    }

    /// Conjugate (the inverse transformation for a unit quaternion).
    pub fn conj(&self) -> Quat {
        Quat {
            s: self.s,
            v: scale(-1.0, self.v),
        }
    }

    /// Negation (same transformation).
    pub fn neg(&self) -> Quat {
        Quat {
            s: -self.s,
            v: scale(-1.0, self.v),
        }
    }

    /// Norm sqrt(s^2 + v.v).
    pub fn norm(&self) -> f64 {
        (self.s * self.s + dot(self.v, self.v)).sqrt()
    }

    /// Unit quaternion in the same direction.
    pub fn normalize(&self) -> Quat {
        let n = self.norm();
        Quat {
            s: self.s / n,
            v: scale(1.0 / n, self.v),
        }
    }
}

/// Angle [rad, 0..pi] of the rotation taking frame q1 to frame q2 (sign-insensitive):
/// 2 atan2(|v|, |s|) of q2 q1^*.
pub fn rotation_angle_between(q1: &Quat, q2: &Quat) -> f64 {
    let d = q2.mul(&q1.conj());
    2.0 * norm(d.v).atan2(d.s.abs())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn max_diff(a: &Mat3, b: &Mat3) -> f64 {
        let mut m = 0.0f64;
        for i in 0..3 {
            for j in 0..3 {
                m = m.max((a[i][j] - b[i][j]).abs());
            }
        }
        m
    }

    #[test]
    fn euler_round_trips_all_sequences() {
        let d = std::f64::consts::PI / 180.0;
        let mut worst = 0.0f64;
        for seq in EulerSequence::ALL {
            let proper = seq.axes()[0] == seq.axes()[2];
            let mids: &[f64] = if proper {
                &[1e-14, 1e-7, 0.3, 1.2, 2.9, std::f64::consts::PI - 1e-9]
            } else {
                &[-89.999999 * d, -0.7, 0.0, 0.4, 89.99999999 * d, 90.0 * d]
            };
            for &a2 in mids {
                for &(a1, a3) in &[(0.3, -2.0), (-3.0, 3.1), (0.0, 0.0), (2.5, 0.1)] {
                    let t = euler_to_matrix(seq, [a1, a2, a3]);
                    let ang = matrix_to_euler(seq, &t);
                    let t2 = euler_to_matrix(seq, ang);
                    worst = worst.max(max_diff(&t, &t2));
                    if (proper && a2 > 0.1 && a2 < 3.0) || (!proper && a2.abs() < 1.5) {
                        let e = (ang[0] - a1)
                            .abs()
                            .max((ang[1] - a2).abs())
                            .max((ang[2] - a3).abs());
                        assert!(e < 1e-12, "{seq:?} {a1} {a2} {a3} -> {ang:?}");
                    }
                }
            }
        }
        println!("Euler matrix round trip worst element error {worst:.2e}");
        assert!(worst < 1e-14);
    }

    #[test]
    fn single_axis_passive_and_quaternion() {
        // A frame rotated by +30 deg about Z: x_body components of inertial X = cos 30.
        let th = 30f64.to_radians();
        let t = euler_to_matrix(EulerSequence::YawPitchRoll, [th, 0.0, 0.0]);
        assert_eq!(t, rot3(th));
        let q = Quat::from_axis_angle([0.0, 0.0, 1.0], th);
        let e = max_diff(&q.to_matrix(), &t);
        println!("quat(axis Z, 30 deg) vs R3: {e:.2e}; q = {q:?}");
        assert!(e < 1e-15 && q.v[2] < 0.0);
        let mut worst = 0.0f64;
        for seq in [
            EulerSequence::RollPitchYaw,
            EulerSequence::PitchYawRoll,
            EulerSequence::YawPitchRoll,
        ] {
            for &ang in &[
                [0.1, 0.2, 0.3],
                [3.0, -1.5, 2.0],
                [-2.9, 1.4, -3.1],
                [3.1, 0.0, 0.0],
            ] {
                let t = euler_to_matrix(seq, ang);
                let q = Quat::from_matrix(&t);
                worst = worst.max(max_diff(&q.to_matrix(), &t));
                assert!(q.s >= 0.0);
                let t2 = euler_to_matrix(seq, [ang[2], ang[0], ang[1]]);
                let q2 = Quat::from_matrix(&t2);
                worst = worst.max(max_diff(&q.mul(&q2).to_matrix(), &mat_mul(&t, &t2)));
            }
        }
        println!("quaternion/matrix consistency worst {worst:.2e}");
        assert!(worst < 1e-15 * 4.0);
        let a = Quat::from_axis_angle([1.0, 1.0, 0.0], 0.2);
        let b = a.mul(&Quat::from_axis_angle([0.0, 0.0, 1.0], 0.5));
        let e = (rotation_angle_between(&a, &b.neg()) - 0.5).abs();
        println!("rotation_angle_between error {e:.2e}");
        assert!(e < 1e-15);
    }

    #[test]
    fn lvlh_typical_orbit() {
        let r = [-4292653.41, 955168.47, 5139356.57];
        let v = [109.649663, -7527.726490, 1484.521489];
        let t = lvlh_from_rv(r, v);
        let w = lvlh_angular_velocity(r, v);
        // SCENARIOS.md 10.1 table: h/r^2 = 1.134454e-3 rad/s.
        println!("LVLH rate {:.9e} (spec 1.134454e-3)", -w[1]);
        assert!((w[1] + 1.134454e-3).abs() < 6e-10);
        let tt = mat_mul(&t, &transpose(&t));
        assert!(max_diff(&tt, &dyncomp_math::IDENTITY) < 1e-15);
        // x roughly along velocity, z toward the centre.
        assert!(dot(t[0], v) > 0.99 * norm(v) && dot(t[2], r) < 0.0);
    }
}
