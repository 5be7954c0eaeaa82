//! Where the repository's data files live, for tests and tools.
//!
//! Every data file the product or its tests use sits in the Python package's data folder,
//! `<repo>/python/dyncomp/data` (gravity/, jeod/, met/, rnp/, trick/), listed with its
//! provenance and sha256 in `registry.toml` there. This crate sits at
//! `<repo>/crates/dyncomp_math`, so the folder is found from the workspace alone.

use std::path::PathBuf;

/// The repository's data folder, `<repo>/python/dyncomp/data`.
pub fn data_dir() -> PathBuf {
    PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../python/dyncomp/data"
    ))
}

/// `rel` under the repository's data folder. The path is not checked: readers report a
/// missing file.
pub fn data_path(rel: &str) -> PathBuf {
    data_dir().join(rel)
}

/// Reads `rel` under the repository's data folder, or panics with the path tried (tests:
/// missing reference data must fail, never skip).
pub fn read_data(rel: &str) -> String {
    let path = data_path(rel);
    std::fs::read_to_string(&path).unwrap_or_else(|e| {
        panic!(
            "reference data missing: {}: {e} (the repository's python/dyncomp/data folder \
             holds every data file; see its registry.toml)",
            path.display()
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn data_dir_holds_the_registry() {
        let reg = data_path("registry.toml");
        println!("data registry = {}", reg.display());
        assert!(
            reg.is_file(),
            "registry.toml not found at {}",
            reg.display()
        );
    }
}
