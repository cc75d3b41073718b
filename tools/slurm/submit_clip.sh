#!/usr/bin/env bash
# Renders one myofem clip on a Slurm cluster; Slurm does all the scheduling.
#   tools/slurm/submit_clip.sh SCENE OUTDIR [--chunk N] [--size WxH] [--movie F.mp4]
#                              [--myofem PATH] [-- SBATCH_OPTION...]
# Submits three steps and returns at once:
#   1. simulate.sbatch       simulates the scene once -> OUTDIR/farm/clip.cache
#   2. render_frames.sbatch  a job array, afterok on 1: task k renders frames
#                            [k*N, (k+1)*N) from the cache -> OUTDIR/frame_NNNN.png
#   3. encode_movie.sbatch   afterok on the whole array: checks every frame is
#                            there and, with --movie, encodes it with ffmpeg
# A failed step cancels the steps after it (--kill-on-invalid-dep). Logs go
# to OUTDIR/farm/logs/. Options after `--` go to every sbatch (partition,
# account, time limit, ...). Prints "simulate=ID", "render=ID", "encode=ID".
# SCENE, OUTDIR and the movie must lie on a file system the nodes share.
# Exit 2 on bad arguments or a bad scene (nothing submitted), 1 when sbatch
# fails (what was already submitted is cancelled).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

usage() { # the comment above, on stdout for --help, on stderr otherwise
  local out=1
  (($1 == 0)) || out=2
  sed -n '2,/^set /{/^#/s/^# \{0,1\}//p}' "${BASH_SOURCE[0]}" >&"$out"
  exit "$1"
}
fail() {
  echo "error: $*" >&2
  exit 2
}
absolute() { # an absolute path for $1, whose directory must exist
  local dir
  dir=$(cd "$(dirname "$1")" 2>/dev/null && pwd) || fail "$1: no such directory"
  echo "$dir/$(basename "$1")"
}

chunk=10 size="" movie="" myofem=${MYOFEM:-}
positional=() sbatch_options=()
while (($#)); do
  case $1 in
    --chunk | --size | --movie | --myofem)
      (($# >= 2)) || fail "$1 needs a value"
      case $1 in
        --chunk) chunk=$2 ;;
        --size) size=$2 ;;
        --movie) movie=$2 ;;
        --myofem) myofem=$2 ;;
      esac
      shift 2
      ;;
    --) shift; sbatch_options=("$@"); break ;;
    -h | --help) usage 0 ;;
    -*) fail "unknown option $1 (see --help)" ;;
    *) positional+=("$1"); shift ;;
  esac
done
((${#positional[@]} == 2)) || { echo "error: expected SCENE OUTDIR" >&2; usage 2; }
[[ $chunk =~ ^[1-9][0-9]*$ ]] || fail "--chunk: expected a positive number of frames per task, got '$chunk'"
[[ -z $size || $size =~ ^[0-9]+x[0-9]+$ ]] || fail "--size: expected WxH, got '$size'"
command -v sbatch >/dev/null 2>&1 || fail "sbatch not found: this script needs a Slurm cluster (apt-get install slurm-client)"

# the myofem the nodes run: --myofem, $MYOFEM, myofem on PATH, or this checkout's build
if [ -z "$myofem" ]; then
  myofem=$(command -v myofem 2>/dev/null || echo "$here/../../build/src/app/myofem")
fi
[ -x "$myofem" ] || fail "$myofem: no myofem executable (build it, or pass --myofem PATH)"
myofem=$(absolute "$myofem")
[ -f "${positional[0]}" ] || fail "${positional[0]}: no such scene file"
scene=$(absolute "${positional[0]}")
mkdir -p "${positional[1]}" || fail "${positional[1]}: cannot create the output directory"
outdir=$(cd "${positional[1]}" && pwd)
if [ -n "$movie" ]; then
  mkdir -p "$(dirname "$movie")" || fail "$movie: cannot create its directory"
  movie=$(absolute "$movie")
fi

# the clip's length from the scene itself; a bad scene stops here (exit 2)
info=$("$myofem" info "$scene") || exit 2
json_number() { sed -n "s/^ *\"$1\": *\([0-9.eE+-]*\).*/\1/p" <<<"$info"; }
frames=$(json_number frames) fps=$(json_number fps)
[[ $frames =~ ^[0-9]+$ && -n $fps ]] || fail "$scene: myofem info printed no frame count and fps"
tasks=$(((frames + chunk - 1) / chunk))

farm="$outdir/farm"
mkdir -p "$farm/logs"
cache="$farm/clip.cache"
name=$(basename "$scene" .toml)

submitted=()
cancel_submitted() {
  if ((${#submitted[@]})); then scancel "${submitted[@]}" 2>/dev/null || true; fi
}
trap 'status=$?; if ((status)); then cancel_submitted; fi' EXIT
submit() { # submit VAR SBATCH_ARGS...: sets VAR to the job id
  local var=$1 id
  shift
  id=$(sbatch --parsable "${sbatch_options[@]}" "$@") || { echo "error: sbatch $* failed" >&2; exit 1; }
  id=${id%%;*} # "id" or "id;cluster"
  submitted+=("$id")
  printf -v "$var" '%s' "$id"
}

submit simulate --job-name="myofem-simulate-$name" --output="$farm/logs/simulate-%j.out" \
  "$here/simulate.sbatch" "$myofem" "$scene" "$cache"
submit render --job-name="myofem-render-$name" --output="$farm/logs/render-%A_%a.out" \
  --array="0-$((tasks - 1))" --dependency="afterok:$simulate" --kill-on-invalid-dep=yes \
  "$here/render_frames.sbatch" "$myofem" "$scene" "$cache" "$outdir" "$chunk" "$frames" "$size"
submit encode --job-name="myofem-encode-$name" --output="$farm/logs/encode-%j.out" \
  --dependency="afterok:$render" --kill-on-invalid-dep=yes \
  "$here/encode_movie.sbatch" "$outdir" "$frames" "$fps" "$movie"

echo "submitted $name: $frames frames in $tasks render tasks of up to $chunk frames; logs in $farm/logs" >&2
echo "simulate=$simulate"
echo "render=$render"
echo "encode=$encode"
