#!/usr/bin/env bash
# `wrft run --sumo-gui` in a virtual X server: the run finishes, sumo-gui saved a view at every
# plan, and the scores are byte for byte those of the same run without the GUI (watching changes
# nothing). Usage: sumo_gui_run_in_xvfb.sh <wrft> <work dir>
set -euo pipefail
wrft=$1
work=$2
command -v xvfb-run >/dev/null || { echo "xvfb-run not found: scripts/install-deps.sh installs xvfb"; exit 1; }
rm -rf "$work"
mkdir -p "$work"
# Two smoke scenarios; reactive mode, so the episode forks while the GUI follows.
args=(run --suite smoke --limit 2 --policy pdm-closed --mode closed-loop-reactive)
"$wrft" "${args[@]}" --out "$work/headless" > "$work/headless.log" 2>&1
xvfb-run -a "$wrft" "${args[@]}" --out "$work/gui" --sumo-gui --sumo-gui-delay 0 \
  --sumo-gui-screenshots "$work/shots" > "$work/gui.log" 2>&1 || { cat "$work/gui.log"; exit 1; }
cat "$work/gui.log"
cmp "$work/headless/scores.csv" "$work/gui/scores.csv"
windows=$(($(wc -l < "$work/gui/scores.csv") - 1))
shots=$(find "$work/shots" -name '*.png' -size +2k | wc -l)
echo "windows scored: $windows, sumo-gui screenshots: $shots"
[ "$windows" -gt 0 ] && [ "$shots" -eq "$windows" ]
echo "sumo-gui run: same scores as headless"
