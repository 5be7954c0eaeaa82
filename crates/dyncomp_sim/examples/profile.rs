//! Run resolved scenarios (contract JSON files, e.g. written by `benchmarks/run.py --dump DIR`)
//! and print best wall time, work counters and the per-model split of a profiled run.
//!
//!     cargo run --release -p dyncomp_sim --example profile -- cfg1.json [cfg2.json ...]
//!
//! `LOOKAHEAD=off|auto|wait` runs the RK4 scenarios with that look-ahead mode (default: as
//! `run`, i.e. auto). Besides the wall time, the best CPU time of the calling thread is printed where Linux
//! reports it (`/proc/thread-self/schedstat`): on a busy machine the wall time includes the
//! waits for a core, the thread's CPU time does not (a run's look-ahead thread is not in it).

use dyncomp_sim::{
    run, run_profiled, LookaheadMode, RunOutput, ScenarioConfig, SimError, Simulation,
};

/// `run`, with the look-ahead mode of `LOOKAHEAD` when it is set.
fn run_mode(cfg: &ScenarioConfig) -> Result<RunOutput, SimError> {
    let mode = match std::env::var("LOOKAHEAD").as_deref() {
        Ok("off") => LookaheadMode::Off,
        Ok("wait") => LookaheadMode::Wait,
        Ok("auto") => LookaheadMode::Auto,
        _ => return run(cfg),
    };
    let mut sim = Simulation::new(cfg)?;
    sim.set_lookahead(mode);
    for t in sim.log_times() {
        sim.advance_to(t)?;
        sim.log_row()?;
    }
    Ok(sim.finish())
}

/// CPU time of the calling thread [s] (Linux), None elsewhere.
fn thread_cpu_s() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = s.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

fn main() {
    let repeat: usize = std::env::var("REPEAT")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3);
    for path in std::env::args().skip(1) {
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
        let cfg: ScenarioConfig =
            serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"));
        let mut best = f64::INFINITY;
        let mut best_cpu = f64::INFINITY;
        let mut stats = None;
        for _ in 0..repeat {
            let c0 = thread_cpu_s();
            let t0 = std::time::Instant::now();
            let out = run_mode(&cfg).unwrap_or_else(|e| panic!("{path}: {e}"));
            best = best.min(t0.elapsed().as_secs_f64());
            if let (Some(c0), Some(c1)) = (c0, thread_cpu_s()) {
                best_cpu = best_cpu.min(c1 - c0);
            }
            stats = Some(out.stats);
        }
        let st = stats.expect("REPEAT must be at least 1");
        let prof = run_profiled(&cfg, true)
            .unwrap_or_else(|e| panic!("{path}: {e}"))
            .stats
            .profile
            .expect("profiled run returns a profile");
        println!(
            "{} {}: best {:.3} ms (calling thread's CPU {:.3} ms), steps {}, evals {}, {:.3} us/eval",
            cfg.id,
            cfg.integrator.method.name(),
            best * 1e3,
            best_cpu * 1e3,
            st.steps,
            st.derivative_evaluations,
            best * 1e6 / st.derivative_evaluations.max(1) as f64
        );
        println!(
            "    profiled total {:.3} ms: gravity {:.3} ({}), ephemeris {:.3} ({}), atmosphere {:.3} ({}), earth orientation {:.3} ({}), rest {:.3}; log rows {:.3}",
            prof.total_s * 1e3,
            prof.gravity_s * 1e3,
            prof.gravity_calls,
            prof.ephemeris_s * 1e3,
            prof.ephemeris_calls,
            prof.atmosphere_s * 1e3,
            prof.atmosphere_calls,
            prof.earth_orientation_s * 1e3,
            prof.earth_orientation_calls,
            prof.rest_s * 1e3,
            prof.log_s * 1e3,
        );
    }
}
