#!/usr/bin/env bash
# Trains K seeds of one `wrft rft` recipe, runs each on a validation suite and keeps the best by
# its PDMS (`wrft average --best`; model/weights/README.md, stage I: a GRPO run's result depends on
# its seed as much as on its settings, and the seed chosen on navval repeats its gain on navtest).
# Resumable: each seed's rft and validation run resume where they stopped.
#   scripts/rft-select.sh OUT K [--best N] -- RFT_FLAGS...
# RFT_FLAGS: `wrft rft` flags without --out, --seed or --resume (e.g. --init CKPT --suite navtrain
# ...). Writes OUT/seed<S>.ckpt and OUT/seed<S>-val/ for S = 0..K-1, then OUT/best.ckpt (the mean
# of the N best, N = 1 by default) and OUT/best.average.json (the ranking).
# Environment: SUITE (scenarios/suites/navval.yaml), JOBS (2: validation run workers), WRFT.
set -euo pipefail
usage="usage: scripts/rft-select.sh OUT K [--best N] -- RFT_FLAGS..."
OUT=${1:?$usage}
K=${2:?$usage}
shift 2
BEST=1
if [ "${1:-}" = --best ]; then
  BEST=${2:?$usage}
  shift 2
fi
[ "${1:-}" = -- ] || { echo "$usage" >&2; exit 2; }
shift
for flag in "$@"; do
  case $flag in
    --out|--seed|--resume) echo "scripts/rft-select.sh: $flag is set per seed; leave it out" >&2; exit 2 ;;
  esac
done
[[ $K =~ ^[1-9][0-9]*$ ]] || { echo "scripts/rft-select.sh: K must be a positive integer, not '$K'" >&2; exit 2; }
WRFT=${WRFT:-$(dirname "$0")/../build/wrft}
SUITE=${SUITE:-$(dirname "$0")/../scenarios/suites/navval.yaml}
JOBS=${JOBS:-2}
mkdir -p "$OUT"
checkpoints=()
runs=()
for ((seed = 0; seed < K; ++seed)); do
  ckpt=$OUT/seed$seed.ckpt
  resume=()
  [ -f "$ckpt" ] && resume=(--resume)
  "$WRFT" rft "$@" --out "$ckpt" --seed "$seed" "${resume[@]}"
  "$WRFT" run --suite "$SUITE" --policy "worldrft:$ckpt" --jobs "$JOBS" --allow-failures --resume \
    --out "$OUT/seed$seed-val"
  checkpoints+=("$ckpt")
  runs+=("$OUT/seed$seed-val")
done
if [ "$K" -eq 1 ]; then
  cp "$OUT/seed0.ckpt" "$OUT/best.ckpt"
  echo "one seed: $OUT/best.ckpt is seed 0"
else
  "$WRFT" average "${checkpoints[@]}" --best "$BEST" --validation "${runs[@]}" --out "$OUT/best.ckpt"
fi
