//! Dormand-Prince 8(5,3) with step-size control and 7th-order dense output.
//!
//! The method is described in Hairer, Norsett & Wanner, *Solving Ordinary Differential
//! Equations I*, 2nd ed. (Springer 1993): the explicit 12-stage order-8 Runge-Kutta formula of
//! Dormand & Prince with its embedded order-5 and order-3 error estimates (sec. II.5; the
//! combined error measure is stated with the numerical experiments of sec. II.10),
//! step-size control by the standard controller h_new = h * clamp(0.9 * err^(-1/8), 1/3, 6)
//! (sec. II.4), the automatic initial step size of sec. II.4 and the continuous extension of
//! order 7 with three extra stages (sec. II.6, dense output). Coefficients and their independent
//! checks: `src/dop853_tableau.rs`.
//!
//! Two levels of API:
//! * [`dop853_integrate`]: integrate `t0 -> t_end`, calling `on_output` at every requested
//!   output time (by dense output, steps are not shortened for outputs) and returning the
//!   state at `t_end` in [`IntegrationStats::y_end`].
//! * [`Dop853`]: a resumable stepper (`step`, `step_to`, `dense_at`, `restart`,
//!   `set_state`) for a caller that must stop at discontinuities (thrust on/off) or
//!   modify the state between steps.

use crate::dop853_tableau::{
    DENSE_WEIGHTS, ERROR_WEIGHTS_ORDER5, NODES, STAGE_MATRIX, WEIGHTS_ORDER3,
};
use crate::{DynamicsError, OdeSystem};

/// Relative resolution of the time variable below which a step counts as underflowed
/// (about the f64 machine epsilon, 2.2e-16).
const TIME_RESOLUTION: f64 = 2.3e-16;
/// Safety factor of the step-size prediction (HNW II.4).
const STEP_SAFETY: f64 = 0.9;
/// Bounds on the ratio new step / old step (HNW II.4: shrink at most 3x, grow at most 6x).
const STEP_RATIO_MIN: f64 = 0.333;
const STEP_RATIO_MAX: f64 = 6.0;

/// Settings of the adaptive integrator.
///
/// The error of a step is measured in a weighted RMS norm (HNW II.4): component `i`
/// is scaled by `sk_i = atol_i + rtol * max(|y_old_i|, |y_new_i|)`, with
/// `atol_i = atol_vec[i]` when given, otherwise `atol`. Use `atol_vec` when the state mixes
/// units (metres, m/s, quaternion, rad/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dop853Settings<const N: usize> {
    /// Relative tolerance (> 0; values below ~1e-15 cannot be honoured in f64).
    pub rtol: f64,
    /// Absolute tolerance, in the units of every state component (>= 0).
    pub atol: f64,
    /// First step \[s\]; 0 = automatic (one extra derivative evaluation).
    pub h_init: f64,
    /// Largest step magnitude \[s\]; 0 or infinite = |t_end - t0|.
    pub h_max: f64,
    /// Largest number of attempted (accepted + rejected) steps.
    pub max_steps: u64,
    /// Per-component absolute tolerance overriding `atol`.
    pub atol_vec: Option<[f64; N]>,
}

impl<const N: usize> Default for Dop853Settings<N> {
    fn default() -> Self {
        Self {
            rtol: 1e-12,
            atol: 1e-12,
            h_init: 0.0,
            h_max: 0.0,
            max_steps: 1_000_000,
            atol_vec: None,
        }
    }
}

impl<const N: usize> Dop853Settings<N> {
    fn atol_i(&self, i: usize) -> f64 {
        match &self.atol_vec {
            Some(a) => a[i],
            None => self.atol,
        }
    }

    fn validate(&self) -> Result<(), DynamicsError> {
        let bad = |m: String| Err(DynamicsError::InvalidInput(m));
        if !(self.rtol > 0.0 && self.rtol.is_finite()) {
            return bad(format!(
                "rtol must be positive and finite, got {}",
                self.rtol
            ));
        }
        if !(self.atol >= 0.0 && self.atol.is_finite()) {
            return bad(format!("atol must be >= 0 and finite, got {}", self.atol));
        }
        if let Some(a) = &self.atol_vec {
            if let Some(i) = a.iter().position(|x| !(*x >= 0.0 && x.is_finite())) {
                return bad(format!(
                    "atol_vec[{i}] must be >= 0 and finite, got {}",
                    a[i]
                ));
            }
        }
        if !(self.h_init >= 0.0 && self.h_init.is_finite()) {
            return bad(format!(
                "h_init must be >= 0 (0 = automatic), got {}",
                self.h_init
            ));
        }
        if self.h_max.is_nan() || self.h_max < 0.0 {
            return bad(format!(
                "h_max must be >= 0 (0 = unlimited), got {}",
                self.h_max
            ));
        }
        if self.max_steps == 0 {
            return bad("max_steps must be at least 1".into());
        }
        Ok(())
    }
}

/// Counters and final state of an integration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IntegrationStats<const N: usize> {
    /// Accepted steps.
    pub steps: u64,
    /// Rejected step attempts.
    pub rejected: u64,
    /// Calls of `OdeSystem::deriv` (exact count, including the starting-step heuristic and
    /// the 3 extra dense-output stages of every step that produced an output).
    pub evaluations: u64,
    /// Time the integration reached (= `t_end` on success).
    pub t_end: f64,
    /// State at `t_end`.
    pub y_end: [f64; N],
    /// Step size proposed for a continuation \[s\] (signed).
    pub h_next: f64,
}

fn first_non_finite<const N: usize>(y: &[f64; N]) -> Option<usize> {
    y.iter().position(|x| !x.is_finite())
}

/// Resumable DOP853 stepper for one system size `N`.
///
/// Invariant: `fcur = f(t, y)` (FSAL); after an accepted step `k[..13]` hold the stages of
/// that step (stage 12 = f at its end = `fcur`), from which the dense output of `[t_old, t]`
/// is built on demand.
#[derive(Debug, Clone)]
pub struct Dop853<const N: usize> {
    settings: Dop853Settings<N>,
    h_max: f64,
    dir: f64,
    t: f64,
    y: [f64; N],
    h: f64,
    fcur: [f64; N],
    /// Low-order bits of `y` lost in `y + h * sum(b k)` (compensated summation).
    y_comp: [f64; N],
    k: [[f64; N]; 16],
    // State at the start of the last accepted step, its step and the dense coefficients.
    t_old: f64,
    y_old: [f64; N],
    h_old: f64,
    has_step: bool,
    dense_ready: bool,
    /// Coefficients of the dense-output polynomial of the last step (see `dense_at`).
    interp: [[f64; N]; 7],
    last_rejected: bool,
    steps: u64,
    rejected: u64,
    evaluations: u64,
}

impl<const N: usize> Dop853<N> {
    /// Start at `(t0, y0)`, integrating towards `t_dir` (only its direction relative to `t0`
    /// and, when `settings.h_max` is 0, the span `|t_dir - t0|` as largest step matter).
    /// Evaluates `f(t0, y0)` (and once more for the automatic first step).
    pub fn new<S: OdeSystem<N>>(
        sys: &mut S,
        t0: f64,
        y0: &[f64; N],
        t_dir: f64,
        settings: &Dop853Settings<N>,
    ) -> Result<Self, DynamicsError> {
        settings.validate()?;
        if !t0.is_finite() || !t_dir.is_finite() || t_dir == t0 {
            return Err(DynamicsError::InvalidInput(format!(
                "need finite t0 != t_end, got t0 = {t0}, t_end = {t_dir}"
            )));
        }
        if let Some(i) = first_non_finite(y0) {
            return Err(DynamicsError::NonFiniteState { t: t0, index: i });
        }
        let span = (t_dir - t0).abs();
        let h_max = if settings.h_max > 0.0 && settings.h_max.is_finite() {
            settings.h_max.min(span)
        } else {
            span
        };
        let dir = if t_dir > t0 { 1.0 } else { -1.0 };
        let mut s = Self {
            settings: *settings,
            h_max,
            dir,
            t: t0,
            y: *y0,
            h: 0.0,
            fcur: [0.0; N],
            y_comp: [0.0; N],
            k: [[0.0; N]; 16],
            t_old: t0,
            y_old: *y0,
            h_old: 0.0,
            has_step: false,
            dense_ready: false,
            interp: [[0.0; N]; 7],
            last_rejected: false,
            steps: 0,
            rejected: 0,
            evaluations: 0,
        };
        s.fcur = s.eval(sys, t0, y0)?;
        s.h = if settings.h_init > 0.0 {
            dir * settings.h_init.min(h_max)
        } else {
            s.initial_step(sys)?
        };
        Ok(s)
    }

    fn eval<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &[f64; N],
    ) -> Result<[f64; N], DynamicsError> {
        self.evaluations += 1;
        let f = sys.deriv(t, y);
        match first_non_finite(&f) {
            Some(index) => Err(DynamicsError::NonFiniteState { t, index }),
            None => Ok(f),
        }
    }

    /// Automatic initial step size (HNW II.4): a trial step from the ratio of
    /// the scaled norms of y0 and f0, an explicit Euler probe for the size of y'', then the
    /// step whose order-8 error term would be 0.01 in the scaled norm.
    fn initial_step<S: OdeSystem<N>>(&mut self, sys: &mut S) -> Result<f64, DynamicsError> {
        let (t0, y0, f0) = (self.t, self.y, self.fcur);
        let scale: [f64; N] = std::array::from_fn(|i| {
            let w = self.settings.atol_i(i) + self.settings.rtol * y0[i].abs();
            if w == 0.0 {
                f64::MIN_POSITIVE
            } else {
                w
            }
        });
        let scaled_norm = |v: &[f64; N]| -> f64 {
            v.iter()
                .zip(scale.iter())
                .map(|(x, w)| (x / w).powi(2))
                .sum::<f64>()
                .sqrt()
        };
        // The norms are not divided by N here (as in the book's RMS): only their ratios
        // and the order of magnitude of the result matter.
        let (y0_size, f0_size) = (scaled_norm(&y0), scaled_norm(&f0));
        let trial = if f0_size <= 1e-5 || y0_size <= 1e-5 {
            1e-6
        } else {
            0.01 * y0_size / f0_size
        };
        let trial = self.dir * trial.min(self.h_max);
        let y_probe: [f64; N] = std::array::from_fn(|i| y0[i] + trial * f0[i]);
        let f_probe = self.eval(sys, t0 + trial, &y_probe)?;
        let df: [f64; N] = std::array::from_fn(|i| f_probe[i] - f0[i]);
        let ypp_size = scaled_norm(&df) / trial.abs();
        let rate = ypp_size.max(f0_size);
        let from_error = if rate <= 1e-15 {
            1e-6_f64.max(trial.abs() * 1e-3)
        } else {
            (0.01 / rate).powf(1.0 / 8.0)
        };
        Ok(self.dir * (100.0 * trial.abs()).min(from_error).min(self.h_max))
    }

    /// Current time \[s\].
    pub fn t(&self) -> f64 {
        self.t
    }

    /// Current state.
    pub fn y(&self) -> &[f64; N] {
        &self.y
    }

    /// `f(t, y)` at the current point (the FSAL stage).
    pub fn f(&self) -> &[f64; N] {
        &self.fcur
    }

    /// Step size that the next `step` will try first (signed) \[s\].
    pub fn h_next(&self) -> f64 {
        self.h
    }

    /// Interval `(t_old, t)` of the last accepted step, if any (dense output domain).
    pub fn last_step(&self) -> Option<(f64, f64)> {
        self.has_step.then_some((self.t_old, self.t))
    }

    /// Counters and current state.
    pub fn stats(&self) -> IntegrationStats<N> {
        IntegrationStats {
            steps: self.steps,
            rejected: self.rejected,
            evaluations: self.evaluations,
            t_end: self.t,
            y_end: self.y,
            h_next: self.h,
        }
    }

    /// Re-evaluate `f(t, y)` after the system itself changed at the current time (e.g. a
    /// thrust switched on): the FSAL stage is refreshed, the step-size history is reset and
    /// the dense output of the previous step is discarded. One evaluation.
    pub fn restart<S: OdeSystem<N>>(&mut self, sys: &mut S) -> Result<(), DynamicsError> {
        let (t, y) = (self.t, self.y);
        self.fcur = self.eval(sys, t, &y)?;
        self.has_step = false;
        self.dense_ready = false;
        self.last_rejected = false;
        Ok(())
    }

    /// Replace the state at the current time (e.g. quaternion re-normalisation) and
    /// [`restart`](Self::restart). One evaluation.
    pub fn set_state<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        y: &[f64; N],
    ) -> Result<(), DynamicsError> {
        if let Some(index) = first_non_finite(y) {
            return Err(DynamicsError::NonFiniteState { t: self.t, index });
        }
        self.y = *y;
        self.y_comp = [0.0; N];
        self.restart(sys)
    }

    /// Take one accepted step (retrying rejected attempts), never passing `t_limit`; when
    /// the proposed step would end within 1% of a step of `t_limit`, the step is stretched or
    /// shortened to end exactly on it. 12 evaluations per attempt (11 stages + FSAL stage).
    pub fn step<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t_limit: f64,
    ) -> Result<(), DynamicsError> {
        if (t_limit - self.t) * self.dir <= 0.0 {
            return Err(DynamicsError::InvalidInput(format!(
                "step target t = {t_limit} s is not ahead of the current t = {} s",
                self.t
            )));
        }
        let n_inv = 1.0 / N as f64;
        loop {
            if self.steps + self.rejected >= self.settings.max_steps {
                return Err(DynamicsError::TooManySteps {
                    max_steps: self.settings.max_steps,
                    t: self.t,
                    t_end: t_limit,
                });
            }
            let mut h = self.dir * self.h.abs().min(self.h_max);
            if 0.1 * h.abs() <= self.t.abs() * TIME_RESOLUTION || h == 0.0 {
                return Err(DynamicsError::StepSizeUnderflow { t: self.t, h });
            }
            let h_proposed = h;
            let mut last = false;
            self.k[0] = self.fcur;
            if (self.t + 1.01 * h - t_limit) * self.dir >= 0.0 {
                h = t_limit - self.t;
                last = true;
            }
            // Stages 1..=11 (stage 0 is the FSAL derivative).
            for stage in 1..12 {
                let y_stage = self.stage_state(&self.y, h, stage);
                let t_stage = self.t + NODES[stage] * h;
                self.k[stage] = self.eval(sys, t_stage, &y_stage)?;
            }
            // Order-8 solution and the squared scaled norms of the two error estimates.
            let mut y_new = [0.0; N];
            let mut comp_new = [0.0; N];
            let mut sq_err_order5 = 0.0;
            let mut sq_err_order3 = 0.0;
            for i in 0..N {
                let (mut slope, mut diff5, mut diff3) = (0.0, 0.0, 0.0);
                for stage in 0..12 {
                    let k = self.k[stage][i];
                    let b = STAGE_MATRIX[12][stage];
                    slope += b * k;
                    diff5 += ERROR_WEIGHTS_ORDER5[stage] * k;
                    diff3 += (b - WEIGHTS_ORDER3[stage]) * k;
                }
                // Compensated summation: the increment carries the bits lost last step.
                let incr = h * slope + self.y_comp[i];
                y_new[i] = self.y[i] + incr;
                comp_new[i] = incr - (y_new[i] - self.y[i]);
                let w = self.settings.atol_i(i)
                    + self.settings.rtol * self.y[i].abs().max(y_new[i].abs());
                let w = if w > 0.0 { w } else { f64::MIN_POSITIVE };
                sq_err_order5 += (diff5 / w).powi(2);
                sq_err_order3 += (diff3 / w).powi(2);
            }
            if let Some(index) = first_non_finite(&y_new) {
                return Err(DynamicsError::NonFiniteState {
                    t: self.t + h,
                    index,
                });
            }
            // Combined estimate |h| e5^2 / sqrt(e5^2 + 0.01 e3^2) (RMS over N): behaves like
            // the order-5 error for small steps and stays pessimistic for large ones.
            let mut blend = sq_err_order5 + 0.01 * sq_err_order3;
            if blend <= 0.0 {
                blend = 1.0;
            }
            let err = h.abs() * sq_err_order5 * (n_inv / blend).sqrt();
            let shrink = err.powf(1.0 / 8.0) / STEP_SAFETY;
            if err <= 1.0 {
                // Accepted.
                let t_new = if last { t_limit } else { self.t + h };
                self.k[12] = self.eval(sys, t_new, &y_new)?;
                let mut h_new = h / shrink.clamp(1.0 / STEP_RATIO_MAX, 1.0 / STEP_RATIO_MIN);
                if h_new.abs() > self.h_max {
                    h_new = self.dir * self.h_max;
                }
                if self.last_rejected {
                    h_new = self.dir * h_new.abs().min(h.abs());
                }
                self.last_rejected = false;
                self.t_old = self.t;
                self.y_old = self.y;
                self.h_old = h;
                self.t = t_new;
                self.y = y_new;
                self.y_comp = comp_new;
                self.fcur = self.k[12];
                self.has_step = true;
                self.dense_ready = false;
                // A step cut short to land on t_limit must not shrink the next proposal
                // unless its own error asks for it.
                self.h = if last && h_new.abs() >= h.abs() {
                    self.dir * h_new.abs().max(h_proposed.abs()).min(self.h_max)
                } else {
                    h_new
                };
                self.steps += 1;
                return Ok(());
            }
            let h_new = h / shrink.min(1.0 / STEP_RATIO_MIN);
            self.last_rejected = true;
            self.rejected += 1;
            self.h = h_new;
        }
    }

    /// State `y_base + h * sum_j a_(stage, j) k_j` at which stage `stage` is evaluated.
    fn stage_state(&self, y_base: &[f64; N], h: f64, stage: usize) -> [f64; N] {
        let row = &STAGE_MATRIX[stage];
        std::array::from_fn(|i| {
            let slope: f64 = (0..stage).map(|j| row[j] * self.k[j][i]).sum();
            y_base[i] + h * slope
        })
    }

    /// Build the order-7 continuous extension of the last accepted step (3 extra stages,
    /// once per step) if not yet done.
    ///
    /// With s = (t - t_old) / h the interpolant is y_old + sum_m q_m(s) p_m, on the basis
    /// q = [s, s(1-s), s^2(1-s), s^2(1-s)^2, s^3(1-s)^2, s^3(1-s)^3, s^4(1-s)^3]. The first
    /// three coefficients make it match y_old, y_new, f_old and f_new (Hermite conditions at
    /// both ends); the last four are h * sum_j DENSE_WEIGHTS[m-3][j] k_j (HNW II.6).
    fn prepare_dense<S: OdeSystem<N>>(&mut self, sys: &mut S) -> Result<(), DynamicsError> {
        if self.dense_ready {
            return Ok(());
        }
        let h = self.h_old;
        for stage in 13..16 {
            let y_stage = self.stage_state(&self.y_old, h, stage);
            let t_stage = self.t_old + NODES[stage] * h;
            self.k[stage] = self.eval(sys, t_stage, &y_stage)?;
        }
        for i in 0..N {
            let chord = self.y[i] - self.y_old[i];
            let start_dev = h * self.k[0][i] - chord;
            let end_dev = h * self.k[12][i] - chord;
            self.interp[0][i] = chord;
            self.interp[1][i] = start_dev;
            self.interp[2][i] = -(start_dev + end_dev);
            for (m, weights) in DENSE_WEIGHTS.iter().enumerate() {
                let slope: f64 = (0..16).map(|j| weights[j] * self.k[j][i]).sum();
                self.interp[3 + m][i] = h * slope;
            }
        }
        self.dense_ready = true;
        Ok(())
    }

    /// State at `t` inside the last accepted step `[t_old, t]` from the order-7 dense
    /// output (HNW II.6); exact end points return the stored states. The first call per
    /// step costs 3 evaluations. Errors when there is no step or `t` is outside it.
    pub fn dense_at<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t: f64,
    ) -> Result<[f64; N], DynamicsError> {
        if !self.has_step {
            return Err(DynamicsError::InvalidInput(
                "dense output requested before any step (or after a restart)".into(),
            ));
        }
        if t == self.t {
            return Ok(self.y);
        }
        if t == self.t_old {
            return Ok(self.y_old);
        }
        if (t - self.t_old) * self.dir < 0.0 || (t - self.t) * self.dir > 0.0 {
            return Err(DynamicsError::InvalidInput(format!(
                "dense output at t = {t} s outside the last step [{}, {}] s",
                self.t_old, self.t
            )));
        }
        self.prepare_dense(sys)?;
        let s = (t - self.t_old) / self.h_old;
        let u = 1.0 - s;
        // Basis q_m(s): multiply alternately by s and by (1 - s).
        let mut basis = [0.0; 7];
        basis[0] = s;
        for m in 1..7 {
            basis[m] = basis[m - 1] * if m % 2 == 1 { u } else { s };
        }
        Ok(std::array::from_fn(|i| {
            let sum: f64 = (0..7).map(|m| basis[m] * self.interp[m][i]).sum();
            self.y_old[i] + sum
        }))
    }

    /// Step until exactly `t_target` (the last step is shortened to land on it).
    pub fn step_to<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t_target: f64,
    ) -> Result<(), DynamicsError> {
        while self.t != t_target {
            self.step(sys, t_target)?;
        }
        Ok(())
    }
}

/// Integrate `y' = f(t, y)` from `(t0, y0)` to `t_end` with the Dormand-Prince order-8
/// method (Hairer, Norsett & Wanner, Solving ODEs I, sec. II.5; dense output II.6), calling `on_output(t, y)` once for every entry of
/// `output_times` (sorted in the direction of integration, all within `[t0, t_end]`; repeats
/// allowed). Outputs strictly inside a step come from the 7th-order dense output (steps are
/// never shortened for them); an output equal to `t0` or `t_end` gets the exact state. The
/// state at `t_end` is returned in [`IntegrationStats::y_end`] (`on_output` is not called for
/// `t_end` unless it is listed). `t_end == t0` is allowed (no steps, outputs at `t0` only).
pub fn dop853_integrate<const N: usize, S: OdeSystem<N>>(
    sys: &mut S,
    t0: f64,
    y0: &[f64; N],
    t_end: f64,
    output_times: &[f64],
    settings: &Dop853Settings<N>,
    on_output: &mut impl FnMut(f64, &[f64; N]),
) -> Result<IntegrationStats<N>, DynamicsError> {
    settings.validate()?;
    let dir = if t_end >= t0 { 1.0 } else { -1.0 };
    for (k, &to) in output_times.iter().enumerate() {
        if !to.is_finite() || (to - t0) * dir < 0.0 || (to - t_end) * dir > 0.0 {
            return Err(DynamicsError::InvalidInput(format!(
                "output_times[{k}] = {to} s is outside [t0, t_end] = [{t0}, {t_end}] s"
            )));
        }
        if k > 0 && (to - output_times[k - 1]) * dir < 0.0 {
            return Err(DynamicsError::InvalidInput(format!(
                "output_times must be sorted in the direction of integration (entry {k})"
            )));
        }
    }
    let mut next = 0;
    while next < output_times.len() && output_times[next] == t0 {
        on_output(t0, y0);
        next += 1;
    }
    if t_end == t0 {
        if let Some(i) = first_non_finite(y0) {
            return Err(DynamicsError::NonFiniteState { t: t0, index: i });
        }
        return Ok(IntegrationStats {
            steps: 0,
            rejected: 0,
            evaluations: 0,
            t_end,
            y_end: *y0,
            h_next: 0.0,
        });
    }
    let mut st = Dop853::new(sys, t0, y0, t_end, settings)?;
    while st.t() != t_end {
        st.step(sys, t_end)?;
        while next < output_times.len() && (output_times[next] - st.t()) * dir <= 0.0 {
            let to = output_times[next];
            let y = st.dense_at(sys, to)?;
            on_output(to, &y);
            next += 1;
        }
    }
    Ok(st.stats())
}
