#!/usr/bin/env bash
# Runs every test (cargo test: unit tests, and integration tests on lavapipe with validation on),
# then prints one closing line with the totals over all test binaries.
set -uo pipefail
cd "$(dirname "$0")/.."
log=$(mktemp)
cargo test "$@" 2>&1 | tee "$log"
status=${PIPESTATUS[0]}
totals=$(awk '/^test result:/ {
    for (i = 1; i <= NF; i++) {
        if ($(i + 1) ~ /^passed/) p += $i
        if ($(i + 1) ~ /^failed/) f += $i
    }
} END { printf "%d passed, %d failed", p, f }' "$log")
rm -f "$log"
echo
echo "tests: $totals"
exit "$status"
