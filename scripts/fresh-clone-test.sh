#!/usr/bin/env bash
# Runs README's test command in a fresh clone of this repository's committed HEAD, in an empty
# folder with no `shared/` beside it and TMTECHS_SHARED_DIR unset: what a new user gets (the tests
# that need Sponza or the glTF samples are reported as skipped; CI=true would make the Sponza ones
# fail). It times the build of every test target (`cargo test --no-run`, from an empty target
# folder) and the tests apart, and prints both.
# Usage: scripts/fresh-clone-test.sh [--record] [WORKDIR]   (default: a new temporary folder,
# removed after). --record writes the times to docs/results/build.md, stamped with the commit,
# the machine, the day and the command.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
record=false
if [ "${1:-}" = "--record" ]; then
    record=true
    shift
fi
work=${1:-$(mktemp -d /tmp/tmtechs-fresh.XXXXXX)}
mkdir -p "$work"
if [ -e "$work/tmtechs" ] || [ -e "$work/shared" ]; then
    echo "fresh-clone-test: $work must be empty of tmtechs/ and shared/" >&2
    exit 1
fi
git clone --quiet "$repo" "$work/tmtechs"
cd "$work/tmtechs"
unset TMTECHS_SHARED_DIR CARGO_TARGET_DIR
# As .ci/run builds.
export CARGO_INCREMENTAL=0
make setup
start=$(date +%s)
env -u CI cargo test --no-run
built=$(date +%s)
status=0
env -u CI make test || status=$?
done_at=$(date +%s)
build_s=$((built - start))
test_s=$((done_at - built))
commit=$(git rev-parse HEAD)
# The disk the build takes (CI's machine must have it free).
target_mib=$(du -sm target | cut -f1)
summary="build ${build_s} s, tests ${test_s} s, whole run $((done_at - start)) s, target folder ${target_mib} MiB; make test exited $status"
echo "fresh-clone-test: $summary in $work/tmtechs"
if $record; then
    cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')
    memory=$(awk '/MemTotal/ {printf "%.0f GiB", $2 / 1048576}' /proc/meminfo)
    cat > "$repo/docs/results/build.md" <<RESULT
<!-- Written by scripts/fresh-clone-test.sh --record; do not edit. -->
# A fresh clone's build and tests

Made by \`scripts/fresh-clone-test.sh --record\` at commit $commit on $(nproc) cores of $cpu,
$memory of memory, $(date -u +%F) (UTC); rustc $(rustc --version | cut -d' ' -f2), $(glslc --version | head -1).

| step | command | seconds |
|---|---|---|
| build from an empty target folder | \`cargo test --no-run\` | $build_s |
| every test | \`make test\` | $test_s |
| both | | $((done_at - start)) |

The target folder holds ${target_mib} MiB after both. \`make test\` exited $status.
RESULT
    echo "fresh-clone-test: wrote $repo/docs/results/build.md"
fi
if [ -z "${1:-}" ]; then
    cd /
    rm -rf "$work"
fi
exit "$status"
