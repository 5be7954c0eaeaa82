//! Test helper shared by the DE405 integration tests: where the `de405` package's data is.

use std::path::PathBuf;
use std::process::Command;

/// The DE405 data folder: `$DYNCOMP_DE405_DIR`, else the installed `de405` Python package's
/// folder; panics with what to do when neither exists (missing data fails, never skips).
pub fn de405_dir() -> PathBuf {
    if let Ok(d) = std::env::var("DYNCOMP_DE405_DIR") {
        return PathBuf::from(d);
    }
    for py in ["python3", "python"] {
        if let Ok(out) = Command::new(py)
            .args([
                "-c",
                "import de405,os;print(os.path.dirname(de405.__file__))",
            ])
            .output()
        {
            if out.status.success() {
                let s = String::from_utf8_lossy(&out.stdout).trim().to_string();
                if !s.is_empty() {
                    return PathBuf::from(s);
                }
            }
        }
    }
    panic!(
        "DE405 data not found: set DYNCOMP_DE405_DIR to the `de405` package folder or install \
         the `de405` Python package (pip install de405)"
    );
}
