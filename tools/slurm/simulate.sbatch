#!/usr/bin/env bash
#SBATCH --job-name=myofem-simulate
#SBATCH --ntasks=1
# Farm step 1 of 3 (submitted by submit_clip.sh): simulates the scene once and
# writes the trajectory cache every render task reads.
#   sbatch simulate.sbatch MYOFEM SCENE CACHE
# myofem writes the cache whole or not at all, so a failed simulation leaves
# none behind and the dependent jobs are cancelled (afterok).
set -euo pipefail
(($# == 3)) || { echo "usage: sbatch simulate.sbatch MYOFEM SCENE CACHE" >&2; exit 2; }
myofem=$1 scene=$2 cache=$3

echo "myofem-farm: simulate $scene on $(hostname) (job ${SLURM_JOB_ID:-none})"
exec "$myofem" simulate "$scene" --cache "$cache" --stats
