#!/usr/bin/env bash
# Renders a cross-checker report in headless Chromium and saves a PNG (checks that the page and its
# inline SVG plots render). usage: compare/screenshot.sh DIR/report.html [OUT.png]
# Needs Debian's chromium (apt-get install -y chromium).
set -euo pipefail
report=$(realpath "$1")
out=${2:-"${report%.html}.png"}
command -v chromium > /dev/null || { echo "screenshot.sh: chromium is not installed; apt-get install -y chromium" >&2; exit 2; }
chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1400,2600 \
    --screenshot="$out" "file://$report" 2> /dev/null
echo "$out"
