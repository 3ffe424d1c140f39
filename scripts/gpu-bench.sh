#!/usr/bin/env bash
# The exact searches' benchmark on a machine with a GPU and neither a toolchain nor a package
# registry (docs/techniques.md, "On a GPU"):
#   scripts/gpu-bench.sh pack [FILE]        here: the built binary (stripped) and the maps the run
#                                           reads, into FILE (default target/gpu-bench.tar.gz; it
#                                           must stay under 64 MiB)
#   scripts/gpu-bench.sh run [DIR] [ARG...] there, in the unpacked folder: lists the Vulkan devices,
#                                           picks the first discrete GPU, runs the benchmark on it
#                                           and writes its tables and report into DIR (default
#                                           gpu-bench-results); ARGs go to `tmtechs bench`
#                                           (e.g. --quick). GPU_BENCH_ANY_DEVICE=1 takes the
#                                           device tmtechs prefers where there is no discrete GPU.
#   scripts/gpu-bench.sh publish DIR        here: copies a run's report into docs/results/gpu.md
#                                           and its charts into docs/results/gpu/
# The benchmark: the five sets (four generated, ground054) at 0-85 degrees, normal mapping, POM
# 8-32, relief, maxmip, packed-maxmip and cone, each timed with and without the maps' reads
# (--without-maps); publish adds the exact searches' table (scripts/exact_table.py).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
command=${1:-}
[ $# -gt 0 ] && shift
sets=bricks,spikes,terraces,noise,scenes/ground054.xml
techniques=normal,pom,relief,maxmip,packed-maxmip,cone
limit=$((64 * 1024 * 1024))

case $command in
    pack)
        cd "$here/.."
        file=${1:-target/gpu-bench.tar.gz}
        cargo build --quiet --bin tmtechs
        stage=target/gpu-bench
        rm -rf "$stage"
        mkdir -p "$stage/scripts" "$stage/scenes" "$stage/assets"
        strip -o "$stage/tmtechs" target/debug/tmtechs
        cp scripts/gpu-bench.sh "$stage/scripts/"
        cp scenes/ground054.xml "$stage/scenes/"
        cp -r assets/ambientcg-ground054 "$stage/assets/"
        git rev-parse HEAD > "$stage/COMMIT" 2>/dev/null || echo unknown > "$stage/COMMIT"
        tar -czf "$file" -C "$stage" .
        size=$(stat -c %s "$file")
        if [ "$size" -ge "$limit" ]; then
            echo "gpu-bench: $file is $size bytes, over 64 MiB" >&2
            exit 1
        fi
        echo "gpu-bench: wrote $file ($((size / 1024 / 1024)) MiB); on the GPU machine:"
        echo "  mkdir gpu-bench && tar -xzf $(basename "$file") -C gpu-bench && cd gpu-bench && scripts/gpu-bench.sh run"
        ;;
    run)
        cd "$here/.."
        out=${1:-gpu-bench-results}
        [ $# -gt 0 ] && shift
        mkdir -p "$out"
        cp COMMIT "$out/COMMIT" 2>/dev/null || true
        ./tmtechs devices | tee "$out/devices.txt"
        gpu=$(grep -m 1 '\[discrete GPU\]' "$out/devices.txt" | sed 's/  \[.*//' || true)
        device=()
        if [ -n "$gpu" ]; then
            device=(--device "$gpu")
        elif [ "${GPU_BENCH_ANY_DEVICE:-0}" != 1 ]; then
            echo "gpu-bench: no discrete GPU among the devices above (GPU_BENCH_ANY_DEVICE=1 takes another)" >&2
            exit 1
        fi
        echo "gpu-bench: on ${gpu:-the device tmtechs prefers}, commit $(cat COMMIT 2>/dev/null || echo unknown)"
        ./tmtechs "${device[@]}" bench --textures "$sets" --techniques "$techniques" \
            --without-maps --out "$out" "$@"
        echo "gpu-bench: wrote $out (report.md, results.json, results.csv, charts; each set's report.html in $out/SET/)"
        ;;
    publish)
        cd "$here/.."
        from=${1:?usage: scripts/gpu-bench.sh publish DIR}
        mkdir -p docs/results/gpu
        cp "$from/error_vs_time.png" "$from/error_vs_samples.png" docs/results/gpu/
        {
            echo "<!-- Written by scripts/gpu-bench.sh publish; do not edit. -->"
            echo "Commit of the packed binary: \`$(cat "$from/COMMIT" 2>/dev/null || echo unknown)\`;"
            echo "devices: $(tr '\n' ';' < "$from/devices.txt")"
            echo
            echo "## The exact searches beside POM 8-32, by scripts/exact_table.py"
            echo
            python3 scripts/exact_table.py "$from"
            echo
            sed -e '/^## Pictures/,$d' -e 's#](error_vs_#](gpu/error_vs_#g' "$from/report.md"
        } > docs/results/gpu.md
        echo "gpu-bench: wrote docs/results/gpu.md"
        ;;
    *)
        sed -n '2,17p' "$0" >&2
        exit 2
        ;;
esac
