//! Rigid-body kernels: quaternion convention and kinematics, Euler's equations (torque-free
//! invariants and the closed-form axisymmetric solution), gravity-gradient torque.

mod common;

use common::point_mass_gradient;
use dyncomp_dynamics::{
    dop853_integrate, euler_rigid_body, gravity_gradient_torque, quat_derivative,
    quat_from_transform, quat_multiply, quat_normalize, quat_sign_continuity, quat_to_transform,
    rk4_step, Dop853Settings, OdeSystem, Quat,
};
use dyncomp_math::{
    cross, dot, inverse, mat_mul, mat_t_vec, mat_vec, norm, rot1, rot2, rot3, skew, transpose,
    Mat3, Vec3,
};

/// ISS inertia about the CM, body axes (spec/SCENARIOS.md sec. 8).
const I_ISS: Mat3 = [
    [1.02e8, -6.96e6, -5.48e6],
    [-6.96e6, 0.91e8, 5.90e5],
    [-5.48e6, 5.90e5, 1.64e8],
];
const W0: Vec3 = [0.001, -0.0011, 0.0005];
const EIGHT_HOURS: f64 = 28800.0;

/// xorshift64* generator for reproducible pseudo-random test inputs.
struct Rng(u64);
impl Rng {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn sym(&mut self) -> f64 {
        2.0 * self.uniform() - 1.0
    }
    fn quat(&mut self) -> Quat {
        quat_normalize([self.sym(), self.sym(), self.sym(), self.sym()])
    }
}

fn mat_max_diff(a: &Mat3, b: &Mat3) -> f64 {
    let mut m: f64 = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            m = m.max((a[i][j] - b[i][j]).abs());
        }
    }
    m
}

/// Passive rotation (frame rotated by `th` about unit `u`) by Rodrigues' formula:
/// `R = cos th I + (1 - cos th) u u^T - sin th [u x]`.
fn rodrigues_passive(u: Vec3, th: f64) -> Mat3 {
    let (s, c) = th.sin_cos();
    let k = skew(u);
    let mut r = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            r[i][j] = (1.0 - c) * u[i] * u[j] - s * k[i][j] + if i == j { c } else { 0.0 };
        }
    }
    r
}

#[test]
fn quaternion_convention_matches_passive_axis_rotations() {
    // q = [cos(th/2), -sin(th/2) u] must give the passive rotation about u.
    let th: f64 = 0.7316;
    let (s, c) = (0.5 * th).sin_cos();
    let cases = [
        ([1.0, 0.0, 0.0], rot1(th)),
        ([0.0, 1.0, 0.0], rot2(th)),
        ([0.0, 0.0, 1.0], rot3(th)),
    ];
    let mut worst: f64 = 0.0;
    for (u, r) in cases {
        let q = [c, -s * u[0], -s * u[1], -s * u[2]];
        worst = worst.max(mat_max_diff(&quat_to_transform(q), &r));
    }
    // General axis against Rodrigues.
    let u = {
        let v = [0.3, -0.5, 0.81];
        let n = norm(v);
        [v[0] / n, v[1] / n, v[2] / n]
    };
    let q = [c, -s * u[0], -s * u[1], -s * u[2]];
    worst = worst.max(mat_max_diff(
        &quat_to_transform(q),
        &rodrigues_passive(u, th),
    ));
    println!("T(q) vs passive rot1/rot2/rot3 and Rodrigues: max element difference {worst:.2e}");
    assert!(worst < 1e-15);
}

#[test]
fn quaternion_product_composes_transformations() {
    let mut rng = Rng(0x1234_5678_9abc_def1);
    let mut worst: f64 = 0.0;
    for _ in 0..100 {
        let (a, b) = (rng.quat(), rng.quat());
        let lhs = quat_to_transform(quat_multiply(a, b));
        let rhs = mat_mul(&quat_to_transform(a), &quat_to_transform(b));
        worst = worst.max(mat_max_diff(&lhs, &rhs));
    }
    println!("T(a (x) b) vs T(a) T(b): max element difference {worst:.2e}");
    assert!(worst < 1e-15);
}

#[test]
fn quaternion_from_transform_roundtrip_all_branches() {
    let mut rng = Rng(0x0bad_cafe_f00d_1234);
    let mut qs: Vec<Quat> = (0..200).map(|_| rng.quat()).collect();
    // Near-180-degree rotations about each axis exercise the v_i pivots.
    for u in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]] {
        qs.push(quat_normalize([1e-3, u[0], u[1], u[2]]));
        qs.push([0.0, -u[0], -u[1], -u[2]]);
    }
    let mut worst: f64 = 0.0;
    let mut worst_orth: f64 = 0.0;
    for q in qs {
        let t = quat_to_transform(q);
        let p = quat_from_transform(&t);
        let p = quat_sign_continuity(p, q);
        let d = (0..4).map(|i| (p[i] - q[i]).abs()).fold(0.0, f64::max);
        worst = worst.max(d);
        worst_orth = worst_orth.max(mat_max_diff(
            &mat_mul(&t, &transpose(&t)),
            &dyncomp_math::IDENTITY,
        ));
    }
    println!("quaternion -> T -> quaternion: max component error {worst:.2e}; |T T^T - I| {worst_orth:.2e}");
    assert!(worst < 1e-15 && worst_orth < 4e-15);
    let p = quat_from_transform(&rot3(3.0));
    assert!(p[0] >= 0.0);
}

#[test]
fn quaternion_derivative_matches_transform_kinematics() {
    // T is quadratic in q, so the central difference of T along q_dot is exact up to
    // round-off: (T(q + e q_dot) - T(q - e q_dot)) / 2e = dT/dt, which must equal -[w x] T.
    let mut rng = Rng(42);
    let mut worst: f64 = 0.0;
    let mut worst_norm_rate: f64 = 0.0;
    for _ in 0..100 {
        let q = rng.quat();
        let w = [rng.sym(), rng.sym(), rng.sym()];
        let qd = quat_derivative(q, w);
        let e = 1e-4;
        let qp = [
            q[0] + e * qd[0],
            q[1] + e * qd[1],
            q[2] + e * qd[2],
            q[3] + e * qd[3],
        ];
        let qm = [
            q[0] - e * qd[0],
            q[1] - e * qd[1],
            q[2] - e * qd[2],
            q[3] - e * qd[3],
        ];
        let (tp, tm) = (quat_to_transform(qp), quat_to_transform(qm));
        let mut td = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                td[i][j] = (tp[i][j] - tm[i][j]) / (2.0 * e);
            }
        }
        let t = quat_to_transform(q);
        let sk = skew(w);
        let mut expect = mat_mul(&sk, &t);
        for row in expect.iter_mut() {
            for x in row.iter_mut() {
                *x = -*x;
            }
        }
        worst = worst.max(mat_max_diff(&td, &expect) / norm(w));
        // d|q|^2/dt = 2 q.q_dot = 0.
        worst_norm_rate =
            worst_norm_rate.max((q[0] * qd[0] + q[1] * qd[1] + q[2] * qd[2] + q[3] * qd[3]).abs());
    }
    println!("dT/dt from q_dot vs -[w x] T: max relative difference {worst:.2e}; max |q . q_dot| {worst_norm_rate:.2e}");
    assert!(worst < 1e-11 && worst_norm_rate < 1e-16);
}

#[test]
fn euler_equations_hand_computed_case() {
    // Principal axes: w_dot_1 = (tau_1 - (I3 - I2) w2 w3) / I1, cyclic.
    let (i1, i2, i3) = (2.0, 3.0, 5.0);
    let inertia = [[i1, 0.0, 0.0], [0.0, i2, 0.0], [0.0, 0.0, i3]];
    let inv = inverse(&inertia).unwrap();
    let (w, tau) = ([0.3, -0.2, 0.7], [0.1, 0.4, -0.25]);
    let wd = euler_rigid_body(&inertia, &inv, w, tau);
    let expect = [
        (tau[0] - (i3 - i2) * w[1] * w[2]) / i1,
        (tau[1] - (i1 - i3) * w[2] * w[0]) / i2,
        (tau[2] - (i2 - i1) * w[0] * w[1]) / i3,
    ];
    let d = (0..3)
        .map(|k| (wd[k] - expect[k]).abs())
        .fold(0.0, f64::max);
    println!("Euler equations vs principal-axis formula: max difference {d:.2e} rad/s^2");
    assert!(d < 1e-15);
}

/// Attitude + rate state [q(4), w(3)] of a torque-free (or constant-torque) body.
struct RigidBody {
    inertia: Mat3,
    inertia_inv: Mat3,
    torque: Vec3,
}

impl OdeSystem<7> for RigidBody {
    fn deriv(&mut self, _t: f64, y: &[f64; 7]) -> [f64; 7] {
        let q = [y[0], y[1], y[2], y[3]];
        let w = [y[4], y[5], y[6]];
        let qd = quat_derivative(q, w);
        let wd = euler_rigid_body(&self.inertia, &self.inertia_inv, w, self.torque);
        [qd[0], qd[1], qd[2], qd[3], wd[0], wd[1], wd[2]]
    }
}

fn invariants(inertia: &Mat3, y: &[f64; 7]) -> (Vec3, f64) {
    let q = quat_normalize([y[0], y[1], y[2], y[3]]);
    let w = [y[4], y[5], y[6]];
    let h_body = mat_vec(inertia, w);
    (
        mat_t_vec(&quat_to_transform(q), h_body),
        0.5 * dot(w, h_body),
    )
}

fn initial_state() -> [f64; 7] {
    // An arbitrary initial attitude.
    let q = quat_from_transform(&mat_mul(&rot1(0.3), &mat_mul(&rot2(-0.2), &rot3(1.1))));
    [q[0], q[1], q[2], q[3], W0[0], W0[1], W0[2]]
}

#[test]
fn torque_free_iss_conserves_momentum_and_energy() {
    let mut body = RigidBody {
        inertia: I_ISS,
        inertia_inv: inverse(&I_ISS).unwrap(),
        torque: [0.0; 3],
    };
    let y0 = initial_state();
    let (h0, e0) = invariants(&I_ISS, &y0);
    let outputs: Vec<f64> = (0..=480).map(|k| k as f64 * 60.0).collect();
    let s = Dop853Settings::<7> {
        rtol: 1e-13,
        atol: 1e-15,
        h_init: 0.0,
        h_max: 0.0,
        max_steps: 100_000,
        atol_vec: None,
    };
    let (mut dh_max, mut de_max, mut qn_max): (f64, f64, f64) = (0.0, 0.0, 0.0);
    let mut dop_states = Vec::new();
    let stats = dop853_integrate(
        &mut body,
        0.0,
        &y0,
        EIGHT_HOURS,
        &outputs,
        &s,
        &mut |_, y| {
            let (h, e) = invariants(&I_ISS, y);
            dh_max = dh_max.max(norm([h[0] - h0[0], h[1] - h0[1], h[2] - h0[2]]) / norm(h0));
            de_max = de_max.max((e / e0 - 1.0).abs());
            qn_max = qn_max.max((norm([y[0], y[1], y[2]]).hypot(y[3]) - 1.0).abs());
            dop_states.push(*y);
        },
    )
    .unwrap();
    println!(
        "torque-free ISS, DOP853 rtol 1e-13 over 8 h: max rel. |dH_inertial| {dh_max:.2e}, max rel. dE {de_max:.2e}, max ||q|-1| {qn_max:.2e} (no normalisation); {} steps, {} evaluations",
        stats.steps, stats.evaluations
    );
    assert!(dh_max < 1e-12 && de_max < 1e-12 && qn_max < 1e-12);

    // JEOD-parity RK4: 0.03125 s, quaternion normalised after every step.
    let h = 0.03125;
    let mut y = y0;
    let (mut dh_rk, mut de_rk, mut qn_rk, mut dw_vs_dop, mut dq_vs_dop): (f64, f64, f64, f64, f64) =
        (0.0, 0.0, 0.0, 0.0, 0.0);
    let per_log = (60.0 / h) as usize;
    for k in 0..(EIGHT_HOURS / h) as usize {
        y = rk4_step(&mut body, k as f64 * h, &y, h);
        qn_rk = qn_rk.max((norm([y[0], y[1], y[2]]).hypot(y[3]) - 1.0).abs());
        let q = quat_sign_continuity(
            quat_normalize([y[0], y[1], y[2], y[3]]),
            [y[0], y[1], y[2], y[3]],
        );
        y[..4].copy_from_slice(&q);
        if (k + 1) % per_log == 0 {
            let (hh, e) = invariants(&I_ISS, &y);
            dh_rk = dh_rk.max(norm([hh[0] - h0[0], hh[1] - h0[1], hh[2] - h0[2]]) / norm(h0));
            de_rk = de_rk.max((e / e0 - 1.0).abs());
            let yd = &dop_states[(k + 1) / per_log];
            dw_vs_dop = dw_vs_dop.max(norm([y[4] - yd[4], y[5] - yd[5], y[6] - yd[6]]));
            let qd = quat_sign_continuity([yd[0], yd[1], yd[2], yd[3]], q);
            dq_vs_dop = dq_vs_dop.max((0..4).map(|i| (q[i] - qd[i]).abs()).fold(0.0, f64::max));
        }
    }
    println!(
        "torque-free ISS, RK4 0.03125 s (normalised) over 8 h: max rel. |dH_inertial| {dh_rk:.2e}, max rel. dE {de_rk:.2e}, max ||q|-1| before normalisation {qn_rk:.2e}; vs DOP853: max |dw| {dw_vs_dop:.2e} rad/s, max |dq| {dq_vs_dop:.2e}"
    );
    assert!(dh_rk < 1e-12 && de_rk < 1e-12 && dw_vs_dop < 1e-13 && dq_vs_dop < 1e-11);
}

#[test]
fn axisymmetric_body_matches_closed_form_precession() {
    // I = diag(I1, I1, I3): w3 constant, (w1 + i w2) rotates at lambda = (I3 - I1) w3 / I1;
    // the attitude is T(t) = R(e3, -lambda t) T0 R(h_inertial, |H| t / I1) (passive
    // rotations), since w = (|H| / I1) h_body - lambda e3.
    let (i1, i3) = (1.0e8, 1.6e8);
    let inertia = [[i1, 0.0, 0.0], [0.0, i1, 0.0], [0.0, 0.0, i3]];
    let mut body = RigidBody {
        inertia,
        inertia_inv: inverse(&inertia).unwrap(),
        torque: [0.0; 3],
    };
    let y0 = initial_state();
    let q0 = [y0[0], y0[1], y0[2], y0[3]];
    let t0 = quat_to_transform(q0);
    let lambda = (i3 - i1) * W0[2] / i1;
    let h_body = mat_vec(&inertia, W0);
    let h_in = mat_t_vec(&t0, h_body);
    let hn = norm(h_in);
    let h_hat = [h_in[0] / hn, h_in[1] / hn, h_in[2] / hn];
    let outputs: Vec<f64> = (0..=48).map(|k| k as f64 * 600.0).collect();
    let s = Dop853Settings::<7> {
        rtol: 1e-13,
        atol: 1e-15,
        ..Default::default()
    };
    let (mut dw, mut dt): (f64, f64) = (0.0, 0.0);
    dop853_integrate(
        &mut body,
        0.0,
        &y0,
        EIGHT_HOURS,
        &outputs,
        &s,
        &mut |t, y| {
            let (sl, cl) = (lambda * t).sin_cos();
            let w_exact = [W0[0] * cl - W0[1] * sl, W0[0] * sl + W0[1] * cl, W0[2]];
            dw = dw.max(norm([y[4] - w_exact[0], y[5] - w_exact[1], y[6] - w_exact[2]]) / norm(W0));
            let t_exact = mat_mul(
                &rot3(-lambda * t),
                &mat_mul(&t0, &rodrigues_passive(h_hat, hn / i1 * t)),
            );
            let t_num = quat_to_transform(quat_normalize([y[0], y[1], y[2], y[3]]));
            dt = dt.max(mat_max_diff(&t_num, &t_exact));
        },
    )
    .unwrap();
    println!("axisymmetric body vs closed form over 8 h (DOP853 rtol 1e-13): max rel. |dw| {dw:.2e}, max |dT| {dt:.2e}");
    assert!(dw < 1e-11 && dt < 1e-11);
}

#[test]
fn gravity_gradient_torque_point_mass_and_general_formula() {
    let mu = 3.986004415e14;
    let mut rng = Rng(7);
    let mut worst: f64 = 0.0;
    for _ in 0..1000 {
        // Random symmetric positive-definite inertia (ISS-scale) and position.
        let a = [
            [rng.sym(), rng.sym(), rng.sym()],
            [rng.sym(), rng.sym(), rng.sym()],
            [rng.sym(), rng.sym(), rng.sym()],
        ];
        let mut inertia = mat_mul(&a, &transpose(&a));
        for i in 0..3 {
            inertia[i][i] += 0.1;
            for j in 0..3 {
                inertia[i][j] *= 1e8;
            }
        }
        let r = [7e6 * rng.sym(), 7e6 * rng.sym(), 7e6 * rng.sym()];
        let k5 = mu / norm(r).powi(5);
        let g = point_mass_gradient(mu, r);
        let tau = gravity_gradient_torque(&g, &inertia);
        let ir = mat_vec(&inertia, r);
        let rxir = cross(r, ir);
        let expect = [3.0 * k5 * rxir[0], 3.0 * k5 * rxir[1], 3.0 * k5 * rxir[2]];
        let err = norm([tau[0] - expect[0], tau[1] - expect[1], tau[2] - expect[2]]) / norm(expect);
        worst = worst.max(err);
    }
    println!("GG torque vs 3 mu/r^5 (r x I r), 1000 random r, I: max relative error {worst:.2e}");
    assert!(worst < 1e-14);

    // General symmetric G against the component formula of spec/SCENARIOS.md sec. 9.
    let mut worst2: f64 = 0.0;
    for _ in 0..1000 {
        let mut g = [[0.0; 3]; 3];
        let mut inertia = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in i..3 {
                g[i][j] = 1e-6 * rng.sym();
                g[j][i] = g[i][j];
                inertia[i][j] = 1e8 * rng.sym();
                inertia[j][i] = inertia[i][j];
            }
        }
        let (gxx, gyy, gzz, gxy, gxz, gyz) = (g[0][0], g[1][1], g[2][2], g[0][1], g[0][2], g[1][2]);
        let (ixx, iyy, izz, ixy, ixz, iyz) = (
            inertia[0][0],
            inertia[1][1],
            inertia[2][2],
            inertia[0][1],
            inertia[0][2],
            inertia[1][2],
        );
        let expect = [
            gyz * (izz - iyy) - gxz * ixy + gxy * ixz - iyz * (gzz - gyy),
            gxz * (ixx - izz) + gyz * ixy - gxy * iyz - ixz * (gxx - gzz),
            gxy * (iyy - ixx) - gyz * ixz + gxz * iyz - ixy * (gyy - gxx),
        ];
        let tau = gravity_gradient_torque(&g, &inertia);
        let scale = 1e-6 * 1e8;
        worst2 = worst2.max(
            (0..3)
                .map(|k| (tau[k] - expect[k]).abs() / scale)
                .fold(0.0, f64::max),
        );
    }
    println!("GG torque vs the component formula (SCENARIOS sec. 9), general symmetric G: max error / (|G| |I|) {worst2:.2e}");
    assert!(worst2 < 1e-14);
}
