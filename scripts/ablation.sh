#!/usr/bin/env bash
# The paper's ablation ladder on navmini (results/ablation.md): every rung of
# model/configs/ablation/ trained the same way (a shorter schedule than the shipped model), then
# GRPO-fine-tuned, then run on navmini closed-loop non-reactive. Resumable: a rung whose result
# exists is skipped, and each step resumes from its own checkpoint.
#   scripts/ablation.sh DATA OUT [RUNG ...]
# DATA: a `wrft collect` dataset of navtrain (pdm-closed); OUT: where checkpoints and runs go.
# One torch thread per process (run it beside other work on a 2-core machine); override with
# THREADS, STEPS (2000), RFT_ITERATIONS (5); SEED (0) seeds the imitation run (initialisation and
# batch order), and a rung trained with SEED=N is named RUNG_seedN. WEIGHT_PATH=W trains every
# rung with `weight_path: W` added to its config (written to OUT/configs/; the paper's 1 if unset).
set -euo pipefail
DATA=${1:?usage: scripts/ablation.sh DATA OUT [RUNG ...]}
OUT=${2:?usage: scripts/ablation.sh DATA OUT [RUNG ...]}
shift 2
RUNGS=("$@")
[ ${#RUNGS[@]} -eq 0 ] && RUNGS=(full no_target no_path no_refinement no_geometry no_world_model)
WRFT=${WRFT:-$(dirname "$0")/../build/wrft}
THREADS=${THREADS:-1}
STEPS=${STEPS:-2000}
RFT_ITERATIONS=${RFT_ITERATIONS:-5}
SEED=${SEED:-0}
WEIGHT_PATH=${WEIGHT_PATH:-}
CONFIGS=$(dirname "$0")/../model/configs/ablation
mkdir -p "$OUT"
export WRFT_TORCH_THREADS=$THREADS

if [ ! -f "$OUT/geo.pt" ]; then
  "$WRFT" train-geometry --data "$DATA" --out "$OUT/geo.pt" --steps 1000 --batch 32 --threads "$THREADS"
fi
for config in "${RUNGS[@]}"; do
  rung=$config
  [ "$SEED" != 0 ] && rung=${config}_seed$SEED
  [ -f "$OUT/$rung-navmini/summary.json" ] && continue
  config_file=$CONFIGS/$config.yaml
  if [ -n "$WEIGHT_PATH" ]; then
    mkdir -p "$OUT/configs"
    config_file=$OUT/configs/$config.yaml
    { cat "$CONFIGS/$config.yaml"; echo "weight_path: $WEIGHT_PATH"; } > "$config_file"
  fi
  geometry=(--geometry "$OUT/geo.pt")
  [ "$config" = no_geometry ] && geometry=()
  resume=()
  [ -f "$OUT/$rung.ckpt" ] && resume=(--resume)
  "$WRFT" train --data "$DATA" --config "$config_file" "${geometry[@]}" --out "$OUT/$rung.ckpt" \
    --steps "$STEPS" --batch 16 --lr 1e-3 --warmup 200 --threads "$THREADS" --checkpoint-every 500 \
    --seed "$SEED" \
    "${resume[@]}"
  resume=()
  [ -f "$OUT/${rung}_rft.ckpt" ] && resume=(--resume)
  "$WRFT" rft --init "$OUT/$rung.ckpt" --suite navtrain --out "$OUT/${rung}_rft.ckpt" \
    --iterations "$RFT_ITERATIONS" --states 32 --lr 1e-5 --threads "$THREADS" "${resume[@]}"
  "$WRFT" run --suite navmini --policy "worldrft:$OUT/${rung}_rft.ckpt" --jobs 1 --allow-failures \
    --resume --out "$OUT/$rung-navmini"
done
