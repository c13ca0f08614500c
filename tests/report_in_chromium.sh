#!/usr/bin/env bash
# Renders a smoke run's report.html in headless Chromium and checks the page's own image check.
set -u
wrft=$1
out=$2
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "SKIPPED: chromium is not installed (scripts/install-deps.sh installs it)"
  exit 77
fi
rm -rf "$out"
"$wrft" run --suite smoke --policy pdm-closed --limit 2 --out "$out" > /dev/null || exit 1
profile=$(mktemp -d)
dom=$("$browser" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --user-data-dir="$profile" --virtual-time-budget=5000 --dump-dom "file://$out/report.html" 2>/dev/null)
rm -rf "$profile"
title=$(printf '%s' "$dom" | grep -o '<title>[^<]*</title>')
echo "$title"
case "$title" in
  *images-ok*) exit 0 ;;
  *) echo "report.html: pictures missing or the page did not load"; exit 1 ;;
esac
