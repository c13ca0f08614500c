#!/usr/bin/env bash
# One wrft evaluation as a Slurm job array: every array task runs one shard of the suite, then
# `wrft merge` joins them (docs/scale-out.md). Submit from the repository root:
#   sbatch --array=0-7 --export=ALL,SUITE=navtest,POLICY=pdm-closed,OUT=results/navtest-pdm \
#          scripts/slurm/wrft-array.sbatch
#   wrft merge results/navtest-pdm/shard-* --out results/navtest-pdm/merged   # after all tasks
#SBATCH --job-name=wrft-eval
#SBATCH --cpus-per-task=1
#SBATCH --mem=4G
#SBATCH --time=02:00:00
set -euo pipefail
: "${SUITE:?set SUITE (a suite name or file)}"
: "${POLICY:?set POLICY}"
: "${OUT:?set OUT (the run folder; shards go to OUT/shard-<task>)}"
WRFT="${WRFT:-./build/wrft}"
MODE_ARGS=()
if [[ -n "${MODE:-}" ]]; then MODE_ARGS=(--mode "$MODE"); fi
# --shard auto reads SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_COUNT; the
# shard's own folder makes a requeued task resume where it stopped.
exec "$WRFT" run --suite "$SUITE" --policy "$POLICY" "${MODE_ARGS[@]}" --shard auto --resume \
  --allow-failures --out "$OUT/shard-${SLURM_ARRAY_TASK_ID}"
