#!/usr/bin/env python3
"""Byte-for-byte comparison of two myofem binaries on every shipped scene.

    tools/check_identical.py BASE NEW [--jobs 2] [--only SCENE] [--keep DIR]

For a change that must not change behaviour (a refactor): runs both binaries
on each scenes/*.toml and compares their exit codes, their stdout and stderr
and every file they write, byte for byte:

  info        info (the JSON on stdout)
  simulate    simulate --csv --displacements --cache --stats (CSV, every
              node's displacement, the render clip's trajectory cache: its
              header holds the scene fingerprint, so a changed fingerprint
              shows here; --stats: CVODE's counters, so the same steps;
              the reduction line's wall-clock times are masked)
  static      static --csv
  modes       modes --csv (and the listing on stdout)
  damped      modes --count 4 --damped --spectrum --csv (the annotated listing;
              refused alike beyond the dense solver's 1500 DOFs)
  tension     experiment tension-length --csv (scenes with a [muscle] and two
              [[tendon]] groups)
  release     experiment quick-release --csv --stats (such scenes that also
              have [quick_release] or [damping]: an undamped muscle rings for
              minutes)
  golden      render --size 320x180 of frames 0 .. the last golden frame
              (tests/golden/goldens.txt), every frame compared
  old-cache   NEW renders frame 0 from BASE's trajectory cache: caches written
              before the change must still match the scene
  export      export --obj --pc2 --mdd --vtu from BASE's trajectory cache (every
              file of the .vtu series; refused alike without a surface to export)

A case where both binaries fail alike (same exit code and message: a scene
an experiment does not apply to) counts as the same. Scenes too slow for a
check of a few minutes run shortened (HEAVY below, said in the table).
Prints a table; exits 1 when anything differs. Run it from anywhere.
"""

import argparse
import concurrent.futures
import filecmp
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import tomllib

ROOT = pathlib.Path(__file__).resolve().parent.parent

# scene -> what to shorten: its [simulation] duration (s) for simulate, and
# whether the experiments run (frog_sag_refined: 4515 DOF, ~4 min of dynamics)
HEAVY = {"frog_sag_refined": {"duration": 0.1, "experiments": False}}

CASE_NAMES = ["info", "simulate", "static", "modes", "damped", "tension", "release", "golden", "old-cache", "export"]


def goldens():
    frames = {}
    for line in (ROOT / "tests/golden/goldens.txt").read_text().splitlines():
        words = line.split()
        if words and not words[0].startswith("#"):
            frames[words[0]] = [int(w) for w in words[1:]]
    return frames


def with_duration(text, duration):
    """The scene text with its [simulation] duration replaced (or added)."""
    lines = text.splitlines()
    out, in_simulation, done = [], False, False
    for line in lines:
        header = re.match(r"\s*\[+([^\]]+)\]+", line)
        if header:
            if in_simulation and not done:
                out.append(f"duration = {duration}")
                done = True
            in_simulation = header.group(1).strip() == "simulation"
        if in_simulation and re.match(r"\s*duration\s*=", line):
            line, done = f"duration = {duration}", True
        out.append(line)
    if not done:
        out += ([] if in_simulation else ["[simulation]"]) + [f"duration = {duration}"]
    return "\n".join(out) + "\n"


def prepare_scenes(work):
    """Copies of scenes/ in work/scenes (HEAVY ones shortened), with
    work/assets -> the repository's, so relative paths resolve as shipped."""
    (work / "scenes").mkdir()
    (work / "assets").symlink_to(ROOT / "assets")
    scenes = {}
    for path in sorted((ROOT / "scenes").glob("*.toml")):
        text = path.read_text()
        name = path.stem
        if name in HEAVY:
            text = with_duration(text, HEAVY[name]["duration"])
        copy = work / "scenes" / path.name
        copy.write_text(text)
        scenes[name] = (copy, tomllib.loads(text))
    return scenes


def cases_of(name, scene, golden_frames):
    """(case, arguments, files written) for one scene; {} marks a skipped case."""
    path, table = scene
    heavy = HEAVY.get(name, {})
    s = str(path)
    cases = {
        "info": (["info", s], []),
        "simulate": (["simulate", s, "--csv", "sim.csv", "--displacements", "disp.csv", "--cache", "clip.cache",
                      "--stats"], ["sim.csv", "disp.csv", "clip.cache"]),
        "static": (["static", s, "--csv", "static.csv"], ["static.csv"]),
        "modes": (["modes", s, "--csv", "modes.csv"], ["modes.csv"]),
        "damped": (["modes", s, "--count", "4", "--damped", "--spectrum", "--csv", "damped.csv"], ["damped.csv"]),
    }
    experiment = "muscle" in table and len(table.get("tendon", [])) >= 2 and heavy.get("experiments", True)
    cases["tension"] = (["experiment", "tension-length", s, "--csv", "tl.csv"], ["tl.csv"]) if experiment else None
    release = experiment and ("quick_release" in table or "damping" in table)
    cases["release"] = (["experiment", "quick-release", s, "--csv", "qr.csv", "--stats"],
                        ["qr.csv", "qr_no_force_velocity.csv"]) if release else None
    if name in golden_frames:
        last = max(golden_frames[name])
        frames = [f"golden/frame_{k:04d}.png" for k in range(last + 1)]
        cases["golden"] = (["render", s, "--size", "320x180", "--frames", f"0:{last + 1}", "-o", "golden"], frames)
    else:
        cases["golden"] = None
    return cases


def run(binary, args, cwd):
    cwd.mkdir(parents=True, exist_ok=True)
    # progress lines come at a steady interval of wall time: off, in both runs
    env = dict(os.environ, MYOFEM_PROGRESS="off")
    result = subprocess.run([str(binary)] + args, cwd=cwd, capture_output=True, timeout=1800, env=env)
    return result.returncode, result.stdout, result.stderr


# --stats' reduction line reports wall-clock times ("built in 0.1 s (...);
# integration 0.2 s, 2582 steps, 78.7 us per step"), which differ between two
# runs of one binary: those figures are masked, everything else (the step
# count included) is compared byte for byte
WALL_CLOCK_LINE = re.compile(rb"^reduction: built in .*$", re.MULTILINE)
WALL_CLOCK_FIGURE = re.compile(rb"\d+(?:\.\d+)?(?:e-?\d+)? (?:s|us)\b")


def without_wall_clock(stderr):
    return WALL_CLOCK_LINE.sub(lambda line: WALL_CLOCK_FIGURE.sub(b"<time>", line.group(0)), stderr)


def compare(base, new, args, files, base_dir, new_dir, new_args=None):
    """'same', 'same (both exit N)' or what differs."""
    rc_base, out_base, err_base = run(base, args, base_dir)
    rc_new, out_new, err_new = run(new, new_args or args, new_dir)
    differences = []
    if rc_base != rc_new:
        differences.append(f"exit {rc_base} vs {rc_new}")
    if out_base != out_new:
        differences.append("stdout")
    if without_wall_clock(err_base) != without_wall_clock(err_new):
        differences.append("stderr")
    # a folder ("vtu/") stands for every file in it, in either run
    listed = []
    for f in files:
        if f.endswith("/"):
            found = {p.relative_to(d).as_posix() for d in (base_dir, new_dir) for p in (d / f).rglob("*") if p.is_file()}
            listed += sorted(found)
        else:
            listed.append(f)
    files = listed
    for f in files:
        a, b = base_dir / f, new_dir / f
        if a.exists() != b.exists():
            differences.append(f"{f} {'missing' if a.exists() else 'extra'}")
        elif a.exists() and not filecmp.cmp(a, b, shallow=False):
            differences.append(f)
    if differences:
        return "DIFF: " + ", ".join(differences[:4]) + (" ..." if len(differences) > 4 else "")
    if rc_base != 0:
        return f"same (both exit {rc_base})"
    written = sum(1 for f in files if (base_dir / f).exists())
    return f"same ({written} file{'s' if written != 1 else ''})" if files else "same"


def cell(result):
    """A table cell: same, same* (both failed alike), DIFF or -."""
    if result.startswith("DIFF"):
        return "DIFF"
    if result.startswith("same (both"):
        return "same*"
    return "same" if result.startswith("same") else result


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("base", type=pathlib.Path, help="the myofem binary before the change")
    parser.add_argument("new", type=pathlib.Path, help="the myofem binary after it")
    parser.add_argument("--jobs", type=int, default=2, help="cases run at once (default 2)")
    parser.add_argument("--only", action="append", help="only this scene (repeatable)")
    parser.add_argument("--keep", type=pathlib.Path, help="keep the outputs in this (new) directory")
    args = parser.parse_args()
    base, new = args.base.resolve(), args.new.resolve()
    for binary in (base, new):
        if not os.access(binary, os.X_OK):
            sys.exit(f"error: {binary}: not an executable")

    if args.keep:
        args.keep.mkdir(parents=True)
        work = args.keep.resolve()
    else:
        work = pathlib.Path(tempfile.mkdtemp(prefix="check_identical_"))
    try:
        scenes = prepare_scenes(work)
        golden_frames = goldens()
        names = [n for n in scenes if not args.only or n in args.only]
        results = {n: {} for n in names}
        jobs = {}
        with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
            for name in names:
                for case, spec in cases_of(name, scenes[name], golden_frames).items():
                    if spec is None:
                        results[name][case] = "-"
                        continue
                    command, files = spec
                    out = work / "out" / name / case
                    jobs[pool.submit(compare, base, new, command, files, out / "base", out / "new")] = (name, case)
            for job in concurrent.futures.as_completed(jobs):
                name, case = jobs[job]
                results[name][case] = job.result()
                print(f"  {name} {case}: {results[name][case]}", file=sys.stderr)
            # NEW draws from the cache BASE wrote (its fingerprint must still match)
            cache_jobs = {}
            for name in names:
                cache = work / "out" / name / "simulate" / "base" / "clip.cache"
                if not cache.exists():
                    results[name]["old-cache"] = results[name]["export"] = "-"
                    continue
                command = ["render", str(scenes[name][0]), "--from-cache", str(cache), "--frames", "0:1", "--size",
                           "64x36", "-o", "frame"]
                out = work / "out" / name / "old-cache"
                cache_jobs[pool.submit(compare, base, new, command, ["frame/frame_0000.png"], out / "base",
                                       out / "new")] = (name, "old-cache")
                command = ["export", str(scenes[name][0]), "--from-cache", str(cache), "--obj", "clip.obj", "--pc2",
                           "clip.pc2", "--mdd", "clip.mdd", "--vtu", "vtu"]
                out = work / "out" / name / "export"
                cache_jobs[pool.submit(compare, base, new, command, ["clip.obj", "clip.pc2", "clip.mdd", "vtu/"],
                                       out / "base", out / "new")] = (name, "export")
            for job in concurrent.futures.as_completed(cache_jobs):
                name, case = cache_jobs[job]
                results[name][case] = job.result()
                print(f"  {name} {case}: {results[name][case]}", file=sys.stderr)

        width = max(len(n) for n in names) + 2
        print(f"base: {base}\nnew:  {new}\n")
        print("scene".ljust(width) + "  ".join(c.ljust(9) for c in CASE_NAMES))
        all_same = True
        for name in names:
            cells = [results[name].get(c, "-") for c in CASE_NAMES]
            print(name.ljust(width) + "  ".join(cell(c).ljust(9) for c in cells)
                  + ("   (shortened: duration %g s, no experiments)" % HEAVY[name]["duration"] if name in HEAVY else ""))
            all_same &= not any(c.startswith("DIFF") for c in cells)
        print("\nsame*: both binaries refused the case alike (the same exit code and message); -: not applicable")
        for name in names:
            for case in CASE_NAMES:
                if results[name].get(case, "").startswith("DIFF"):
                    print(f"{name} {case}: {results[name][case]}")
        print("\nall identical" if all_same else "\nDIFFERENCES FOUND")
        return 0 if all_same else 1
    finally:
        if not args.keep:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
