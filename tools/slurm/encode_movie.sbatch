#!/usr/bin/env bash
#SBATCH --job-name=myofem-encode
#SBATCH --ntasks=1
# Farm step 3 of 3 (submitted by submit_clip.sh after the whole render array
# succeeded): checks that every frame is there, then, when a movie is asked
# for, encodes it with ffmpeg exactly as `myofem render --movie` does.
#   sbatch encode_movie.sbatch OUTDIR FRAMES FPS [MOVIE.mp4]
# Exit 1 when a frame is missing or ffmpeg fails. Without ffmpeg on the node
# it prints a warning line and succeeds: the frames are the result, the movie
# a convenience (the same as `myofem render --movie`).
set -euo pipefail
(($# == 3 || $# == 4)) || { echo "usage: sbatch encode_movie.sbatch OUTDIR FRAMES FPS [MOVIE.mp4]" >&2; exit 2; }
outdir=$1 frames=$2 fps=$3 movie=${4:-}

missing=0
for ((k = 0; k < frames; ++k)); do
  frame=$(printf '%s/frame_%04d.png' "$outdir" "$k")
  if [ ! -s "$frame" ]; then
    echo "error: $frame: missing" >&2
    missing=$((missing + 1))
  fi
done
if ((missing)); then
  echo "error: $outdir: $missing of $frames frames are missing" >&2
  exit 1
fi
echo "myofem-farm: all $frames frames are in $outdir"
[ -n "$movie" ] || exit 0

if ! command -v ffmpeg >/dev/null 2>&1; then
  echo "warning: ffmpeg is not installed on $(hostname), so no movie was made (the frames are in $outdir); install it with: apt-get install ffmpeg"
  exit 0
fi
# H.264 needs even sizes: pad by one pixel where odd; write, then rename
temporary="$(dirname "$movie")/.$(basename "$movie").tmp.mp4"
if ! ffmpeg -y -loglevel error -framerate "$fps" -start_number 0 -i "$outdir/frame_%04d.png" -frames:v "$frames" \
  -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -c:v libx264 -pix_fmt yuv420p "$temporary"; then
  rm -f "$temporary"
  echo "error: $movie: ffmpeg failed to encode the movie" >&2
  exit 1
fi
mv -f "$temporary" "$movie"
echo "wrote $movie"
