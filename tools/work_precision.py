#!/usr/bin/python3
"""Work-precision benchmark of myofem's dynamics, and a side-by-side with CalculiX.

What it measures
----------------
1. Scene families (FAMILIES below: frog sag, frog quick release, the refined
   4,515-DOF frog, the human gastrocnemius, the kinematic and the dynamic
   biceps; each family says its duration and reference tolerance where it
   differs from the scene's / 1e-10).  For each family, a ladder of tolerances
   (rtol 1e-3 .. 1e-8, atol = rtol * the family's displacement scale, cm; only
   rtols 100x or more above the reference's) and solver choices:

     bdf-reduced   BDF + our reduced n x n sparse Newton solver ("reduced")
     bdf2-reduced  the same with the order capped at 2 (max_order = 2: A-stable, for
                   the lightly damped clips at loose tolerances)
     bdf-klu       BDF + CVODE's SUNLinSol_KLU on the 2n first-order system ("klu")
     adams         Adams-Moulton with fixed-point iteration
     bdf-reduced at coarser / finer meshes (box-generated meshes only)

   each against a reference trajectory of the same mesh at rtol 1e-10 (BDF,
   reduced).  Error = the largest, over output times, of
     max over nodes |u - u_ref| / max over nodes and times |u_ref|,
     |F - F_ref| / F0                     (the measured tendon force, F0 of [muscle]) and,
     where the CSV has elbow_angle_deg (a [joint]),
     |angle - angle_ref| / (max - min of angle_ref)   (the flexion the reference sweeps).
   Nodal displacements come from `myofem simulate --displacements`.

   The `reduced` family (--only reduced, or reduced_<family> for one): the
   same scenes with [reduction] (reduced dynamics: modes = r of 5, 10, 20, 40,
   80, each with and without static corrections, the other [reduction] keys at
   their defaults; r below the model's DOFs only) at rtol 1e-3 and 1e-5 (1e-3
   with --quick), against the same full-model reference.  Besides the errors
   above it reports the visual error: the largest nodal displacement error
   over the muscle's rest length (the largest extent of the rest mesh), which
   is about a pixel at 1.5e-3 for a muscle spanning half of a 1280-pixel frame.
   The families: frog_sag, frog_refined, human_gastrocnemius, biceps,
   biceps_dynamic.

2. CalculiX (ccx *DYNAMIC, DIRECT: fixed increments, HHT-alpha Newmark) and
   myofem on one linear elastic dynamic problem: a 1 x 1 x 6 cm bar of C3D20
   bricks held at z = 0, gravity switched on at t = 0 along -y, Rayleigh
   damping C = alpha M + beta K (ccx: *DAMPING, ALPHA=, BETA= under *MATERIAL,
   which ccx's implicit direct integration applies as alpha M + beta K), on a
   2x2x8 mesh (783 DOF, 0.3 s of motion) and a 4x4x16 mesh (4,515 DOF, 0.1 s).
   ccx runs a ladder of fixed increments (ALPHA=0: trapezoidal Newmark, no
   numerical damping; ccx does two Newton iterations per increment even on
   this linear problem), myofem a ladder of tolerances; both are measured
   against one shared reference, myofem at rtol 1e-10, which the tool checks
   on the 783-DOF bar against ccx at an increment 2x below its ladder (the
   difference printed is ccx's own error there: it falls as dt^2 towards the
   reference).  ccx prints nodal displacements with 7 significant digits
   (*NODE PRINT), so errors below ~1e-6 are not resolved for ccx.  The time
   ratio ccx / myofem at equal error is interpolated in log-log between the
   measured points of each curve, for wall and for CPU time (user + system of
   the child process: the fairer figure on a loaded machine).

Every wall and CPU time is the median of --repeats runs (one only when the
first takes over 20 s of CPU) of the real command (process
start, scene loading, CSV writing included), single-threaded
(OMP_NUM_THREADS=1 etc. for both programs), without the nodal CSV, which is
written by one extra run used only for the errors.

Run from the repository root after building myofem:

    /usr/bin/python3 tools/work_precision.py            # everything (~15-30 min on 2 cores)
    /usr/bin/python3 tools/work_precision.py --quick    # fewer tolerances, 1 repeat (a few minutes)
    /usr/bin/python3 tools/work_precision.py --only ccx          # only the CalculiX side-by-side
    /usr/bin/python3 tools/work_precision.py --only frog_sag,frog_refined
    /usr/bin/python3 tools/work_precision.py --only reduced --quick       # reduced dynamics on the five scenes
    /usr/bin/python3 tools/work_precision.py --only reduced_frog_sag,reduced_biceps

Options: --myofem PATH (default build/src/app/myofem), --ccx PATH, --out DIR
(default out/work_precision), --repeats N, --timeout S (a run past it is
recorded as "timeout"), --solvers bdf-reduced,... (only these of the full
ladders).  Writes DIR/work_precision.csv, DIR/work_precision.png,
DIR/ccx_comparison.csv, DIR/ccx_work_precision.png, and prints the tables.
"""

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS",
             "CCX_NPROC_STIFFNESS", "CCX_NPROC_EQUATION_SOLVER",
             "CCX_NPROC_RESULTS", "NUMBER_OF_CPUS"):
    os.environ[_var] = "1"

import argparse
import csv
import math
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tools"))
import ccx_reference  # noqa: E402  (C3D20 box meshes, deck helpers, .dat parser)

REFERENCE_RTOL = 1e-10
# a timed run longer than this (CPU s) is not repeated: its noise is small
LONG_RUN_CPU_S = 20.0
WALL_PER_CPU_LIMIT = 20.0
CCX_REFERENCE_RTOL = 1e-10


# ---------------------------------------------------------------------------
# scene families: add one line when a scene lands in scenes/
# ---------------------------------------------------------------------------

@dataclass
class Family:
    name: str
    scene: str                   # relative to the repository root
    atol_scale: float = 0.1      # atol = rtol * atol_scale (cm, cm/s)
    duration: float = 0.0        # s; 0 = the scene's own
    quick_duration: float = 0.0  # s with --quick; 0 = duration
    refinements: list = field(default_factory=list)   # extra box divisions, bdf-reduced only
    solvers: tuple = ("bdf-reduced", "bdf2-reduced", "bdf-klu", "adams")
    fallback: str = ""           # scene to derive it from when `scene` is missing
    fallback_divisions: tuple = ()
    quick_release: bool = False  # turn the scene's [quick_release] into clamp motion
    reference_rtol: float = 0.0  # 0 = REFERENCE_RTOL (1e-10), else this (where 1e-10 takes too long)
    reduced: bool = False        # part of the `reduced` family (reduced dynamics against this reference)


FAMILIES = [
    Family("frog_sag", "scenes/frog_sag.toml", refinements=[(2, 2, 8)], reduced=True),
    Family("frog_quick_release", "scenes/frog_quick_release.toml", duration=0.6, quick_release=True),
    # 4,515 DOF: the first 0.2 s (sag only) with --quick, reference at rtol 1e-9
    Family("frog_refined", "scenes/frog_sag_refined.toml", duration=2.0, quick_duration=0.2,
           solvers=("bdf-reduced", "bdf-klu"), reference_rtol=1e-9,
           fallback="scenes/frog_sag.toml", fallback_divisions=(4, 4, 16), reduced=True),
    # 2.0 s of the scene's 3 s: the sag, the activation at 1.5-1.6 s and the pull
    # taut; reference at rtol 1e-9 (1e-8 alone takes ~50 s of CPU over 3 s)
    Family("human_gastrocnemius", "scenes/human_gastrocnemius.toml", duration=2.0,
           solvers=("bdf-reduced", "bdf-klu"), reference_rtol=1e-9, reduced=True),
    # the whole 2 s (flexion to 92 / 74 degrees): seconds of CPU even at the
    # reference's rtol 1e-10 (CVODE stalled there while f_T's slope jumped at
    # strain 0, as tendons went slack; the knee is rounded now)
    Family("biceps", "scenes/biceps_flexion.toml", solvers=("bdf-reduced", "bdf-klu"), reduced=True),
    Family("biceps_dynamic", "scenes/biceps_flexion_dynamic.toml", solvers=("bdf-reduced", "bdf-klu"), reduced=True),
]

# the `reduced` family: [reduction] modes = r, with and without static corrections
REDUCED_MODES = [5, 10, 20, 40, 80]

SOLVERS = {
    "bdf-reduced": {"method": '"bdf"', "linear_solver": '"reduced"'},
    "bdf2-reduced": {"method": '"bdf"', "linear_solver": '"reduced"', "max_order": "2"},
    "bdf-klu": {"method": '"bdf"', "linear_solver": '"klu"'},
    "adams": {"method": '"adams"'},
}
# steps allowed between two outputs: Adams on a stiff scene then fails at
# once (CV_TOO_MUCH_WORK, recorded as "failed") instead of running to the timeout
MAX_STEPS = {"bdf-reduced": "1000000", "bdf2-reduced": "1000000", "bdf-klu": "1000000", "adams": "20000"}


# ---------------------------------------------------------------------------
# scene text editing (line based: keeps the scene's comments and key order)
# ---------------------------------------------------------------------------

def split_sections(text):
    """[(header line or '', [lines])] in order; the first has no header."""
    sections = [("", [])]
    for line in text.splitlines():
        if re.match(r"^\s*\[", line):
            sections.append((line.strip().split("#")[0].strip(), []))
        else:
            sections[-1][1].append(line)
    return sections


def join_sections(sections):
    out = []
    for header, lines in sections:
        if header:
            out.append(header)
        out.extend(lines)
    return "\n".join(out) + "\n"


def set_key(lines, key, value):
    pattern = re.compile(rf"^\s*{re.escape(key)}\s*=")
    for i, line in enumerate(lines):
        if pattern.match(line):
            lines[i] = f"{key} = {value}"
            return
    lines.insert(0, f"{key} = {value}")


def section(sections, header, create=True):
    for h, lines in sections:
        if h == header:
            return lines
    if not create:
        return None
    sections.append((header, []))
    return sections[-1][1]


def variant_scene(source, settings, divisions=None, quick_release=False, reduction=None):
    """The scene text of `source` with [simulation] keys replaced, surfaces and
    camera dropped (simulate ignores them), relative mesh paths made absolute;
    with `reduction` (a dict) a [reduction] table with those keys."""
    text = Path(source).read_text()
    parsed = tomllib.loads(text)
    sections = [s for s in split_sections(text)
                if s[0] not in ("[[surface]]", "[camera]", "[[light]]", "[render]")]
    # any relative `file = "..."` (mesh, props) relative to the source scene
    for _, lines in sections:
        for i, line in enumerate(lines):
            m = re.match(r'^(\s*\w*file\s*=\s*)"([^"]+)"(.*)$', line)
            if m and not os.path.isabs(m.group(2)):
                lines[i] = f'{m.group(1)}"{(Path(source).parent / m.group(2)).resolve()}"{m.group(3)}'
    mesh = section(sections, "[mesh]")
    if divisions is not None:
        set_key(mesh, "divisions", "[" + ", ".join(str(d) for d in divisions) + "]")
    simulation = section(sections, "[simulation]")
    for key, value in settings.items():
        set_key(simulation, key, value)
    if quick_release and "quick_release" in parsed:
        # the experiment's stop as a scene: the measured tendon's anchors jump
        # toward the muscle by `shortening` during the release
        qr = parsed["quick_release"]
        sections = [s for s in sections if s[0] != "[quick_release]"]
        t0 = qr.get("release_time", 0.3)
        t1 = t0 + qr.get("release_duration", 0.001)
        tendons = [s for s in sections if s[0] == "[[tendon]]"]
        for (h, lines), spec in zip(tendons, parsed["tendon"]):
            if spec.get("measure"):
                d = np.array(spec["direction"], dtype=float)
                jump = -qr["shortening"] * d / np.linalg.norm(d)
                lines.insert(0, f"motion = [[{t0!r}, 0.0, 0.0, 0.0], [{t1!r}, {jump[0]!r}, {jump[1]!r}, {jump[2]!r}]]")
    if reduction is not None:
        table = section(sections, "[reduction]")
        for key, value in reduction.items():
            set_key(table, key, value)
    return join_sections(sections)


# ---------------------------------------------------------------------------
# running myofem
# ---------------------------------------------------------------------------

def timed_run(cmd, timeout, cwd=None):
    """(CompletedProcess or None past the limit, wall s, CPU s of the child: user + system).
    `timeout` is a CPU-time limit (RLIMIT_CPU: on a loaded machine wall time runs
    many times the CPU time), with a wall-clock limit of WALL_PER_CPU_LIMIT times it."""
    def limit_cpu():
        seconds = max(1, int(math.ceil(timeout)))
        resource.setrlimit(resource.RLIMIT_CPU, (seconds, seconds + 5))
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    try:
        res = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=WALL_PER_CPU_LIMIT * timeout,
                             preexec_fn=limit_cpu)
    except subprocess.TimeoutExpired:
        return None, time.perf_counter() - start, math.nan
    if res.returncode < 0 or res.returncode == 137:  # SIGXCPU / SIGKILL from the CPU limit
        return None, time.perf_counter() - start, math.nan
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return res, wall, cpu


@dataclass
class Run:
    status: str            # ok, failed (exit 1), timeout
    walls: list
    cpus: list = field(default_factory=list)
    steps: int = -1
    times: np.ndarray = None
    force: np.ndarray = None
    angle: np.ndarray = None  # elbow_angle_deg where the scene has a [joint]
    u: np.ndarray = None   # (rows, nodes, 3)
    message: str = ""
    basis: int = 0         # [reduction]: the basis size --stats reports


def run_simulate(myofem, scene_path, workdir, repeats, timeout, want_nodal=True):
    csv_path = Path(workdir) / "out.csv"
    nodal_path = Path(workdir) / "nodal.csv"
    walls = []
    result = Run("ok", walls)
    for k in range(repeats + (1 if want_nodal else 0)):
        nodal = want_nodal and k == 0
        if result.cpus and result.cpus[0] > LONG_RUN_CPU_S:
            break
        cmd = [myofem, "simulate", str(scene_path), "--csv", str(csv_path), "--stats"]
        if nodal:
            cmd += ["--displacements", str(nodal_path)]
        res, wall, cpu = timed_run(cmd, timeout)
        if res is None:
            result.status = "timeout"
            result.message = f"killed after {timeout:g} s of CPU"
            return result
        if res.returncode != 0:
            result.status = "failed"
            result.message = res.stderr.strip().splitlines()[-1] if res.stderr.strip() else f"exit {res.returncode}"
            return result
        if not nodal:
            walls.append(wall)
            result.cpus.append(cpu)
        m = re.search(r"cvode: steps (\d+)", res.stderr)
        if m:
            result.steps = int(m.group(1))
        m = re.search(r"reduction: basis (\d+)", res.stderr)
        if m:
            result.basis = int(m.group(1))
        if nodal:
            table = np.loadtxt(csv_path, delimiter=",", skiprows=1, ndmin=2)
            header = csv_path.read_text().split("\n", 1)[0].strip().split(",")
            result.times, result.force = table[:, 0], table[:, 1]
            if "elbow_angle_deg" in header:
                result.angle = table[:, header.index("elbow_angle_deg")]
            data = np.loadtxt(nodal_path, delimiter=",", skiprows=1, ndmin=2)
            result.u = data[:, 1:].reshape(len(data), -1, 3)
    return result


def trajectory_error(run, ref, f0):
    """(displacement error, force error, elbow angle error or None) of run against
    ref, see the module doc."""
    if run.u.shape != ref.u.shape or not np.allclose(run.times, ref.times, rtol=0, atol=1e-9):
        raise SystemExit("error: run and reference have different output rows")
    scale = np.linalg.norm(ref.u, axis=2).max()
    disp = np.linalg.norm(run.u - ref.u, axis=2).max() / scale if scale > 0 else 0.0
    force = np.abs(run.force - ref.force).max() / f0 if f0 > 0 else 0.0
    angle = None
    if ref.angle is not None and run.angle is not None:
        # relative to the angle range the reference sweeps (the flexion), as u to max |u|
        swept = ref.angle.max() - ref.angle.min()
        angle = np.abs(run.angle - ref.angle).max() / swept if swept > 0 else 0.0
    return disp, force, angle


def visual_error(run, ref, rest_length):
    """The largest nodal displacement error over the muscle's rest length."""
    return np.linalg.norm(run.u - ref.u, axis=2).max() / rest_length


def rest_length(myofem, scene_path, workdir):
    """The rest mesh's largest extent, cm (its nodes from `myofem static --csv`)."""
    out = Path(workdir) / "rest_nodes.csv"
    res = subprocess.run([myofem, "static", str(scene_path), "--csv", str(out)], capture_output=True, text=True)
    if res.returncode != 0:
        raise SystemExit(f"error: static for the rest mesh failed: {res.stderr.strip()}")
    xyz = np.loadtxt(out, delimiter=",", skiprows=1, ndmin=2)[:, 1:4]
    return float((xyz.max(axis=0) - xyz.min(axis=0)).max())


def family_scene_source(family, workdir):
    path = ROOT / family.scene
    if path.exists():
        return path, "scene"
    if family.fallback and (ROOT / family.fallback).exists():
        # not on this branch yet: a generated copy with the family's divisions
        text = variant_scene(ROOT / family.fallback, {}, divisions=family.fallback_divisions)
        generated = Path(workdir) / f"{family.name}_generated.toml"
        generated.write_text(text)
        return generated, f"generated from {family.fallback} with divisions {list(family.fallback_divisions)}"
    return None, "missing"


def run_families(args, families, workdir, reduced_families=()):
    """The full ladders of `families`, and the `reduced` family's runs of
    `reduced_families` (each against its reference)."""
    rows = []
    rtols = [1e-3, 1e-5, 1e-7] if args.quick else [1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8]
    names = {f.name for f in families} | {f.name for f in reduced_families}
    for family in [f for f in FAMILIES if f.name in names]:
        full_ladder = family in families
        reduced_runs = family in reduced_families
        source, origin = family_scene_source(family, workdir)
        if source is None:
            print(f"\n== {family.name}: {family.scene} not found, skipped")
            continue
        parsed = tomllib.loads(Path(source).read_text())
        f0 = parsed.get("muscle", {}).get("max_isometric_force", 0.0)
        base_div = tuple(parsed["mesh"].get("divisions", ())) if parsed["mesh"].get("generator") == "box" else None
        meshes = [None] + ([tuple(d) for d in family.refinements] if base_div and full_ladder else [])
        print(f"\n== {family.name} ({family.scene}: {origin})")
        for divisions in meshes:
            mesh_label = "x".join(str(d) for d in (divisions or base_div)) if (divisions or base_div) else "file"
            common = {}
            duration = family.quick_duration if (args.quick and family.quick_duration > 0) else family.duration
            if duration > 0:
                common["duration"] = repr(duration)

            def scene_for(settings, tag, reduction=None):
                text = variant_scene(source, {**common, **settings}, divisions, family.quick_release, reduction)
                path = Path(workdir) / f"{family.name}_{mesh_label}_{tag}.toml"
                path.write_text(text)
                return path

            # the reference: rtol 1e-10, or 1e-9 where CVODE cannot reach 1e-10 (said so)
            first_rtol = family.reference_rtol or REFERENCE_RTOL
            for ref_rtol in (first_rtol, 10 * first_rtol):
                ref_settings = {**SOLVERS["bdf-reduced"], "rtol": repr(ref_rtol),
                                "atol": repr(ref_rtol * family.atol_scale), "max_num_steps": "10000000"}
                ref = run_simulate(args.myofem, scene_for(ref_settings, "ref"), workdir, 0, args.ref_timeout)
                print(f"   reference {mesh_label} at rtol {ref_rtol:g}: {ref.status} {ref.message} "
                      f"({ref.steps} steps)", flush=True)
                if ref.status == "ok":
                    break
            if ref.status != "ok":
                print(f"   reference {mesh_label}: skipped")
                continue
            dofs = ref.u.shape[1] * 3
            # a run is measured only 100x or more above the reference's rtol
            ladder = [r for r in rtols if r >= 100 * ref_rtol * (1 - 1e-9)]
            if reduced_runs and divisions is None:
                rows += run_reduced(args, family, scene_for, ref, f0, mesh_label, dofs, ref_rtol, workdir)
            if not full_ladder:
                continue
            solvers = ["bdf-reduced"] if divisions is not None else list(family.solvers)
            if args.solvers:
                solvers = [x for x in solvers if x in args.solvers]
            for solver in solvers:
                for rtol in ladder:
                    atol = rtol * family.atol_scale
                    settings = {**SOLVERS[solver], "rtol": repr(rtol), "atol": repr(atol),
                                "max_num_steps": MAX_STEPS[solver]}
                    # Adams on a stiff scene crawls: a short limit, recorded as "timeout"
                    timeout = min(args.timeout, 20.0) if solver == "adams" else args.timeout
                    run = run_simulate(args.myofem, scene_for(settings, f"{solver}_{rtol:g}"), workdir,
                                       args.repeats, timeout)
                    row = {"family": family.name, "mesh": mesh_label, "dofs": dofs, "reference_rtol": ref_rtol,
                           "solver": solver,
                           "rtol": rtol, "atol": atol, "status": run.status, "steps": run.steps,
                           "wall_s": "", "cpu_s": "", "disp_error": "", "force_error": "", "angle_error": "",
                           "error": "",
                           "note": run.message}
                    if run.status == "ok":
                        disp, force, angle = trajectory_error(run, ref, f0)
                        row.update(wall_s=statistics.median(run.walls), cpu_s=statistics.median(run.cpus),
                                   disp_error=disp, force_error=force,
                                   angle_error="" if angle is None else angle,
                                   error=max(disp, force, angle or 0.0))
                    rows.append(row)
                    print(format_family_row(row), flush=True)
    return rows


def run_reduced(args, family, scene_for, ref, f0, mesh_label, dofs, ref_rtol, workdir):
    """[reduction] modes = r with and without corrections against the full reference."""
    rows = []
    length = rest_length(args.myofem, scene_for({}, "rest"), workdir)
    rtols = [1e-3] if args.quick else [1e-3, 1e-5]
    for corrections in (True, False):
        for modes in REDUCED_MODES:
            if modes >= dofs - 6:
                continue
            for rtol in rtols:
                atol = rtol * family.atol_scale
                settings = {**SOLVERS["bdf-reduced"], "rtol": repr(rtol), "atol": repr(atol),
                            "max_num_steps": MAX_STEPS["bdf-reduced"]}
                reduction = {"modes": str(modes), "corrections": "true" if corrections else "false"}
                solver = f"reduced-r{modes}" + ("" if corrections else "-nocorr")
                run = run_simulate(args.myofem, scene_for(settings, f"{solver}_{rtol:g}", reduction), workdir,
                                   args.repeats, args.timeout)
                row = {"family": f"reduced_{family.name}", "mesh": mesh_label, "dofs": dofs,
                       "reference_rtol": ref_rtol, "solver": solver, "rtol": rtol, "atol": atol,
                       "status": run.status, "steps": run.steps, "wall_s": "", "cpu_s": "", "disp_error": "",
                       "force_error": "", "angle_error": "", "error": "", "visual_error": "",
                       "basis": run.basis, "note": run.message}
                if run.status == "ok":
                    disp, force, angle = trajectory_error(run, ref, f0)
                    row.update(wall_s=statistics.median(run.walls), cpu_s=statistics.median(run.cpus),
                               disp_error=disp, force_error=force, angle_error="" if angle is None else angle,
                               error=max(disp, force, angle or 0.0), visual_error=visual_error(run, ref, length))
                rows.append(row)
                print(format_family_row(row), flush=True)
    return rows


def format_family_row(r):
    if r["status"] != "ok":
        return (f"   {r['family']:<20} {r['mesh']:>7} {r['dofs']:>6} {r['solver']:<12} {r['rtol']:>7.0e}  "
                f"{r['status']}: {r['note']}")
    return (f"   {r['family']:<20} {r['mesh']:>7} {r['dofs']:>6} {r['solver']:<12} {r['rtol']:>7.0e} "
            f"{r['steps']:>7} {r['wall_s'] * 1000:>10.1f} {r['cpu_s'] * 1000:>10.1f} {r['disp_error']:>10.2e} "
            f"{r['force_error']:>10.2e}" + (f" {r['angle_error']:>10.2e}" if r["angle_error"] != "" else
                                             (" " * 11 if r.get("visual_error", "") != "" else "")) +
            (f" {r['visual_error']:>10.2e} r={r['basis']}" if r.get("visual_error", "") != "" else ""))


FAMILY_HEADER = (f"   {'family':<20} {'mesh':>7} {'dofs':>6} {'solver':<12} {'rtol':>7} {'steps':>7} "
                 f"{'wall_ms':>10} {'cpu_ms':>10} {'u_error':>10} {'F_error':>10} {'angle_error':>10} "
                 f"{'visual':>10} (reduced: basis size)")


# ---------------------------------------------------------------------------
# CalculiX side by side
# ---------------------------------------------------------------------------

CCX_E = 1.0e7          # dyne/cm^2
CCX_NU = 0.45
CCX_RHO = 1.04         # g/cm^3
CCX_G = 980.0          # cm/s^2 along -y
CCX_ALPHA = 2.0        # 1/s   (C = alpha M + beta K)
CCX_BETA = 1.0e-4      # s
CCX_INTERVAL = 0.01    # s between outputs


def box_mesh(n):
    size = (1.0, 1.0, 6.0)
    return ccx_reference.structured_c3d20(
        f"bar{n[0]}x{n[1]}x{n[2]}", n,
        lambda s, t, u: (size[0] * s / n[0] - 0.5, size[1] * t / n[1] - 0.5, size[2] * u / n[2]))


def ccx_deck(mesh, mesh_file, dt, duration, alpha_hht):
    every = round(CCX_INTERVAL / dt)
    fmt = ccx_reference.fmt
    return "\n".join([
        f"** {mesh.name}: linear elastic dynamics under gravity, Rayleigh damping (tools/work_precision.py)",
        f"*INCLUDE, INPUT={mesh_file}",
        "*NSET, NSET=NALL, GENERATE",
        f"1, {len(mesh.coords)}, 1",
        "*MATERIAL, NAME=MAT",
        "*ELASTIC",
        f"{fmt(CCX_E)}, {fmt(CCX_NU)}",
        "*DENSITY",
        f"{fmt(CCX_RHO)}",
        f"*DAMPING, ALPHA={fmt(CCX_ALPHA)}, BETA={fmt(CCX_BETA)}",
        "*SOLID SECTION, ELSET=EALL, MATERIAL=MAT",
        "*AMPLITUDE, NAME=ON",
        "0., 1., 1000., 1.",
        "*STEP, INC=10000000",
        f"*DYNAMIC, DIRECT, ALPHA={fmt(alpha_hht)}",
        f"{fmt(dt)}, {fmt(duration)}",
        "*BOUNDARY",
        "FIX, 1, 3",
        "*DLOAD, AMPLITUDE=ON",
        f"EALL, GRAV, {fmt(CCX_G)}, 0., -1., 0.",
        f"*NODE PRINT, NSET=NALL, FREQUENCY={every}",
        "U",
        "*END STEP",
    ]) + "\n"


def myofem_bar_scene(mesh_file, duration, rtol, atol):
    return "\n".join([
        "# the bar of tools/work_precision.py's CalculiX comparison",
        "[mesh]", f'file = "{mesh_file}"',
        "[material]", 'model = "linear"', f"youngs_modulus = {CCX_E!r}", f"poisson_ratio = {CCX_NU!r}",
        f"density = {CCX_RHO!r}",
        "[gravity]", f"acceleration = [0.0, {-CCX_G!r}, 0.0]",
        "[damping]", f"mass = {CCX_ALPHA!r}", f"stiffness = {CCX_BETA!r}",
        "[[fixed]]", 'nset = "FIX"',
        "[simulation]", f"duration = {duration!r}", f"output_interval = {CCX_INTERVAL!r}",
        f"rtol = {rtol!r}", f"atol = {atol!r}", 'method = "bdf"', 'linear_solver = "reduced"',
        "max_num_steps = 10000000",
    ]) + "\n"


def parse_dat_series(path, n_nodes):
    """(times, u (rows, nodes, 3)) from every 'displacements' block of a .dat."""
    times, blocks = [], []
    current = None
    with open(path) as f:
        for line in f:
            m = re.search(r"displacements \(vx,vy,vz\).*time\s+([-+0-9.Ee]+)", line)
            if m:
                times.append(float(m.group(1)))
                current = np.full((n_nodes, 3), np.nan)
                blocks.append(current)
                continue
            if current is not None:
                parts = line.split()
                if len(parts) == 4 and parts[0].isdigit():
                    current[int(parts[0]) - 1] = [float(v) for v in parts[1:]]
    u = np.array(blocks)
    if u.size == 0 or np.isnan(u).any():
        raise SystemExit(f"error: {path}: missing displacements")
    return np.array(times), u


def run_ccx_case(ccx, workdir, mesh, mesh_file, dt, duration, alpha_hht, repeats, timeout):
    """(median wall s, median CPU s, output times, u) of ccx at increment dt, or Nones on a timeout."""
    job = f"{mesh.name}_dt{dt:.3e}".replace(".", "p").replace("+", "").replace("-", "m")
    (Path(workdir) / f"{job}.inp").write_text(ccx_deck(mesh, mesh_file, dt, duration, alpha_hht))
    walls, cpus = [], []
    for _ in range(max(repeats, 1)):
        if walls and cpus[0] > LONG_RUN_CPU_S:
            break
        res, wall, cpu = timed_run([ccx, "-i", job], timeout, cwd=workdir)
        if res is None:
            return None, None, None, None
        if res.returncode != 0 or "*ERROR" in res.stdout:
            sys.stderr.write(res.stdout[-2000:])
            raise SystemExit(f"error: ccx failed on {job}.inp")
        walls.append(wall)
        cpus.append(cpu)
    times, u = parse_dat_series(Path(workdir) / f"{job}.dat", len(mesh.coords))
    return statistics.median(walls), statistics.median(cpus), times, u


def compare_at_times(times, u, ref_times, ref_u, scale):
    index = {round(t / CCX_INTERVAL): i for i, t in enumerate(ref_times)}
    err = 0.0
    for t, ut in zip(times, u):
        k = round(t / CCX_INTERVAL)
        if abs(t - k * CCX_INTERVAL) > 1e-9 or k not in index:
            raise SystemExit(f"error: output time {t} is not on the reference grid")
        err = max(err, np.linalg.norm(ut - ref_u[index[k]], axis=1).max())
    return err / scale


def interpolate_time(points, error):
    """Wall time at `error` by log-log interpolation of (error, wall) points, or None
    when `error` lies outside the measured errors."""
    pts = sorted((e, w) for e, w in points if e > 0)
    if len(pts) < 2 or not (pts[0][0] <= error <= pts[-1][0]):
        return None
    return float(np.exp(np.interp(math.log(error), [math.log(p[0]) for p in pts], [math.log(p[1]) for p in pts])))


def cheapest_time(points, error):
    """The least time of the runs at least as accurate as `error` (no
    interpolation), or None when none is. myofem's error is not monotone in
    rtol at loose tolerances (on the 783-DOF bar rtol 3e-2 lands at 7e-2 and
    rtol 1e-2 at 1.5e-3): a user after an error takes the cheapest run that
    reaches it."""
    times = [w for e, w in points if 0 < e <= error]
    return min(times) if times else None


def run_ccx_comparison(args, workdir):
    rows, ratio_rows = [], []
    if not shutil.which(args.ccx):
        print(f"\n== ccx: {args.ccx} not found, skipped")
        return rows, ratio_rows
    # (bricks, seconds of motion, ccx increments per output interval, extra finer ccx check)
    cases = [((2, 2, 8), 0.3, [1, 2, 4, 8] if args.quick else [1, 2, 4, 8, 16], 16 if args.quick else 32),
             ((4, 4, 16), 0.1, [1, 2, 4, 8] if args.quick else [1, 2, 4, 8, 16], 0)]
    if args.ccx_meshes:
        cases = [c for c in cases if "x".join(map(str, c[0])) in args.ccx_meshes.split(",")]
    # myofem meets ccx's errors (1e-1 .. 1e-3 at these increments) at loose tolerances
    rtols = [3e-1, 1e-1, 1e-2, 1e-3, 1e-5] if args.quick else [3e-1, 1e-1, 3e-2, 1e-2, 3e-3, 1e-3, 1e-4, 1e-5, 1e-6]
    for n, duration, subdivisions, check in cases:
        mesh = box_mesh(n)
        mesh_file = f"{mesh.name}_mesh.inp"
        (Path(workdir) / mesh_file).write_text(ccx_reference.mesh_file_text(mesh))
        dofs = 3 * len(mesh.coords)
        print(f"\n== ccx comparison: {mesh.name}, {dofs} DOF, {duration} s of motion; "
              "wall and CPU time: median of the runs")

        def myofem_run(rtol, repeats, nodal=True, timeout=args.timeout):
            path = Path(workdir) / f"{mesh.name}_myofem_{rtol:g}.toml"
            path.write_text(myofem_bar_scene(str(Path(workdir) / mesh_file), duration, rtol, rtol * 1e-2))
            return run_simulate(args.myofem, path, workdir, repeats, timeout, nodal)

        ref = myofem_run(CCX_REFERENCE_RTOL, 0, timeout=args.ref_timeout)
        if ref.status != "ok":
            raise SystemExit(f"error: myofem reference failed: {ref.message}")
        scale = np.linalg.norm(ref.u, axis=2).max()
        print(f"   shared reference: myofem rtol {CCX_REFERENCE_RTOL:g}, {ref.steps} steps; max |u| = {scale:.5g} cm")
        if check:
            # the shared reference checked against ccx at a much smaller increment
            dt = CCX_INTERVAL / check
            _, _, t_fine, u_fine = run_ccx_case(args.ccx, workdir, mesh, mesh_file, dt, duration, 0.0, 1,
                                                args.ref_timeout)
            agreement = compare_at_times(t_fine, u_fine, ref.times, ref.u, scale)
            print(f"   check: ccx at dt = {dt:.3g} s differs from it by {agreement:.2e} of max |u| "
                  "(ccx's own error at that increment, and its 7-digit print)")
        points = {"ccx": [], "myofem": []}
        for k in subdivisions:
            dt = CCX_INTERVAL / k
            wall, cpu, t, u = run_ccx_case(args.ccx, workdir, mesh, mesh_file, dt, duration, 0.0, args.repeats,
                                           args.timeout)
            if wall is None:
                print(f"   ccx     dt   {dt:9.3e}: timeout")
                continue
            err = compare_at_times(t, u, ref.times, ref.u, scale)
            rows.append({"mesh": mesh.name, "dofs": dofs, "program": "ccx", "setting": f"dt={dt:.4g}",
                         "increments": round(duration / dt), "wall_s": wall, "cpu_s": cpu, "error": err})
            points["ccx"].append((err, wall, cpu))
            print(f"   ccx     dt   {dt:9.3e} {round(duration / dt):>6} incr {wall * 1000:10.1f} ms wall "
                  f"{cpu * 1000:10.1f} ms cpu  error {err:.2e}", flush=True)
        for rtol in rtols:
            run = myofem_run(rtol, args.repeats)
            if run.status != "ok":
                print(f"   myofem rtol {rtol:g}: {run.status} {run.message}")
                continue
            err, _, _ = trajectory_error(run, ref, 0.0)
            wall, cpu = statistics.median(run.walls), statistics.median(run.cpus)
            rows.append({"mesh": mesh.name, "dofs": dofs, "program": "myofem", "setting": f"rtol={rtol:g}",
                         "increments": run.steps, "wall_s": wall, "cpu_s": cpu, "error": err})
            points["myofem"].append((err, wall, cpu))
            print(f"   myofem  rtol {rtol:9.0e} {run.steps:>6} step {wall * 1000:10.1f} ms wall "
                  f"{cpu * 1000:10.1f} ms cpu  error {err:.2e}", flush=True)
        for level in (1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 1e-5):
            row = {"mesh": mesh.name, "dofs": dofs, "error": level}
            for kind, column in (("wall", 1), ("cpu", 2)):
                w_ccx = interpolate_time([(p[0], p[column]) for p in points["ccx"]], level)
                w_my = interpolate_time([(p[0], p[column]) for p in points["myofem"]], level)
                row[f"ccx_{kind}_s"] = w_ccx if w_ccx else ""
                row[f"myofem_{kind}_s"] = w_my if w_my else ""
                row[f"{kind}_ratio"] = (w_ccx / w_my) if (w_ccx and w_my) else ""
            c_ccx = cheapest_time([(p[0], p[1]) for p in points["ccx"]], level)
            c_my = cheapest_time([(p[0], p[1]) for p in points["myofem"]], level)
            row["ccx_cheapest_wall_s"] = c_ccx if c_ccx else ""
            row["myofem_cheapest_wall_s"] = c_my if c_my else ""
            row["cheapest_wall_ratio"] = (c_ccx / c_my) if (c_ccx and c_my) else ""
            ratio_rows.append(row)
        plot_ccx(args, mesh, points)
    return rows, ratio_rows


# ---------------------------------------------------------------------------
# output
# ---------------------------------------------------------------------------

def write_csv(path, rows):
    if not rows:
        return
    fields = list(dict.fromkeys(key for row in rows for key in row))  # every row's keys, first seen first
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=fields, restval="")
        writer.writeheader()
        writer.writerows(rows)
    print(f"wrote {path}")


def plot_families(args, rows):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    order = [f.name for f in FAMILIES] + [f"reduced_{f.name}" for f in FAMILIES]
    families = sorted({r["family"] for r in rows}, key=order.index)
    if not families:
        return
    fig, axes = plt.subplots(1, len(families), figsize=(5 * len(families), 4.2), squeeze=False)
    for ax, name in zip(axes[0], families):
        curves = {}
        for r in rows:
            if r["family"] == name and r["status"] == "ok":
                curves.setdefault(f"{r['solver']} {r['mesh']} ({r['dofs']} DOF)", []).append((r["error"], r["cpu_s"]))
        for label, pts in curves.items():
            pts.sort()
            ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=label)
        ax.set_title(name)
        ax.set_xlabel("error (max of |u - u_ref| / max |u_ref|, |F - F_ref| / F0)")
        ax.set_ylabel("CPU time, s (median)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    path = Path(args.out) / "work_precision.png"
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


def plot_ccx(args, mesh, points):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    path = Path(args.out) / f"ccx_work_precision_{mesh.name}.png"
    fig, ax = plt.subplots(figsize=(5.5, 4.2))
    for label, pts in points.items():
        pts = sorted(pts)
        if pts:
            ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=f"{label} wall")
            ax.loglog([p[0] for p in pts], [p[2] for p in pts], "x--", label=f"{label} CPU")
    ax.set_title(f"{mesh.name} ({3 * len(mesh.coords)} DOF): ccx *DYNAMIC vs myofem")
    ax.set_xlabel("error (max |u - u_ref| / max |u_ref|)")
    ax.set_ylabel("time, s (median): wall o-, CPU x--")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--myofem", default=str(ROOT / "build/src/app/myofem"))
    parser.add_argument("--ccx", default="ccx")
    parser.add_argument("--out", default=str(ROOT / "out/work_precision"))
    parser.add_argument("--quick", action="store_true", help="fewer tolerances and increments, 1 repeat")
    parser.add_argument("--repeats", type=int, default=0, help="runs per wall time (default 3, --quick 1)")
    parser.add_argument("--timeout", type=float, default=120.0,
                        help="CPU s per run (wall limit: 20x that); Adams runs get 20 s at most")
    parser.add_argument("--ref-timeout", type=float, default=600.0, help="CPU s per reference run")
    parser.add_argument("--only", default="",
                        help="comma-separated family names, 'reduced' or reduced_<family>, and/or 'ccx'")
    parser.add_argument("--solvers", default="",
                        help="comma-separated solver choices of the full ladders to run (default: each family's)")
    parser.add_argument("--ccx-meshes", default="", help="comma-separated bar meshes for ccx: 2x2x8,4x4x16 (default both)")
    args = parser.parse_args()
    args.repeats = args.repeats or (1 if args.quick else 3)
    args.solvers = [x for x in args.solvers.split(",") if x]
    if not Path(args.myofem).exists():
        raise SystemExit(f"error: {args.myofem} not found (build it: cmake --build build --target myofem)")
    Path(args.out).mkdir(parents=True, exist_ok=True)
    only = {s for s in args.only.split(",") if s}
    families = [f for f in FAMILIES if not only or f.name in only]
    reduced_families = [f for f in FAMILIES if f.reduced and ("reduced" in only or f"reduced_{f.name}" in only)]
    with tempfile.TemporaryDirectory(prefix="myofem_wp_") as workdir:
        print(FAMILY_HEADER)
        rows = run_families(args, families, workdir, reduced_families)
        write_csv(Path(args.out) / "work_precision.csv", rows)
        if rows:
            plot_families(args, rows)
        if not only or "ccx" in only:
            ccx_rows, ratio_rows = run_ccx_comparison(args, workdir)
            write_csv(Path(args.out) / "ccx_comparison.csv", ccx_rows)
            write_csv(Path(args.out) / "ccx_equal_error.csv", ratio_rows)
            if ratio_rows:
                print("\n   time at equal error (log-log interpolation), ccx / myofem;"
                      " cheapest: the least wall time of a run at least that accurate")
                print(f"   {'mesh':<12} {'dofs':>6} {'error':>8} {'ccx_wall':>10} {'my_wall':>10} {'ratio':>7} "
                      f"{'ccx_cpu':>10} {'my_cpu':>10} {'ratio':>7} {'cheapest: ccx':>14} {'myofem':>8} {'ratio':>7}")
                for r in ratio_rows:
                    cheapest = (f" {r['ccx_cheapest_wall_s']:>13.3f}s {r['myofem_cheapest_wall_s']:>7.3f}s "
                                f"{r['cheapest_wall_ratio']:>7.1f}" if r["cheapest_wall_ratio"] != "" else "")
                    if r["wall_ratio"] == "":
                        print(f"   {r['mesh']:<12} {r['dofs']:>6} {r['error']:>8.0e}   (outside a measured range)")
                    else:
                        print(f"   {r['mesh']:<12} {r['dofs']:>6} {r['error']:>8.0e} {r['ccx_wall_s']:>9.3f}s "
                              f"{r['myofem_wall_s']:>9.3f}s {r['wall_ratio']:>7.1f} {r['ccx_cpu_s']:>9.3f}s "
                              f"{r['myofem_cpu_s']:>9.3f}s {r['cpu_ratio']:>7.1f}" + cheapest)


if __name__ == "__main__":
    main()
