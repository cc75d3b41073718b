#!/usr/bin/python3
"""Make the polygonal surfaces of the frog gastrocnemius scene (cm, OBJ).

Chen & Zeltzer (1992), section 3.1, built the frog gastrocnemius surface from
"the top and side dimensions measured" on the muscle: "Swivel was used to lathe
a polyhedral model" of 576 polygons. This script does the same from a profile
table: at each station z along the muscle it takes the half-width (top view,
x) and half-depth (side view, y) and sweeps an ellipse through them.

  assets/frog_gastrocnemius.obj
      The muscle, along z from its origin (z = 0, the knee) to its Achilles
      tendon (z = 6). 24 points around x 23 rings = 22 bands of 24 quads (528)
      plus two slightly domed end caps of 24 triangles (48): 576 polygons,
      554 vertices. Belly 0.96 cm wide and 0.80 cm deep at z = 2.0 .. 2.5,
      tapering to about 0.2 cm at the tendon ends. It lies inside the scene's
      FEM box (1 x 1 x 6 cm, origin (-0.5, -0.5, 0)): |x|, |y| <= 0.49 and
      0.01 <= z <= 5.99, which the script checks.
  assets/frog_bone.obj
      A femur-like prop for the set-up of the paper's Fig. 12: a shaft with
      knobbed, rounded ends, lathed about the x axis, 3 cm long, at z = -0.8
      (below the muscle's origin). 16 around x 19 rings: 288 quads and 32
      triangles, 320 polygons.
  assets/frog_clamp.obj
      The tendon clamp of Fig. 12: a horseshoe (a 300 degree torus segment with
      flat ends) lying in the plane z = 6.8 around the muscle's axis, open
      towards -y. 12 around the tube x 24 bands: 288 quads and 24 triangles,
      312 polygons.

Every mesh is closed, consistently oriented with outward normals
(counter-clockwise seen from outside) and checked for both. The output is
deterministic: same numbers, same bytes.

Run from anywhere (the system python, which has numpy):

    /usr/bin/python3 tools/make_frog_assets.py [--out-dir assets]
"""

import argparse
import math
import os
import sys

import numpy as np

from polygon_mesh import (check_closed_and_oriented, closed_tube, orient_outward, pchip, signed_volume,
                          write_obj)

# muscle profile: station z (cm), half-width along x (cm), half-depth along y (cm)
MUSCLE_PROFILE = np.array([
    # z     half-width  half-depth
    [0.00, 0.12, 0.10],
    [0.30, 0.20, 0.16],
    [0.80, 0.34, 0.27],
    [1.40, 0.44, 0.36],
    [2.00, 0.48, 0.40],
    [2.50, 0.48, 0.40],
    [3.00, 0.46, 0.38],
    [3.60, 0.40, 0.33],
    [4.20, 0.31, 0.25],
    [4.80, 0.21, 0.17],
    [5.40, 0.13, 0.11],
    [6.00, 0.10, 0.08],
])
MUSCLE_AROUND = 24
MUSCLE_BANDS = 22
MUSCLE_TIPS = (0.01, 5.99)   # cap apexes, cm
MUSCLE_RINGS = (0.05, 5.95)  # first and last ring, cm
MUSCLE_POLYGONS = 576        # the paper's count

# the FEM box the muscle must stay inside (with a 0.01 cm margin)
BOX_HALF_EXTENT = 0.49
BOX_Z_RANGE = (0.01, 5.99)

BONE_AROUND = 16
BONE_RINGS = 19
BONE_HALF_LENGTH = 1.5  # cm
BONE_SHAFT_RADIUS = 0.16
BONE_KNOB_RADIUS = 0.25
BONE_KNOB_CENTRE = 1.25  # |x| of the knob centres
BONE_HEIGHT = -0.8       # z of the bone's axis

CLAMP_AROUND = 12
CLAMP_BANDS = 24
CLAMP_MAJOR_RADIUS = 0.30
CLAMP_TUBE_RADIUS = 0.07
CLAMP_HEIGHT = 6.8
CLAMP_SPAN_DEGREES = (-60.0, 240.0)  # the gap is centred on -y


def check_outward_normals(name, vertices, polygons, axis_point, axis_direction):
    """Each polygon's normal points away from the shape's axis (or its arc)."""
    direction = np.asarray(axis_direction, dtype=float)
    for p in polygons:
        a, b, c = (vertices[i] for i in p[:3])
        normal = np.cross(b - a, c - a)
        centre = np.mean([vertices[i] for i in p], axis=0)
        offset = axis_point(centre)
        radial = offset - np.dot(offset, direction) * direction if direction.any() else offset
        if np.linalg.norm(radial) > 1e-9 and np.dot(normal, radial) <= 0.0:
            sys.exit(f"{name}: a polygon faces inward")


def muscle():
    z = np.linspace(MUSCLE_RINGS[0], MUSCLE_RINGS[1], MUSCLE_BANDS + 1)
    half_width = pchip(MUSCLE_PROFILE[:, 0], MUSCLE_PROFILE[:, 1], z)
    half_depth = pchip(MUSCLE_PROFILE[:, 0], MUSCLE_PROFILE[:, 2], z)
    angle = 2.0 * math.pi * np.arange(MUSCLE_AROUND) / MUSCLE_AROUND
    rings = np.stack([
        np.stack([w * np.cos(angle), d * np.sin(angle), np.full_like(angle, zr)], axis=1)
        for zr, w, d in zip(z, half_width, half_depth)
    ])
    vertices, polygons = closed_tube(rings, np.array([0.0, 0.0, MUSCLE_TIPS[0]]),
                                     np.array([0.0, 0.0, MUSCLE_TIPS[1]]))
    polygons = orient_outward(vertices, polygons)
    check_outward_normals("muscle", vertices, polygons,
                          lambda c: c - np.array([0.0, 0.0, 3.0]), (0.0, 0.0, 0.0))
    if len(polygons) != MUSCLE_POLYGONS:
        sys.exit(f"muscle: {len(polygons)} polygons, expected {MUSCLE_POLYGONS}")
    low, high = vertices.min(axis=0), vertices.max(axis=0)
    if (np.abs(vertices[:, :2]).max() > BOX_HALF_EXTENT or low[2] < BOX_Z_RANGE[0] - 1e-12 or
            high[2] > BOX_Z_RANGE[1] + 1e-12):
        sys.exit(f"muscle: leaves the FEM box ({low} .. {high})")
    return vertices, polygons


def bone_radius(x):
    distance = abs(x)
    if distance >= BONE_KNOB_CENTRE:
        return math.sqrt(max(BONE_KNOB_RADIUS ** 2 - (distance - BONE_KNOB_CENTRE) ** 2, 0.0))
    # the shaft, widening smoothly into the knobs from |x| = 0.6
    blend = min(max((distance - 0.6) / (BONE_KNOB_CENTRE - 0.6), 0.0), 1.0)
    blend = blend * blend * (3.0 - 2.0 * blend)
    return BONE_SHAFT_RADIUS + (BONE_KNOB_RADIUS - BONE_SHAFT_RADIUS) * blend


def bone():
    # rings cluster towards the rounded ends
    t = np.arange(1, BONE_RINGS + 1) / (BONE_RINGS + 1)
    x = -BONE_HALF_LENGTH * np.cos(math.pi * t)
    angle = 2.0 * math.pi * np.arange(BONE_AROUND) / BONE_AROUND
    rings = np.stack([
        np.stack([np.full_like(angle, xr), bone_radius(xr) * np.cos(angle),
                  BONE_HEIGHT + bone_radius(xr) * np.sin(angle)], axis=1)
        for xr in x
    ])
    vertices, polygons = closed_tube(rings, np.array([-BONE_HALF_LENGTH, 0.0, BONE_HEIGHT]),
                                     np.array([BONE_HALF_LENGTH, 0.0, BONE_HEIGHT]))
    polygons = orient_outward(vertices, polygons)
    check_outward_normals("bone", vertices, polygons,
                          lambda c: c - np.array([0.0, 0.0, BONE_HEIGHT]), (1.0, 0.0, 0.0))
    return vertices, polygons


def clamp():
    start, end = (math.radians(a) for a in CLAMP_SPAN_DEGREES)
    sweep = np.linspace(start, end, CLAMP_BANDS + 1)
    tube = 2.0 * math.pi * np.arange(CLAMP_AROUND) / CLAMP_AROUND
    rings = []
    for phi in sweep:
        radial = np.array([math.cos(phi), math.sin(phi), 0.0])
        centre = CLAMP_MAJOR_RADIUS * radial + np.array([0.0, 0.0, CLAMP_HEIGHT])
        rings.append(np.stack([
            centre + CLAMP_TUBE_RADIUS * (math.cos(theta) * radial + math.sin(theta) * np.array([0, 0, 1.0]))
            for theta in tube
        ]))
    rings = np.stack(rings)
    first_tip = rings[0].mean(axis=0)
    last_tip = rings[-1].mean(axis=0)
    vertices, polygons = closed_tube(rings, first_tip, last_tip)
    polygons = orient_outward(vertices, polygons)

    def from_tube_axis(c):
        radial = np.array([c[0], c[1], 0.0])
        radial /= np.linalg.norm(radial)
        return c - (CLAMP_MAJOR_RADIUS * radial + np.array([0.0, 0.0, CLAMP_HEIGHT]))

    tube_polygons = [p for p in polygons if len(p) == 4]
    check_outward_normals("clamp", vertices, tube_polygons, from_tube_axis, (0.0, 0.0, 0.0))
    return vertices, polygons


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    default_out = os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "assets")
    parser.add_argument("--out-dir", default=os.path.normpath(default_out),
                        help="where to write the OBJ files (default: the repository's assets/)")
    args = parser.parse_args()
    os.makedirs(args.out_dir, exist_ok=True)

    shapes = [
        ("frog_gastrocnemius", "frog gastrocnemius lathed from its top and side profiles "
         "(Chen & Zeltzer 1992, 576 polygons), along z from 0 to 6", muscle),
        ("frog_bone", "femur-like bone along x at z = -0.8 (Fig. 12 prop)", bone),
        ("frog_clamp", "horseshoe tendon clamp in the plane z = 6.8, open towards -y "
         "(Fig. 12 prop)", clamp),
    ]
    for name, description, make in shapes:
        vertices, polygons = make()
        check_closed_and_oriented(name, polygons)
        if signed_volume(vertices, polygons) <= 0.0:
            sys.exit(f"{name}: encloses no volume")
        write_obj(os.path.join(args.out_dir, name + ".obj"), name, description, vertices, polygons,
                  "tools/make_frog_assets.py")


if __name__ == "__main__":
    main()
