//! Integrator verification against the analytic two-body (Kepler) solution.
//!
//! Orbit: the "typical" ISS initial state of spec/SCENARIOS.md sec. 10.1 with
//! mu = 3.986004415e14 m^3/s^2.

use dyncomp_dynamics::{
    dop853_integrate, rk4_step, Dop853, Dop853Settings, DynamicsError, OdeSystem,
};

mod common;

use common::kepler::{cross, dist, dot, Kepler, KeplerOrbit};

const MU: f64 = 3.986004415e14;
const R0: [f64; 3] = [-4292653.41, 955168.47, 5139356.57];
const V0: [f64; 3] = [109.649663, -7527.726490, 1484.521489];
const EIGHT_HOURS: f64 = 28800.0;

fn y0() -> [f64; 6] {
    [R0[0], R0[1], R0[2], V0[0], V0[1], V0[2]]
}

#[test]
fn analytic_reference_reproduces_initial_state() {
    let orb = KeplerOrbit::new(R0, V0, MU);
    let s = orb.state(0.0, MU);
    let dr = dist(&s[..3], &R0);
    let dv = dist(&s[3..], &V0);
    // One period later the analytic state must return to the start (checks dE and f, g).
    let period = 2.0 * std::f64::consts::PI / orb.n;
    let p = orb.state(period, MU);
    let dp = dist(&p[..3], &R0);
    // Energy and angular momentum of the analytic state after 8 h.
    let s8 = orb.state(EIGHT_HOURS, MU);
    let en = |y: &[f64; 6]| {
        0.5 * dot([y[3], y[4], y[5]], [y[3], y[4], y[5]])
            - MU / dot([y[0], y[1], y[2]], [y[0], y[1], y[2]]).sqrt()
    };
    let hm = |y: &[f64; 6]| cross([y[0], y[1], y[2]], [y[3], y[4], y[5]]);
    let de = (en(&s8) / en(&s) - 1.0).abs();
    let dh = dist(&hm(&s8), &hm(&s)) / dot(hm(&s), hm(&s)).sqrt();
    println!(
        "Kepler reference: t=0 |dr| = {dr:.3e} m, |dv| = {dv:.3e} m/s; after one period ({period:.4} s) |dr| = {dp:.3e} m; 8 h: rel. energy {de:.2e}, rel. ang. momentum {dh:.2e}; a = {:.3} m, e = {:.6}",
        orb.a,
        orb.e()
    );
    assert!(dr < 1e-8 && dv < 1e-11 && dp < 1e-7 && de < 1e-14 && dh < 1e-14);
}

fn rk4_error(h: f64, t_end: f64) -> f64 {
    let mut sys = Kepler { mu: MU, calls: 0 };
    let n = (t_end / h).round() as usize;
    let mut y = y0();
    for k in 0..n {
        y = rk4_step(&mut sys, k as f64 * h, &y, h);
    }
    assert_eq!(
        sys.calls,
        4 * n as u64,
        "RK4 must use exactly 4 evaluations per step"
    );
    let exact = KeplerOrbit::new(R0, V0, MU).state(n as f64 * h, MU);
    dist(&y[..3], &exact[..3])
}

#[test]
fn rk4_is_fourth_order_on_kepler_orbit() {
    let t_end = 5520.0; // about one orbit, a multiple of every step below
    let e20 = rk4_error(20.0, t_end);
    let e10 = rk4_error(10.0, t_end);
    let e5 = rk4_error(5.0, t_end);
    let (r1, r2) = (e20 / e10, e10 / e5);
    println!("RK4 Kepler position error after {t_end} s: h=20: {e20:.4e} m, h=10: {e10:.4e} m, h=5: {e5:.4e} m; ratios {r1:.3}, {r2:.3} (4th order: 16)");
    assert!(
        (r1 - 16.0).abs() < 1.5 && (r2 - 16.0).abs() < 0.8,
        "ratios {r1} {r2}"
    );
    // The JEOD step over 8 h.
    let e_jeod = rk4_error(0.03125, EIGHT_HOURS);
    println!("RK4 h = 0.03125 s over 8 h: position error {e_jeod:.4e} m");
    assert!(e_jeod < 1e-4);
}

/// Position error of the order-8 solution with a fixed step `h` over `t_end`: tolerances so
/// loose that every step is accepted, `h_init = h_max = h`.
fn dop853_fixed_step_error(h: f64, t_end: f64) -> f64 {
    let mut sys = Kepler { mu: MU, calls: 0 };
    let fixed = Dop853Settings {
        rtol: 1e10,
        atol: 1e10,
        h_init: h,
        h_max: h,
        max_steps: 100_000,
        atol_vec: None,
    };
    let stats = dop853_integrate(&mut sys, 0.0, &y0(), t_end, &[], &fixed, &mut |_, _| {}).unwrap();
    let n = (t_end / h).round() as u64;
    assert_eq!(
        (stats.steps, stats.rejected),
        (n, 0),
        "not a fixed-step run"
    );
    let exact = KeplerOrbit::new(R0, V0, MU).state(t_end, MU);
    dist(&stats.y_end[..3], &exact[..3])
}

/// The main solution is of order 8: halving a fixed step divides the global error by
/// ~2^8 = 256 (HNW II.5), against the analytic Kepler orbit.
#[test]
fn dop853_main_solution_is_eighth_order() {
    let t_end = 5520.0; // about one orbit, a multiple of every step below
    let errs: Vec<f64> = [460.0, 230.0, 115.0]
        .iter()
        .map(|&h| dop853_fixed_step_error(h, t_end))
        .collect();
    let ratios = [errs[0] / errs[1], errs[1] / errs[2]];
    let orders = ratios.map(f64::log2);
    println!(
        "DOP853 fixed h = 460/230/115 s over {t_end} s: position errors {:.3e} / {:.3e} / {:.3e} m, \
         ratios {:.1} / {:.1}, observed orders {:.2} / {:.2}",
        errs[0], errs[1], errs[2], ratios[0], ratios[1], orders[0], orders[1]
    );
    // Smallest error >> the ~1e-9 m rounding level of a 7e6 m position.
    assert!(
        errs[2] > 1e-6,
        "errors too close to rounding to measure the order"
    );
    for p in orders {
        assert!((7.5..8.5).contains(&p), "observed order {p}, want 8");
    }
}

fn settings(rtol: f64) -> Dop853Settings<6> {
    Dop853Settings {
        rtol,
        atol: 1e-12,
        h_init: 0.0,
        h_max: 0.0,
        max_steps: 100_000,
        atol_vec: None,
    }
}

#[test]
fn dop853_kepler_eight_hours_with_dense_output() {
    let orb = KeplerOrbit::new(R0, V0, MU);
    let outputs: Vec<f64> = (0..=480).map(|k| k as f64 * 60.0).collect();
    for rtol in [1e-10, 1e-12, 1e-13, 1e-14, 1e-15] {
        let mut sys = Kepler { mu: MU, calls: 0 };
        let mut max_err: f64 = 0.0;
        let mut max_verr: f64 = 0.0;
        let mut n_out = 0;
        let stats = dop853_integrate(
            &mut sys,
            0.0,
            &y0(),
            EIGHT_HOURS,
            &outputs,
            &settings(rtol),
            &mut |t, y| {
                let ex = orb.state(t, MU);
                max_err = max_err.max(dist(&y[..3], &ex[..3]));
                max_verr = max_verr.max(dist(&y[3..], &ex[3..]));
                assert_eq!(t, outputs[n_out]);
                n_out += 1;
            },
        )
        .unwrap();
        let ex = orb.state(EIGHT_HOURS, MU);
        let end_err = dist(&stats.y_end[..3], &ex[..3]);
        println!(
            "DOP853 rtol {rtol:e}: end position error {end_err:.3e} m, max over 481 dense outputs {max_err:.3e} m / {max_verr:.3e} m/s; steps {}, rejected {}, evaluations {}",
            stats.steps, stats.rejected, stats.evaluations
        );
        assert_eq!(n_out, outputs.len());
        assert_eq!(
            stats.evaluations, sys.calls,
            "evaluation count must be exact"
        );
        assert_eq!(stats.t_end, EIGHT_HOURS);
        // Hairer's error norm scales rtol by |r| = 6.8e6 m, and along-track errors grow
        // secularly over the 5.2 orbits; scipy's independent DOP853 gives 5.1e-6 m at
        // rtol 1e-13 and 5.2e-7 m at 1e-14 on this problem (atol 1e-12).
        if rtol == 1e-13 {
            assert!(
                end_err < 1e-5 && max_err < 1e-5,
                "rtol 1e-13: {end_err} {max_err}"
            );
        }
        // Below rtol ~1e-14 the f64 round-off of the stage sums (coefficients up to 43)
        // sets a floor of a few 1e-7 m over 8 h.
        if rtol <= 1e-14 {
            assert!(
                end_err < 1e-6 && max_err < 1e-6,
                "rtol {rtol:e}: {end_err} {max_err}"
            );
        }
        if rtol == 1e-10 {
            assert!(max_err < 1e-2, "rtol 1e-10: {max_err}");
        }
    }
}

#[test]
fn dense_output_agrees_with_stepping_to_output_times() {
    let outputs: Vec<f64> = (0..=480).map(|k| k as f64 * 60.0).collect();
    let orb = KeplerOrbit::new(R0, V0, MU);
    // (a) Local: inside every step of a dense run, the interpolant vs a fresh integration from
    // the step's start state stepping exactly to the output time. (The interpolation error is
    // O(h^8): 4e-7 m for the 80-s steps of rtol 1e-13, 5e-8 m for the 62-s steps of 1e-14.)
    let s = settings(1e-14);
    let mut sys = Kepler { mu: MU, calls: 0 };
    let mut st = Dop853::new(&mut sys, 0.0, &y0(), EIGHT_HOURS, &s).unwrap();
    let mut next = 1;
    let mut max_local: f64 = 0.0;
    while st.t() < EIGHT_HOURS {
        let (t_a, y_a) = (st.t(), *st.y());
        st.step(&mut sys, EIGHT_HOURS).unwrap();
        while next < outputs.len() && outputs[next] <= st.t() {
            let to = outputs[next];
            let yd = st.dense_at(&mut sys, to).unwrap();
            if to > t_a && to < st.t() {
                let mut sub = Kepler { mu: MU, calls: 0 };
                let r = dop853_integrate(&mut sub, t_a, &y_a, to, &[], &s, &mut |_, _| {}).unwrap();
                max_local = max_local.max(dist(&yd[..3], &r.y_end[..3]));
            }
            next += 1;
        }
    }
    println!("dense output vs stepping from each step's start to the output time (rtol 1e-14): max |dr| = {max_local:.3e} m");
    assert!(max_local < 1e-7, "{max_local}");

    // (b) Global: a dense run and a run whose steps are cut to land on every output time.
    for rtol in [1e-13, 1e-14] {
        let s = settings(rtol);
        let mut sys = Kepler { mu: MU, calls: 0 };
        let mut dense = Vec::new();
        let st_dense = dop853_integrate(
            &mut sys,
            0.0,
            &y0(),
            EIGHT_HOURS,
            &outputs,
            &s,
            &mut |_, y| dense.push(*y),
        )
        .unwrap();
        let mut sys2 = Kepler { mu: MU, calls: 0 };
        let mut st = Dop853::new(&mut sys2, 0.0, &y0(), EIGHT_HOURS, &s).unwrap();
        let (mut max_d, mut err_dense, mut err_step): (f64, f64, f64) = (0.0, 0.0, 0.0);
        for (k, &t) in outputs.iter().enumerate().skip(1) {
            st.step_to(&mut sys2, t).unwrap();
            assert_eq!(st.t(), t);
            let ex = orb.state(t, MU);
            max_d = max_d.max(dist(&st.y()[..3], &dense[k][..3]));
            err_dense = err_dense.max(dist(&dense[k][..3], &ex[..3]));
            err_step = err_step.max(dist(&st.y()[..3], &ex[..3]));
        }
        let stepped = st.stats();
        println!(
            "rtol {rtol:e}: dense run vs run stepping to the 480 output times: max |dr| = {max_d:.3e} m (errors vs Kepler: dense {err_dense:.3e} m, stepped {err_step:.3e} m); dense run {} steps / {} evaluations, stepped run {} steps / {} evaluations",
            st_dense.steps, st_dense.evaluations, stepped.steps, stepped.evaluations
        );
        assert_eq!(stepped.evaluations, sys2.calls);
        assert!(
            stepped.steps > st_dense.steps,
            "stepping to outputs must need more steps"
        );
        // The two runs take different steps; they differ by their global errors.
        let bound = if rtol == 1e-13 { 1e-5 } else { 1e-6 };
        assert!(
            max_d < bound && err_dense < bound && err_step < bound,
            "{max_d} {err_dense} {err_step}"
        );
    }
}

#[test]
fn dense_output_is_seventh_order_inside_a_step() {
    // One long step (h fixed by h_init = h_max, loose tolerance so it is accepted), dense
    // output at mid-step against the analytic solution for two step sizes.
    let orb = KeplerOrbit::new(R0, V0, MU);
    let mut errs = Vec::new();
    for h in [400.0, 200.0] {
        let s = Dop853Settings {
            rtol: 1.0,
            atol: 1e6,
            h_init: h,
            h_max: h,
            max_steps: 10,
            atol_vec: None,
        };
        let mut sys = Kepler { mu: MU, calls: 0 };
        let mut st = Dop853::new(&mut sys, 0.0, &y0(), h, &s).unwrap();
        st.step(&mut sys, h).unwrap();
        assert_eq!(st.stats().steps, 1);
        // The error of the mid-step interpolant minus that of the step end's 8th-order
        // solution is dominated by the interpolation error (order 7 -> local h^8).
        let ym = st.dense_at(&mut sys, 0.37 * h).unwrap();
        let e = dist(&ym[..3], &orb.state(0.37 * h, MU)[..3]);
        errs.push(e);
    }
    let ratio = errs[0] / errs[1];
    println!("dense output mid-step error: h=400 s {:.3e} m, h=200 s {:.3e} m, ratio {ratio:.1} (local order 8: 256)", errs[0], errs[1]);
    assert!(ratio > 128.0, "dense output order too low: ratio {ratio}");
}

#[test]
fn backward_integration_returns_to_start() {
    let s = settings(1e-13);
    let mut sys = Kepler { mu: MU, calls: 0 };
    let fwd = dop853_integrate(&mut sys, 0.0, &y0(), 6000.0, &[], &s, &mut |_, _| {}).unwrap();
    let back = dop853_integrate(
        &mut sys,
        6000.0,
        &fwd.y_end,
        0.0,
        &[3000.0, 0.0],
        &s,
        &mut |_, _| {},
    )
    .unwrap();
    let d = dist(&back.y_end[..3], &R0);
    println!("forward 6000 s then backward: |dr| = {d:.3e} m");
    assert!(d < 1e-6);
}

#[test]
fn errors_are_reported() {
    let mut sys = Kepler { mu: MU, calls: 0 };
    let mut s = settings(1e-13);
    s.max_steps = 5;
    let e =
        dop853_integrate(&mut sys, 0.0, &y0(), EIGHT_HOURS, &[], &s, &mut |_, _| {}).unwrap_err();
    println!("{e}");
    assert!(matches!(
        e,
        DynamicsError::TooManySteps { max_steps: 5, .. }
    ));

    let e = dop853_integrate(
        &mut sys,
        0.0,
        &y0(),
        100.0,
        &[50.0, 10.0],
        &settings(1e-10),
        &mut |_, _| {},
    )
    .unwrap_err();
    println!("{e}");
    assert!(matches!(e, DynamicsError::InvalidInput(_)));
    let e = dop853_integrate(
        &mut sys,
        0.0,
        &y0(),
        100.0,
        &[150.0],
        &settings(1e-10),
        &mut |_, _| {},
    )
    .unwrap_err();
    assert!(matches!(e, DynamicsError::InvalidInput(_)));

    // Blow-up y' = y^2, y(0) = 1 at t = 1.
    let mut blow = |_t: f64, y: &[f64; 1]| [y[0] * y[0]];
    let s1 = Dop853Settings::<1> {
        rtol: 1e-10,
        atol: 1e-10,
        ..Default::default()
    };
    let e = dop853_integrate(&mut blow, 0.0, &[1.0], 2.0, &[], &s1, &mut |_, _| {}).unwrap_err();
    println!("{e}");
    assert!(matches!(
        e,
        DynamicsError::StepSizeUnderflow { .. }
            | DynamicsError::NonFiniteState { .. }
            | DynamicsError::TooManySteps { .. }
    ));

    let mut nan = |t: f64, _y: &[f64; 1]| [if t > 0.5 { f64::NAN } else { 1.0 }];
    let e = dop853_integrate(&mut nan, 0.0, &[1.0], 2.0, &[], &s1, &mut |_, _| {}).unwrap_err();
    println!("{e}");
    assert!(matches!(e, DynamicsError::NonFiniteState { index: 0, .. }));
}

#[test]
fn per_component_atol_is_used() {
    // Exponential decay; with a huge atol on the component the error control ignores it.
    let mut f = |_t: f64, y: &[f64; 2]| [-y[0], -y[1]];
    let tight = Dop853Settings::<2> {
        rtol: 1e-12,
        atol: 1e-14,
        ..Default::default()
    };
    let loose = Dop853Settings::<2> {
        atol_vec: Some([1e-14, 1e3]),
        ..tight
    };
    let loose_all = Dop853Settings::<2> {
        rtol: 1e-3,
        atol: 1e3,
        ..tight
    };
    let a = dop853_integrate(&mut f, 0.0, &[1.0, 1.0], 10.0, &[], &tight, &mut |_, _| {}).unwrap();
    let b = dop853_integrate(&mut f, 0.0, &[1.0, 1.0], 10.0, &[], &loose, &mut |_, _| {}).unwrap();
    let c = dop853_integrate(
        &mut f,
        0.0,
        &[1.0, 0.0],
        10.0,
        &[],
        &loose_all,
        &mut |_, _| {},
    )
    .unwrap();
    let exact = (-10.0f64).exp();
    let err_b = (b.y_end[0] - exact).abs() / exact;
    println!("exp decay: steps tight {} / component-1 loosened {} / all loose {}; rel error comp 0 with atol_vec {err_b:.2e}", a.steps, b.steps, c.steps);
    assert!(err_b < 1e-10);
    // The loosened component does not drive the step size: same steps as a 1-D problem.
    let mut g = |_t: f64, y: &[f64; 1]| [-y[0]];
    let one = Dop853Settings::<1> {
        rtol: 1e-12,
        atol: 1e-14,
        ..Default::default()
    };
    let d = dop853_integrate(&mut g, 0.0, &[1.0], 10.0, &[], &one, &mut |_, _| {}).unwrap();
    assert!(b.steps <= d.steps + 1, "{} vs {}", b.steps, d.steps);
    assert!(c.steps < a.steps);
}

#[test]
fn rk4_with_known_k1_is_identical() {
    let mut sys = Kepler { mu: MU, calls: 0 };
    let k1 = sys.deriv(0.0, &y0());
    let a = dyncomp_dynamics::rk4_step_with_k1(&mut sys, 0.0, &y0(), &k1, 10.0);
    assert_eq!(sys.calls, 4, "3 evaluations when k1 is given");
    let b = rk4_step(&mut sys, 0.0, &y0(), 10.0);
    println!(
        "rk4_step_with_k1 vs rk4_step: max |difference| {:.1e}",
        dist(&a, &b)
    );
    assert_eq!(a, b);
}

/// x'' = u(t) with a thrust u = 2 m/s^2 on [1, 2.5) s: x(t) piecewise quadratic.
struct Pulse {
    on: bool,
    calls: u64,
}

impl OdeSystem<2> for Pulse {
    fn deriv(&mut self, _t: f64, y: &[f64; 2]) -> [f64; 2] {
        self.calls += 1;
        [y[1], if self.on { 2.0 } else { 0.0 }]
    }
}

fn pulse_exact(t: f64) -> [f64; 2] {
    // x(0) = 0, v(0) = 1.
    let (t1, t2, u) = (1.0, 2.5, 2.0);
    if t < t1 {
        [t, 1.0]
    } else if t < t2 {
        let d = t - t1;
        [t1 + d + 0.5 * u * d * d, 1.0 + u * d]
    } else {
        let d = t2 - t1;
        let (x2, v2) = (t1 + d + 0.5 * u * d * d, 1.0 + u * d);
        [x2 + v2 * (t - t2), v2]
    }
}

#[test]
fn discontinuity_handled_by_step_to_and_restart() {
    let s = Dop853Settings::<2> {
        rtol: 1e-12,
        atol: 1e-12,
        ..Default::default()
    };
    // Segmented: step exactly to the switching times, change the model, restart.
    let mut sys = Pulse {
        on: false,
        calls: 0,
    };
    let mut st = Dop853::new(&mut sys, 0.0, &[0.0, 1.0], 4.0, &s).unwrap();
    st.step_to(&mut sys, 1.0).unwrap();
    sys.on = true;
    st.restart(&mut sys).unwrap();
    st.step_to(&mut sys, 2.5).unwrap();
    sys.on = false;
    st.restart(&mut sys).unwrap();
    st.step_to(&mut sys, 4.0).unwrap();
    let ex = pulse_exact(4.0);
    let seg_err = dist(st.y(), &ex);
    let seg = st.stats();
    assert_eq!(seg.evaluations, sys.calls);
    // set_state: replace the state mid-run (here with the exact state) and continue.
    let mut sys3 = Pulse {
        on: false,
        calls: 0,
    };
    let mut st3 = Dop853::new(&mut sys3, 0.0, &[0.0, 1.0], 4.0, &s).unwrap();
    st3.step_to(&mut sys3, 0.5).unwrap();
    st3.set_state(&mut sys3, &pulse_exact(0.5)).unwrap();
    assert!(
        st3.dense_at(&mut sys3, 0.4).is_err(),
        "dense output must be gone after set_state"
    );
    st3.step_to(&mut sys3, 0.9).unwrap();
    let set_err = dist(st3.y(), &pulse_exact(0.9));
    assert_eq!(st3.stats().evaluations, sys3.calls);

    // Unsegmented: the step control has to find the discontinuity by rejections.
    let mut sys2 = Pulse {
        on: false,
        calls: 0,
    };
    let mut st2 = Dop853::new(&mut sys2, 0.0, &[0.0, 1.0], 4.0, &s).unwrap();
    while st2.t() < 4.0 {
        st2.step(&mut sys2, 4.0).unwrap();
        // The model switches by the time of the evaluation (a stage may straddle it).
        let t = st2.t();
        sys2.on = (1.0..2.5).contains(&t);
    }
    let raw_err = dist(st2.y(), &ex);
    let raw = st2.stats();
    println!(
        "thrust pulse: segmented with restart error {seg_err:.2e} ({} steps, {} rejected, {} evaluations); set_state run {set_err:.2e}; unsegmented (switch after steps) error {raw_err:.2e} ({} steps, {} rejected)",
        seg.steps, seg.rejected, seg.evaluations, raw.steps, raw.rejected
    );
    assert!(seg_err < 1e-13 && set_err < 1e-14, "{seg_err} {set_err}");
    assert!(raw_err > 1e3 * seg_err.max(1e-16));
}
