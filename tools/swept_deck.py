"""A C3D20 deck around a muscle surface that runs along y: one column of
bricks (one across x, one across z, `bricks` along y), each of its 2 bricks + 1
levels a rectangle around the muscle's extent there with a pad, the
mid-edge nodes at the middle of the edges. The bricks' faces are then smooth
quadratic curves through the levels' rectangles, so the column follows a
muscle whose section grows, shrinks and drifts in x along its length (a
lattice deformer fitted around the art, not a conforming mesh of it). Used
by tools/make_arm_assets.py for the muscles of scenes/arm_flexion.toml.

Node order and natural directions as the box generator's: nodes x fastest,
then y, then z; xi along x, eta along y (the fibers: fiber_direction =
"eta"), zeta along z. Node sets ORIGIN (the top level, largest y) and
INSERTION (the bottom level), FRONT and BACK (the x faces, largest and
smallest x), ALL; element set MUSCLE. Deterministic."""

import math
import sys

import numpy as np

# CalculiX C3D20 node order: natural coordinates of the 20 nodes
HEX20_NATURAL = np.array([
    [-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1], [-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1],
    [0, -1, -1], [1, 0, -1], [0, 1, -1], [-1, 0, -1], [0, -1, 1], [1, 0, 1], [0, 1, 1], [-1, 0, 1],
    [-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]])
# the six faces, 4 corners counter-clockwise seen from outside then 4 mid-edge nodes (C3D20's S1..S6)
HEX20_FACES = [[0, 3, 2, 1, 11, 10, 9, 8], [4, 5, 6, 7, 12, 13, 14, 15], [0, 1, 5, 4, 8, 17, 12, 16],
               [1, 2, 6, 5, 9, 18, 13, 17], [2, 3, 7, 6, 10, 19, 14, 18], [3, 0, 4, 7, 11, 16, 15, 19]]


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


class SweptDeck:
    def __init__(self, vertices, bricks, pad, extent):
        """The column around `vertices` (#V x 3, cm): `bricks` along y over
        the vertices' span, each level's rectangle extent(y) = (x_lo, x_hi,
        z_lo, z_hi) of the muscle there widened by `pad` cm on every side,
        then widened where a vertex still lies outside."""
        y0, y1 = vertices[:, 1].min() - pad, vertices[:, 1].max() + pad
        self.levels = np.linspace(y0, y1, 2 * bricks + 1)
        self.rectangles = []
        for y in self.levels:
            x_lo, x_hi, z_lo, z_hi = extent(y)
            self.rectangles.append((x_lo - pad, x_hi + pad, z_lo - pad, z_hi + pad))
        self.bricks = bricks
        self.build_nodes()
        # a vertex between two levels may bulge past the quadratic faces
        # through them: widen its brick's levels on that side until all are held
        for _ in range(50):
            widened = False
            for v in vertices:
                e, xi = self.natural_coordinates(v, inside_only=False)
                if np.abs(xi).max() <= 1.0 + 1e-9:
                    continue
                widened = True
                for j in (2 * e, 2 * e + 1, 2 * e + 2):
                    x_lo, x_hi, z_lo, z_hi = self.rectangles[j]
                    grow_x = max(abs(xi[0]) - 1.0, 0.0) * 0.5 * (x_hi - x_lo) + 0.25 * pad
                    grow_z = max(abs(xi[2]) - 1.0, 0.0) * 0.5 * (z_hi - z_lo) + 0.25 * pad
                    if xi[0] < -1.0:
                        x_lo -= grow_x
                    if xi[0] > 1.0:
                        x_hi += grow_x
                    if xi[2] < -1.0:
                        z_lo -= grow_z
                    if xi[2] > 1.0:
                        z_hi += grow_z
                    self.rectangles[j] = (x_lo, x_hi, z_lo, z_hi)
                self.build_nodes()
            if not widened:
                break
        last = 2 * bricks
        self.node_sets = {
            "ORIGIN": self.node_set(lambda i, j, k: j == last),
            "INSERTION": self.node_set(lambda i, j, k: j == 0),
            "FRONT": self.node_set(lambda i, j, k: i == 2),
            "BACK": self.node_set(lambda i, j, k: i == 0),
            "ALL": self.node_set(lambda i, j, k: True),
        }

    def build_nodes(self):
        bricks = self.bricks
        self.index = {}
        nodes = []
        for k in range(3):               # z
            for j in range(2 * bricks + 1):  # y
                for i in range(3):       # x
                    if (i % 2) + (j % 2) + (k % 2) > 1:
                        continue
                    x_lo, x_hi, z_lo, z_hi = self.rectangles[j]
                    self.index[(i, j, k)] = len(nodes)
                    nodes.append([x_lo + 0.5 * i * (x_hi - x_lo), self.levels[j], z_lo + 0.5 * k * (z_hi - z_lo)])
        self.nodes = np.array(nodes)
        self.elements = [[self.index[(1 + c[0], 2 * e + 1 + c[1], 1 + c[2])] for c in HEX20_NATURAL]
                         for e in range(bricks)]

    def node_set(self, keep):
        return sorted(n for (i, j, k), n in self.index.items() if keep(i, j, k))

    def natural_coordinates(self, point, inside_only=True):
        """The brick holding `point` and its natural coordinates there (Newton
        on the isoparametric map), or None when no brick holds it; with
        inside_only false, the brick whose levels bracket its y and the
        coordinates there, inside or not."""
        for e in range(self.bricks):
            if not (self.levels[2 * e] - 1e-9 <= point[1] <= self.levels[2 * e + 2] + 1e-9):
                continue
            coords = self.nodes[self.elements[e]]
            xi = np.zeros(3)
            for _ in range(30):
                residual = hex20_shapes(xi) @ coords - point
                jacobian = np.empty((3, 3))
                for d in range(3):
                    step = np.zeros(3)
                    step[d] = 1e-6
                    jacobian[:, d] = (hex20_shapes(xi + step) @ coords - hex20_shapes(xi - step) @ coords) / 2e-6
                delta = np.linalg.solve(jacobian, residual)
                xi -= delta
                if np.abs(delta).max() < 1e-12:
                    break
            if np.abs(xi).max() <= 1.0 + 1e-9 or not inside_only:
                return e, xi
        return None

    def check_holds(self, name, vertices):
        outside = [v for v in vertices if self.natural_coordinates(v) is None]
        if outside:
            sys.exit(f"{name}: {len(outside)} surface vertices lie outside its deck, e.g. {outside[0]}")

    def boundary_triangles(self):
        """The outer faces as six triangles each through their nodes
        (as the contact's deformed boundary), node indices."""
        faces = {}
        for element in self.elements:
            for face in HEX20_FACES:
                nodes = [element[i] for i in face]
                key = tuple(sorted(nodes[:4]))
                faces[key] = None if key in faces else nodes
        triangles = []
        for nodes in faces.values():
            if nodes is None:
                continue
            corner, mid = nodes[:4], nodes[4:]
            for i in range(4):
                triangles.append((corner[i], mid[i], mid[(i + 3) % 4]))
            triangles += [(mid[0], mid[1], mid[2]), (mid[0], mid[2], mid[3])]
        return triangles

    def write_inp(self, path, name, description, number):
        lines = [f"** {name}: {description}",
                 f"** C3D20, {len(self.nodes)} nodes, {len(self.elements)} elements, cm; "
                 "written by tools/make_arm_assets.py (tools/swept_deck.py); do not edit by hand",
                 "*NODE"]
        lines += [f"{n + 1}, {number(p[0])}, {number(p[1])}, {number(p[2])}" for n, p in enumerate(self.nodes)]
        lines.append("*ELEMENT, TYPE=C3D20, ELSET=MUSCLE")
        for e, nodes in enumerate(self.elements):
            ids = [str(n + 1) for n in nodes]
            lines.append(f"{e + 1}, " + ", ".join(ids[:15]) + ",")
            lines.append(", ".join(ids[15:]))
        for set_name, members in self.node_sets.items():
            lines.append(f"*NSET, NSET={set_name}")
            ids = [str(n + 1) for n in members]
            lines += [", ".join(ids[k:k + 16]) for k in range(0, len(ids), 16)]
        with open(path, "w", newline="\n") as out:
            out.write("\n".join(lines) + "\n")
        print(f"{path}: {len(self.nodes)} nodes, {len(self.elements)} elements, y {number(self.levels[0])} .. "
              f"{number(self.levels[-1])} cm, sets " + ", ".join(f"{k} ({len(v)})" for k, v in self.node_sets.items()))
