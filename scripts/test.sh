#!/usr/bin/env bash
# Runs every test (cargo test: unit tests, and integration tests on lavapipe with validation on),
# then prints the tests that skipped (those that need Sponza where it is absent; under CI=true they
# fail instead) and one closing line with the totals over all test binaries. A skipped test passes
# as far as cargo knows; here it counts as skipped, not passed.
set -uo pipefail
cd "$(dirname "$0")/.."
log=$(mktemp)
export TMTECHS_SKIP_LOG
TMTECHS_SKIP_LOG=$(mktemp)
cargo test --no-fail-fast "$@" 2>&1 | tee "$log"
status=${PIPESTATUS[0]}
skipped=$(sort -u "$TMTECHS_SKIP_LOG" | grep -c . || true)
totals=$(awk -v skipped="$skipped" '/^test result:/ {
    for (i = 1; i <= NF; i++) {
        if ($(i + 1) ~ /^passed/) p += $i
        if ($(i + 1) ~ /^failed/) f += $i
    }
} END { printf "%d passed, %d failed, %d skipped", p - skipped, f, skipped }' "$log")
echo
if [ "$skipped" -gt 0 ]; then
    echo "skipped (Sponza or a glTF sample not found; see assets/README.md): $(sort -u "$TMTECHS_SKIP_LOG" | paste -sd ' ')"
fi
rm -f "$log" "$TMTECHS_SKIP_LOG"
echo "tests: $totals"
exit "$status"
