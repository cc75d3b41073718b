#!/usr/bin/python3
"""Make the CalculiX reference results that myofem's element tests compare against.

What it does
------------
For two 20-node-hexahedron (C3D20) meshes

  block   a straight bar 1 x 1.2 x 6 cm (x, y, z) in 2 x 2 x 6 bricks, E = 1000
          dyne/cm^2, nu = 0.49 (the paper's muscle), fixed at z = 0;
  curved  a quarter-annulus bar (axis: arc of radius 8 cm in the x-z plane,
          cross-section 1.5 cm radial x 1 cm in y) in 2 x 2 x 8 bricks with
          curved edges and seeded pseudo-random node perturbations, so the
          elements are non-affine; E = 2e5 dyne/cm^2, nu = 0.3; fixed at z = 0,

it writes, into the output folder (default tests/data/ccx):

  <name>_mesh.inp       *NODE, *ELEMENT (TYPE=C3D20, ELSET=EALL), *NSET FIX/TIP;
                        the file myofem reads
  <name>_static.inp     ccx deck: *INCLUDE of the mesh, material, *STATIC step with
                        *BOUNDARY FIX, gravity (*DLOAD GRAV) and *CLOAD on TIP
  <name>_modes.inp      ccx deck: same model, *FREQUENCY step, lowest 10 modes
  <name>_matrix.inp     ccx deck: same model, *FREQUENCY, SOLVER=MATRIXSTORAGE
                        (writes K and M; see Precision)
  <name>_static.dat     ccx's own .dat output of the static deck (7 digits)
  <name>_modes.dat      ccx's own .dat output of the frequency deck
  <name>_static.csv     node,ux,uy,uz  (node = id in the mesh file, cm)
  <name>_modes.csv      mode,frequency_hz  (lowest 10)
  <name>_static.toml    myofem scene describing exactly the static deck
  <name>_modes.toml     myofem scene describing exactly the frequency deck

Precision
---------
ccx prints *NODE PRINT displacements with Fortran format E13.6 (d.dddddd) and
the eigenvalue table with E14.7 (0.ddddddd): 7 significant digits either way,
a rounding error of up to 5e-7 of each value.  That is too coarse for a 1e-6
comparison with margin, so the CSVs come from ccx's own assembled matrices:
`*FREQUENCY, SOLVER=MATRIXSTORAGE` (the <name>_matrix.inp deck; no *BOUNDARY,
so the matrices are those of the unconstrained model) makes ccx write K and M
to <job>.sti / <job>.mas with format %20.13e (14 significant digits), with the
row -> node.direction map in <job>.dof, and stop.  The tool then removes the
FIX dofs and solves, in double precision,

    K_ff u_f = (M a)_f + tip loads      (a = the gravity acceleration at every
                                         node; M a over *all* nodes, because
                                         the free-fixed block of M contributes)
    K_ff phi = w^2 M_ff phi             (dense LAPACK, scipy.linalg.eigh)

For a consistent mass matrix M a is ccx's GRAV load vector (the shape
functions sum to one and both use the same 3x3x3 rule).  Before anything is
written both results must agree with ccx's own printed .dat values to within
their print rounding (plus 1e-7 for ccx's SPOOLES / ARPACK solver error);
the effect of the matrices' 14-digit rounding is measured by re-solving with
randomly perturbed entries (a few 1e-9 of max |u|, see the README the tool
writes).  The tool also assembles K and M with a textbook C3D20 element
(3x3x3 Gauss rule, isotropic Hooke, consistent mass) and reports how far
ccx's matrices are from it: about 1e-14, i.e. ccx 2.20 uses C3D20 as it is,
with no expansion, reduced integration or incompatible modes.

Two ccx traps met on the way: ccx reads only the first 20 characters of every
number in a deck (2.500000000000000e-01 is silently read as 2.5), so
coordinates are written with at most 14 significant digits (fmt() refuses
anything longer); and a *FREQUENCY step after a *STATIC step in one deck is
the plain eigenproblem (same frequencies as alone), but with
*STEP, PERTURBATION it includes the static stress stiffness, hence the
separate decks.

Run it from the repository root with the numpy interpreter:

    /usr/bin/python3 tools/ccx_reference.py [--out tests/data/ccx] [--ccx /usr/bin/ccx]

It is deterministic: same input, same files, byte for byte (ccx and numpy are
run single-threaded; the perturbation uses a fixed seed of Python's random).
"""

import os

# Single-threaded BLAS/LAPACK and ccx so that every run gives the same bits.
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS",
             "CCX_NPROC_STIFFNESS", "CCX_NPROC_EQUATION_SOLVER",
             "CCX_NPROC_RESULTS", "NUMBER_OF_CPUS"):
    os.environ[_var] = "1"

import argparse
import math
import random
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field

import numpy as np

# ---------------------------------------------------------------------------
# C3D20 element topology (CalculiX / Abaqus node order)
# ---------------------------------------------------------------------------

# natural coordinates of the 8 corner nodes
C3D20_CORNERS = [(-1, -1, -1), (1, -1, -1), (1, 1, -1), (-1, 1, -1),
                 (-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]
# corner pairs (0-based) of the edges carrying mid-edge nodes 9..20
C3D20_EDGES = [(0, 1), (1, 2), (2, 3), (3, 0),
               (4, 5), (5, 6), (6, 7), (7, 4),
               (0, 4), (1, 5), (2, 6), (3, 7)]
C3D20_NATURAL = np.array(
    C3D20_CORNERS
    + [tuple((C3D20_CORNERS[a][d] + C3D20_CORNERS[b][d]) // 2 for d in range(3))
       for a, b in C3D20_EDGES], dtype=float)


def shape_derivatives(xi):
    """Serendipity 20-node shape functions N (20,) and dN/dxi (20, 3) at xi."""
    x, y, z = xi
    N = np.empty(20)
    dN = np.empty((20, 3))
    for i, (a, b, c) in enumerate(C3D20_NATURAL):
        if i < 8:
            fx, fy, fz = 1 + a * x, 1 + b * y, 1 + c * z
            s = a * x + b * y + c * z - 2
            N[i] = fx * fy * fz * s / 8
            dN[i, 0] = a * fy * fz * (s + fx) / 8
            dN[i, 1] = b * fx * fz * (s + fy) / 8
            dN[i, 2] = c * fx * fy * (s + fz) / 8
        else:
            # one natural coordinate of a mid-edge node is 0: that is the edge axis
            if a == 0:
                g, dg = 1 - x * x, -2 * x
                p, q = 1 + b * y, 1 + c * z
                N[i] = g * p * q / 4
                dN[i] = (dg * p * q / 4, g * b * q / 4, g * p * c / 4)
            elif b == 0:
                g, dg = 1 - y * y, -2 * y
                p, q = 1 + a * x, 1 + c * z
                N[i] = g * p * q / 4
                dN[i] = (g * a * q / 4, dg * p * q / 4, g * p * c / 4)
            else:
                g, dg = 1 - z * z, -2 * z
                p, q = 1 + a * x, 1 + b * y
                N[i] = g * p * q / 4
                dN[i] = (g * a * q / 4, g * p * b / 4, dg * p * q / 4)
    return N, dN


GAUSS3_POINTS = (-math.sqrt(0.6), 0.0, math.sqrt(0.6))
GAUSS3_WEIGHTS = (5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0)


def gauss27():
    """3x3x3 Gauss rule: list of (xi (3,), weight)."""
    return [(np.array((GAUSS3_POINTS[i], GAUSS3_POINTS[j], GAUSS3_POINTS[k])),
             GAUSS3_WEIGHTS[i] * GAUSS3_WEIGHTS[j] * GAUSS3_WEIGHTS[k])
            for k in range(3) for j in range(3) for i in range(3)]


# ---------------------------------------------------------------------------
# Meshes
# ---------------------------------------------------------------------------

@dataclass
class Mesh:
    name: str
    coords: np.ndarray                 # (N, 3); node id = row + 1
    elements: np.ndarray               # (E, 20) node ids, C3D20 order
    nsets: dict = field(default_factory=dict)   # name -> sorted list of node ids


def snap(v):
    """A coordinate as it is written to the mesh file: 14 significant digits,
    0 for |v| < 1e-12 (ccx reads at most 20 characters of a number, see
    field())."""
    return 0.0 if abs(v) < 1e-12 else float(f"{v:.14g}")


def structured_c3d20(name, n, mapping, perturb=None):
    """Structured C3D20 mesh of n = (nx, ny, nz) bricks.

    Nodes live on a doubled logical grid (I, J, K), 0 <= I <= 2 nx etc.: corner
    nodes have all indices even, mid-edge nodes exactly one odd; face and body
    centres (two or three odd) do not exist.  mapping(s, t, u) takes logical
    coordinates s = I/2 in [0, nx] (etc.) to x, y, z; perturb(I, J, K) returns an
    offset of (s, t, u) or None.  Element natural axes xi, eta, zeta follow
    s, t, u, so a mapping with positive Jacobian gives right-handed elements.
    Nodes are numbered with I fastest, K slowest; elements with ex fastest.
    FIX = the nodes at K = 0, TIP = the nodes at K = 2 nz.
    """
    nx, ny, nz = n
    ids = {}
    logical = []
    for K in range(2 * nz + 1):
        for J in range(2 * ny + 1):
            for I in range(2 * nx + 1):
                if I % 2 + J % 2 + K % 2 > 1:
                    continue
                logical.append((I, J, K))
                ids[(I, J, K)] = len(logical)

    params = {}
    for ijk in logical:
        p = np.array(ijk, dtype=float) / 2
        if perturb is not None:
            d = perturb(*ijk)
            if d is not None:
                p = p + d
        params[ijk] = p
    coords = np.array([[snap(v) for v in mapping(*params[ijk])] for ijk in logical])

    elements = []
    for ez in range(nz):
        for ey in range(ny):
            for ex in range(nx):
                base = np.array((2 * ex, 2 * ey, 2 * ez))
                conn = [ids[tuple(int(v) for v in base + (C3D20_NATURAL[i] + 1))]
                        for i in range(20)]
                elements.append(conn)

    fix = [ids[ijk] for ijk in logical if ijk[2] == 0]
    tip = [ids[ijk] for ijk in logical if ijk[2] == 2 * nz]
    return Mesh(name, coords, np.array(elements, dtype=int),
                {"FIX": sorted(fix), "TIP": sorted(tip)})


def block_mesh():
    """Straight 1 x 1.2 x 6 cm block, 2 x 2 x 6 bricks, axis along z."""
    n = (2, 2, 6)
    size = (1.0, 1.2, 6.0)
    return structured_c3d20(
        "block", n,
        lambda s, t, u: (size[0] * s / n[0], size[1] * t / n[1], size[2] * u / n[2]))


CURVED_RADIUS = 8.0          # cm, radius of the bar's axis
CURVED_WIDTH = 1.5           # cm, radial extent of the cross-section
CURVED_THICKNESS = 1.0       # cm, extent in y
CURVED_ANGLE = math.pi / 2   # the bar sweeps a quarter circle
CURVED_SEED = 1992           # Chen & Zeltzer's year
CURVED_CORNER_AMPL = 0.10    # corner perturbation, fraction of the element size
CURVED_MID_AMPL = 0.05       # extra mid-edge perturbation, fraction of element size


def curved_mesh():
    """Quarter-annulus bar, 2 x 2 x 8 bricks, curved edges and perturbed nodes.

    Logical s -> radial offset a, t -> y, u -> angle theta;
    x = (R + a) cos theta, y = b, z = (R + a) sin theta.  The bar starts in the
    plane z = 0 (fixed end, axis along +z there) and ends in the plane x = 0.
    Every mid-edge node is mapped through the same curved map, so edges along
    the axis are arcs.  Node parameters are perturbed with a seeded generator:
    corners by up to +-10% of the element size, mid-edge nodes by the mean of
    their two corners' offsets plus up to +-5% of their own.  A node is never
    moved off a boundary face of the bar (only tangentially on it), so the
    bar's outer surfaces and its two planar end faces stay exact.
    """
    n = (2, 2, 8)
    rng = random.Random(CURVED_SEED)
    limit = (2 * n[0], 2 * n[1], 2 * n[2])

    corner_offset = {}

    def own_offset(ijk, ampl):
        d = np.zeros(3)
        for axis in range(3):
            value = rng.uniform(-ampl, ampl)      # always draw: fixed sequence
            if 0 < ijk[axis] < limit[axis]:
                d[axis] = value
        return d

    # draw corner offsets first, in node order, then mid-edge offsets
    order = [(I, J, K) for K in range(limit[2] + 1) for J in range(limit[1] + 1)
             for I in range(limit[0] + 1)]
    for ijk in order:
        if all(v % 2 == 0 for v in ijk):
            corner_offset[ijk] = own_offset(ijk, CURVED_CORNER_AMPL)
    mid_offset = {}
    for ijk in order:
        odd = [axis for axis in range(3) if ijk[axis] % 2 == 1]
        if len(odd) == 1:
            axis = odd[0]
            lo = list(ijk); lo[axis] -= 1
            hi = list(ijk); hi[axis] += 1
            mean = 0.5 * (corner_offset[tuple(lo)] + corner_offset[tuple(hi)])
            mid_offset[ijk] = mean + own_offset(ijk, CURVED_MID_AMPL)

    def perturb(I, J, K):
        ijk = (I, J, K)
        return corner_offset.get(ijk, mid_offset.get(ijk))

    def mapping(s, t, u):
        a = CURVED_WIDTH * (s / n[0] - 0.5)
        b = CURVED_THICKNESS * (t / n[1] - 0.5)
        theta = CURVED_ANGLE * u / n[2]
        r = CURVED_RADIUS + a
        return (r * math.cos(theta), b, r * math.sin(theta))

    return structured_c3d20("curved", n, mapping, perturb)


def check_jacobians(mesh):
    """Assert det J > 0 on a 5x5x5 grid of natural points (corners included)
    and at the 27 Gauss points of every element; return (min det J,
    smallest per-element ratio min/max det J)."""
    pts = [np.array((a, b, c)) for a in np.linspace(-1, 1, 5)
           for b in np.linspace(-1, 1, 5) for c in np.linspace(-1, 1, 5)]
    pts += [xi for xi, _ in gauss27()]
    derivs = [shape_derivatives(xi)[1] for xi in pts]
    worst_det, worst_ratio = math.inf, math.inf
    for e, conn in enumerate(mesh.elements):
        X = mesh.coords[conn - 1]
        dets = np.array([np.linalg.det(X.T @ dN) for dN in derivs])
        if dets.min() <= 0:
            raise SystemExit(f"error: {mesh.name}: element {e + 1} has det J = "
                             f"{dets.min():.3g} <= 0")
        worst_det = min(worst_det, dets.min())
        worst_ratio = min(worst_ratio, dets.min() / dets.max())
    return worst_det, worst_ratio


# ---------------------------------------------------------------------------
# Problems (material and loads) and the files that describe them
# ---------------------------------------------------------------------------

@dataclass
class Problem:
    mesh: Mesh
    youngs_modulus: float     # dyne/cm^2
    poisson_ratio: float
    density: float            # g/cm^3
    gravity_magnitude: float  # cm/s^2
    gravity_direction: tuple  # unit vector
    tip_force: tuple          # dyne on each TIP node
    n_modes: int = 10

    @property
    def gravity(self):
        return tuple(self.gravity_magnitude * c for c in self.gravity_direction)


def problems():
    # Bars run along +z at the fixed end; gravity gets a transverse x part so it
    # bends them, and the TIP force is along -y, so the response is 3D.
    return [
        Problem(block_mesh(), 1000.0, 0.49, 1.04, 980.0, (-0.6, 0.0, -0.8),
                (0.0, -10.0, 0.0)),
        Problem(curved_mesh(), 2.0e5, 0.3, 1.04, 980.0, (0.6, 0.0, -0.8),
                (0.0, -10.0, 0.0)),
    ]


def fmt(v):
    """Shortest decimal that reads back as the same double (repr).

    ccx silently truncates every number in a deck to its first 20 characters
    (so 2.500000000000000e-01 would be read as 2.5); refuse anything longer."""
    text = repr(float(v))
    if len(text) > 20:
        raise ValueError(f"{text} is longer than the 20 characters ccx reads")
    return text


def write_id_list(lines, ids, per_line=10):
    for i in range(0, len(ids), per_line):
        chunk = ids[i:i + per_line]
        lines.append(", ".join(str(v) for v in chunk) + ("," if i + per_line < len(ids) else ""))


def mesh_file_text(mesh):
    lines = [f"** {mesh.name}: C3D20 mesh written by tools/ccx_reference.py",
             f"** {len(mesh.coords)} nodes, {len(mesh.elements)} elements, cm",
             "*NODE"]
    for i, x in enumerate(mesh.coords):
        lines.append(f"{i + 1}, {fmt(x[0])}, {fmt(x[1])}, {fmt(x[2])}")
    lines.append("*ELEMENT, TYPE=C3D20, ELSET=EALL")
    for e, conn in enumerate(mesh.elements):
        # 16 entries at most per line (Abaqus rule): id + 15 nodes, then 5 nodes
        lines.append(f"{e + 1}, " + ", ".join(str(v) for v in conn[:15]) + ",")
        lines.append(", ".join(str(v) for v in conn[15:]))
    for name, ids in mesh.nsets.items():
        lines.append(f"*NSET, NSET={name}")
        write_id_list(lines, ids)
    return "\n".join(lines) + "\n"


def model_text(p):
    """Deck lines shared by all decks: mesh include, NALL, material, section."""
    return "\n".join([
        f"*INCLUDE, INPUT={p.mesh.name}_mesh.inp",
        "*NSET, NSET=NALL, GENERATE",
        f"1, {len(p.mesh.coords)}, 1",
        "*MATERIAL, NAME=MAT",
        "*ELASTIC",
        f"{fmt(p.youngs_modulus)}, {fmt(p.poisson_ratio)}",
        "*DENSITY",
        f"{fmt(p.density)}",
        "*SOLID SECTION, ELSET=EALL, MATERIAL=MAT",
    ])


def static_deck(p):
    g = p.gravity_direction
    cload = [f"TIP, {d + 1}, {fmt(f)}" for d, f in enumerate(p.tip_force) if f != 0.0]
    return "\n".join([
        f"** {p.mesh.name}: linear static, gravity + tip load (tools/ccx_reference.py)",
        model_text(p),
        "*STEP",
        "*STATIC",
        "*BOUNDARY",
        "FIX, 1, 3",
        "*DLOAD",
        f"EALL, GRAV, {fmt(p.gravity_magnitude)}, {fmt(g[0])}, {fmt(g[1])}, {fmt(g[2])}",
        "*CLOAD",
        *cload,
        "*NODE PRINT, NSET=NALL",
        "U",
        "*END STEP",
    ]) + "\n"


def modes_deck(p):
    return "\n".join([
        f"** {p.mesh.name}: lowest {p.n_modes} natural frequencies (tools/ccx_reference.py)",
        model_text(p),
        "*STEP",
        "*FREQUENCY",
        f"{p.n_modes}",
        "*BOUNDARY",
        "FIX, 1, 3",
        "*END STEP",
    ]) + "\n"


def matrix_deck(p):
    return "\n".join([
        f"** {p.mesh.name}: store the unconstrained stiffness and mass matrices "
        "(%20.13e) (tools/ccx_reference.py)",
        model_text(p),
        "*STEP",
        "*FREQUENCY, SOLVER=MATRIXSTORAGE",
        "*END STEP",
    ]) + "\n"


def toml_vec(v):
    return "[" + ", ".join(fmt(c) for c in v) + "]"


def scene_text(p, kind):
    lines = [f"# {p.mesh.name}: the problem of {p.mesh.name}_{kind}.inp "
             "(tools/ccx_reference.py)",
             "[mesh]",
             f'file = "{p.mesh.name}_mesh.inp"',
             "",
             "[material]",
             'model = "linear"',
             f"youngs_modulus = {fmt(p.youngs_modulus)}",
             f"poisson_ratio = {fmt(p.poisson_ratio)}",
             f"density = {fmt(p.density)}",
             ""]
    if kind == "static":
        lines += ["[gravity]",
                  f"acceleration = {toml_vec(p.gravity)}",
                  ""]
    lines += ["[[fixed]]", 'nset = "FIX"', ""]
    if kind == "static":
        lines += ["[[nodal_load]]", 'nset = "TIP"',
                  f"force = {toml_vec(p.tip_force)}     # dyne on each node", ""]
    return "\n".join(lines)


# ---------------------------------------------------------------------------
# Running ccx and reading its output
# ---------------------------------------------------------------------------

def run_ccx(ccx, workdir, job):
    """Run ccx on workdir/job.inp; fail loudly on any *ERROR; return stdout."""
    res = subprocess.run([ccx, "-i", job], cwd=workdir, capture_output=True, text=True)
    out = res.stdout + res.stderr
    if res.returncode != 0 or "*ERROR" in out:
        sys.stderr.write(out)
        raise SystemExit(f"error: ccx failed on {job}.inp (exit {res.returncode})")
    warnings = sorted({line.strip() for line in out.splitlines() if "*WARNING" in line})
    for w in warnings:
        print(f"    ccx {job}: {w}")
    return out


def parse_dat_displacements(path, n_nodes):
    """Node -> (ux, uy, uz) from the 'displacements (vx,vy,vz)' block of a .dat."""
    u = np.full((n_nodes, 3), np.nan)
    in_block = False
    with open(path) as f:
        for line in f:
            if "displacements (vx,vy,vz)" in line:
                in_block = True
                continue
            if in_block:
                parts = line.split()
                if len(parts) == 4 and parts[0].isdigit():
                    u[int(parts[0]) - 1] = [float(v) for v in parts[1:]]
                elif parts:
                    in_block = False
    if np.isnan(u).any():
        raise SystemExit(f"error: {path}: displacements missing for some nodes")
    return u


def parse_dat_frequencies(path):
    """Frequencies (cycles/time) from the E I G E N V A L U E   O U T P U T table."""
    freqs = []
    in_table = False
    with open(path) as f:
        for line in f:
            if "E I G E N V A L U E   O U T P U T" in line:
                in_table = True
                continue
            if in_table:
                parts = line.split()
                # MODE NO, EIGENVALUE, OMEGA (rad/time), FREQUENCY (cycles/time), imag
                if len(parts) >= 4 and parts[0].isdigit():
                    freqs.append(float(parts[3]))
                elif freqs and not parts:
                    break
    if not freqs:
        raise SystemExit(f"error: {path}: no eigenvalue table")
    return np.array(freqs)


def read_sparse_symmetric(path, n):
    """A ccx .sti/.mas file ('row col value', one triangle) as a dense matrix."""
    data = np.loadtxt(path)
    rows = data[:, 0].astype(int) - 1
    cols = data[:, 1].astype(int) - 1
    A = np.zeros((n, n))
    A[rows, cols] = data[:, 2]
    A[cols, rows] = data[:, 2]
    return A


def read_dof_map(path):
    """List of (node id, direction 1..3) per matrix row of a ccx .dof file."""
    dofs = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line:
                node, direction = line.split(".")
                dofs.append((int(node), int(direction)))
    return dofs


# ---------------------------------------------------------------------------
# A textbook C3D20 element, to see whether ccx's matrices are plain C3D20
# ---------------------------------------------------------------------------

def textbook_matrices(p):
    """Full (3N x 3N) K and M: 3x3x3 Gauss, isotropic Hooke, consistent mass."""
    E, nu, rho = p.youngs_modulus, p.poisson_ratio, p.density
    lam = E * nu / ((1 + nu) * (1 - 2 * nu))
    mu = E / (2 * (1 + nu))
    D = np.zeros((6, 6))
    D[:3, :3] = lam
    D[np.arange(3), np.arange(3)] += 2 * mu
    D[np.arange(3, 6), np.arange(3, 6)] = mu
    ndof = 3 * len(p.mesh.coords)
    K = np.zeros((ndof, ndof))
    M = np.zeros((ndof, ndof))
    rule = [(xi, w, *shape_derivatives(xi)) for xi, w in gauss27()]
    for conn in p.mesh.elements:
        X = p.mesh.coords[conn - 1]
        ke = np.zeros((60, 60))
        me = np.zeros((20, 20))
        for _, w, N, dN in rule:
            J = X.T @ dN                      # dx/dxi
            detJ = np.linalg.det(J)
            G = dN @ np.linalg.inv(J)         # dN/dx (20, 3)
            B = np.zeros((6, 60))
            B[0, 0::3] = G[:, 0]
            B[1, 1::3] = G[:, 1]
            B[2, 2::3] = G[:, 2]
            B[3, 0::3], B[3, 1::3] = G[:, 1], G[:, 0]
            B[4, 1::3], B[4, 2::3] = G[:, 2], G[:, 1]
            B[5, 0::3], B[5, 2::3] = G[:, 2], G[:, 0]
            ke += B.T @ D @ B * (w * detJ)
            me += np.outer(N, N) * (rho * w * detJ)
        dofs = (3 * (conn - 1)[:, None] + np.arange(3)).ravel()
        K[np.ix_(dofs, dofs)] += ke
        for d in range(3):
            M[np.ix_(dofs[d::3], dofs[d::3])] += me
    return K, M


# ---------------------------------------------------------------------------
# The reference solution
# ---------------------------------------------------------------------------

def solve_generalized(K, M, count):
    """Lowest `count` eigenvalues of K phi = lambda M phi (dense LAPACK)."""
    try:
        from scipy.linalg import eigh
        return eigh(K, M, eigvals_only=True, subset_by_index=(0, count - 1))
    except ImportError:
        # numpy only: K -> L^-1 K L^-T with M = L L^T, by triangular solves
        L = np.linalg.cholesky(M)
        A = np.linalg.solve(L, np.linalg.solve(L, K).T)
        return np.linalg.eigvalsh(0.5 * (A + A.T))[:count]


def to_hz(lam):
    return np.sqrt(lam) / (2 * math.pi)


def reference_solution(p, workdir, ccx, report):
    """Run the three decks and return (u (N,3), frequencies (n_modes,))."""
    name = p.mesh.name
    n_nodes = len(p.mesh.coords)

    run_ccx(ccx, workdir, f"{name}_static")
    u_dat = parse_dat_displacements(os.path.join(workdir, f"{name}_static.dat"), n_nodes)
    run_ccx(ccx, workdir, f"{name}_modes")
    f_dat = parse_dat_frequencies(os.path.join(workdir, f"{name}_modes.dat"))
    run_ccx(ccx, workdir, f"{name}_matrix")

    # ccx's matrices of the unconstrained model, all 3N dofs
    dofs = read_dof_map(os.path.join(workdir, f"{name}_matrix.dof"))
    if sorted(dofs) != [(node, d) for node in range(1, n_nodes + 1) for d in (1, 2, 3)]:
        raise SystemExit(f"error: {name}: ccx's dof map does not hold every node's x, y, z")
    perm = np.array([3 * (node - 1) + d - 1 for node, d in dofs])   # matrix row -> our dof
    Kc = read_sparse_symmetric(os.path.join(workdir, f"{name}_matrix.sti"), len(dofs))
    Mc = read_sparse_symmetric(os.path.join(workdir, f"{name}_matrix.mas"), len(dofs))
    ndof = 3 * n_nodes
    K_all = np.zeros((ndof, ndof)); K_all[np.ix_(perm, perm)] = Kc
    M_all = np.zeros((ndof, ndof)); M_all[np.ix_(perm, perm)] = Mc

    # compare with a textbook C3D20 element
    Kt, Mt = textbook_matrices(p)
    report["K_vs_textbook"] = np.abs(K_all - Kt).max() / np.abs(K_all).max()
    report["M_vs_textbook"] = np.abs(M_all - Mt).max() / np.abs(M_all).max()

    # load vector: consistent gravity load M a over all nodes (the free-fixed
    # coupling block of M matters), plus the point loads
    accel = np.tile(np.array(p.gravity), n_nodes)
    point = np.zeros((n_nodes, 3))
    point[np.array(p.mesh.nsets["TIP"]) - 1] = p.tip_force
    fixed = np.array(p.mesh.nsets["FIX"]) - 1
    rows = np.setdiff1d(np.arange(ndof), (3 * fixed[:, None] + np.arange(3)).ravel())
    K = K_all[np.ix_(rows, rows)]
    M = M_all[np.ix_(rows, rows)]
    f = (M_all @ accel + point.ravel())[rows]
    neq = len(rows)

    free = np.linalg.solve(K, f)
    u = np.zeros((n_nodes, 3))
    u.flat[rows] = free
    lam = solve_generalized(K, M, p.n_modes)
    freqs = to_hz(lam)

    # sensitivity to the 14-digit rounding of the stored matrices: perturb
    # every stored entry by up to half a unit in its 14th digit and re-solve
    rng = np.random.default_rng(0)
    worst_u, worst_f = 0.0, 0.0
    for _ in range(3):
        def perturbed(A):
            d = np.triu(rng.uniform(-5e-14, 5e-14, A.shape))
            return A * (1 + d + np.triu(d, 1).T)
        Kp, Mp = perturbed(K_all), perturbed(M_all)
        fp = (Mp @ accel + point.ravel())[rows]
        Kp, Mpr = Kp[np.ix_(rows, rows)], Mp[np.ix_(rows, rows)]
        worst_u = max(worst_u, np.abs(np.linalg.solve(Kp, fp) - free).max())
        worst_f = max(worst_f, np.abs(to_hz(solve_generalized(Kp, Mpr, p.n_modes))
                                      / freqs - 1).max())
    umax = np.linalg.norm(u, axis=1).max()
    report["u_rounding_sensitivity"] = worst_u / umax
    report["f_rounding_sensitivity"] = worst_f

    # The printed .dat values must agree to within their print rounding:
    # E13.6 displacements (d.dddddd E+xx) and the 0.ddddddd E+xx frequency
    # column both carry 7 significant digits.  What is left over beyond half
    # a unit in the last printed digit is the difference between ccx's own
    # solver (SPOOLES, ARPACK) and the dense double-precision solution here.
    def half_ulp(v):
        return 0.5e-6 * 10.0 ** np.floor(np.log10(np.maximum(np.abs(v), 1e-300)))
    report["u_vs_dat"] = np.abs(u - u_dat).max() / umax
    report["u_vs_dat_beyond_print"] = max(
        0.0, (np.abs(u - u_dat) - half_ulp(u_dat)).max()) / umax
    f_dat = f_dat[:p.n_modes]
    report["f_vs_dat"] = np.abs(freqs / f_dat - 1).max()
    report["f_vs_dat_beyond_print"] = max(
        0.0, ((np.abs(freqs - f_dat) - half_ulp(f_dat)) / f_dat).max())
    report["umax"] = umax
    report["freqs"] = freqs
    report["nodes"], report["elements"], report["dofs"] = n_nodes, len(p.mesh.elements), neq
    if report["u_vs_dat_beyond_print"] > 1e-7 or report["f_vs_dat_beyond_print"] > 1e-7:
        raise SystemExit(f"error: {name}: matrix solution disagrees with ccx's .dat "
                         f"beyond print rounding (u {report['u_vs_dat_beyond_print']:.2e} of max |u|, "
                         f"f {report['f_vs_dat_beyond_print']:.2e} relative)")
    return u, freqs


# ---------------------------------------------------------------------------

def write(path, text):
    with open(path, "w", newline="\n") as f:
        f.write(text)


README_TEXT = """# CalculiX reference results

Made by `tools/ccx_reference.py` (run `/usr/bin/python3 tools/ccx_reference.py`
from the repository root to remake them; the output is deterministic). Read by
`tests/app/test_ccx_agreement.cpp`, which runs `myofem static` / `myofem modes`
on the `*.toml` scenes and compares with the `*.csv` files.

Per mesh `<name>` (`block`, `curved`):

| file | what |
| --- | --- |
| `<name>_mesh.inp` | C3D20 mesh (*NODE, *ELEMENT ELSET=EALL, *NSET FIX, TIP): what myofem reads |
| `<name>_static.inp`, `<name>_modes.inp` | the ccx decks (they *INCLUDE the mesh) |
| `<name>_matrix.inp` | ccx deck that stores ccx's K and M (`*FREQUENCY, SOLVER=MATRIXSTORAGE`) |
| `<name>_static.dat`, `<name>_modes.dat` | ccx's own printed output (7 significant digits) |
| `<name>_static.csv` | `node,ux,uy,uz` in cm, node = id in the mesh file |
| `<name>_modes.csv` | `mode,frequency_hz`, lowest 10 |
| `<name>_static.toml`, `<name>_modes.toml` | myofem scenes of exactly the same problems |

The CSV values are not the 7-digit `.dat` numbers: they solve K u = f and
K phi = w^2 M phi in double precision with ccx's own assembled K and M (written
by ccx with 14 significant digits), f being ccx's consistent gravity load M a
plus the tip forces, and are checked against the `.dat` values to within their
print rounding. See the tool's docstring for the details. The run that made
these files reported:

```
{log}
```
"""


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", default=os.path.join(here, "..", "tests", "data", "ccx"),
                        help="output folder (default: tests/data/ccx)")
    parser.add_argument("--ccx", default=shutil.which("ccx") or "/usr/bin/ccx",
                        help="CalculiX executable")
    args = parser.parse_args()
    out = os.path.normpath(args.out)
    os.makedirs(out, exist_ok=True)

    log = []

    def say(line):
        print(line)
        log.append(line)

    version = subprocess.run([args.ccx, "-v"], capture_output=True, text=True).stdout
    say(f"ccx: {' '.join(version.split())}")
    print(f"output: {out}")

    for p in problems():
        name = p.mesh.name
        min_det, min_ratio = check_jacobians(p.mesh)
        say(f"{name}: {len(p.mesh.coords)} nodes, {len(p.mesh.elements)} C3D20 elements, "
            f"FIX {len(p.mesh.nsets['FIX'])} nodes, TIP {len(p.mesh.nsets['TIP'])} nodes; "
            f"E = {p.youngs_modulus:g}, nu = {p.poisson_ratio:g}, rho = {p.density:g}, "
            f"gravity {toml_vec(p.gravity)} cm/s^2, TIP force {toml_vec(p.tip_force)} "
            "dyne per node")
        say(f"  det J > 0 at 27 Gauss points and 125 grid points of every element: min "
            f"{min_det:.4g} cm^3, smallest min/max det J within one element {min_ratio:.3f}")
        files = {
            f"{name}_mesh.inp": mesh_file_text(p.mesh),
            f"{name}_static.inp": static_deck(p),
            f"{name}_modes.inp": modes_deck(p),
            f"{name}_matrix.inp": matrix_deck(p),
            f"{name}_static.toml": scene_text(p, "static"),
            f"{name}_modes.toml": scene_text(p, "modes"),
        }
        with tempfile.TemporaryDirectory(prefix=f"ccx_{name}_") as work:
            for fname, text in files.items():
                if fname.endswith(".inp"):
                    write(os.path.join(work, fname), text)
            report = {}
            u, freqs = reference_solution(p, work, args.ccx, report)
            for job in ("static", "modes"):
                with open(os.path.join(work, f"{name}_{job}.dat")) as f:
                    files[f"{name}_{job}.dat"] = f.read()

        rows = ["node,ux,uy,uz"]
        rows += [f"{i + 1},{v[0]:.12e},{v[1]:.12e},{v[2]:.12e}" for i, v in enumerate(u)]
        files[f"{name}_static.csv"] = "\n".join(rows) + "\n"
        rows = ["mode,frequency_hz"] + [f"{m + 1},{fr:.12e}" for m, fr in enumerate(freqs)]
        files[f"{name}_modes.csv"] = "\n".join(rows) + "\n"
        for fname, text in files.items():
            write(os.path.join(out, fname), text)

        umag = np.linalg.norm(u, axis=1)
        say(f"  {report['dofs']} free dofs; |u| up to {umag.max():.6g} cm "
            f"(node {int(umag.argmax()) + 1}); frequencies "
            + ", ".join(f"{fr:.6g}" for fr in freqs) + " Hz")
        say(f"  ccx's K, M vs a textbook C3D20 (27 Gauss points, consistent mass): "
            f"{report['K_vs_textbook']:.1e} of max |K|, {report['M_vs_textbook']:.1e} of max |M|")
        say(f"  ccx's 7-digit .dat vs the CSV: u {report['u_vs_dat']:.1e} of max |u| "
            f"({report['u_vs_dat_beyond_print']:.1e} beyond print rounding), frequencies "
            f"{report['f_vs_dat']:.1e} relative ({report['f_vs_dat_beyond_print']:.1e} beyond)")
        say(f"  effect of the 14-digit rounding of ccx's K, M on the CSV: u "
            f"{report['u_rounding_sensitivity']:.0e} of max |u|, frequencies "
            f"{report['f_rounding_sensitivity']:.0e} relative")
        print("  wrote " + ", ".join(sorted(files)))

    write(os.path.join(out, "README.md"), README_TEXT.replace("{log}", "\n".join(log)))
    print("  wrote README.md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
