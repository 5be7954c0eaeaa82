//! Where a run's engine time goes, Rust only: for each resolved scenario (contract JSON files,
//! e.g. written by `benchmarks/run.py --all --dump DIR`) the time of parsing the contract,
//! `Simulation::new` (setup), the integration (`advance_to` to every log time), the log rows
//! (`record_log_row`) and `finish`, and the plain `run` (no clock reads inside) for the total.
//! Prints per scenario and the suite's totals with the ratio to the 40 ms target (issue 13).
//!
//!     REPEAT=5 cargo run --release -p dyncomp_sim --example suite_engine -- DIR/*__reference.json
//!
//! Every figure is the best of REPEAT rounds (default 5); the rounds go over the whole suite
//! (scenarios interleaved), so a busy moment of the machine hits one round, not one scenario.
//! Round 1 is also reported on its own: it pays the once-per-process loading (gravity fields,
//! MET tables).

use std::time::Instant;

use dyncomp_sim::{parse_contract, run, Simulation};

const TARGET_S: f64 = 0.040;

#[derive(Clone, Copy)]
struct Phases {
    parse: f64,
    setup: f64,
    integrate: f64,
    log: f64,
    finish: f64,
    /// `run` of the parsed contract (setup, integration, log rows, finish; no clock reads).
    run: f64,
}

impl Phases {
    const INF: Phases = Phases {
        parse: f64::INFINITY,
        setup: f64::INFINITY,
        integrate: f64::INFINITY,
        log: f64::INFINITY,
        finish: f64::INFINITY,
        run: f64::INFINITY,
    };
    fn min(self, o: Phases) -> Phases {
        Phases {
            parse: self.parse.min(o.parse),
            setup: self.setup.min(o.setup),
            integrate: self.integrate.min(o.integrate),
            log: self.log.min(o.log),
            finish: self.finish.min(o.finish),
            run: self.run.min(o.run),
        }
    }
    fn add(self, o: Phases) -> Phases {
        Phases {
            parse: self.parse + o.parse,
            setup: self.setup + o.setup,
            integrate: self.integrate + o.integrate,
            log: self.log + o.log,
            finish: self.finish + o.finish,
            run: self.run + o.run,
        }
    }
    fn row(&self, label: &str) -> String {
        let ms = |x: f64| x * 1e3;
        format!(
            "{label:<14} {:>8.3} {:>8.3} {:>10.3} {:>8.3} {:>8.3} {:>9.3} {:>9.3}",
            ms(self.parse),
            ms(self.setup),
            ms(self.integrate),
            ms(self.log),
            ms(self.finish),
            ms(self.parse + self.setup + self.integrate + self.log + self.finish),
            ms(self.parse + self.run),
        )
    }
}

fn one(text: &str, path: &str) -> (Phases, u64) {
    let fail = |e: dyncomp_sim::SimError| -> ! { panic!("{path}: {e}") };
    let t0 = Instant::now();
    let cfg = parse_contract(text).unwrap_or_else(|e| fail(e));
    let parse = t0.elapsed().as_secs_f64();
    let t0 = Instant::now();
    let mut sim = Simulation::new(&cfg).unwrap_or_else(|e| fail(e));
    let setup = t0.elapsed().as_secs_f64();
    let (mut integrate, mut log) = (0.0, 0.0);
    for t in sim.log_times() {
        let t0 = Instant::now();
        sim.advance_to(t).unwrap_or_else(|e| fail(e));
        let t1 = Instant::now();
        sim.record_log_row().unwrap_or_else(|e| fail(e));
        log += t1.elapsed().as_secs_f64();
        integrate += (t1 - t0).as_secs_f64();
    }
    let t0 = Instant::now();
    let out = sim.finish();
    let finish = t0.elapsed().as_secs_f64();
    let evals = out.stats.derivative_evaluations;
    drop(out);
    let t0 = Instant::now();
    let out = run(&cfg).unwrap_or_else(|e| fail(e));
    let run_s = t0.elapsed().as_secs_f64();
    drop(out);
    (
        Phases {
            parse,
            setup,
            integrate,
            log,
            finish,
            run: run_s,
        },
        evals,
    )
}

fn main() {
    let repeat: usize = std::env::var("REPEAT")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(5)
        .max(1);
    let files: Vec<(String, String)> = std::env::args()
        .skip(1)
        .map(|p| {
            let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{p}: {e}"));
            (p, text)
        })
        .collect();
    let mut best = vec![Phases::INF; files.len()];
    let mut first = Phases::INF;
    let mut evals = vec![0u64; files.len()];
    for round in 0..repeat {
        let mut tot: Option<Phases> = None;
        for (i, (path, text)) in files.iter().enumerate() {
            let (p, n) = one(text, path);
            best[i] = best[i].min(p);
            evals[i] = n;
            tot = Some(tot.map_or(p, |t| t.add(p)));
        }
        if round == 0 {
            first = tot.unwrap_or(Phases::INF);
        }
    }
    println!(
        "{:<14} {:>8} {:>8} {:>10} {:>8} {:>8} {:>9} {:>9}   [ms, best of {repeat}]",
        "scenario", "parse", "setup", "integrate", "log", "finish", "sum", "run"
    );
    let mut total: Option<Phases> = None;
    for (i, (path, _)) in files.iter().enumerate() {
        let name = std::path::Path::new(path)
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or(path);
        let name = name.split("__").next().unwrap_or(name);
        println!("{}  evals {}", best[i].row(name), evals[i]);
        total = Some(total.map_or(best[i], |t| t.add(best[i])));
    }
    let Some(total) = total else {
        return;
    };
    println!("{}", total.row("total (best)"));
    println!("{}", first.row("total round 1"));
    let engine = total.parse + total.run;
    println!(
        "suite engine time (parse + run, best per scenario): {:.2} ms over {} scenarios, {} \
         evaluations; target {:.0} ms: ratio {:.2}",
        engine * 1e3,
        files.len(),
        evals.iter().sum::<u64>(),
        TARGET_S * 1e3,
        engine / TARGET_S
    );
    let other = total.parse + total.setup + total.log + total.finish;
    println!(
        "    of which outside the integration (parse, setup, log rows, finish): {:.2} ms ({:.0} % of the phase sum)",
        other * 1e3,
        100.0 * other / (other + total.integrate)
    );
}
