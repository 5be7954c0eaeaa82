//! CPU time per run of resolved scenarios (contract JSON files), measured from the thread's
//! on-CPU time (Linux `/proc/thread-self/schedstat`, nanoseconds) rather than the wall clock,
//! so that a machine shared with other work still gives stable figures; the files are run in
//! interleaved rounds and the best round of each is printed.
//!
//!     ROUNDS=5 RUNS=20 cargo run --release -p dyncomp_sim --example cpu_time -- a.json b.json

use dyncomp_sim::{run, ScenarioConfig};

/// On-CPU time of the calling thread [s].
fn thread_cpu_s() -> f64 {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat")
        .expect("/proc/thread-self/schedstat (Linux) is needed");
    let ns: f64 = s
        .split_whitespace()
        .next()
        .and_then(|x| x.parse().ok())
        .expect("schedstat starts with the on-CPU time in ns");
    ns * 1e-9
}

fn env_usize(key: &str, default: usize) -> usize {
    std::env::var(key)
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

fn main() {
    let (rounds, runs) = (env_usize("ROUNDS", 5), env_usize("RUNS", 10));
    let cfgs: Vec<(String, ScenarioConfig)> = std::env::args()
        .skip(1)
        .map(|p| {
            let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{p}: {e}"));
            let cfg = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{p}: {e}"));
            (p, cfg)
        })
        .collect();
    let mut best = vec![f64::INFINITY; cfgs.len()];
    let mut evals = vec![0u64; cfgs.len()];
    for _ in 0..rounds {
        for (i, (p, cfg)) in cfgs.iter().enumerate() {
            let t0 = thread_cpu_s();
            for _ in 0..runs {
                let out = run(cfg).unwrap_or_else(|e| panic!("{p}: {e}"));
                evals[i] = out.stats.derivative_evaluations;
            }
            best[i] = best[i].min((thread_cpu_s() - t0) / runs as f64);
        }
    }
    for (i, (_, cfg)) in cfgs.iter().enumerate() {
        println!(
            "{:<24} {:>9.3} ms CPU per run ({} evaluations, best of {rounds} rounds of {runs})",
            cfg.id,
            best[i] * 1e3,
            evals[i]
        );
    }
}
