#!/usr/bin/env bash
# Runs `make test` in a fresh clone of this repository's committed HEAD, in an empty folder with no
# `shared/` beside it and TMTECHS_SHARED_DIR unset: what a new user gets. The tests that need Sponza
# are reported as skipped (unless CI=true, which makes them fail). Prints the wall time.
# Usage: scripts/fresh-clone-test.sh [WORKDIR]   (default: a new temporary folder, removed after)
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-$(mktemp -d /tmp/tmtechs-fresh.XXXXXX)}
mkdir -p "$work"
if [ -e "$work/tmtechs" ] || [ -e "$work/shared" ]; then
    echo "fresh-clone-test: $work must be empty of tmtechs/ and shared/" >&2
    exit 1
fi
git clone --quiet "$repo" "$work/tmtechs"
cd "$work/tmtechs"
unset TMTECHS_SHARED_DIR
start=$(date +%s)
status=0
env -u CI make test || status=$?
echo "fresh-clone-test: make test exited $status after $(( $(date +%s) - start )) s in $work/tmtechs"
if [ -z "${1:-}" ]; then
    rm -rf "$work"
fi
exit "$status"
