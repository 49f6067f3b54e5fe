#!/usr/bin/env bash
# Screenshots of the committed reports in headless Chromium (the browser the browser test
# uses): the baseline report page and the tether-33m lateral root locus. Run from the
# repository root after `bash reports/regenerate.sh`:
#   bash reports/screenshots.sh
set -euo pipefail
cd "$(dirname "$0")/.."
browser="$(command -v chromium || command -v chromium-browser || command -v google-chrome)"
profile="$(mktemp -d)"
trap 'rm -rf "$profile"' EXIT
shoot() { # file, output png, window size
  "$browser" --headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking \
    --disable-component-update --disable-sync --hide-scrollbars --user-data-dir="$profile" \
    --window-size="$3" --screenshot="$2" "file://$PWD/$1" 2>/dev/null
}
mkdir -p reports/screenshots
shoot reports/baseline/index.html reports/screenshots/baseline-index.png 1280,7000
svg=reports/tether-33m/root-locus-lateral.svg
size="$(head -c 200 "$svg" | sed -n 's/^<svg width="\([0-9]*\)" height="\([0-9]*\)".*/\1,\2/p')"
shoot "$svg" reports/screenshots/tether-33m-root-locus-lateral.png "${size:-1912,730}"
echo "screenshots in reports/screenshots/"
