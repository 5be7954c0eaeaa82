#!/usr/bin/env bash
# The project's one test command: Rust unit tests of the physics crates, then the Python suite
# (which checks the engine against pyerfa, jplephem, mpmath, analytic solutions and JEOD's rows).
# Reference data lives in the repository (python/dyncomp/data, tests/data/spec; see the data
# registry python/dyncomp/data/registry.toml); missing data fails, it never skips.
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== cargo test (physics crates)"
cargo_log=$(mktemp)
trap 'rm -f "$cargo_log"' EXIT
if ! cargo test --workspace --exclude dyncomp_py --release -- --nocapture >"$cargo_log" 2>&1; then
  cat "$cargo_log"
  echo "cargo test failed (output above)" >&2
  exit 1
fi
cat "$cargo_log"
awk '/^test result:/ {p += $4; f += $6} END {print "cargo: " p " passed, " f " failed"}' "$cargo_log"

echo "== pytest"
set +e
python -m pytest -q -rA "$@"
rc=$?
set -e
if [ "$rc" -eq 5 ]; then
  echo "pytest collected no tests: that is a failure here" >&2
  exit 1
fi
exit "$rc"
