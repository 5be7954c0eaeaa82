//! Classical fourth-order Runge-Kutta (the JEOD-parity fixed-step integrator).

use crate::OdeSystem;

/// One classical RK4 step from `(t, y)` to `t + h`; stages at t, t+h/2, t+h/2, t+h
/// (Hairer, Norsett & Wanner, Solving ODEs I, sec. II.1, table 1.2 "the" Runge-Kutta method).
///
/// Exactly four calls of `sys.deriv`, in stage order.
pub fn rk4_step<const N: usize, S: OdeSystem<N>>(
    sys: &mut S,
    t: f64,
    y: &[f64; N],
    h: f64,
) -> [f64; N] {
    let k1 = sys.deriv(t, y);
    rk4_step_with_k1(sys, t, y, &k1, h)
}

/// RK4 step when the first stage `k1 = f(t, y)` is already known (e.g. it was needed for
/// logging the accelerations at `t`); three calls of `sys.deriv`.
pub fn rk4_step_with_k1<const N: usize, S: OdeSystem<N>>(
    sys: &mut S,
    t: f64,
    y: &[f64; N],
    k1: &[f64; N],
    h: f64,
) -> [f64; N] {
    let half = 0.5 * h;
    let mut tmp = [0.0; N];
    for i in 0..N {
        tmp[i] = y[i] + half * k1[i];
    }
    let k2 = sys.deriv(t + half, &tmp);
    for i in 0..N {
        tmp[i] = y[i] + half * k2[i];
    }
    let k3 = sys.deriv(t + half, &tmp);
    for i in 0..N {
        tmp[i] = y[i] + h * k3[i];
    }
    let k4 = sys.deriv(t + h, &tmp);
    let h6 = h / 6.0;
    let mut out = [0.0; N];
    for i in 0..N {
        out[i] = y[i] + h6 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
    }
    out
}
