#!/usr/bin/python3
"""Make the polygonal surfaces of the biceps flexion scenes (cm, OBJ).

The paper's Fig. 17 (Chen & Zeltzer 1992, section 5.4) shows a human biceps
attached at the shoulder, its forearm end free, and a forearm that follows
it. Their geometry was digitised from a plastic model; ours is procedural,
in the scenes' frame: y up along the hanging upper arm, +x anterior, +z
lateral, the elbow's hinge at the origin with its axis along +z (flexion
turns the forearm from -y toward +x). Every shape is a closed tube swept
along a path with an elliptic section (a lathe with a bent axis):

  assets/arm_biceps.obj
      The two-headed biceps: the long head (lateral, z > 0) and the short
      head (medial, z < 0) are two spindles that share their distal tendon
      at (1.6, -3.3, 0) and part toward the shoulder, where they end at
      y = 26.8 some 1.1 cm apart; they overlap in the belly (y ~ 4 .. 16),
      which is 2.6 cm deep and 2.8 cm wide. Everything lies inside the
      scenes' FEM box x in [-0.2, 3.4], y in [-3.5, 27], z in [-1.5, 1.5]
      (the script checks it), so it rides on the mesh.
  assets/arm_humerus.obj
      A prop: the shaft from the elbow up to the head, the condyles across
      the hinge axis, the head at y ~ 28.5.
  assets/arm_forearm.obj
      The radius (with the bicipital tuberosity, the biceps' insertion, near
      (1.83, -4, 0)) and the ulna (with the olecranon behind the hinge), 25 cm,
      hanging at the rest angle 0; drawn with the joint's rigid transform.
  assets/arm_hand.obj
      A simple hand (palm and a block of fingers) at the forearm's end, y ~ -30.
  assets/arm_weight.obj
      The hand load of the dynamic scene: a ball held at the hand point (0.6, -30, 0).

The three muscles of scenes/arm_flexion.toml, each laid on what lies under
it at a clearance of CLEARANCE cm (checked: no vertex of one within it of
another's surface, none inside another; the biceps CAGE_ROOM more over the
brachialis) so that their FEM meshes, which the scene cages from these
surfaces with `myofem cage` as it loads, start apart and meet only as they
bulge and slide:

  assets/arm_brachialis.obj
      The brachialis, deep to the biceps: a flat, wide spindle (up to 1.9 cm
      thick, 3.6 cm wide) on the front of the humerus's lower half, from
      y = 17 down over the condyles to y = -1.8 near the ulna's coronoid.
  assets/arm_flexion_biceps.obj
      The biceps of the three-muscle arm: the two heads of arm_biceps.obj
      (same sections, same parting toward the shoulder), laid on the front of
      the brachialis and, above it, of the humerus; its distal end at
      y = -1.6, in front of the brachialis's.
  assets/arm_triceps.obj
      The triceps behind the humerus: one thick spindle (up to 2.9 cm deep,
      4 cm wide) from y = 25.5 below the humerus's head down to y = 4.2, its
      tendon's insertion on the olecranon's tip, behind the hinge.

Every mesh is closed, consistently oriented with outward normals, checked.
Deterministic: same numbers, same bytes. Run from anywhere:

    /usr/bin/python3 tools/make_arm_assets.py [--out-dir assets]
"""

import argparse
import math
import os
import sys

import numpy as np

from polygon_mesh import check_closed_and_oriented, signed_volume, write_obj

AROUND = 20          # points around each ring
CLEARANCE = 0.3      # cm between the arm_flexion muscles at rest, and from them to the humerus
# cm more between the biceps and the brachialis it lies on: their FEM meshes are
# cages (myofem cage) a little larger than the surfaces, and the cages must start
# apart by more than the scene's contact margin (tests/app/test_arm_flexion.cpp)
CAGE_ROOM = 0.45
FEM_BOX = (np.array([-0.2, -3.5, -1.5]), np.array([3.4, 27.0, 1.5]))


def smoothstep(a, b, x):
    t = np.clip((x - a) / (b - a), 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def tube(path, half_a, half_b, normal_hint, around=AROUND):
    """A closed tube along `path` (#rings x 3): at each station an ellipse with
    semi-axis half_a along the section's first direction (perpendicular to the
    path, in the plane of normal_hint) and half_b along the second; tips close
    the ends. Returns (vertices, polygons), polygons outward."""
    path = np.asarray(path, dtype=float)
    rings = []
    for i, centre in enumerate(path):
        tangent = path[min(i + 1, len(path) - 1)] - path[max(i - 1, 0)]
        tangent /= np.linalg.norm(tangent)
        first = np.asarray(normal_hint, dtype=float) - np.dot(normal_hint, tangent) * tangent
        first /= np.linalg.norm(first)
        second = np.cross(tangent, first)
        angles = 2.0 * math.pi * np.arange(around) / around
        rings.append(centre + np.outer(half_a[i] * np.cos(angles), first) + np.outer(half_b[i] * np.sin(angles), second))
    rings = np.array(rings)
    n = around
    start_tip = path[0] - 0.3 * min(half_a[0], half_b[0]) * (path[1] - path[0]) / np.linalg.norm(path[1] - path[0])
    end_tip = path[-1] + 0.3 * min(half_a[-1], half_b[-1]) * (path[-1] - path[-2]) / np.linalg.norm(path[-1] - path[-2])
    vertices = np.vstack([rings.reshape(-1, 3), start_tip, end_tip])
    first_tip, last_tip = len(path) * n, len(path) * n + 1
    polygons = []
    for r in range(len(path) - 1):
        for a in range(n):
            b = (a + 1) % n
            polygons.append((r * n + a, r * n + b, (r + 1) * n + b, (r + 1) * n + a))
    for a in range(n):
        b = (a + 1) % n
        polygons.append((first_tip, b, a))
        polygons.append((last_tip, (len(path) - 1) * n + a, (len(path) - 1) * n + b))
    if signed_volume(vertices, polygons) < 0.0:
        polygons = [tuple(reversed(p)) for p in polygons]
    return vertices, polygons


def ball(centre, radius, around=AROUND, rings=12):
    """A UV sphere as a tube along a diameter with a round profile."""
    s = np.cos(math.pi * (np.arange(rings) + 0.5) / rings)
    path = np.array(centre) + np.outer(-s * radius, [0.0, 1.0, 0.0])
    half = radius * np.sqrt(1.0 - s * s)
    return tube(path, half, half, [1.0, 0.0, 0.0], around)


def merge(parts):
    vertices, polygons, offset = [], [], 0
    for v, p in parts:
        vertices.append(v)
        polygons += [tuple(i + offset for i in q) for q in p]
        offset += len(v)
    return np.vstack(vertices), polygons


def check_closed_and_positive(name, vertices, polygons):
    """Closed, consistently oriented, and outward: a positive enclosed volume."""
    check_closed_and_oriented(name, polygons)
    if signed_volume(vertices, polygons) <= 0.0:
        sys.exit(f"{name}: encloses no positive volume (inward normals)")


def biceps():
    """Two heads along y from the shared distal tendon to the shoulder."""
    y = np.linspace(-3.3, 26.8, 41)
    # section of one head: half-depth (x) and half-width (z), cm
    belly = np.exp(-((y - 9.0) / 8.0) ** 2)
    half_depth = 0.32 + 0.98 * belly + 0.18 * smoothstep(18.0, 26.8, y)
    half_width = 0.30 + 1.10 * belly
    parts = []
    for side, depth_shift in ((1.0, 0.15), (-1.0, -0.15)):  # long head lateral (+z), short head medial
        spread = smoothstep(6.0, 24.0, y)
        z = side * 0.55 * spread
        x = 1.6 + depth_shift * spread
        path = np.column_stack([x, y, z])
        width = half_width * (1.0 - 0.35 * spread)
        parts.append(tube(path, half_depth, width, [1.0, 0.0, 0.0]))
    return merge(parts)


def humerus():
    shaft_y = np.linspace(0.8, 27.0, 24)
    shaft_x = -0.4 - 1.0 * (shaft_y - 0.8) / 26.2
    radius = 0.85 + 0.25 * np.exp(-((shaft_y - 1.5) / 2.5) ** 2)
    shaft = tube(np.column_stack([shaft_x, shaft_y, np.zeros_like(shaft_y)]), radius, radius, [1.0, 0.0, 0.0])
    z = np.linspace(-2.3, 2.3, 13)
    condyle_radius = 0.95 + 0.15 * np.cos(math.pi * z / 2.3) ** 2
    condyles = tube(np.column_stack([-0.1 + 0 * z, 0 * z, z]), condyle_radius, condyle_radius, [1.0, 0.0, 0.0])
    head = ball([-1.7, 28.3, 0.0], 2.2)
    return merge([shaft, condyles, head])


def forearm():
    y = np.linspace(-0.9, -25.0, 22)
    radius_path = np.column_stack([0.95 - 0.2 * (y + 0.9) / -24.1, y, -0.35 - 0.7 * (y + 0.9) / -24.1])
    r = 0.55 + 0.25 * smoothstep(-18.0, -25.0, y)
    radius_bone = tube(radius_path, r, r * 0.85, [1.0, 0.0, 0.0])
    tuberosity = ball([1.45, -4.0, -0.05], 0.45)
    y = np.linspace(1.6, -25.0, 24)
    ulna_path = np.column_stack([-0.55 + 0.15 * (1.6 - y) / 26.6, y, 0.55 + 0.25 * (1.6 - y) / 26.6])
    u = 0.45 + 0.45 * np.exp(-((y - 0.6) / 2.0) ** 2)
    ulna = tube(ulna_path, u, u, [1.0, 0.0, 0.0])
    return merge([radius_bone, tuberosity, ulna])


def hand():
    y = np.linspace(-25.2, -34.5, 14)
    palm_depth = 0.9 - 0.45 * smoothstep(-30.0, -34.5, y)
    palm_width = 1.3 + 0.6 * smoothstep(-25.2, -28.0, y) - 0.5 * smoothstep(-31.0, -34.5, y)
    palm = tube(np.column_stack([0.4 + 0 * y, y, 0 * y]), palm_depth, palm_width, [1.0, 0.0, 0.0])
    thumb_y = np.linspace(-26.5, -30.5, 6)
    thumb = tube(np.column_stack([1.0 + 0.15 * (thumb_y + 26.5), thumb_y, -1.6 + 0 * thumb_y]),
                 0.35 + 0 * thumb_y, 0.35 + 0 * thumb_y, [1.0, 0.0, 0.0])
    return merge([palm, thumb])


def weight():
    return ball([2.6, -30.0, 0.0], 2.0)


def smooth_max(a, b, sharpness=12.0):
    """A smooth max (log-sum-exp), at most log(2)/sharpness above the max."""
    top = np.maximum(a, b)
    return top + np.log(np.exp(sharpness * (a - top)) + np.exp(sharpness * (b - top))) / sharpness


def bump(y, centre, width):
    return np.exp(-((y - centre) / width) ** 2)


def humerus_extent(y, side):
    """How far the humerus reaches in front (side = +1, largest x) or behind
    (side = -1, smallest x, returned negated) at height y, near z = 0: the
    shaft, the condyles across the hinge and the head, as humerus() makes
    them (a smooth max of the three, never below the true extent)."""
    shaft_x = -0.4 - 1.0 * (y - 0.8) / 26.2
    radius = 0.85 + 0.25 * np.exp(-((y - 1.5) / 2.5) ** 2)
    shaft = side * shaft_x + radius
    shaft = np.where((y > 0.8) & (y < 27.0), shaft, -10.0)
    condyles = np.where(np.abs(y) < 1.1, side * -0.1 + np.sqrt(np.clip(1.1 ** 2 - y ** 2, 0.0, None)), -10.0)
    head = np.where(np.abs(y - 28.3) < 2.2, side * -1.7 + np.sqrt(np.clip(2.2 ** 2 - (y - 28.3) ** 2, 0.0, None)),
                    -10.0)
    return smooth_max(smooth_max(shaft, condyles), head)


def brachialis_sections(y):
    """Centre x, half-thickness (x) and half-width (z) of the brachialis."""
    half_thickness = 0.22 + 0.73 * bump(y, 5.0, 6.5)
    half_width = 0.35 + 1.45 * bump(y, 5.0, 7.0)
    # below the condyles' middle it leaves the bone, slanting back to its insertion
    centre = (humerus_extent(np.maximum(y, -0.2), 1.0) + CLEARANCE * (1.0 + 0.3 * bump(y, 0.0, 1.5)) + half_thickness +
              0.25 * np.minimum(y, 0.0))
    return centre, half_thickness, half_width


# Each muscle as heads: for stations y, per head its path's x and z and its
# section's half-axes along x and z (tube() sweeps them).

def brachialis_heads(y):
    centre, half_thickness, half_width = brachialis_sections(y)
    z = 0.45 * (1.0 - smoothstep(-1.8, 2.0, y))   # its insertion lies medial, on the ulna
    return [(centre, z, half_thickness, half_width)]


def flexion_biceps_heads(y):
    """The two heads of biceps(), laid on the brachialis and the humerus."""
    belly = np.exp(-((y - 9.0) / 8.0) ** 2)
    half_depth = 0.32 + 0.98 * belly + 0.18 * smoothstep(18.0, 26.8, y)
    half_width = 0.30 + 1.10 * belly
    # over the brachialis, and past its top end blending down onto the humerus
    brachialis_centre, brachialis_half, _ = brachialis_sections(np.minimum(y, 17.0))
    bone = humerus_extent(np.maximum(y, -0.2), 1.0)
    under = bone + (brachialis_centre + brachialis_half - bone) * (1.0 - smoothstep(17.5, 21.0, y))
    # (the sections tilt where the path bends over the condyles: a little more room there)
    base = smooth_max(under, bone) + CLEARANCE * (1.0 + 0.5 * (1.0 - smoothstep(1.0, 5.0, y))) + CAGE_ROOM
    heads = []
    for side, depth_shift in ((1.0, 0.15), (-1.0, -0.15)):
        spread = smoothstep(6.0, 24.0, y)
        z = side * 0.55 * spread
        x = base + half_depth + depth_shift * spread + 0.15 * spread
        width = half_width * (1.0 - 0.35 * spread)
        heads.append((x, z, half_depth, width))
    return heads


def triceps_heads(y):
    half_depth = 0.45 + 1.0 * bump(y, 13.0, 8.0)
    half_width = 0.7 + 1.3 * bump(y, 12.0, 9.0)
    centre = -humerus_extent(y, -1.0) - CLEARANCE - half_depth
    return [(centre, 0.0 * y, half_depth, half_width)]


MUSCLE_SPANS = {"arm_brachialis": (brachialis_heads, -1.8, 17.0), "arm_flexion_biceps": (flexion_biceps_heads, -1.6, 26.8),
                "arm_triceps": (triceps_heads, 4.2, 25.5)}


def muscle_surface(name):
    heads_of, first, last = MUSCLE_SPANS[name]
    y = np.linspace(first, last, 41)
    return merge([tube(np.column_stack([x, y, z]), half_x, half_z, [1.0, 0.0, 0.0])
                  for x, z, half_x, half_z in heads_of(y)])


def triangles(polygons):
    return np.array([(p[0], p[k], p[k + 1]) for p in polygons for k in range(1, len(p) - 1)])


def point_triangle_distances(points, vertices, polygons):
    """The distance of each point to the nearest triangle of a surface (Ericson's
    closest point, vectorised over triangles), #points."""
    tri = vertices[triangles(polygons)]
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    out = np.empty(len(points))
    for i, x in enumerate(points):
        ab, ac, ax = b - a, c - a, x - a
        d1, d2 = np.einsum("ij,ij->i", ab, ax), np.einsum("ij,ij->i", ac, ax)
        bx, cx = x - b, x - c
        d3, d4 = np.einsum("ij,ij->i", ab, bx), np.einsum("ij,ij->i", ac, bx)
        d5, d6 = np.einsum("ij,ij->i", ab, cx), np.einsum("ij,ij->i", ac, cx)
        va, vb, vc = d3 * d6 - d5 * d4, d5 * d2 - d1 * d6, d1 * d4 - d3 * d2
        denominator = va + vb + vc
        denominator = np.where(np.abs(denominator) > 1e-300, denominator, 1e-300)
        v, w = vb / denominator, vc / denominator
        q = a + ab * v[:, None] + ac * w[:, None]
        # regions outside the face, in Ericson's order of precedence
        q = np.where(((vb <= 0) & (d2 >= 0) & (d6 <= 0))[:, None], a + ac * (d2 / np.where(d2 - d6 != 0, d2 - d6, 1))[:, None], q)
        e = (d4 - d3) + (d5 - d6)
        q = np.where(((va <= 0) & (d4 - d3 >= 0) & (d5 - d6 >= 0))[:, None],
                     b + (c - b) * ((d4 - d3) / np.where(e != 0, e, 1))[:, None], q)
        q = np.where(((vc <= 0) & (d1 >= 0) & (d3 <= 0))[:, None], a + ab * (d1 / np.where(d1 - d3 != 0, d1 - d3, 1))[:, None], q)
        q = np.where(((d6 >= 0) & (d5 <= d6))[:, None], c, q)
        q = np.where(((d3 >= 0) & (d4 <= d3))[:, None], b, q)
        q = np.where(((d1 <= 0) & (d2 <= 0))[:, None], a, q)
        out[i] = np.sqrt(np.min(np.einsum("ij,ij->i", x - q, x - q)))
    return out


def winding_numbers(points, vertices, polygons):
    """The generalised winding number of a closed surface at each point (1 inside, 0 outside)."""
    tri = vertices[triangles(polygons)]
    out = np.empty(len(points))
    for i, x in enumerate(points):
        a, b, c = tri[:, 0] - x, tri[:, 1] - x, tri[:, 2] - x
        la, lb, lc = np.linalg.norm(a, axis=1), np.linalg.norm(b, axis=1), np.linalg.norm(c, axis=1)
        numerator = np.einsum("ij,ij->i", a, np.cross(b, c))
        denominator = (la * lb * lc + np.einsum("ij,ij->i", a, b) * lc + np.einsum("ij,ij->i", b, c) * la +
                       np.einsum("ij,ij->i", c, a) * lb)
        out[i] = np.sum(2.0 * np.arctan2(numerator, denominator)) / (4.0 * math.pi)
    return out


def check_apart(name, mesh, others, clearance):
    """No vertex of `mesh` inside any of `others`, nor nearer than `clearance` to one, and back."""
    for other_name, other in others:
        for (a_name, (va, pa)), (b_name, (vb, pb)) in (((name, mesh), (other_name, other)),
                                                       ((other_name, other), (name, mesh))):
            inside = winding_numbers(va, vb, pb) > 0.5
            if inside.any():
                sys.exit(f"{a_name}: {inside.sum()} vertices inside {b_name}")
            nearest = point_triangle_distances(va, vb, pb).min()
            if nearest < clearance:
                sys.exit(f"{a_name}: a vertex {nearest:.4f} cm from {b_name}, under the clearance {clearance}")
            print(f"{a_name}: {nearest:.3f} cm from {b_name} at the nearest")


def number(x):
    text = f"{x:.5f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    default_out = os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "assets")
    parser.add_argument("--out-dir", default=os.path.normpath(default_out))
    out_dir = parser.parse_args().out_dir
    os.makedirs(out_dir, exist_ok=True)
    shapes = [
        ("arm_biceps", "two-headed biceps spindle, embedded in the FEM box", biceps()),
        ("arm_humerus", "humerus prop (shaft, condyles, head)", humerus()),
        ("arm_forearm", "radius and ulna at the rest angle 0, on the elbow joint", forearm()),
        ("arm_hand", "a simple hand at the forearm's end, on the elbow joint", hand()),
        ("arm_weight", "the hand load, a ball at the hand", weight()),
    ]
    arm = {name: muscle_surface(name) for name in MUSCLE_SPANS}
    shapes += [
        ("arm_brachialis", "brachialis on the humerus's front, under the biceps (scenes/arm_flexion.toml)",
         arm["arm_brachialis"]),
        ("arm_flexion_biceps", "two-headed biceps laid on the brachialis (scenes/arm_flexion.toml)",
         arm["arm_flexion_biceps"]),
        ("arm_triceps", "triceps behind the humerus (scenes/arm_flexion.toml)", arm["arm_triceps"]),
    ]
    # the muscles keep their clearance from each other and from the humerus;
    # the biceps' two heads overlap each other by design (one surface)
    humerus_mesh = shapes[1][2]
    names = list(arm)
    for i, name in enumerate(names):
        check_apart(name, arm[name], [(other, arm[other]) for other in names[i + 1:]] + [("arm_humerus", humerus_mesh)],
                    0.8 * CLEARANCE)
    for name, description, (vertices, polygons) in shapes:
        check_closed_and_positive(name, vertices, polygons)
        if name == "arm_biceps":
            low, high = FEM_BOX
            if (vertices < low - 1e-9).any() or (vertices > high + 1e-9).any():
                sys.exit("arm_biceps: a vertex lies outside the FEM box")
        write_obj(os.path.join(out_dir, name + ".obj"), name, description, vertices, polygons,
                  "tools/make_arm_assets.py", number)


if __name__ == "__main__":
    main()
