#!/usr/bin/env bash
# The project's one test command: Rust unit tests of the physics crates, then the Python suite
# (which checks the engine against pyerfa, jplephem, mpmath, analytic solutions and JEOD's rows).
# Reference data is read from ../shared (or $DYNCOMP_SHARED); missing data fails, it never skips.
set -euo pipefail
cd "$(dirname "$0")/.."
export DYNCOMP_SHARED="${DYNCOMP_SHARED:-$(cd .. && pwd)/shared}"
export DYNCOMP_DATA="${DYNCOMP_DATA:-$DYNCOMP_SHARED/data/gravity}"

echo "== cargo test (physics crates)"
cargo test --workspace --exclude dyncomp_py --release -- --nocapture 2>&1 | tee /dev/stderr | \
  grep -E "^test result:" | awk '{p+=$4; f+=$6} END {print "cargo: " p " passed, " f " failed"}'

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
