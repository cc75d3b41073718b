#!/usr/bin/env python3
"""Plots a myofem experiment CSV as a PNG with matplotlib (Debian python3-matplotlib).

    plot_experiment.py tension-length  tl.csv  tl.png   # Fig. 13: force against length
    plot_experiment.py quick-release   qr.csv  qr.png [more.csv ...]  # Fig. 14: force against time

The CSV is the source of truth; the picture only shows it. Written whole or
not at all (temporary name, then rename).
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {key: [float(r[key]) for r in rows] for key in rows[0]} if rows else {}


def tension_length(data, ax):
    x = data["length_norm"]
    ax.plot(x, data["total_force_dyn"], ":o", label="total (fully active)", markersize=3)
    ax.plot(x, data["passive_force_dyn"], "--s", label="passive", markersize=3)
    ax.plot(x, data["active_force_dyn"], "-^", label="developed (total - passive)", markersize=3)
    ax.set_xlabel("muscle length / rest length")
    ax.set_ylabel("isometric force (dyne)")
    ax.set_title("Tension-length (Chen & Zeltzer 1992, Fig. 13)")


def quick_release(datasets, ax):
    for label, data in datasets:
        ax.plot(data["time_s"], data["force_dyn"], label=label)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("muscle force (dyne)")
    ax.set_title("Quick release (Chen & Zeltzer 1992, Fig. 14)")


def main(argv):
    if len(argv) < 4 or argv[1] not in ("tension-length", "quick-release"):
        print(__doc__, file=sys.stderr)
        return 2
    kind, csv_path, png_path = argv[1], argv[2], argv[3]
    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=120)
    if kind == "tension-length":
        tension_length(read(csv_path), ax)
    else:
        paths = [csv_path] + argv[4:]
        quick_release([(os.path.splitext(os.path.basename(p))[0], read(p)) for p in paths], ax)
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    tmp = os.path.join(os.path.dirname(os.path.abspath(png_path)), "." + os.path.basename(png_path) + ".tmp")
    fig.savefig(tmp, format="png")
    os.replace(tmp, png_path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
