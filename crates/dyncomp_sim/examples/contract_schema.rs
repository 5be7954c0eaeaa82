//! Write the JSON Schema of the contract (`ScenarioConfig`) to stdout:
//!
//!     cargo run -p dyncomp_sim --example contract_schema > python/dyncomp/contract.schema.json
//!
//! `tests/contract_schema.rs` checks that the committed file is this output.

fn main() {
    println!("{}", dyncomp_sim::contract_schema_text());
}
