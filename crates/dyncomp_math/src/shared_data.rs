//! Where the project's shared reference data lives, for tests and tools.
//!
//! `$DYNCOMP_SHARED` when set (README, scripts/test.sh), else `../shared` beside the
//! repository (this crate sits at `<repo>/crates/dyncomp_math`).

use std::path::PathBuf;

/// `rel` under the shared reference folder: `$DYNCOMP_SHARED/rel` if the variable is set,
/// else `<repo>/../shared/rel`. The path is not checked: readers report a missing file.
pub fn shared_path(rel: &str) -> PathBuf {
    let root = std::env::var_os("DYNCOMP_SHARED")
        .filter(|v| !v.is_empty())
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared")));
    root.join(rel)
}

/// Reads `rel` under the shared reference folder, or panics with the path tried and what
/// to do (tests: missing reference data must fail, never skip).
pub fn read_shared(rel: &str) -> String {
    let path = shared_path(rel);
    std::fs::read_to_string(&path).unwrap_or_else(|e| {
        panic!(
            "reference data missing: {}: {e} (set DYNCOMP_SHARED to the shared/ folder, or \
             place it beside the repository)",
            path.display()
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_root_is_beside_the_repository() {
        // Independent of the code's string: the folder holding this crate's workspace root.
        let repo = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
        let want = repo.join("../shared/spec");
        if std::env::var_os("DYNCOMP_SHARED").is_none() {
            let got = shared_path("spec");
            println!("shared_path(spec) = {}", got.display());
            assert_eq!(got.canonicalize().ok(), want.canonicalize().ok());
            assert!(got.is_dir(), "shared/spec not found at {}", got.display());
        }
    }
}
