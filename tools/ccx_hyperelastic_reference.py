#!/usr/bin/python3
"""Make the CalculiX large-deformation neo-Hookean references for myofem.

Problems (C3D20, 3x3x3 Gauss, *HYPERELASTIC, NEO HOOKE with C10 = mu/2,
D1 = 2/kappa from E and nu; static, *STEP, NLGEOM, dead loads):

  bar    1 x 1 x 4 cm (x, y, z) in 1 x 1 x 4 bricks, E = 1000 dyne/cm^2,
         nu = 0.45, clamped at z = 0 (FIX: all dofs), *CLOAD on each of the 8
         TIP nodes (z = 4) of (-1.0, 0.3, 0) dyne: max |u| is about 1.74 cm
         and the end face turns by about 34 degrees;
  block  1 x 1 x 1 cm in 2 x 2 x 2 bricks, E = 1000, nu = 0.3, bottom (BOTTOM,
         z = 0) clamped, top (TOP, z = 1) displaced by uz = -0.35 cm and
         ux = +0.15 cm with uy free: 35 % compression plus shear, barrelling.

It writes into the output folder (default tests/data/ccx_hyperelastic):

  <name>_mesh.inp   *NODE, *ELEMENT TYPE=C3D20 ELSET=EALL, the node sets
  <name>.inp        the ccx deck (*INCLUDE of the mesh)
  <name>.dat        ccx's printed output (all increments; 7 significant digits)
  <name>.csv        node,ux,uy,uz of the last increment (time 1.0), cm
  README.md         what was run and how ccx converged

Convergence: ccx's default field tolerances (residual 0.5 % of the mean force)
are too loose for a 1e-5 comparison, so the deck tightens them with
*CONTROLS, PARAMETERS=FIELD; the final increment's residual is then far below
the 7-digit print rounding. The hyperelastic answer does not depend on the
increments (no path dependence, no bifurcation on these problems).

Run from the repository root:  /usr/bin/python3 tools/ccx_hyperelastic_reference.py
Deterministic: ccx runs single-threaded on fixed decks.
"""

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "CCX_NPROC_STIFFNESS",
             "CCX_NPROC_EQUATION_SOLVER", "CCX_NPROC_RESULTS", "NUMBER_OF_CPUS"):
    os.environ[_var] = "1"

import argparse
import re
import shutil
import subprocess
import sys
import tempfile

# C3D20 natural coordinates (CalculiX/Abaqus order)
CORNERS = [(-1, -1, -1), (1, -1, -1), (1, 1, -1), (-1, 1, -1),
           (-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]
EDGES = [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4),
         (0, 4), (1, 5), (2, 6), (3, 7)]
NATURAL = CORNERS + [tuple((CORNERS[a][d] + CORNERS[b][d]) // 2 for d in range(3))
                     for a, b in EDGES]


def box_mesh(size, n):
    """Structured C3D20 box [0, size], n bricks; the node order of myofem's
    generate_box (half-step grid, x fastest, ids from 1)."""
    ids, coords = {}, []
    for k in range(2 * n[2] + 1):
        for j in range(2 * n[1] + 1):
            for i in range(2 * n[0] + 1):
                if i % 2 + j % 2 + k % 2 > 1:
                    continue
                ids[(i, j, k)] = len(coords) + 1
                coords.append(tuple(size[d] * (i, j, k)[d] / (2 * n[d]) for d in range(3)))
    elements = []
    for ez in range(n[2]):
        for ey in range(n[1]):
            for ex in range(n[0]):
                elements.append([ids[(2 * ex + 1 + c[0], 2 * ey + 1 + c[1], 2 * ez + 1 + c[2])]
                                 for c in NATURAL])
    zmin = sorted(v for (i, j, k), v in ids.items() if k == 0)
    zmax = sorted(v for (i, j, k), v in ids.items() if k == 2 * n[2])
    return coords, elements, zmin, zmax


def num(v):
    """A number as ccx reads it (ccx reads at most 20 characters of a field)."""
    text = repr(float(v))
    if len(text) > 20:
        text = f"{v:.14g}"
    return text


def neo_hooke(e, nu):
    mu = e / (2 * (1 + nu))
    kappa = e / (3 * (1 - 2 * nu))
    return mu / 2, 2 / kappa


def mesh_text(name, coords, elements, sets):
    lines = [f"** {name}: C3D20 mesh (tools/ccx_hyperelastic_reference.py)", "*NODE"]
    lines += [f"{i + 1}, {num(x)}, {num(y)}, {num(z)}" for i, (x, y, z) in enumerate(coords)]
    lines.append("*ELEMENT, TYPE=C3D20, ELSET=EALL")
    for e, conn in enumerate(elements):
        lines.append(f"{e + 1}, " + ", ".join(str(v) for v in conn[:15]) + ",")
        lines.append(", ".join(str(v) for v in conn[15:]))
    for set_name, members in sets.items():
        lines.append(f"*NSET, NSET={set_name}")
        for start in range(0, len(members), 10):
            lines.append(", ".join(str(v) for v in members[start:start + 10]))
    return "\n".join(lines) + "\n"


def deck_text(name, n_nodes, e, nu, boundary, loads):
    c10, d1 = neo_hooke(e, nu)
    lines = [f"** {name}: neo-Hookean, NLGEOM static (tools/ccx_hyperelastic_reference.py)",
             f"** E = {e}, nu = {nu}: C10 = mu/2, D1 = 2/kappa",
             f"*INCLUDE, INPUT={name}_mesh.inp",
             "*NSET, NSET=NALL, GENERATE", f"1, {n_nodes}, 1",
             "*MATERIAL, NAME=MAT", "*HYPERELASTIC, NEO HOOKE", f"{num(c10)}, {num(d1)}",
             "*SOLID SECTION, ELSET=EALL, MATERIAL=MAT",
             "*STEP, NLGEOM, INC=1000",
             "*STATIC", "0.1, 1.0, 1e-5, 0.1",
             "*CONTROLS, PARAMETERS=FIELD", "1e-10, 1e-10",
             "*BOUNDARY"]
    lines += boundary
    if loads:
        lines.append("*CLOAD")
        lines += loads
    lines += ["*NODE PRINT, NSET=NALL", "U", "*END STEP"]
    return "\n".join(lines) + "\n"


def problems():
    coords, elements, zmin, zmax = box_mesh((1.0, 1.0, 4.0), (1, 1, 4))
    bar = dict(name="bar", coords=coords, elements=elements, sets={"FIX": zmin, "TIP": zmax},
               e=1000.0, nu=0.45, boundary=["FIX, 1, 3"],
               loads=["TIP, 1, -1.0", "TIP, 2, 0.3"])
    coords, elements, zmin, zmax = box_mesh((1.0, 1.0, 1.0), (2, 2, 2))
    block = dict(name="block", coords=coords, elements=elements,
                 sets={"BOTTOM": zmin, "TOP": zmax}, e=1000.0, nu=0.3,
                 boundary=["BOTTOM, 1, 3", "TOP, 1, 1, 0.15", "TOP, 3, 3, -0.35"], loads=[])
    return [bar, block]


def last_displacements(dat_text, n_nodes):
    """The last 'displacements' block of a .dat: {node: (ux, uy, uz)} and its time."""
    blocks = re.split(r"\n\s*displacements \(vx,vy,vz\) for set NALL and time\s+", dat_text)
    if len(blocks) < 2:
        raise SystemExit("error: no displacement block in the .dat")
    body = blocks[-1]
    time = float(body.split()[0])
    values = {}
    for line in body.splitlines()[1:]:
        parts = line.split()
        if len(parts) == 4:
            values[int(parts[0])] = tuple(float(v) for v in parts[1:])
    if len(values) != n_nodes:
        raise SystemExit(f"error: {len(values)} nodes in the last block, expected {n_nodes}")
    return time, values


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", default=os.path.join(here, "..", "tests", "data", "ccx_hyperelastic"))
    parser.add_argument("--ccx", default=shutil.which("ccx") or "/usr/bin/ccx")
    args = parser.parse_args()
    out = os.path.normpath(args.out)
    os.makedirs(out, exist_ok=True)
    version = " ".join(subprocess.run([args.ccx, "-v"], capture_output=True, text=True).stdout.split())
    log = [f"ccx: {version}"]
    for p in problems():
        name, n_nodes = p["name"], len(p["coords"])
        files = {f"{name}_mesh.inp": mesh_text(name, p["coords"], p["elements"], p["sets"]),
                 f"{name}.inp": deck_text(name, n_nodes, p["e"], p["nu"], p["boundary"], p["loads"])}
        with tempfile.TemporaryDirectory(prefix=f"ccx_hyper_{name}_") as work:
            for fname, text in files.items():
                with open(os.path.join(work, fname), "w", newline="\n") as f:
                    f.write(text)
            run = subprocess.run([args.ccx, "-i", name], cwd=work, capture_output=True, text=True)
            if run.returncode != 0 or "Job finished" not in run.stdout:
                sys.stdout.write(run.stdout[-3000:])
                raise SystemExit(f"error: ccx failed on {name}")
            increments = len(re.findall(r"increment\s+\d+ attempt", run.stdout))
            iterations = len(re.findall(r"iteration\s+\d+", run.stdout))
            with open(os.path.join(work, f"{name}.dat")) as f:
                files[f"{name}.dat"] = f.read()
        time, values = last_displacements(files[f"{name}.dat"], n_nodes)
        if abs(time - 1.0) > 1e-12:
            raise SystemExit(f"error: {name}: last increment at time {time}, not 1.0")
        rows = ["node,ux,uy,uz"] + [f"{i},{v[0]:.6e},{v[1]:.6e},{v[2]:.6e}"
                                    for i, v in sorted(values.items())]
        files[f"{name}.csv"] = "\n".join(rows) + "\n"
        umax = max(sum(c * c for c in v) ** 0.5 for v in values.values())
        c10, d1 = neo_hooke(p["e"], p["nu"])
        log.append(f"{name}: {n_nodes} nodes, {len(p['elements'])} C3D20; E = {p['e']}, "
                   f"nu = {p['nu']} (C10 = {num(c10)}, D1 = {num(d1)}); "
                   f"{increments} increments, {iterations} iterations; max |u| = {umax:.6g} cm")
        for fname, text in files.items():
            with open(os.path.join(out, fname), "w", newline="\n") as f:
                f.write(text)
    readme = ("# CalculiX neo-Hookean (NLGEOM) references\n\n"
              "Made by `tools/ccx_hyperelastic_reference.py` (see its docstring for the\n"
              "problems); read by `tests/fem/test_nonlinear_elasticity.cpp`, which solves\n"
              "the same static problems with its own Newton loop. Per problem `<name>`:\n"
              "`<name>_mesh.inp` (mesh), `<name>.inp` (ccx deck), `<name>.dat` (ccx output,\n"
              "7 digits), `<name>.csv` (node,ux,uy,uz at time 1.0, cm).\n\nThe run that made them:\n\n```\n"
              + "\n".join(log) + "\n```\n")
    with open(os.path.join(out, "README.md"), "w", newline="\n") as f:
        f.write(readme)
    print("\n".join(log))
    return 0


if __name__ == "__main__":
    sys.exit(main())
