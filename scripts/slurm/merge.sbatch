#!/bin/bash
# The merge after an aislebench array job: joins OUTDIR/shard-*-of-N.csv into OUTDIR/all.csv,
# byte-identical to a single-machine run. `aislebench merge` refuses missing or foreign shards.
#   sbatch --dependency=afterany:ARRAY_JOB scripts/slurm/merge.sbatch OUTDIR N
#SBATCH --job-name=aislebench-merge
#SBATCH --output=slurm-%j-merge.out
set -euo pipefail
out_dir=$1
n=$2
tool=${AISLEBENCH:-aislebench}
shards=()
for k in $(seq 1 "$n"); do shards+=("$out_dir/shard-$k-of-$n.csv"); done
"$tool" merge "${shards[@]}" -o "$out_dir/all.csv"
echo "aislebench: merged $n shards into $out_dir/all.csv"
