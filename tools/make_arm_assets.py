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
