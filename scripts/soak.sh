#!/usr/bin/env bash
# The long soak of the viewer: 3000 frames (or $1) under Xvfb with validation on. Up to
# frame 500 a sweep builds every pipeline the walk can ask for (filling the bounded pipeline cache)
# and visits every shape and window size; then a scripted random walk over every panel parameter.
# Memory is sampled every 100 frames and printed. Pass: no validation message, no panic, the
# pipeline cache within its bound, and neither resident memory nor the GPU allocator's bytes grow by
# more than 5% over their values at frame 500. `make test` runs a 600-frame version over three
# techniques (judged from frame 300, resident memory within 25%).
set -euo pipefail
cd "$(dirname "$0")/.."
TMTECHS_SOAK_FRAMES=${1:-3000} cargo test --test viewer viewer_soak_shows_no_memory_growth -- --nocapture
