//! Run resolved scenarios (contract JSON files, e.g. written by `benchmarks/run.py --dump DIR`)
//! and write every log column's exact bits to `OUT_DIR/<file stem>.bits` (one line per column:
//! name, then the hexadecimal IEEE-754 bits of each value), with the model descriptions and
//! the counters, so that two builds can be compared to the last bit with `cmp` or `diff`.
//!
//!     cargo run --release -p dyncomp_sim --example column_bits -- OUT_DIR cfg1.json [...]

use dyncomp_sim::{run, ScenarioConfig};
use std::fmt::Write as _;

fn main() {
    let mut args = std::env::args().skip(1);
    let out_dir = std::path::PathBuf::from(args.next().expect("usage: OUT_DIR cfg.json ..."));
    std::fs::create_dir_all(&out_dir).expect("create OUT_DIR");
    for path in args {
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
        let cfg: ScenarioConfig =
            serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"));
        let mut s = String::new();
        match run(&cfg) {
            Ok(out) => {
                for (name, v) in &out.columns {
                    s.push_str(name);
                    for x in v {
                        write!(s, " {:016x}", x.to_bits()).expect("write to a String");
                    }
                    s.push('\n');
                }
                for (k, d) in &out.models {
                    writeln!(s, "model {k}: {d}").expect("write to a String");
                }
                writeln!(
                    s,
                    "steps {} evaluations {}",
                    out.stats.steps, out.stats.derivative_evaluations
                )
                .expect("write to a String");
            }
            Err(e) => writeln!(s, "error: {e}").expect("write to a String"),
        }
        let stem = std::path::Path::new(&path)
            .file_stem()
            .and_then(|x| x.to_str())
            .unwrap_or("cfg");
        std::fs::write(out_dir.join(format!("{stem}.bits")), s).expect("write the bits file");
        println!("{stem}");
    }
}
