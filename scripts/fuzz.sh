#!/usr/bin/env bash
# Runs the loaders' fuzz targets (fuzz/, cargo fuzz with libFuzzer on the nightly toolchain):
#   scripts/fuzz.sh [TARGET|all] [SECONDS]      (default: all, 600 seconds each)
# Targets: scene_xml obj texture block_texture set_assignment gltf tuning. Corpora start from the repository's own
# files (tests/scenes, assets, the kept regression inputs in tests/fuzz/TARGET); a crash, a hang
# (over 1 s per input) or an out-of-memory (over 2 GB) stops the target and leaves its input in
# fuzz/artifacts/TARGET/. Fix it, then copy the input into tests/fuzz/TARGET/, which
# `cargo test --test integration fuzz_regressions` replays on stable in CI.
# Needs: rustup toolchain nightly, and `cargo install cargo-fuzz`.
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:-all}
seconds=${2:-600}
targets=(scene_xml obj texture block_texture set_assignment gltf tuning)
if [ "$target" != all ]; then
    targets=("$target")
fi

seed() {
    local name=$1 dir=fuzz/corpus/$1
    mkdir -p "$dir"
    case $name in
        # Not the scenes that draw Sponza: loading 92 MB of real data is work, not a hang, and
        # takes longer than the 1 s an input may.
        scene_xml) for f in tests/scenes/*/*.xml scenes/*.xml scenes/presets/*.xml; do
                       grep -q "assets/sponza/" "$f" || cp "$f" "$dir"/
                   done
                   rm -f "$dir"/sponza*.xml ;;
        obj) for f in tests/scenes/*/models/*.obj tests/scenes/good/*.obj; do
                 # The target's first byte splits OBJ from MTL: 255 = all OBJ.
                 { printf '\377'; cat "$f"; } > "$dir/$(basename "$f").seed"
             done ;;
        texture) i=0
             for f in tests/scenes/good/*.png tests/scenes/good/*.webp tests/scenes/bad-images/images/* assets/ogre-rockwall/*.tga; do
                 # The first byte picks the extension (0 png, 1 jpg, 2 tga, 3 bmp, 4 exr, 5 webp) and the map kind.
                 case $f in *.tga) p=2 ;; *.jpg) p=1 ;; *.webp) p=5 ;; *) p=0 ;; esac
                 { printf "\\$(printf '%03o' $(( p + 6 * (i % 6) )))"; cat "$f"; } > "$dir/seed$i"
                 i=$((i + 1))
             done ;;
        set_assignment) printf 'material.height_scale=0.08\ncamera.eye=0,1,2\n' > "$dir/seed0"
             printf 'material.technique=pom\nmaterial.max_layers=64\n' > "$dir/seed1" ;;
        # block_texture: its seeds are the KTX2 and DDS files kept in tests/fuzz/block_texture.
        gltf) cp tests/scenes/bad/models/*.gltf tests/scenes/bad/models/*.glb "$dir"/ ;;
    esac
    if [ -d "tests/fuzz/$name" ]; then cp tests/fuzz/"$name"/* "$dir"/ 2>/dev/null || true; fi
}

for t in "${targets[@]}"; do
    seed "$t"
    dict=()
    if [ -f "fuzz/dict/$t.dict" ]; then dict=(-dict="fuzz/dict/$t.dict"); fi
    echo "fuzz: $t for $seconds s"
    (cd fuzz && cargo +nightly fuzz run "$t" "corpus/$t" -- -max_total_time="$seconds" \
        -timeout=1 -rss_limit_mb=2048 -max_len=262144 "${dict[@]/#-dict=/-dict=../}" 2>&1) \
        | tee "fuzz/$t.log" | grep -E "^#[0-9]+.*(DONE|pulse)|ERROR|SUMMARY|Done" || true
    tail -n 3 "fuzz/$t.log"
done
