#!/usr/bin/env bash
#SBATCH --job-name=myofem-render
#SBATCH --ntasks=1
# Farm step 2 of 3 (submitted by submit_clip.sh as a job array): array task k
# renders frames [k*CHUNK, min((k+1)*CHUNK, FRAMES)) from the trajectory
# cache, without simulating.
#   sbatch --array=0-K render_frames.sbatch MYOFEM SCENE CACHE OUTDIR CHUNK FRAMES [WxH]
# Frames are written atomically as OUTDIR/frame_NNNN.png, so a task that is
# killed and requeued leaves no half-written frame.
set -euo pipefail
(($# == 6 || $# == 7)) || {
  echo "usage: sbatch --array=0-K render_frames.sbatch MYOFEM SCENE CACHE OUTDIR CHUNK FRAMES [WxH]" >&2
  exit 2
}
myofem=$1 scene=$2 cache=$3 outdir=$4 chunk=$5 frames=$6 size=${7:-}
if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "error: render_frames.sbatch runs as a task of a Slurm job array (sbatch --array)" >&2
  exit 2
fi

first=$((SLURM_ARRAY_TASK_ID * chunk))
end=$((first + chunk))
if ((end > frames)); then end=$frames; fi
if ((first >= end)); then
  echo "error: array task $SLURM_ARRAY_TASK_ID starts at frame $first, but the clip has $frames frames" >&2
  exit 2
fi

args=(render "$scene" --from-cache "$cache" --frames "$first:$end" -o "$outdir")
if [ -n "$size" ]; then args+=(--size "$size"); fi
echo "myofem-farm: frames $first:$end on $(hostname) (job ${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID})"
exec "$myofem" "${args[@]}"
