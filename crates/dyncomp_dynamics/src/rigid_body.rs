//! Rigid-body rotational dynamics in body axes, SI units.
//!
//! Attitude is the JEOD *left transformation* quaternion, scalar first (the log's
//! `Q_parent_this`): for a body frame rotated by `th` about the unit axis `u` of the parent
//! (inertial) frame, `q = [cos(th/2), -sin(th/2) u]`, and its transformation matrix
//! `T(q) = (s^2 - v.v) I + 2 v v^T + 2 s [v x]` gives `v_body = T(q) v_parent`. In Hamilton
//! quaternion products this is `v_body = q (x) v_parent (x) q*`. Derivations:
//! `docs/models/rigid_body.md`.

use dyncomp_math::{cross, mat_vec, sub, Mat3, Vec3};

/// Scalar-first quaternion `[s, v0, v1, v2]`.
pub type Quat = [f64; 4];

/// Euler's equations for a rigid body: `w_dot = I^-1 (tau - w x I w)` with the full inertia
/// tensor about the CM, all in body axes \[rad/s^2\] (Goldstein, Classical Mechanics, eq. 5.39).
#[inline]
pub fn euler_rigid_body(inertia: &Mat3, inertia_inv: &Mat3, w: Vec3, torque: Vec3) -> Vec3 {
    let h_body = mat_vec(inertia, w);
    mat_vec(inertia_inv, sub(torque, cross(w, h_body)))
}

/// Hamilton product `a (x) b = [a0 b0 - a.b, a0 b + b0 a + a x b]`; with left transformation
/// quaternions `T(a (x) b) = T(a) T(b)`, so `q_parent_to_c = q_b_to_c (x) q_parent_to_b`.
#[inline]
pub fn quat_multiply(a: Quat, b: Quat) -> Quat {
    [
        a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
        a[0] * b[1] + b[0] * a[1] + a[2] * b[3] - a[3] * b[2],
        a[0] * b[2] + b[0] * a[2] + a[3] * b[1] - a[1] * b[3],
        a[0] * b[3] + b[0] * a[3] + a[1] * b[2] - a[2] * b[1],
    ]
}

/// Conjugate `[s, -v]` (the inverse of a unit quaternion; `T(q*) = T(q)^T`).
#[inline]
pub fn quat_conjugate(q: Quat) -> Quat {
    [q[0], -q[1], -q[2], -q[3]]
}

/// Time derivative of the left transformation quaternion for the body rate `w_body`
/// (body w.r.t. parent, body axes): `q_dot = -1/2 [0, w] (x) q`, i.e.
/// `s_dot = 1/2 w.v`, `v_dot = -1/2 (s w + w x v)` (derived in docs/models/rigid_body.md
/// from `T_dot = -[w x] T`).
#[inline]
pub fn quat_derivative(q: Quat, w_body: Vec3) -> Quat {
    let (s, v) = (q[0], [q[1], q[2], q[3]]);
    let wxv = cross(w_body, v);
    [
        0.5 * (w_body[0] * v[0] + w_body[1] * v[1] + w_body[2] * v[2]),
        -0.5 * (s * w_body[0] + wxv[0]),
        -0.5 * (s * w_body[1] + wxv[1]),
        -0.5 * (s * w_body[2] + wxv[2]),
    ]
}

/// `q / |q|` (unit quaternion); a zero quaternion is returned unchanged.
#[inline]
pub fn quat_normalize(q: Quat) -> Quat {
    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    if n == 0.0 {
        return q;
    }
    let inv = 1.0 / n;
    [q[0] * inv, q[1] * inv, q[2] * inv, q[3] * inv]
}

/// `q` or `-q`, whichever is on the same hemisphere as `q_prev` (`q.q_prev >= 0`); both
/// represent the same attitude, this keeps a logged quaternion history continuous.
#[inline]
pub fn quat_sign_continuity(q: Quat, q_prev: Quat) -> Quat {
    let d = q[0] * q_prev[0] + q[1] * q_prev[1] + q[2] * q_prev[2] + q[3] * q_prev[3];
    if d < 0.0 {
        [-q[0], -q[1], -q[2], -q[3]]
    } else {
        q
    }
}

/// Transformation matrix of a unit left transformation quaternion,
/// `T(q) = (s^2 - v.v) I + 2 v v^T + 2 s [v x]` (JEOD quaternion model, app_trans.tex);
/// `v_body = T v_parent`.
pub fn quat_to_transform(q: Quat) -> Mat3 {
    let (s, x, y, z) = (q[0], q[1], q[2], q[3]);
    let d = s * s - x * x - y * y - z * z;
    [
        [
            d + 2.0 * x * x,
            2.0 * (x * y - s * z),
            2.0 * (x * z + s * y),
        ],
        [
            2.0 * (x * y + s * z),
            d + 2.0 * y * y,
            2.0 * (y * z - s * x),
        ],
        [
            2.0 * (x * z - s * y),
            2.0 * (y * z + s * x),
            d + 2.0 * z * z,
        ],
    ]
}

/// Unit left transformation quaternion of a proper orthogonal transformation matrix `t`
/// (inverse of [`quat_to_transform`]), scalar part >= 0; Shepperd's method (J. Guidance
/// and Control 1(3), 1978), pivoting on the largest of 4 s^2, 4 v_i^2.
pub fn quat_from_transform(t: &Mat3) -> Quat {
    let tr = t[0][0] + t[1][1] + t[2][2];
    let q: Quat = if tr >= t[0][0] && tr >= t[1][1] && tr >= t[2][2] {
        let s = 0.5 * (1.0 + tr).max(0.0).sqrt();
        let f = 0.25 / s;
        [
            s,
            f * (t[2][1] - t[1][2]),
            f * (t[0][2] - t[2][0]),
            f * (t[1][0] - t[0][1]),
        ]
    } else if t[0][0] >= t[1][1] && t[0][0] >= t[2][2] {
        let x = 0.5 * (1.0 + 2.0 * t[0][0] - tr).max(0.0).sqrt();
        let f = 0.25 / x;
        [
            f * (t[2][1] - t[1][2]),
            x,
            f * (t[0][1] + t[1][0]),
            f * (t[0][2] + t[2][0]),
        ]
    } else if t[1][1] >= t[2][2] {
        let y = 0.5 * (1.0 + 2.0 * t[1][1] - tr).max(0.0).sqrt();
        let f = 0.25 / y;
        [
            f * (t[0][2] - t[2][0]),
            f * (t[0][1] + t[1][0]),
            y,
            f * (t[1][2] + t[2][1]),
        ]
    } else {
        let z = 0.5 * (1.0 + 2.0 * t[2][2] - tr).max(0.0).sqrt();
        let f = 0.25 / z;
        [
            f * (t[1][0] - t[0][1]),
            f * (t[0][2] + t[2][0]),
            f * (t[1][2] + t[2][1]),
            z,
        ]
    };
    let q = quat_normalize(q);
    if q[0] < 0.0 {
        [-q[0], -q[1], -q[2], -q[3]]
    } else {
        q
    }
}

/// Gravity-gradient torque about the CM in body axes \[N m\] from the gravity-gradient matrix
/// `g_body = d a / d r` (symmetric, body axes, 1/s^2) and the inertia tensor about the CM
/// (body axes): `tau_i = -eps_ijk (I G)_jk`, i.e. `tau = sum_m r x (G r)` with
/// `sum_m r r^T = tr(I)/2 1 - I` (derived in docs/models/rigid_body.md); for a point-mass
/// field it equals `3 mu / r^5 (r x I r)`.
pub fn gravity_gradient_torque(g_body: &Mat3, inertia: &Mat3) -> Vec3 {
    // P = I G; tau = (P_zy - P_yz, P_xz - P_zx, P_yx - P_xy).
    let p = dyncomp_math::mat_mul(inertia, g_body);
    [p[2][1] - p[1][2], p[0][2] - p[2][0], p[1][0] - p[0][1]]
}
