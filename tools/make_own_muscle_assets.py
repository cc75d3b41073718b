#!/usr/bin/python3
"""Make the surfaces of scenes/own_muscle.toml: a user's own muscle (cm, OBJ).

The shipped example of `myofem cage` (README, "Your own muscle"): a muscle
the box generator could not make, in a y-up frame, about the size of the
paper's frog gastrocnemius:

  assets/own_muscle.obj
      A fusiform muscle 10 cm from tendon tip to tendon tip along x, its
      centreline an arch (bowing 1.3 cm up, y) with an S across it (0.5 cm
      in z). Its elliptic section tapers from a 2.2 x 1.3 cm belly to thin
      tendons and turns by 40 degrees from end to end (the belly's width
      lies along z at the near end, turns toward y). 28 points around x 40
      rings, tips closing both ends: 2184 triangles and quads.
  assets/own_bone.obj
      A bone the muscle's origin (its +x end) holds on to: a shaft along y
      with rounded, knobbed ends, 6 cm long, 0.35 cm beyond the tendon tip.
      `--attach assets/own_bone.obj:0.5` ties the cage's nodes within
      0.5 cm of it to it.

Every mesh is closed and consistently oriented with outward normals,
checked. Deterministic: same numbers, same bytes.

    /usr/bin/python3 tools/make_own_muscle_assets.py [--out-dir assets]
    /usr/bin/python3 tools/make_own_muscle_assets.py --scene build/src/app/myofem
        also writes scenes/own_muscle.toml: the scene `myofem cage` writes for
        the surface and the bone, with its [mesh] table made the generator
        (generator = "cage" and the same options), so the scene cages the
        surface as it loads
"""

import argparse
import math
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

from polygon_mesh import check_closed_and_oriented, closed_tube, orient_outward, signed_volume, write_obj

AROUND = 28
RINGS = 40
LENGTH = 10.0   # cm, tip to tip along x


def muscle():
    rings = []
    ts = np.linspace(0.0, 1.0, RINGS + 2)[1:-1]
    for t in ts:
        centre = np.array([LENGTH * (t - 0.5), 1.3 * math.sin(math.pi * t), 0.5 * math.sin(2.0 * math.pi * t)])
        ahead = np.array([LENGTH, 1.3 * math.pi * math.cos(math.pi * t), math.pi * math.cos(2.0 * math.pi * t)])
        tangent = ahead / np.linalg.norm(ahead)
        first = np.array([0.0, 0.0, 1.0]) - tangent[2] * tangent
        first /= np.linalg.norm(first)
        second = np.cross(tangent, first)
        belly = math.sin(math.pi * t) ** 0.8
        half_a = 0.12 + 0.98 * belly     # across, along z at first
        half_b = 0.10 + 0.55 * belly
        turn = math.radians(40.0) * t
        angles = 2.0 * math.pi * np.arange(AROUND) / AROUND
        x, y = half_a * np.cos(angles), half_b * np.sin(angles)
        u = math.cos(turn) * x - math.sin(turn) * y
        v = math.sin(turn) * x + math.cos(turn) * y
        rings.append(centre + np.outer(u, first) + np.outer(v, second))
    rings = np.array(rings)
    first_tip = np.array([-0.5 * LENGTH, 0.0, 0.0])
    last_tip = np.array([0.5 * LENGTH, 0.0, 0.0])
    vertices, polygons = closed_tube(rings, first_tip, last_tip)
    return vertices, orient_outward(vertices, polygons)


def bone():
    """A shaft along y at x = 5.35 + radius, knobbed ends, lathed."""
    around = 20
    profile = [(-3.0, 0.0), (-3.0, 0.25), (-2.8, 0.42), (-2.5, 0.45), (-2.2, 0.36), (-1.8, 0.3), (1.8, 0.3),
               (2.2, 0.36), (2.5, 0.45), (2.8, 0.42), (3.0, 0.25), (3.0, 0.0)]
    axis_x = 0.5 * LENGTH + 0.35 + 0.3
    rings = []
    for y, r in profile[1:-1]:
        angles = 2.0 * math.pi * np.arange(around) / around
        rings.append(np.stack([axis_x + r * np.cos(angles), np.full(around, y), r * np.sin(angles)], axis=1))
    rings = np.array(rings)
    vertices, polygons = closed_tube(rings, np.array([axis_x, profile[0][0], 0.0]), np.array([axis_x, profile[-1][0], 0.0]))
    return vertices, orient_outward(vertices, polygons)


def number(value):
    text = f"{round(float(value), 6) + 0.0:.6f}"
    return "0.000000" if text == "-0.000000" else text


def write_scene(myofem, assets, scene_path):
    """The scene `myofem cage` writes, its [mesh] made the generator."""
    with tempfile.TemporaryDirectory() as out:
        surface, bone_file = os.path.join(assets, "own_muscle.obj"), os.path.join(assets, "own_bone.obj")
        subprocess.run([myofem, "cage", surface, "--attach", bone_file + ":0.5", "-o", out], check=True,
                       stdout=subprocess.DEVNULL)
        text = open(os.path.join(out, "scene.toml")).read()
    match = re.search(r"\[mesh\]\n.*?\n\n", text, re.S)
    bricks = re.search(r"(\d+) x (\d+) x (\d+) twenty-node bricks", text).groups()
    mesh = ("[mesh]\n"
            'generator = "cage"              # cage the surface as the scene loads (kept in own_muscle.cage.inp)\n'
            'surface = "../assets/own_muscle.obj"  # the muscle, relative to this scene\n'
            'unit = "cm"                     # the surface\'s length unit: mm, cm or m\n'
            f"bricks = [{', '.join(bricks)}]             # across its width, its thickness, along it (myofem cage's default)\n"
            'attach = [{ file = "../assets/own_bone.obj", distance = 0.5 }]  # node set OWN_BONE: the nodes within 0.5 cm\n\n')
    text = text[:match.start()] + mesh + text[match.end():]
    text = re.sub(r'file = "[^"]*own_muscle\.obj"', 'file = "../assets/own_muscle.obj"', text)
    text = re.sub(r'file = "[^"]*own_bone\.obj"', 'file = "../assets/own_bone.obj"', text)
    header = ("# Your own muscle (README, \"Your own muscle\"): made by `myofem cage assets/own_muscle.obj\n"
              "# --attach assets/own_bone.obj:0.5` (tools/make_own_muscle_assets.py --scene), with the\n"
              "# [mesh] table turned into the generator, so the scene cages the surface as it loads.\n"
              "# The surface is arched, S-bent, tapered and twisted: no box of bricks holds it.\n#\n")
    text = header + text.replace("scene.toml", "scenes/own_muscle.toml")
    with open(scene_path, "w", newline="\n") as f:
        f.write(text)
    print(f"{scene_path}: written")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    root = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir))
    parser.add_argument("--out-dir", default=os.path.join(root, "assets"))
    parser.add_argument("--scene", metavar="MYOFEM", help="also write scenes/own_muscle.toml with this myofem")
    args = parser.parse_args()
    os.makedirs(args.out_dir, exist_ok=True)
    for name, description, (vertices, polygons) in [
            ("own_muscle", "an arched, S-bent, tapered, twisted fusiform muscle for myofem cage", muscle()),
            ("own_bone", "a bone the muscle's origin holds on to (--attach)", bone())]:
        check_closed_and_oriented(name, polygons)
        if signed_volume(vertices, polygons) <= 0.0:
            sys.exit(f"{name}: encloses no positive volume")
        write_obj(os.path.join(args.out_dir, name + ".obj"), name, description, vertices, polygons,
                  "tools/make_own_muscle_assets.py", number)
    if args.scene:
        write_scene(args.scene, args.out_dir, os.path.join(root, "scenes", "own_muscle.toml"))


if __name__ == "__main__":
    main()
