#!/usr/bin/env bash
# The farm scripts on a real Slurm: starts a one-node cluster (munged,
# slurmctld, slurmd) in a temporary directory on localhost
# (tools/slurm/local_cluster.sh), submits a short clip with
# tools/slurm/submit_clip.sh in >= 3 array tasks, waits for the three steps
# with a time limit, checks that Slurm ran them in dependency order, and that
# every frame equals, byte for byte, the frame of a one-machine
# `myofem render` of the same scene and size (which simulates directly, no
# cache); with ffmpeg, the movie must be the one `render --movie` encodes.
# Beside it, a clip whose simulation fails (max_num_steps) must end with its
# render array and encode job cancelled, no frame and no cache written, and
# a bad scene must be refused before anything is submitted (exit 2).
# Everything is stopped on exit, also on failure.
#   test_slurm_farm.sh MYOFEM SOURCE_DIR
# Exit 0 pass, 1 fail, 77 skip (Slurm or munge missing or unable to start;
# MYOFEM_REQUIRE_SLURM=1 turns that into a failure).
set -euo pipefail
(($# == 2)) || { echo "usage: test_slurm_farm.sh MYOFEM SOURCE_DIR" >&2; exit 2; }
myofem=$(realpath "$1") source_dir=$(realpath "$2")
cluster_tool="$source_dir/tools/slurm/local_cluster.sh"
frames=10 chunk=3 size=96x54
# the test gives up this long after its start, well below ctest's TIMEOUT (180 s), so that its clean-up runs
limit_s=140
tasks=$(((frames + chunk - 1) / chunk))

skip() {
  if [ "${MYOFEM_REQUIRE_SLURM:-0}" = 1 ]; then
    echo "FAIL: $* (MYOFEM_REQUIRE_SLURM=1)"
    exit 1
  fi
  echo "SKIP: $*"
  exit 77
}
fail() {
  echo "FAIL: $*"
  exit 1
}

# /tmp, not $TMPDIR: munged needs every directory above its socket open to all
# and the socket path short; chmod 755 because mktemp -d makes 700
work=$(mktemp -d /tmp/myofem-farm.XXXXXX)
chmod 755 "$work"
cleanup() {
  local status=$?
  if [ -n "${reference_pid:-}" ] && kill "$reference_pid" 2>/dev/null; then wait "$reference_pid" || true; fi
  "$cluster_tool" stop "$work/cluster" || true
  if ((status == 1)) && [ -d "$work/out/farm/logs" ]; then
    for log in "$work"/out/farm/logs/*; do echo "---- $log"; tail -n 20 "$log"; done
  fi
  if [ "${MYOFEM_KEEP_FARM_TMP:-0}" = 1 ]; then echo "kept $work"; else rm -rf "$work"; fi
  exit "$status"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

start=$SECONDS
# a short clip of the sag scene: its first $frames frames, assets by absolute path
scene="$work/clip.toml"
fps=$(sed -n 's/^fps *= *\([0-9.]*\).*/\1/p' "$source_dir/scenes/frog_sag.toml")
duration=$(python3 -c "print(repr(($frames - 1) / $fps))")
sed -e "s|^duration *=.*|duration = $duration|" -e "s|\"\.\./assets/|\"$source_dir/assets/|" \
  "$source_dir/scenes/frog_sag.toml" >"$scene"
clip_frames=$("$myofem" info "$scene" | sed -n 's/^ *"frames": *\([0-9]*\).*/\1/p')
[ "$clip_frames" = "$frames" ] || fail "myofem info says $clip_frames frames, expected $frames"

# the same clip, but CVODE may take only 5 steps: the simulation job fails
failing_scene="$work/failing.toml"
sed -e "s|^duration *=.*|&\nmax_num_steps = 5|" "$scene" >"$failing_scene"

# the one-machine reference (simulating, no cache), rendered while the cluster starts and works
"$myofem" render "$scene" --size "$size" -o "$work/reference" --movie "$work/reference.mp4" \
  >"$work/reference.log" 2>&1 &
reference_pid=$!

"$cluster_tool" start "$work/cluster" --stop-with $$ || {
  status=$?
  ((status == 3)) && skip "a local Slurm cluster cannot start here (see the logs above)"
  fail "local_cluster.sh start exited $status"
}
export SLURM_CONF="$work/cluster/slurm.conf"
echo "cluster up in $((SECONDS - start)) s"

have_ffmpeg=0
command -v ffmpeg >/dev/null 2>&1 && have_ffmpeg=1

status=0
"$source_dir/tools/slurm/submit_clip.sh" "$work/no_such_scene.toml" "$work/out_bad" --myofem "$myofem" \
  >"$work/bad.log" 2>&1 || status=$?
((status == 2)) || fail "a missing scene: submit_clip.sh exited $status, expected 2"
[ -z "$(squeue -h -o %i)" ] || fail "a missing scene: jobs were submitted"
printf '%s\n' "$(head -n 1 "$work/bad.log")"

failing=$("$source_dir/tools/slurm/submit_clip.sh" "$failing_scene" "$work/out_failing" --chunk "$chunk" \
  --size "$size" --myofem "$myofem") || fail "submit_clip.sh failed on the failing scene"
submitted=$("$source_dir/tools/slurm/submit_clip.sh" "$scene" "$work/out" --chunk "$chunk" --size "$size" \
  --movie "$work/out/clip.mp4" --myofem "$myofem") || fail "submit_clip.sh failed"
echo "$submitted"
job() { sed -n "s/^$1=\([0-9]*\)$/\1/p" <<<"$2"; }
simulate=$(job simulate "$submitted") render=$(job render "$submitted") encode=$(job encode "$submitted")
failing_jobs="$(job simulate "$failing") $(job render "$failing") $(job encode "$failing")"
[[ -n $simulate && -n $render && -n $encode && $failing_jobs =~ ^[0-9]+\ [0-9]+\ [0-9]+$ ]] ||
  fail "submit_clip.sh printed no job ids"


# job states from scontrol (no accounting here), one line per job or array task
states() { scontrol show job -o "$1" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p'; }
field() { scontrol show job -o "$1" | sed -n "s/.* $2=\([^ ]*\).*/\1/p"; }
deadline=$((start + limit_s))
while :; do
  all_done=1
  for id in "$simulate" "$render" "$encode"; do
    id_states=$(states "$id") || true
    [ -n "$id_states" ] || fail "scontrol knows no job $id"
    for state in $id_states; do
      case $state in
        COMPLETED) ;;
        PENDING | CONFIGURING | RUNNING | COMPLETING) all_done=0 ;;
        *) scontrol show job "$id"; fail "job $id ended $state" ;;
      esac
    done
  done
  for id in $failing_jobs; do
    for state in $(states "$id"); do
      case $state in
        PENDING | CONFIGURING | RUNNING | COMPLETING) all_done=0 ;;
      esac
    done
  done
  ((all_done)) && break
  ((SECONDS < deadline)) || { squeue; fail "the jobs did not finish within $limit_s s of the start"; }
  sleep 1
done
echo "all jobs completed $((SECONDS - start)) s after the start"
wait "$reference_pid" || { cat "$work/reference.log"; fail "the one-machine render failed"; }
reference_pid=""

# the failing clip: its simulation failed, the steps after it were cancelled
read -r failed_simulate failed_render failed_encode <<<"$failing_jobs"
[ "$(states "$failed_simulate")" = FAILED ] || fail "the failing simulation ended $(states "$failed_simulate")"
for id in "$failed_render" "$failed_encode"; do
  [ "$(states "$id" | sort -u)" = CANCELLED ] || fail "job $id after the failed simulation ended $(states "$id" | sort -u)"
done
grep -q "CV_TOO_MUCH_WORK" "$work/out_failing/farm/logs/simulate-$failed_simulate.out" ||
  fail "the failing simulation's log does not say why"
[ ! -e "$work/out_failing/farm/clip.cache" ] || fail "the failed simulation left a cache"
[ -z "$(cd "$work/out_failing" && ls frame_*.png 2>/dev/null)" ] || fail "frames of the failing clip were rendered"
echo "failing clip: simulation FAILED, render array and encode CANCELLED, no cache, no frames"

# Slurm ran the steps as one array of $tasks tasks, each after the simulation, all before encoding
[ "$(states "$render" | grep -c COMPLETED)" = "$tasks" ] || fail "expected $tasks completed array tasks"
simulate_end=$(field "$simulate" EndTime) encode_start=$(field "$encode" StartTime)
while read -r task_start task_end; do
  [[ ! $task_start < $simulate_end ]] || fail "a render task started ($task_start) before the simulation ended ($simulate_end)"
  [[ ! $encode_start < $task_end ]] || fail "encoding started ($encode_start) before a render task ended ($task_end)"
done < <(scontrol show job -o "$render" | sed -n 's/.* StartTime=\([^ ]*\) EndTime=\([^ ]*\).*/\1 \2/p')
for ((k = 0; k < tasks; ++k)); do
  first=$((k * chunk)) end=$(((k + 1) * chunk > frames ? frames : (k + 1) * chunk))
  grep -q "frames $first:$end on" "$work/out/farm/logs/render-${render}_$k.out" ||
    fail "array task $k did not render frames $first:$end"
done

# byte for byte against the one-machine render
(cd "$work/reference" && ls frame_*.png) >"$work/reference.list"
(cd "$work/out" && ls frame_*.png) >"$work/farm.list"
[ "$(wc -l <"$work/reference.list")" = "$frames" ] || fail "the reference has not $frames frames"
cmp -s "$work/reference.list" "$work/farm.list" || fail "the farm wrote other frames than the reference: $(diff "$work/reference.list" "$work/farm.list" | tr '\n' ' ')"
while read -r frame; do
  cmp "$work/reference/$frame" "$work/out/$frame" || fail "$frame differs from the one-machine render"
done <"$work/reference.list"
echo "all $frames frames byte-identical to the one-machine render: $(cd "$work/out" && cat frame_*.png | sha256sum | cut -c1-16)"

if ((have_ffmpeg)); then
  cmp "$work/reference.mp4" "$work/out/clip.mp4" || fail "the farm's movie differs from render --movie's"
  echo "movie byte-identical to render --movie's ($(stat -c %s "$work/out/clip.mp4") bytes)"
else
  grep -q "warning: ffmpeg is not installed" "$work"/out/farm/logs/encode-"$encode".out ||
    fail "without ffmpeg the encode job should say so"
  echo "no ffmpeg: the encode job said so and succeeded"
fi
echo "PASS in $((SECONDS - start)) s"
