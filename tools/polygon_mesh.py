"""Polygon-mesh pieces shared by the procedural asset tools
(tools/make_frog_assets.py, make_calf_assets.py, make_arm_assets.py):
profile interpolation, closed tubes, the closedness and orientation checks,
and the OBJ writer. Deterministic: the same input gives the same bytes."""

import sys

import numpy as np


def pchip(x_knots, y_knots, x):
    """Monotone piecewise-cubic Hermite interpolation (Fritsch-Carlson), so a
    profile never overshoots its table (a belly stays <= its largest entry)."""
    x = np.atleast_1d(np.asarray(x, dtype=float))
    h = np.diff(x_knots)
    delta = np.diff(y_knots) / h
    slopes = np.zeros_like(y_knots)
    for k in range(1, len(x_knots) - 1):
        if delta[k - 1] * delta[k] > 0.0:
            w1 = 2.0 * h[k] + h[k - 1]
            w2 = h[k] + 2.0 * h[k - 1]
            slopes[k] = (w1 + w2) / (w1 / delta[k - 1] + w2 / delta[k])
    slopes[0] = delta[0]
    slopes[-1] = delta[-1]
    out = np.empty_like(x)
    for i, xv in enumerate(x):
        k = min(max(np.searchsorted(x_knots, xv) - 1, 0), len(h) - 1)
        t = (xv - x_knots[k]) / h[k]
        h00 = (1 + 2 * t) * (1 - t) ** 2
        h10 = t * (1 - t) ** 2
        h01 = t * t * (3 - 2 * t)
        h11 = t * t * (t - 1)
        out[i] = (h00 * y_knots[k] + h10 * h[k] * slopes[k] + h01 * y_knots[k + 1] +
                  h11 * h[k] * slopes[k + 1])
    return out


def closed_tube(rings, first_tip, last_tip):
    """Vertices and polygons of a closed tube: quads between consecutive rings
    (each ring n points, same winding), a triangle fan to each tip.
    Returns (vertices #V x 3, list of index tuples)."""
    num_rings, n, _ = rings.shape
    vertices = np.vstack([rings.reshape(-1, 3), first_tip, last_tip])
    first, last = num_rings * n, num_rings * n + 1
    polygons = []
    for r in range(num_rings - 1):
        for a in range(n):
            b = (a + 1) % n
            polygons.append((r * n + a, r * n + b, (r + 1) * n + b, (r + 1) * n + a))
    for a in range(n):
        b = (a + 1) % n
        polygons.append((first, b, a))
        polygons.append((last, (num_rings - 1) * n + a, (num_rings - 1) * n + b))
    return vertices, polygons


def triangles_of(polygons):
    return [(p[0], p[k], p[k + 1]) for p in polygons for k in range(1, len(p) - 1)]


def signed_volume(vertices, polygons):
    total = 0.0
    for a, b, c in triangles_of(polygons):
        total += np.dot(vertices[a], np.cross(vertices[b], vertices[c]))
    return total / 6.0


def orient_outward(vertices, polygons):
    """Reverses every polygon if the surface encloses a negative volume."""
    if signed_volume(vertices, polygons) < 0.0:
        polygons = [tuple(reversed(p)) for p in polygons]
    return polygons


def check_closed_and_oriented(name, polygons):
    """Every directed edge once and its reverse once: closed, manifold, consistent."""
    directed = {}
    for p in polygons:
        for k in range(len(p)):
            edge = (p[k], p[(k + 1) % len(p)])
            directed[edge] = directed.get(edge, 0) + 1
    for (a, b), count in directed.items():
        if count != 1 or directed.get((b, a)) != 1:
            sys.exit(f"{name}: edge {a}-{b} is not shared by exactly two polygons")


def fixed6(value):
    """Six decimals, no negative zero: stable text for the OBJ files."""
    text = f"{round(float(value), 6) + 0.0:.6f}"
    return "0.000000" if text == "-0.000000" else text


def write_obj(path, name, description, vertices, polygons, made_by, number=fixed6):
    """One object `name`, 1-based faces; prints a summary line."""
    counts = {3: 0, 4: 0}
    for p in polygons:
        counts[len(p)] += 1
    lines = [
        f"# {name}: {description}",
        f"# {len(vertices)} vertices, {len(polygons)} polygons "
        f"({counts[4]} quads, {counts[3]} triangles), cm",
        f"# made by {made_by}; do not edit by hand",
        f"o {name}",
    ]
    lines += [f"v {number(x)} {number(y)} {number(z)}" for x, y, z in vertices]
    lines += ["f " + " ".join(str(i + 1) for i in p) for p in polygons]
    with open(path, "w", newline="\n") as out:
        out.write("\n".join(lines) + "\n")
    low, high = vertices.min(axis=0), vertices.max(axis=0)
    print(f"{path}: {len(polygons)} polygons ({counts[4]} quads, {counts[3]} triangles), "
          f"{len(vertices)} vertices, volume {signed_volume(vertices, polygons):.4f} cm^3, "
          f"bounds ({number(low[0])}, {number(low[1])}, {number(low[2])}) .. "
          f"({number(high[0])}, {number(high[1])}, {number(high[2])}) cm")
