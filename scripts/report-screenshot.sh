#!/usr/bin/env bash
# A picture of a benchmark report as a browser shows it: report.html opened at ANCHOR (a section's
# id, e.g. `shimmer`) in headless Chromium (Debian: `apt-get install chromium`), WIDTHxHEIGHT pixels.
# Usage: scripts/report-screenshot.sh DIR/report.html ANCHOR OUT.png [WIDTHxHEIGHT]
set -euo pipefail
report=$(realpath "$1") anchor=$2 out=$3 size=${4:-1400x1500}
browser=$(command -v chromium || command -v chromium-browser || command -v google-chrome || true)
[ -n "$browser" ] || { echo "report-screenshot: no Chromium (apt-get install chromium)" >&2; exit 1; }
# A page holding the report in a frame scrolled to the section (a screenshot starts at the top).
frame=$(dirname "$report")/screenshot-frame.html
w=${size%x*} h=${size#*x}
cat > "$frame" <<HTML
<!DOCTYPE html><html><body style="margin:0"><iframe src="$(basename "$report")#$anchor"
 style="border:0;width:${w}px;height:${h}px"></iframe></body></html>
HTML
"$browser" --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size="$w,$h" \
    --screenshot="$(realpath -m "$out")" "file://$frame" 2>/dev/null
rm -f "$frame"
[ -s "$out" ] || { echo "report-screenshot: $browser wrote no $out" >&2; exit 1; }
echo "report-screenshot: wrote $out"
