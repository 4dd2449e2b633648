#!/bin/bash
# One shard of an aislebench batch per Slurm array task: task K of N runs `--shard K/N`.
# Submit through scripts/slurm/submit (which also queues the merge), or by hand:
#   sbatch --array=1-N scripts/slurm/array.sbatch OUTDIR [SCENARIO.yaml] [run options...]
# --resume makes a requeued or restarted task continue from its shard's journal.
#SBATCH --job-name=aislebench
#SBATCH --cpus-per-task=2
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
out_dir=$1
shift
tool=${AISLEBENCH:-aislebench}
# Array indices may start anywhere (--array=0-3 or 1-4): K counts from 1 within the array.
k=$((SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN + 1))
n=$SLURM_ARRAY_TASK_COUNT
mkdir -p "$out_dir"
status=0
"$tool" run "$@" -j "${SLURM_CPUS_PER_TASK:-1}" --shard "$k/$n" \
  -o "$out_dir/shard-$k-of-$n.csv" --resume || status=$?
# Exit 3 (some episodes ended with status=error) still wrote every row: the merge goes on.
if [ "$status" -eq 3 ]; then exit 0; fi
exit "$status"
