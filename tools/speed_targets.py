#!/usr/bin/python3
"""The speed targets of the project, measured as medians of repeated runs of the real commands.

Targets (issue 6):
  sag       the paper's 168-DOF frog sag clip (scenes/frog_sag.toml, 3 s) simulates in under 20 ms:
                myofem simulate scenes/frog_sag.toml --csv F
  refined   the 4,515-DOF frog (scenes/frog_sag_refined.toml, rtol 1e-6) simulates one second of
            motion in under one second of wall time: the wall time of a --refined-duration run
            (default 1 s) divided by that duration. A shorter run is the start of the clip, the
            sag under suddenly applied gravity, which is the part that takes the most steps.
  cached    a 1280x720 frame of the frog clip renders and is written in under 30 ms on average:
                myofem render scenes/frog_sag.toml -o DIR --from-cache C    (C made once, not timed)
  render    the same while simulating:
                myofem render scenes/frog_sag.toml -o DIR
  A frame's time is the command's wall time (start-up included) over the frames it wrote.

Every figure is the median of --repeats runs of the whole process (wall: perf_counter around it;
CPU: user + system of the child). With --baseline B, the same runs of the binary B alternate with
myofem's (ABAB..., then BABA.. on the next repeat) so both see the same machine load, and the
table gives the ratio baseline / myofem. The environment is passed through as it is: the
commands run as a user would run them (OpenBLAS and llvmpipe pick their own thread counts).

    /usr/bin/python3 tools/speed_targets.py                    # all four, 5 repeats
    /usr/bin/python3 tools/speed_targets.py --only sag,cached --repeats 9
    /usr/bin/python3 tools/speed_targets.py --refined-duration 0.05 --baseline /tmp/old/myofem
    /usr/bin/python3 tools/speed_targets.py --only cached --baseline /tmp/old/build/src/app/myofem --baseline-scenes /tmp/old/scenes

--baseline-scenes: the scenes the baseline reads (its own checkout's, when the scene files have keys it
does not know); by default both read this checkout's.

Writes DIR/speed_targets.csv (default out/speed_targets) and prints the table.
"""

import argparse
import csv
import math
import os
import re
import shutil
import statistics
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tools"))
_user_environment = dict(os.environ)
from work_precision import timed_run, variant_scene  # noqa: E402  (the same scene edits and timing)
# work_precision pins every library to one thread for its ratios; these runs are the user's
os.environ.clear()
os.environ.update(_user_environment)

SAG_SCENE = ROOT / "scenes" / "frog_sag.toml"
REFINED_SCENE = ROOT / "scenes" / "frog_sag_refined.toml"
# a run is killed past this much CPU time (s); the refined frog's second takes minutes
CPU_LIMIT_S = 1200.0


@dataclass
class Target:
    name: str
    what: str
    limit: float   # the target, in `unit`
    unit: str


TARGETS = {
    "sag": Target("sag", "frog sag clip, 168 DOF, 3 s: simulate", 0.020, "s"),
    "refined": Target("refined", "refined frog, 4,515 DOF, rtol 1e-6: wall s per simulated s", 1.0, "s/s"),
    "cached": Target("cached", "1280x720 frame from the cache: render", 30.0, "ms/frame"),
    "render": Target("render", "1280x720 frame while simulating: render", 30.0, "ms/frame"),
}


def run_once(cmd, cwd):
    """(wall s, CPU s, stderr) of one run; exits on a failure, which is not a timing."""
    res, wall, cpu = timed_run(cmd, CPU_LIMIT_S, cwd=cwd)
    if res is None:
        sys.exit(f"error: {' '.join(cmd)}: past the CPU limit of {CPU_LIMIT_S:.0f} s")
    if res.returncode != 0:
        sys.exit(f"error: {' '.join(cmd)}: exit {res.returncode}: {res.stderr.strip()[-400:]}")
    return wall, cpu, res.stderr


def frames_written(stderr):
    m = re.search(r"wrote ([0-9]+) frames", stderr)
    if not m:
        sys.exit("error: render did not say how many frames it wrote")
    return int(m.group(1))


def commands(target, binary, work, tag, refined_scene, cache, sag_scene=SAG_SCENE):
    """The command of `target` for `binary`, and how a run's wall time becomes the figure."""
    out = work / f"{target}_{tag}"
    if target == "sag":
        return [binary, "simulate", str(sag_scene), "--csv", str(out) + ".csv"], lambda wall, err: wall
    if target == "refined":
        duration = refined_scene[1]
        return ([binary, "simulate", str(refined_scene[0]), "--csv", str(out) + ".csv"],
                lambda wall, err: wall / duration)
    if target == "cached":
        return ([binary, "render", str(sag_scene), "-o", str(out), "--from-cache", str(cache[tag])],
                lambda wall, err: 1000.0 * wall / frames_written(err))
    if target == "render":
        return [binary, "render", str(sag_scene), "-o", str(out)], lambda wall, err: 1000.0 * wall / frames_written(err)
    raise ValueError(target)


def measure(target, binaries, work, repeats, refined_scene, cache, sag_scenes):
    """{tag: ([figures], [cpu s])} over `repeats` alternating rounds."""
    results = {tag: ([], []) for tag in binaries}
    tags = list(binaries)
    for round_index in range(repeats):
        order = tags if round_index % 2 == 0 else list(reversed(tags))
        for tag in order:
            cmd, figure = commands(target, binaries[tag], work, tag, refined_scene, cache, sag_scenes[tag])
            wall, cpu, err = run_once(cmd, work)
            results[tag][0].append(figure(wall, err))
            results[tag][1].append(cpu)
            out = work / f"{target}_{tag}"
            if out.is_dir():
                shutil.rmtree(out)
    return results


def format_figure(value, unit):
    return f"{value * 1000.0:.1f} ms" if unit == "s" else f"{value:.3g} {unit}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--myofem", default=str(ROOT / "build" / "src" / "app" / "myofem"))
    parser.add_argument("--baseline", help="a second myofem binary, run alternately with the first")
    parser.add_argument("--baseline-scenes", help="the scenes folder the baseline reads (default: this checkout's)")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--only", default="sag,refined,cached,render", help="comma-separated targets")
    parser.add_argument("--refined-duration", type=float, default=1.0, help="s of the refined frog to simulate")
    parser.add_argument("--out", default=str(ROOT / "out" / "speed_targets"))
    args = parser.parse_args()

    wanted = [t.strip() for t in args.only.split(",") if t.strip()]
    for t in wanted:
        if t not in TARGETS:
            sys.exit(f"error: --only: unknown target '{t}' (known: {', '.join(TARGETS)})")
    if args.repeats < 1:
        sys.exit("error: --repeats must be at least 1")
    if not args.refined_duration > 0.0:
        sys.exit("error: --refined-duration must be positive")
    binaries = {"myofem": str(Path(args.myofem).resolve())}
    if args.baseline:
        binaries["baseline"] = str(Path(args.baseline).resolve())
    for tag, binary in binaries.items():
        if not Path(binary).is_file():
            sys.exit(f"error: {binary} not found (build it: cmake --build build --target myofem)")

    sag_scenes = {"myofem": SAG_SCENE,
                  "baseline": Path(args.baseline_scenes).resolve() / SAG_SCENE.name if args.baseline_scenes else SAG_SCENE}
    out_dir = Path(args.out)
    out_dir.mkdir(parents=True, exist_ok=True)
    rows = []
    with tempfile.TemporaryDirectory(prefix="speed_targets_") as tmp:
        work = Path(tmp)
        refined = work / "frog_sag_refined.toml"
        refined.write_text(variant_scene(REFINED_SCENE, {"duration": repr(args.refined_duration)}))
        cache = {}
        if "cached" in wanted:
            for tag, binary in binaries.items():
                cache[tag] = work / f"frog_sag_{tag}.cache"
                run_once([binary, "simulate", str(sag_scenes[tag]), "--cache", str(cache[tag])], work)
        print(f"{'target':8s} {'binary':9s} {'median':>12s} {'min':>12s} {'max':>12s} {'cpu median':>11s} "
              f"{'goal':>12s}  met", flush=True)
        for name in wanted:
            target = TARGETS[name]
            results = measure(name, binaries, work, args.repeats, (refined, args.refined_duration), cache, sag_scenes)
            medians = {tag: statistics.median(figures) for tag, (figures, _) in results.items()}
            for tag, (figures, cpus) in results.items():
                median = medians[tag]
                met = "yes" if median < target.limit else f"no ({median / target.limit:.3g}x)"
                print(f"{name:8s} {tag:9s} {format_figure(median, target.unit):>12s} "
                      f"{format_figure(min(figures), target.unit):>12s} {format_figure(max(figures), target.unit):>12s} "
                      f"{statistics.median(cpus):10.3f}s {format_figure(target.limit, target.unit):>12s}  {met}",
                      flush=True)
                rows.append({"target": name, "description": target.what, "binary": tag, "unit": target.unit,
                             "median": median, "min": min(figures), "max": max(figures),
                             "cpu_median_s": statistics.median(cpus), "goal": target.limit,
                             "met": median < target.limit, "runs": len(figures),
                             "refined_duration_s": args.refined_duration if name == "refined" else math.nan})
            if "baseline" in medians:
                print(f"{name:8s} baseline / myofem: {medians['baseline'] / medians['myofem']:.3f}", flush=True)
    path = out_dir / "speed_targets.csv"
    temporary = path.with_suffix(".csv.tmp")
    with open(temporary, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    temporary.replace(path)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
