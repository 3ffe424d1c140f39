#!/usr/bin/env bash
# Writes the measurement tables of docs/results/ from the commands that measure them. Each file
# starts with a line naming the command, the commit, the device, the driver and the day.
#   bench      tmtechs bench: the built-in benchmark scene, every technique at five views
#   sets       the five texture sets (four generated, ground054) at five views
#   exact      the exact searches (maxmip, packed-maxmip) beside POM 8-32 and relief on the five
#              sets at five views, timed with and without the maps' reads (scripts/exact_table.py)
#   stability  tmtechs stability: every extreme case with its verdict
#   tuner      auto against the cheapest fixed configuration, six sets, budgets 0.5, 0.1, 0.02,
#              at views outside the tuning grid
#   compression  what block compression adds: six sets drawn as they are and BC-compressed
#              (`SET:bc`) at five views, and Sponza's memory, load time and per-material FLIP
#   shimmer    every technique along the three built-in camera paths, and POM and steep parallax
#              at 8 layers along each with the options that change what a moving camera sees
#              (mip-aware sampling, a distance fade, texel-sized layers, FXAA, self-shadows, layer jitter)
#   ranking    two default runs of tmtechs bench back to back, and two with --keep-renderers, each
#              pair's order of the rows per view compared (scripts/compare_runs.py); and two
#              tunings of the bricks, their choices per band compared (scripts/compare_tunings.py)
# Usage: scripts/results.sh [NAME...]   (default: all eight; `make results`)
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --quiet --bin tmtechs
bin=target/debug/tmtechs
names=("$@")
# The tuner's sets (four generated, two real) and its held-out views (none within a degree of the
# tuning's nine, 0 to 85 degrees).
TUNER_SETS=bricks,spikes,terraces,noise,scenes/ground054.xml,scenes/bricks102.xml
TUNER_ANGLES=5,16,26,37,48,58,69,80
[ ${#names[@]} -gt 0 ] || names=(bench sets exact stability tuner compression shimmer ranking)
# The shimmer table's options, each a name and its --set assignments (none: as they are).
SHIMMER_OPTIONS=("as-is:" "mip_lod:material.mip_lod=true"
    "fade:material.fade_start=1.5 material.fade_end=2.5" "layer_texels:material.layer_texels=2 material.min_layers=4 material.max_layers=64"
    "fxaa:settings.fxaa=true" "self_shadow:material.self_shadow=true"
    "layer_jitter:material.layer_jitter=true")
# The compression table's sets, each as it is and block-compressed.
COMPRESSION_SETS=$(for s in bricks spikes terraces noise scenes/ground054.xml scenes/bricks102.xml; do
    printf '%s,%s:bc,' "$s" "$s"; done)
COMPRESSION_SETS=${COMPRESSION_SETS%,}

# The report without its per-row pictures, its charts copied beside it.
publish_bench() {
    local name=$1 out=$2
    mkdir -p "docs/results/$name"
    cp "$out/error_vs_time.png" "$out/error_vs_samples.png" "docs/results/$name/"
    {
        echo "<!-- Written by scripts/results.sh $name; do not edit. -->"
        sed -e '/^## Pictures/,$d' -e "s#](error_vs_#]($name/error_vs_#g" "$out/report.md"
    } > "docs/results/$name.md"
}

for name in "${names[@]}"; do
    out=target/results/$name
    rm -rf "$out"
    case $name in
        bench)
            "$bin" bench --out "$out"
            publish_bench bench "$out" ;;
        sets)
            "$bin" bench --textures bricks,spikes,terraces,noise,scenes/ground054.xml \
                --techniques normal,parallax,steep-parallax,relief,pom,maxmip,cone,reference \
                --size 160x120 --frames 10 --warmup 3 --out "$out"
            publish_bench sets "$out" ;;
        exact)
            args=(--textures bricks,spikes,terraces,noise,scenes/ground054.xml
                --techniques normal,pom,relief,maxmip,packed-maxmip --without-maps
                --size 160x120 --frames 10 --warmup 3)
            "$bin" bench "${args[@]}" --out "$out" >/dev/null
            {
                echo "<!-- Written by scripts/results.sh exact; do not edit. -->"
                echo "# The exact searches beside POM 8-32"
                echo
                echo "\`$(git rev-parse --short HEAD)\`, $(date -u +%F), $("$bin" devices | head -n 1)."
                echo "\`tmtechs bench ${args[*]}\`, the table by \`scripts/exact_table.py\`:"
                echo
                python3 scripts/exact_table.py "$out"
            } > docs/results/exact.md ;;
        stability)
            "$bin" stability --validate --out "$out" || true
            {
                echo "<!-- Written by scripts/results.sh stability; do not edit. -->"
                sed -e 's/ !\[\]([^)]*)//g' "$out/stability.md"
            } > docs/results/stability.md ;;
        tuner)
            {
                echo "<!-- Written by scripts/results.sh tuner; do not edit. -->"
                echo "# auto against one configuration"
                echo
                echo "\`$(git rev-parse --short HEAD)\`, $(date -u +%F); per budget:"
                echo "\`tmtechs bench --textures $TUNER_SETS --techniques auto --set material.error_budget=B --angles $TUNER_ANGLES --size 160x120 --frames 10 --warmup 3\`"
                for budget in 0.5 0.1 0.02; do
                    "$bin" bench --textures "$TUNER_SETS" --techniques auto \
                        --set "material.error_budget=$budget" --angles "$TUNER_ANGLES" \
                        --size 160x120 --frames 10 --warmup 3 --out "$out/$budget" >/dev/null
                    echo
                    echo "device: $(python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); print(d["device"] + ", " + d["driver"])' "$out/$budget/results.json")"
                    for set in "$out/$budget"/*/tuned.md; do
                        echo
                        echo "### budget $budget, $(basename "$(dirname "$set")")"
                        tail -n +4 "$set"
                    done
                done
            } > docs/results/tuner.md ;;
        compression)
            "$bin" bench --textures "$COMPRESSION_SETS" \
                --techniques parallax,steep-parallax,relief,pom,maxmip,cone \
                --size 160x120 --frames 10 --warmup 3 --max-seconds 20 --out "$out/sets"
            sponza=scenes/sponza.xml
            "$bin" compress --scene "$sponza" > "$out/compress.txt"
            for c in none bc; do
                "$bin" scene-info "$sponza" --set "material.texture_compression=$c" > "$out/info-$c.txt"
            done
            "$bin" bench --scene "$sponza" --set material.texture_compression=bc --techniques pom \
                --quick --out "$out/sponza"
            {
                echo "<!-- Written by scripts/results.sh compression; do not edit. -->"
                echo "# What block compression adds"
                echo
                echo "## Sponza"
                echo
                echo "\`$(git rev-parse --short HEAD)\`, $(date -u +%F), $("$bin" devices | head -n 1)."
                echo "\`tmtechs compress --scene $sponza\` (its last line; the cache was cold or warm as it found it):"
                echo
                echo "    $(tail -n 2 "$out/compress.txt" | head -n 1)"
                echo
                echo "\`tmtechs scene-info $sponza --set material.texture_compression=none\` and \`=bc\` (the cache warm):"
                echo
                for c in none bc; do
                    echo "- $c: $(grep -E '^GPU memory' "$out/info-$c.txt"); $(grep -E '^load time' "$out/info-$c.txt")"
                done
                echo
                echo "Per material, FLIP against the same technique and view drawn uncompressed:"
                echo "\`tmtechs bench --scene $sponza --set material.texture_compression=bc --techniques pom --quick\`"
                echo
                sed -n '/^## Block compression/,/^## Pictures/p' "$out/sponza/report.md" | sed -e '1,3d' -e '/^## Pictures/d'
                echo
                echo "## Six sets, as they are and block-compressed"
                echo
                sed -e '1,2d' -e '/^!\[/d' -e '/^| technique | textures | view | error against/,/^$/d' \
                    -e '/^## Pictures/,$d' "$out/sets/report.md"
            } > docs/results/compression.md ;;
        shimmer)
            for path in orbit strafe dolly; do
                "$bin" bench --path "$path" --size 160x120 --out "$out/$path" >/dev/null
            done
            for path in orbit strafe dolly; do
                for option in "${SHIMMER_OPTIONS[@]}"; do
                    sets=(--set material.max_layers=8 --set material.min_layers=8)
                    for a in ${option#*:}; do sets+=(--set "$a"); done
                    "$bin" bench --quick --techniques pom,steep-parallax "${sets[@]}" --path "$path" \
                        --size 160x120 --out "$out/options/$path-${option%%:*}" >/dev/null
                done
            done
            mkdir -p docs/results/shimmer
            for path in orbit strafe dolly; do
                cp "$out/$path/shimmer_vs_time.png" "docs/results/shimmer/$path.png"
            done
            # report.html's shimmer section as Chromium shows it (skipped without a browser).
            shot=""
            if scripts/report-screenshot.sh "$out/orbit/report.html" shimmer \
                docs/results/shimmer/report.png; then
                shot="![report.html's shimmer section, orbit path, in headless Chromium](shimmer/report.png)"
            fi
            {
                echo "<!-- Written by scripts/results.sh shimmer; do not edit. -->"
                echo "# Shimmer along the camera paths"
                echo
                echo "\`$(git rev-parse --short HEAD)\`, $(date -u +%F), $("$bin" devices | head -n 1)."
                [ -z "$shot" ] || { echo; echo "$shot"; }
                for path in orbit strafe dolly; do
                    echo
                    echo "## $path: \`tmtechs bench --path $path --size 160x120\`"
                    sed -n '/^## Shimmer/,/^## /p' "$out/$path/report.md" | sed -e '1,2d' -e '/^## /d' \
                        -e "s#](shimmer_vs_time.png)#](shimmer/$path.png)#"
                done
                echo
                echo "## Options along each path"
                echo
                echo "\`tmtechs bench --quick --techniques pom,steep-parallax --set material.max_layers=8 --set material.min_layers=8 --path orbit --size 160x120\`, and the same along strafe and dolly, each with the assignments of one option as more \`--set\`s after the layer counts:"
                echo
                for option in "${SHIMMER_OPTIONS[@]}"; do
                    sets=${option#*:}
                    echo "- ${option%%:*}: ${sets:-none}"
                done
                echo
                python3 scripts/shimmer_options.py "$out/options" "${SHIMMER_OPTIONS[@]%%:*}"
            } > docs/results/shimmer.md ;;
        ranking)
            for renderers in fresh keep; do
                flag=()
                [ "$renderers" = fresh ] || flag=(--keep-renderers)
                for run in first second; do
                    "$bin" bench "${flag[@]}" --out "$out/$renderers-$run" >/dev/null
                done
            done
            for run in first second; do
                "$bin" --tuning "$out/tuning-$run.json" tune --textures bricks --again >/dev/null
            done
            {
                echo "<!-- Written by scripts/results.sh ranking; do not edit. -->"
                echo "# Two default runs back to back"
                echo
                echo "\`$(git rev-parse --short HEAD)\`, $(date -u +%F), $("$bin" devices | head -n 1). Each pair is two runs, one right after the other, compared by \`scripts/compare_runs.py FIRST SECOND\`."
                echo
                echo "## \`tmtechs bench\`: a renderer per round"
                echo
                python3 scripts/compare_runs.py "$out/fresh-first" "$out/fresh-second"
                echo
                echo "## \`tmtechs bench --keep-renderers\`: one renderer per setting"
                echo
                python3 scripts/compare_runs.py "$out/keep-first" "$out/keep-second"
                echo
                echo "## \`tmtechs tune --textures bricks --again\`, twice"
                echo
                python3 scripts/compare_tunings.py "$out/tuning-first.json" "$out/tuning-second.json" 0.1
            } > docs/results/ranking.md ;;
        *)
            echo "results: unknown table \`$name\` (bench, sets, stability, tuner, compression, shimmer, ranking)" >&2
            exit 1 ;;
    esac
    echo "results: wrote docs/results/$name.md"
done
