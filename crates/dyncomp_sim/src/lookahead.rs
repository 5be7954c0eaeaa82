//! Look-ahead of the fixed-step (RK4) loop: the quantities of a step that depend on time
//! only, computed ahead on a second thread so that the stepping thread does only the
//! state-dependent work (Earth field, drag, MET, attitude).
//!
//! Per step n (t = n dt, stage times t, t + dt/2, t + dt as `rk4_step` forms them) the
//! producer evaluates, with its own copy of the environment and the same functions the
//! evaluation would call ([`Environment::t_ecef_deriv`], [`Environment::sun_moon_deriv`],
//! [`Environment::orientation`]) and the same Earth-orientation refreshes at the same step
//! counts, so every value has the bits the stepping thread would have computed itself:
//!
//! - the J2000 -> Earth-fixed matrix of the derivative evaluations at the three stage times;
//! - the Sun and Moon positions at the three stage times;
//! - the J2000 -> Earth-fixed matrix of the step-start MET (the held drag density).
//!
//! Steps travel in blocks through a bounded channel. The consumer never waits: a step whose
//! block has not arrived is computed inline (and the producer, seeing the consumer's progress,
//! skips ahead); a producer that stops (its ephemeris call failed, or the thread could not be
//! started) leaves every later step to the inline path, which then meets the same error at the
//! same step. With one CPU no thread is started; when the producer serves fewer than half of
//! a window of 4096 steps (no idle core), the stepping thread stops it and goes inline. The producer runs at the lowest priority
//! (nice 19 on Linux): on a busy machine it takes only idle time, and the stepping thread,
//! finding no block ready, computes the values itself (as fast as without a look-ahead). Dropping the look-ahead stops and joins the
//! thread (a producer blocked on a full channel is released by the dropped receiver).

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::mpsc::{sync_channel, Receiver, SyncSender, TryRecvError};
use std::sync::Arc;
use std::thread::JoinHandle;

use dyncomp_math::Mat3;

use crate::environment::{Environment, SunMoonPos};

/// Steps per block (one block is ~220 KB and ~0.3 ms of producer work).
const BLOCK: usize = 512;
/// Blocks in flight (the channel's bound).
const IN_FLIGHT: usize = 4;
/// Steps per judgement of the look-ahead's use: when the producer served fewer than half of
/// them (it gets no idle core), the stepping thread stops it and computes inline.
const WINDOW: u64 = 8 * BLOCK as u64;

/// What the producer computes (the consumer's models that need each part).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub(crate) struct Needs {
    /// The derivative evaluation forms T_j2000_to_ecef (Earth field, per-evaluation MET).
    pub t_ecef: bool,
    /// Third bodies use the Sun and Moon positions.
    pub sun_moon: bool,
    /// The step-start MET (held drag density) uses the logged-form Earth orientation.
    pub met_frame: bool,
}

impl Needs {
    pub fn any(&self) -> bool {
        self.t_ecef || self.sun_moon || self.met_frame
    }
}

/// The pure functions of time of one step.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct StepAhead {
    /// Step index.
    pub n: u64,
    /// T_j2000_to_ecef of the derivative evaluations at t, t + dt/2, t + dt.
    pub t_ecef: [Mat3; 3],
    /// Sun and Moon at t, t + dt/2, t + dt.
    pub sun_moon: [SunMoonPos; 3],
    /// T_j2000_to_ecef of the step-start MET at t.
    pub t_ecef_met: Mat3,
}

/// The stage times of the step starting at `t` exactly as `rk4_step` forms them.
#[inline(always)]
pub(crate) fn stage_times(t: f64, dt: f64) -> [f64; 3] {
    let half = 0.5 * dt;
    [t, t + half, t + dt]
}

impl StepAhead {
    /// Put this step's values for stage time `tt` into the environment's time-keyed caches,
    /// where the evaluation finds them (a time not among the stage times is left alone).
    #[inline(always)]
    pub fn prime(&self, env: &Environment, needs: Needs, times: &[f64; 3], tt: f64) {
        let Some(i) = times.iter().position(|&s| s == tt) else {
            return;
        };
        if needs.t_ecef {
            env.t_ecef_cache.set(Some((tt, self.t_ecef[i])));
        }
        if needs.sun_moon {
            env.sun_moon_cache.set(Some((tt, self.sun_moon[i])));
        }
    }
}

/// The producer's schedule: steps [n0, n_end) of `dt`, Earth orientation refreshed after every
/// `refresh_every`-th step (as the stepping loop does).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Schedule {
    pub dt: f64,
    pub n0: u64,
    pub n_end: u64,
    pub refresh_every: Option<u64>,
}

/// The consumer's end of a running producer.
pub(crate) struct Lookahead {
    needs: Needs,
    rx: Option<Receiver<Vec<StepAhead>>>,
    /// Emptied blocks back to the producer (no allocation per block after the first few).
    free: Option<SyncSender<Vec<StepAhead>>>,
    cur: Vec<StepAhead>,
    /// Index in `cur` of the current step.
    pos: usize,
    /// The producer has stopped and every block it sent is consumed.
    done: bool,
    /// Wait for the producer's block instead of computing inline (tests).
    wait: bool,
    /// Steps whose values came from the producer.
    served: u64,
    /// Steps asked and served in the current judgement window.
    window: (u64, u64),
    /// The consumer's next step (the producer skips to it when it is behind).
    progress: Arc<AtomicU64>,
    stop: Arc<AtomicBool>,
    handle: Option<JoinHandle<()>>,
}

impl Lookahead {
    /// Start a producer for `schedule` from a time-only copy of `env` (None: one CPU, nothing
    /// needed, or no thread could be started).
    pub fn start(env: &Environment, needs: Needs, schedule: Schedule, wait: bool) -> Option<Self> {
        if !needs.any() || schedule.n0 >= schedule.n_end {
            return None;
        }
        if std::thread::available_parallelism().map_or(1, |n| n.get()) < 2 {
            return None;
        }
        let (tx, rx) = sync_channel::<Vec<StepAhead>>(IN_FLIGHT);
        let (free_tx, free_rx) = sync_channel::<Vec<StepAhead>>(IN_FLIGHT + 2);
        let progress = Arc::new(AtomicU64::new(schedule.n0));
        let stop = Arc::new(AtomicBool::new(false));
        let producer_env = env.time_only_copy();
        let (p, s) = (progress.clone(), stop.clone());
        let handle = std::thread::Builder::new()
            .name("dyncomp-lookahead".into())
            .spawn(move || {
                lower_priority();
                produce(producer_env, needs, schedule, &tx, &free_rx, &p, &s)
            })
            .ok()?;
        Some(Self {
            needs,
            rx: Some(rx),
            free: Some(free_tx),
            cur: Vec::new(),
            pos: 0,
            done: false,
            wait,
            served: 0,
            window: (0, 0),
            progress,
            stop,
            handle: Some(handle),
        })
    }

    pub fn needs(&self) -> Needs {
        self.needs
    }

    /// False when the producer served fewer than half of the last window's steps (the
    /// machine has no idle core for it): the caller should stop it (drop) and go inline.
    #[inline]
    pub fn worthwhile(&mut self) -> bool {
        let (asked, served) = self.window;
        if asked < WINDOW {
            return true;
        }
        self.window = (0, 0);
        self.wait || 2 * served >= asked
    }

    /// Steps whose values came from the producer so far.
    pub fn served(&self) -> u64 {
        self.served
    }

    /// Make step `n`'s values current when the producer has them (steps are asked in
    /// increasing order): true, and [`Lookahead::current`] returns them; false: compute them
    /// inline.
    #[inline]
    pub fn advance(&mut self, n: u64) -> bool {
        self.progress.store(n, Ordering::Relaxed);
        self.window.0 += 1;
        loop {
            // A block holds consecutive steps.
            if let Some(first) = self.cur.first() {
                if n < first.n {
                    return false; // the producer skipped ahead of us: inline until reached
                }
                let k = n - first.n;
                if k < self.cur.len() as u64 {
                    self.pos = k as usize;
                    self.served += 1;
                    self.window.1 += 1;
                    return true;
                }
            }
            if self.done {
                return false;
            }
            let Some(rx) = &self.rx else { return false };
            let got = if self.wait {
                rx.recv().map_err(|_| TryRecvError::Disconnected)
            } else {
                rx.try_recv()
            };
            match got {
                Ok(block) => {
                    let old = std::mem::replace(&mut self.cur, block);
                    if let Some(free) = &self.free {
                        let _ = free.try_send(old);
                    }
                }
                Err(TryRecvError::Empty) => return false,
                Err(TryRecvError::Disconnected) => {
                    self.done = true;
                    return false;
                }
            }
        }
    }

    /// The values of the step of the last successful [`Lookahead::advance`].
    #[inline]
    pub fn current(&self) -> &StepAhead {
        &self.cur[self.pos]
    }
}

impl Drop for Lookahead {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        // Dropping the receiver releases a producer blocked on the full channel.
        self.rx = None;
        self.free = None;
        if let Some(h) = self.handle.take() {
            let _ = h.join();
        }
    }
}

/// Give the calling (producer) thread the lowest priority: it should use an idle core, never
/// take time from the stepping thread (Linux, where nice is per thread; elsewhere nothing).
fn lower_priority() {
    #[cfg(target_os = "linux")]
    // SAFETY: setpriority only reads its integer arguments; who = 0 with PRIO_PROCESS is the
    // calling thread on Linux. A failure leaves the priority unchanged, which is harmless.
    unsafe {
        libc::setpriority(libc::PRIO_PROCESS, 0, 19);
    }
}

/// The producer: blocks of steps until the schedule's end, the consumer's departure, or an
/// ephemeris failure (the consumer's inline path then reports it at the same step).
fn produce(
    mut env: Environment,
    needs: Needs,
    s: Schedule,
    tx: &SyncSender<Vec<StepAhead>>,
    free: &Receiver<Vec<StepAhead>>,
    progress: &AtomicU64,
    stop: &AtomicBool,
) {
    let mut n = s.n0;
    while n < s.n_end {
        if stop.load(Ordering::Relaxed) {
            return;
        }
        // Behind the consumer: skip to its step, applying only the latest refresh passed (the
        // slow part is a function of its last update time alone).
        let wanted = progress.load(Ordering::Relaxed);
        if wanted > n {
            if let Some(k) = s.refresh_every {
                let last = wanted / k * k;
                if last > n {
                    env.refresh_earth_orientation(last as f64 * s.dt);
                }
            }
            n = wanted;
            if n >= s.n_end {
                return;
            }
        }
        let mut block = free.try_recv().unwrap_or_default();
        block.clear();
        block.reserve(BLOCK);
        let mut failed = false;
        while block.len() < BLOCK && n < s.n_end {
            if stop.load(Ordering::Relaxed) {
                return;
            }
            let times = stage_times(n as f64 * s.dt, s.dt);
            let mut e = StepAhead {
                n,
                ..StepAhead::default()
            };
            if needs.t_ecef {
                for (m, &tt) in e.t_ecef.iter_mut().zip(&times) {
                    *m = env.t_ecef_deriv(tt);
                }
            }
            if needs.sun_moon {
                for (sm, &tt) in e.sun_moon.iter_mut().zip(&times) {
                    match env.sun_moon_deriv(tt) {
                        Ok(Some(v)) => *sm = v,
                        _ => failed = true,
                    }
                }
            }
            if failed {
                break;
            }
            if needs.met_frame {
                e.t_ecef_met = env.orientation(times[0]).t_j2000_to_ecef;
            }
            block.push(e);
            n += 1;
            if let Some(k) = s.refresh_every {
                if n % k == 0 {
                    env.refresh_earth_orientation(n as f64 * s.dt);
                }
            }
        }
        if !block.is_empty() && tx.send(block).is_err() {
            return;
        }
        if failed {
            return;
        }
    }
}
