//! The committed JSON Schema of the contract (python/dyncomp/contract.schema.json) is the one
//! generated from the Rust types; regenerate it with
//! `cargo run -p dyncomp_sim --example contract_schema > python/dyncomp/contract.schema.json`.

use std::path::Path;

#[test]
fn committed_schema_is_generated_from_the_types() {
    let path =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../python/dyncomp/contract.schema.json");
    let committed = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    let generated = format!("{}\n", dyncomp_sim::contract_schema_text());
    let differing = committed
        .lines()
        .zip(generated.lines())
        .position(|(a, b)| a != b);
    println!(
        "schema: {} lines committed, {} generated, first differing line {differing:?}",
        committed.lines().count(),
        generated.lines().count()
    );
    assert!(
        committed == generated,
        "{} is stale: regenerate it with `cargo run -p dyncomp_sim --example contract_schema > \
         python/dyncomp/contract.schema.json`",
        path.display()
    );
}

/// Every enumeration of the contract appears in the schema with its contract spelling.
#[test]
fn schema_lists_the_serde_enums() {
    let s = dyncomp_sim::contract_schema_text();
    for word in [
        "rk4_parity",
        "dop853",
        "met2",
        "lvlh",
        "jeod_parity",
        "exact",
        "refresh",
        "direct_minus_indirect",
        "battin",
        "step_start",
        "each_evaluation",
        "every_step",
        "at_restarts",
    ] {
        assert!(
            s.contains(&format!("\"{word}\"")),
            "{word} missing from the schema"
        );
    }
}
