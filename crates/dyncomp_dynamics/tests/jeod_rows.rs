//! Rotational dynamics against the rows JEOD logged (python/dyncomp/data/jeod, SCENARIOS.md).
//!
//! RUN_9A (ISS, zero initial inertial rate, 10 N m about body X on [1000 s, 2000 s), no
//! gravity-gradient torque): rotation is decoupled from translation, so [q, w] alone is
//! integrated from JEOD's t = 0 row. RUN_10A (cylinder, point-mass Earth, gravity-gradient
//! torque): the 13-state translation + rotation problem from JEOD's t = 0 row. Both with the
//! JEOD-parity RK4 (0.03125 s, quaternion normalised after every step).

mod common;

use common::point_mass_gradient;
use dyncomp_dynamics::{
    dop853_integrate, euler_rigid_body, gravity_gradient_torque, quat_conjugate, quat_derivative,
    quat_multiply, quat_normalize, quat_sign_continuity, quat_to_transform, rk4_step, Dop853,
    Dop853Settings, OdeSystem, Quat,
};
use dyncomp_math::{inverse, mat_mul, norm, read_data, transpose, Mat3, Vec3};

const MU: f64 = 3.986004415e14;
const H: f64 = 0.03125;
const I_ISS: Mat3 = [
    [1.02e8, -6.96e6, -5.48e6],
    [-6.96e6, 0.91e8, 5.90e5],
    [-5.48e6, 5.90e5, 1.64e8],
];
const I_CYL: Mat3 = [[500.0, 0.0, 0.0], [0.0, 12250.0, 0.0], [0.0, 0.0, 12250.0]];

struct Row {
    t: f64,
    r: Vec3,
    v: Vec3,
    q: Quat,
    w: Vec3,
}

fn load(run: &str) -> Vec<Row> {
    let path = format!("jeod/{run}_log_state_ASCII.csv");
    let text = read_data(&path);
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("empty file").split(',').collect();
    let col = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .unwrap_or_else(|| panic!("no column {name} in {path}"))
    };
    let idx: Vec<usize> = [
        "t", "r_x", "r_y", "r_z", "v_x", "v_y", "v_z", "q_s", "q_x", "q_y", "q_z", "w_x", "w_y",
        "w_z",
    ]
    .iter()
    .map(|n| col(n))
    .collect();
    let rows: Vec<Row> = lines
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let f: Vec<f64> = l
                .split(',')
                .map(|x| x.trim().parse::<f64>().expect("bad number"))
                .collect();
            let g = |k: usize| f[idx[k]];
            Row {
                t: g(0),
                r: [g(1), g(2), g(3)],
                v: [g(4), g(5), g(6)],
                q: [g(7), g(8), g(9), g(10)],
                w: [g(11), g(12), g(13)],
            }
        })
        .collect();
    assert!(
        rows.len() > 30 && rows[0].t == 0.0,
        "{path}: expected ~41 rows from t = 0"
    );
    rows
}

/// Rotation angle [deg] between two attitudes given as left transformation quaternions.
fn attitude_error_deg(a: Quat, b: Quat) -> f64 {
    let d = quat_multiply(a, quat_conjugate(b));
    2.0 * norm([d[1], d[2], d[3]]).atan2(d[0].abs()).to_degrees()
}

/// Rotation only, body-axis torque switched by time.
struct Rot {
    inertia: Mat3,
    inertia_inv: Mat3,
    torque: Vec3,
}

impl OdeSystem<7> for Rot {
    fn deriv(&mut self, _t: f64, y: &[f64; 7]) -> [f64; 7] {
        let qd = quat_derivative([y[0], y[1], y[2], y[3]], [y[4], y[5], y[6]]);
        let wd = euler_rigid_body(
            &self.inertia,
            &self.inertia_inv,
            [y[4], y[5], y[6]],
            self.torque,
        );
        [qd[0], qd[1], qd[2], qd[3], wd[0], wd[1], wd[2]]
    }
}

#[test]
fn run_9a_torque_pulse_matches_jeod() {
    let rows = load("RUN_9A");
    let r0 = &rows[0];
    let mut sys = Rot {
        inertia: I_ISS,
        inertia_inv: inverse(&I_ISS).unwrap(),
        torque: [0.0; 3],
    };
    let mut y = [
        r0.q[0], r0.q[1], r0.q[2], r0.q[3], r0.w[0], r0.w[1], r0.w[2],
    ];
    let (mut max_att, mut max_w, mut max_w_rel): (f64, f64, f64) = (0.0, 0.0, 0.0);
    let mut next = 1;
    let n = (28800.0 / H) as usize;
    for k in 0..n {
        let t = k as f64 * H;
        sys.torque = if (1000.0..2000.0).contains(&t) {
            [10.0, 0.0, 0.0]
        } else {
            [0.0; 3]
        };
        y = rk4_step(&mut sys, t, &y, H);
        let q = quat_sign_continuity(
            quat_normalize([y[0], y[1], y[2], y[3]]),
            [y[0], y[1], y[2], y[3]],
        );
        y[..4].copy_from_slice(&q);
        let tn = (k + 1) as f64 * H;
        while next < rows.len() && rows[next].t == tn {
            let row = &rows[next];
            max_att = max_att.max(attitude_error_deg(q, row.q));
            let dw = norm([y[4] - row.w[0], y[5] - row.w[1], y[6] - row.w[2]]);
            max_w = max_w.max(dw);
            max_w_rel = max_w_rel.max(dw / norm(row.w));
            next += 1;
        }
    }
    assert_eq!(next, rows.len(), "not every JEOD row was reached");
    println!("RUN_9A, RK4 0.03125 s vs {} JEOD rows: max attitude error {max_att:.3e} deg, max |dw| {max_w:.3e} rad/s ({max_w_rel:.2e} relative)", rows.len());
    // Paper criterion 0.1 deg; the parity integrator reproduces JEOD to its logged digits.
    assert!(max_att < 1e-9 && max_w_rel < 1e-12, "{max_att} {max_w_rel}");

    // Same run with DOP853, split at the torque switching times.
    let s = Dop853Settings::<7> {
        rtol: 1e-13,
        atol: 1e-15,
        ..Default::default()
    };
    let mut y = [
        r0.q[0], r0.q[1], r0.q[2], r0.q[3], r0.w[0], r0.w[1], r0.w[2],
    ];
    let mut max_att_d: f64 = 0.0;
    for (a, b, tau) in [
        (0.0, 1000.0, 0.0),
        (1000.0, 2000.0, 10.0),
        (2000.0, 28800.0, 0.0),
    ] {
        sys.torque = [tau, 0.0, 0.0];
        let outs: Vec<f64> = rows
            .iter()
            .map(|r| r.t)
            .filter(|&t| t > a && t <= b)
            .collect();
        let st = dop853_integrate(&mut sys, a, &y, b, &outs, &s, &mut |t, yy| {
            let row = rows.iter().find(|r| r.t == t).unwrap();
            max_att_d = max_att_d.max(attitude_error_deg(
                quat_normalize([yy[0], yy[1], yy[2], yy[3]]),
                row.q,
            ));
        })
        .unwrap();
        y = st.y_end;
    }
    println!("RUN_9A, DOP853 rtol 1e-13 (3 segments) vs JEOD rows: max attitude error {max_att_d:.3e} deg");
    assert!(max_att_d < 1e-9);
}

/// Point-mass translation + rotation with the gravity-gradient torque (RUN_10A).
struct Coupled {
    inertia: Mat3,
    inertia_inv: Mat3,
}

impl OdeSystem<13> for Coupled {
    fn deriv(&mut self, _t: f64, y: &[f64; 13]) -> [f64; 13] {
        let r = [y[0], y[1], y[2]];
        let k3 = MU / norm(r).powi(3);
        let g_in = point_mass_gradient(MU, r);
        let q = [y[6], y[7], y[8], y[9]];
        let w = [y[10], y[11], y[12]];
        let t = quat_to_transform(q);
        let g_body = mat_mul(&t, &mat_mul(&g_in, &transpose(&t)));
        let tau = gravity_gradient_torque(&g_body, &self.inertia);
        let qd = quat_derivative(q, w);
        let wd = euler_rigid_body(&self.inertia, &self.inertia_inv, w, tau);
        [
            y[3],
            y[4],
            y[5],
            -k3 * r[0],
            -k3 * r[1],
            -k3 * r[2],
            qd[0],
            qd[1],
            qd[2],
            qd[3],
            wd[0],
            wd[1],
            wd[2],
        ]
    }
}

#[test]
fn run_10a_gravity_gradient_matches_jeod() {
    let rows = load("RUN_10A");
    let r0 = &rows[0];
    let y0: [f64; 13] = [
        r0.r[0], r0.r[1], r0.r[2], r0.v[0], r0.v[1], r0.v[2], r0.q[0], r0.q[1], r0.q[2], r0.q[3],
        r0.w[0], r0.w[1], r0.w[2],
    ];
    let mut sys = Coupled {
        inertia: I_CYL,
        inertia_inv: inverse(&I_CYL).unwrap(),
    };
    let mut y = y0;
    let (mut max_att, mut max_r, mut max_w): (f64, f64, f64) = (0.0, 0.0, 0.0);
    let mut next = 1;
    for k in 0..(28800.0 / H) as usize {
        y = rk4_step(&mut sys, k as f64 * H, &y, H);
        let q = quat_normalize([y[6], y[7], y[8], y[9]]);
        y[6..10].copy_from_slice(&q);
        let tn = (k + 1) as f64 * H;
        while next < rows.len() && rows[next].t == tn {
            let row = &rows[next];
            max_att = max_att.max(attitude_error_deg(q, row.q));
            max_r = max_r.max(norm([y[0] - row.r[0], y[1] - row.r[1], y[2] - row.r[2]]));
            max_w = max_w.max(norm([y[10] - row.w[0], y[11] - row.w[1], y[12] - row.w[2]]));
            next += 1;
        }
    }
    assert_eq!(next, rows.len(), "not every JEOD row was reached");
    println!("RUN_10A, RK4 0.03125 s vs {} JEOD rows: max attitude error {max_att:.3e} deg, max |dw| {max_w:.3e} rad/s, max |dr| {max_r:.3e} m", rows.len());
    assert!(
        max_att < 1e-9 && max_w < 1e-14 && max_r < 1e-5,
        "{max_att} {max_w} {max_r}"
    );

    // DOP853 through the resumable stepper, stepping exactly onto the rows.
    let mut atol = [1e-9; 13];
    for a in atol.iter_mut().skip(3) {
        *a = 1e-12;
    }
    let s = Dop853Settings::<13> {
        rtol: 1e-13,
        atol: 1e-9,
        atol_vec: Some(atol),
        ..Default::default()
    };
    let mut st = Dop853::new(&mut sys, 0.0, &y0, 28800.0, &s).unwrap();
    let mut max_att_d: f64 = 0.0;
    for row in rows.iter().skip(1) {
        st.step_to(&mut sys, row.t).unwrap();
        let yy = st.y();
        max_att_d = max_att_d.max(attitude_error_deg(
            quat_normalize([yy[6], yy[7], yy[8], yy[9]]),
            row.q,
        ));
    }
    println!(
        "RUN_10A, DOP853 rtol 1e-13 vs JEOD rows: max attitude error {max_att_d:.3e} deg; {} steps",
        st.stats().steps
    );
    assert!(max_att_d < 1e-8);
}
