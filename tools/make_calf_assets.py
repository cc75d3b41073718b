#!/usr/bin/python3
"""Make the FEM mesh and the surfaces of the human calf scene (cm, .inp and OBJ).

Chen & Zeltzer (1992), section 5.3, simulate the human medial gastrocnemius
(24 cm, four 20-node bricks) inside a calf segmented from MRI (their Fig. 8:
gastrocnemius heads, soleus, tibia and fibula). That data set is not
available, so this script builds a procedural calf of the same parts.

Frame (the leg's own, cm): x lateral (+) / medial (-), y posterior (+, the
back of the calf), z proximal (+, from the heel at z = 0 up to the knee).
The scene tilts gravity so that the leg lies at 45 degrees to horizontal.

  assets/human_gastrocnemius.inp
      The FEM mesh: 2 x 2 x 4 twenty-node bricks (C3D20), 141 nodes, from
      z = 19 (distal, the Achilles aponeurosis) to z = 43 (proximal, the
      femoral condyles): 24 cm. Across x the two columns of bricks carry the
      medial and lateral heads; through y the deep face (toward the soleus)
      wraps the soleus with a gap. Every station has the same cross-section
      (14 cm^2; 6.0 x 2.75 cm distally, 6.8 x 2.4 cm proximally), since the
      fibers pull in series (see MESH_PROFILE); the surface inside tapers.
      Node sets: ALL, PROXIMAL (z = 43 face), DISTAL (z = 19 face),
      POSTERIOR (the back face without its end rows: the fascia tendons),
      DEEP (the face toward the soleus), BELLY (25 <= z <= 37).
  assets/human_gastrocnemius.obj
      The gastrocnemius surface: a medial and a lateral head, separate at
      their origins and merging into one belly and aponeurosis distally (two
      closed shells that overlap where they merge). Built in the mesh's
      parametric space and mapped through the bricks' own 20-node
      interpolation, so every vertex lies inside the FEM mesh.
  assets/human_soleus.obj
      The soleus as the ellipsoid the scene's collider uses: centre
      (0, 0, 22), radii (4.2, 2.5, 16); the gastrocnemius mesh keeps at least
      0.4 cm off it at rest (checked).
  assets/human_tibia.obj, assets/human_fibula.obj
      Lathed long bones with flared ends: the tibia anterior-medial
      (axis x = -1.2, y = -4.4), the fibula lateral (x = 3.7, y = -2.6).

Every surface is closed, consistently oriented with outward normals and
encloses a positive volume (checked). Deterministic: same numbers, same bytes.

    /usr/bin/python3 tools/make_calf_assets.py [--out-dir assets]
"""

import argparse
import math
import os
import sys

import numpy as np

from polygon_mesh import (check_closed_and_oriented, closed_tube, fixed6 as number, orient_outward, pchip,
                          signed_volume, write_obj)

# ---- the FEM mesh -----------------------------------------------------------
DIVISIONS = (2, 2, 4)      # bricks across x (heads), through y, along z
Z_DISTAL, Z_PROXIMAL = 19.0, 43.0
# stations along z: half-width (x) of the mesh, cm. The thickness follows from
# a constant cross-section area: the fibers run in series along z, and with F0
# split by cross-section a narrower station would be weaker than the rest, be
# stretched by them and take the whole activation's shortening elsewhere (the
# series instability of a fiber chain). The surface inside tapers instead.
MESH_PROFILE = np.array([
    # z     half-width
    [19.0, 3.00],
    [25.0, 3.15],
    [31.0, 3.30],
    [37.0, 3.35],
    [43.0, 3.40],
])
CROSS_SECTION = 14.0       # cm^2 at every station
EDGE_THINNING = 0.45       # thickness at the side edges is (1 - this) of the middle's
DEEP_Y = 2.9               # cm, the deep face at x = 0 (soleus apex 2.5 + 0.4 gap)
DEEP_CURVE = 0.072         # 1/cm, the deep face falls by this x^2 toward the sides
BELLY_RANGE = (25.0, 37.0)

# ---- the soleus (also the scene's [[collider]] ellipsoid) ---------------------
SOLEUS_CENTRE = np.array([0.0, 0.0, 22.0])
SOLEUS_RADII = np.array([4.2, 2.5, 16.0])
SOLEUS_AROUND, SOLEUS_RINGS = 32, 24
MIN_GAP = 0.39             # cm every mesh node and gastrocnemius vertex keeps off the soleus

# ---- the gastrocnemius heads, in the mesh's parametric space ---------------------
# s in [-1, 1] across x, t in [0, 1] from the deep to the posterior face,
# zeta in [0, 1] from distal to proximal. Per station: zeta, centre s,
# half-width in s, half-depth in t (the centre of t is 0.5)
MEDIAL_HEAD = np.array([
    [0.015, -0.02, 0.07, 0.08],
    [0.08, -0.04, 0.22, 0.16],
    [0.20, -0.10, 0.42, 0.30],
    [0.40, -0.22, 0.64, 0.43],
    [0.65, -0.38, 0.56, 0.45],
    [0.85, -0.48, 0.46, 0.42],
    [0.95, -0.50, 0.36, 0.34],
    [0.985, -0.50, 0.22, 0.22],
])
LATERAL_HEAD = np.array([
    [0.28, 0.14, 0.08, 0.10],
    [0.36, 0.20, 0.28, 0.26],
    [0.50, 0.30, 0.50, 0.40],
    [0.70, 0.42, 0.50, 0.42],
    [0.88, 0.50, 0.42, 0.40],
    [0.96, 0.50, 0.32, 0.30],
    [0.985, 0.50, 0.20, 0.20],
])
HEAD_AROUND, HEAD_RINGS = 28, 30
HEAD_SQUARENESS = 2.6      # superellipse exponent of the cross-sections (2 = ellipse)

# ---- the bones (lathed: z, radius) --------------------------------------------------
TIBIA_AXIS = (-1.2, -4.4)
TIBIA_PROFILE = np.array([[1.0, 0.0], [1.2, 1.2], [2.5, 1.8], [5.0, 1.5], [9.0, 1.2], [30.0, 1.3],
                          [37.0, 1.9], [40.5, 3.0], [42.6, 3.2], [43.0, 0.0]])
FIBULA_AXIS = (3.7, -2.6)
FIBULA_PROFILE = np.array([[2.0, 0.0], [2.3, 0.8], [4.0, 0.85], [7.0, 0.55], [34.0, 0.6],
                           [38.0, 1.0], [39.7, 1.05], [40.2, 0.0]])
BONE_AROUND, BONE_RINGS = 20, 26


# ---- the mesh map and the 20-node brick ----------------------------------------------

def mesh_point(s, t, zeta):
    """The calf mesh's shape: parametric (s, t, zeta) -> cm."""
    z = Z_DISTAL + zeta * (Z_PROXIMAL - Z_DISTAL)
    half_width = pchip(MESH_PROFILE[:, 0], MESH_PROFILE[:, 1], z)[0]
    # area of x in [-w, w], y in deep + [0, T (1 - k s^2)]: 2 w T (1 - k / 3)
    thickness = CROSS_SECTION / (2.0 * half_width * (1.0 - EDGE_THINNING / 3.0))
    x = s * half_width
    deep = DEEP_Y - DEEP_CURVE * x * x
    return np.array([x, deep + t * thickness * (1.0 - EDGE_THINNING * s * s), z])


# CalculiX C3D20 node order: natural coordinates of the 20 nodes
HEX20_NATURAL = np.array([
    [-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1], [-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1],
    [0, -1, -1], [1, 0, -1], [0, 1, -1], [-1, 0, -1], [0, -1, 1], [1, 0, 1], [0, 1, 1], [-1, 0, 1],
    [-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]])


def hex20_shapes(xi):
    """The serendipity shape functions at natural coordinates xi (3,)."""
    values = np.empty(20)
    for i, c in enumerate(HEX20_NATURAL):
        a, b, g = 1 + c[0] * xi[0], 1 + c[1] * xi[1], 1 + c[2] * xi[2]
        if c.all():
            values[i] = 0.125 * a * b * g * (c[0] * xi[0] + c[1] * xi[1] + c[2] * xi[2] - 2.0)
        elif c[0] == 0:
            values[i] = 0.25 * (1 - xi[0] ** 2) * b * g
        elif c[1] == 0:
            values[i] = 0.25 * a * (1 - xi[1] ** 2) * g
        else:
            values[i] = 0.25 * a * b * (1 - xi[2] ** 2)
    return values


class CalfMesh:
    """Nodes on the half-step lattice of the parametric box, as the box generator lays them out."""

    def __init__(self):
        nx, ny, nz = DIVISIONS
        self.half = (2 * nx, 2 * ny, 2 * nz)
        self.index = {}
        self.nodes = []
        for k in range(self.half[2] + 1):
            for j in range(self.half[1] + 1):
                for i in range(self.half[0] + 1):
                    if (i % 2) + (j % 2) + (k % 2) > 1:
                        continue
                    self.index[(i, j, k)] = len(self.nodes)
                    self.nodes.append(mesh_point(*self.parametric(i, j, k)))
        self.nodes = np.array(self.nodes)
        self.elements = []
        for ez in range(nz):
            for ey in range(ny):
                for ex in range(nx):
                    self.elements.append([self.index[(2 * ex + 1 + c[0], 2 * ey + 1 + c[1], 2 * ez + 1 + c[2])]
                                          for c in HEX20_NATURAL])

    def parametric(self, i, j, k):
        return -1.0 + 2.0 * i / self.half[0], j / self.half[1], k / self.half[2]

    def node_set(self, keep):
        return sorted(n for (i, j, k), n in self.index.items() if keep(i, j, k, self.nodes[n]))

    def interpolate(self, s, t, zeta):
        """The point of the bricks' own isoparametric map at parametric (s, t, zeta)."""
        nx, ny, nz = DIVISIONS
        u = np.array([(s + 1.0) / 2.0 * nx, t * ny, zeta * nz])
        cell = np.minimum(np.floor(u).astype(int), np.array(DIVISIONS) - 1)
        xi = 2.0 * (u - cell) - 1.0
        element = self.elements[cell[0] + nx * (cell[1] + ny * cell[2])]
        return hex20_shapes(xi) @ self.nodes[element]


def write_inp(path, mesh, node_sets):
    lines = ["** human_gastrocnemius: C3D20 mesh written by tools/make_calf_assets.py; do not edit by hand",
             f"** {len(mesh.nodes)} nodes, {len(mesh.elements)} elements, cm; x lateral, y posterior, z proximal",
             "*NODE"]
    lines += [f"{n + 1}, {number(p[0])}, {number(p[1])}, {number(p[2])}" for n, p in enumerate(mesh.nodes)]
    lines.append("*ELEMENT, TYPE=C3D20, ELSET=EALL")
    for e, nodes in enumerate(mesh.elements):
        ids = [str(n + 1) for n in nodes]
        lines.append(f"{e + 1}, " + ", ".join(ids[:15]) + ",")
        lines.append(", ".join(ids[15:]))
    for name, members in node_sets.items():
        lines.append(f"*NSET, NSET={name}")
        ids = [str(n + 1) for n in members]
        lines += [", ".join(ids[k:k + 16]) for k in range(0, len(ids), 16)]
    with open(path, "w", newline="\n") as out:
        out.write("\n".join(lines) + "\n")
    print(f"{path}: {len(mesh.nodes)} nodes, {len(mesh.elements)} elements, sets "
          + ", ".join(f"{k} ({len(v)})" for k, v in node_sets.items()))


# ---- surfaces ---------------------------------------------------------------------


def check_outward(name, vertices, polygons, centre_of):
    """Each quad's normal points away from its ring's centre (the tube's axis)."""
    for p in polygons:
        if len(p) != 4:
            continue
        a, b, c = (vertices[i] for i in p[:3])
        normal = np.cross(b - a, c - a)
        centre = np.mean([vertices[i] for i in p], axis=0)
        if np.dot(normal, centre - centre_of(centre)) <= 0.0:
            sys.exit(f"{name}: a polygon faces inward")


def superellipse(angle, exponent):
    """Unit superellipse |x|^e + |y|^e = 1 at the given angles."""
    c, s = np.cos(angle), np.sin(angle)
    return (np.sign(c) * np.abs(c) ** (2.0 / exponent), np.sign(s) * np.abs(s) ** (2.0 / exponent))


def head_shell(mesh, table):
    """One head: rings of a superellipse cross-section in parametric space, mapped by the mesh."""
    zeta = table[0, 0] + (table[-1, 0] - table[0, 0]) * (1 - np.cos(np.linspace(0, math.pi, HEAD_RINGS))) / 2
    centre = pchip(table[:, 0], table[:, 1], zeta)
    half_s = pchip(table[:, 0], table[:, 2], zeta)
    half_t = pchip(table[:, 0], table[:, 3], zeta)
    angle = 2.0 * math.pi * np.arange(HEAD_AROUND) / HEAD_AROUND
    us, ut = superellipse(angle, HEAD_SQUARENESS)
    rings, axis = [], []
    for z, c, hs, ht in zip(zeta, centre, half_s, half_t):
        rings.append([mesh.interpolate(c + hs * a, 0.5 + ht * b, z) for a, b in zip(us, ut)])
        axis.append(mesh.interpolate(c, 0.5, z))
    rings = np.array(rings)
    tip_gap = 0.004
    first = mesh.interpolate(centre[0], 0.5, zeta[0] - tip_gap)
    last = mesh.interpolate(centre[-1], 0.5, zeta[-1] + tip_gap)
    vertices, polygons = closed_tube(rings, first, last)
    polygons = orient_outward(vertices, polygons)
    axis = np.array(axis)
    check_outward("gastrocnemius head", vertices, polygons,
                  lambda p: axis[np.argmin(np.abs(axis[:, 2] - p[2]))])
    check_closed_and_oriented("gastrocnemius head", polygons)
    return vertices, polygons


def gastrocnemius(mesh):
    """Both heads in one file: two closed shells."""
    mv, mp = head_shell(mesh, MEDIAL_HEAD)
    lv, lp = head_shell(mesh, LATERAL_HEAD)
    offset = len(mv)
    return np.vstack([mv, lv]), mp + [tuple(i + offset for i in p) for p in lp]


def soleus():
    polar = math.pi * np.arange(1, SOLEUS_RINGS) / SOLEUS_RINGS
    angle = 2.0 * math.pi * np.arange(SOLEUS_AROUND) / SOLEUS_AROUND
    rings = np.array([[SOLEUS_CENTRE + SOLEUS_RADII * np.array([math.sin(p) * math.cos(a), math.sin(p) * math.sin(a),
                                                                  -math.cos(p)]) for a in angle] for p in polar])
    vertices, polygons = closed_tube(rings, SOLEUS_CENTRE - [0, 0, SOLEUS_RADII[2]],
                                     SOLEUS_CENTRE + [0, 0, SOLEUS_RADII[2]])
    polygons = orient_outward(vertices, polygons)
    check_outward("soleus", vertices, polygons, lambda p: np.array([SOLEUS_CENTRE[0], SOLEUS_CENTRE[1], p[2]]))
    return vertices, polygons


def lathed_bone(name, axis_xy, profile):
    z = profile[0, 0] + (profile[-1, 0] - profile[0, 0]) * (1 - np.cos(np.linspace(0, math.pi, BONE_RINGS + 2)[1:-1])) / 2
    radius = np.interp(z, profile[:, 0], profile[:, 1])
    angle = 2.0 * math.pi * np.arange(BONE_AROUND) / BONE_AROUND
    rings = np.array([[[axis_xy[0] + r * math.cos(a), axis_xy[1] + r * math.sin(a), zr] for a in angle]
                      for zr, r in zip(z, radius)])
    vertices, polygons = closed_tube(rings, np.array([axis_xy[0], axis_xy[1], profile[0, 0]]),
                                     np.array([axis_xy[0], axis_xy[1], profile[-1, 0]]))
    polygons = orient_outward(vertices, polygons)
    check_outward(name, vertices, polygons, lambda p: np.array([axis_xy[0], axis_xy[1], p[2]]))
    return vertices, polygons


def distance_to_soleus(points):
    """Exact distance of outside points to the soleus ellipsoid (negative inside: -1): the closest
    point is q_i = r_i^2 p_i / (r_i^2 + lam) with lam >= 0 the root of sum (q_i / r_i)^2 = 1."""
    p = points - SOLEUS_CENTRE
    r2 = SOLEUS_RADII ** 2
    outside = np.sum(p * p / r2, axis=1) > 1.0
    low, high = np.zeros(len(p)), np.full(len(p), 1e4)
    for _ in range(200):
        lam = 0.5 * (low + high)
        q = r2 * p / (r2 + lam[:, None])
        beyond = np.sum(q * q / r2, axis=1) > 1.0
        low = np.where(beyond, lam, low)
        high = np.where(beyond, high, lam)
    q = r2 * p / (r2 + high[:, None])
    return np.where(outside, np.linalg.norm(p - q, axis=1), -1.0)


def check_off_soleus(name, points):
    """Every point at least MIN_GAP outside the soleus ellipsoid."""
    gap = distance_to_soleus(points)
    if (gap < MIN_GAP).any():
        sys.exit(f"{name}: {int((gap < MIN_GAP).sum())} points closer than {MIN_GAP} cm to the soleus "
                 f"(closest {gap.min():.3f} cm)")
    print(f"{name}: closest {gap.min():.3f} cm to the soleus")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    default_out = os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "assets")
    parser.add_argument("--out-dir", default=os.path.normpath(default_out),
                        help="where to write the files (default: the repository's assets/)")
    args = parser.parse_args()
    os.makedirs(args.out_dir, exist_ok=True)

    mesh = CalfMesh()
    top, back = mesh.half[2], mesh.half[1]
    node_sets = {
        "ALL": list(range(len(mesh.nodes))),
        "PROXIMAL": mesh.node_set(lambda i, j, k, p: k == top),
        "DISTAL": mesh.node_set(lambda i, j, k, p: k == 0),
        "POSTERIOR": mesh.node_set(lambda i, j, k, p: j == back and 0 < k < top),
        "DEEP": mesh.node_set(lambda i, j, k, p: j == 0),
        "BELLY": mesh.node_set(lambda i, j, k, p: BELLY_RANGE[0] - 1e-9 <= p[2] <= BELLY_RANGE[1] + 1e-9),
    }
    check_off_soleus("FEM mesh", mesh.nodes)
    write_inp(os.path.join(args.out_dir, "human_gastrocnemius.inp"), mesh, node_sets)

    shapes = [
        ("human_gastrocnemius", "medial and lateral heads merging distally, inside the FEM mesh "
         "(z = 19 .. 43)", lambda: gastrocnemius(mesh)),
        ("human_soleus", "ellipsoid, centre (0, 0, 22), radii (4.2, 2.5, 16): the scene's collider", soleus),
        ("human_tibia", "lathed tibia, anterior-medial, z = 1 .. 43", lambda: lathed_bone("tibia", TIBIA_AXIS,
                                                                                         TIBIA_PROFILE)),
        ("human_fibula", "lathed fibula, lateral, z = 2 .. 40.2", lambda: lathed_bone("fibula", FIBULA_AXIS,
                                                                                     FIBULA_PROFILE)),
    ]
    for name, description, make in shapes:
        vertices, polygons = make()
        check_closed_and_oriented(name, polygons)
        if signed_volume(vertices, polygons) <= 0.0:
            sys.exit(f"{name}: encloses no volume")
        if name == "human_gastrocnemius":
            check_off_soleus(name, vertices)
        write_obj(os.path.join(args.out_dir, name + ".obj"), name, description, vertices, polygons,
                  "tools/make_calf_assets.py")


if __name__ == "__main__":
    main()
