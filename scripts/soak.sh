#!/usr/bin/env bash
# The long soak of the viewer (issue: reliability): 3000 frames (or $1) under Xvfb with validation
# on: a sweep that fills the pipeline cache (judged from frame 1000), then a scripted random walk
# over every panel parameter; memory sampled every 100 frames and printed. Pass: no validation
# message, no panic, the pipeline cache within its bound, and neither resident memory (past its
# earlier peak) nor
# the GPU allocator's bytes grow by more than 5%. `make test` runs a 600-frame version over three techniques (judged after frame 300).
set -euo pipefail
cd "$(dirname "$0")/.."
TMTECHS_SOAK_FRAMES=${1:-3000} cargo test --test viewer viewer_soak_shows_no_memory_growth -- --nocapture
