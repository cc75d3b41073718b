#!/usr/bin/env python3
"""Plots a myofem experiment CSV as a PNG with matplotlib (Debian python3-matplotlib).

    plot_experiment.py tension-length  tl.csv  tl.png   # Fig. 13: force against length
    plot_experiment.py quick-release   qr.csv  qr.png [more.csv ...]  # Fig. 14: force against time

The CSV is the source of truth; the picture only shows it. Written whole or
not at all (temporary name, then rename).
"""
import csv
import io
import os
import stat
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


def release_index(force):
    """The last sample before the force first falls below half of what it held."""
    peak = 0.0
    for i, f in enumerate(force):
        peak = max(peak, f)
        if i > 0 and peak > 0.0 and f < 0.5 * force[i - 1] and force[i - 1] > 0.5 * peak:
            return i - 1
    return None


def quick_release(datasets, axes):
    """The whole run, and the drop and the recovery after the release. The
    scale is the force held before the release (plus 15%), so that a spike,
    should a run have one, does not flatten the recovery: it is clipped and
    its peak written in the legend."""
    held = None
    release = None
    for _, data in datasets:
        i = release_index(data["force_dyn"])
        if i is not None and held is None:
            held, release = data["force_dyn"][i], data["time_s"][i]
    if held is None:
        held = max(max(d["force_dyn"]) for _, d in datasets)
    top = 1.15 * held
    for ax in axes:
        for label, data in datasets:
            peak = max(data["force_dyn"])
            if peak > top:
                label += " (peak %.3g dyne, clipped)" % peak
            ax.plot(data["time_s"], data["force_dyn"], label=label)
        ax.axhline(held, color="0.5", linewidth=0.8, linestyle=":", label="held before the release")
        ax.set_ylim(0.0, top)
        ax.set_xlabel("time (s)")
        ax.set_ylabel("muscle force (dyne)")
    axes[0].set_title("Quick release (Chen & Zeltzer 1992, Fig. 14)")
    if release is not None:
        axes[1].set_xlim(release - 0.02, release + 0.18)
        axes[1].set_title("the drop and the recovery")
    axes[0].legend(fontsize="small")


def label(path):
    """myofem's second quick-release CSV is the first's name + _no_force_velocity."""
    stem = os.path.splitext(os.path.basename(path))[0]
    return "without force-velocity" if stem.endswith("_no_force_velocity") else "with force-velocity (" + stem + ")"


def main(argv):
    if len(argv) < 4 or argv[1] not in ("tension-length", "quick-release"):
        print(__doc__, file=sys.stderr)
        return 64  # EX_USAGE: 2 means the write failed
    kind, csv_path, png_path = argv[1], argv[2], argv[3]
    if kind == "tension-length":
        fig, ax = plt.subplots(figsize=(7, 4.5), dpi=120)
        tension_length(read(csv_path), ax)
        ax.grid(True, alpha=0.3)
        ax.legend()
    else:
        fig, axes = plt.subplots(2, 1, figsize=(7, 7), dpi=120)
        paths = [csv_path] + argv[4:]
        quick_release([(label(p), read(p)) for p in paths], axes)
        for ax in axes:
            ax.grid(True, alpha=0.3)
    fig.tight_layout()
    return write_png(fig, png_path)


def write_png(fig, png_path):
    """As myofem writes its outputs (util/atomic_file): a file whole or not at
    all (a temporary name beside it, then a rename), through a symbolic link
    to the file it names; a device or a FIFO (/dev/null, /dev/full) is written
    into, never replaced. Returns 2 (printing nothing: myofem reports it)
    when the write fails."""
    target = os.path.realpath(png_path)
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png")
    data = buffer.getvalue()
    try:
        if os.path.exists(target) and not stat.S_ISREG(os.stat(target).st_mode):
            with open(target, "wb") as out:
                out.write(data)
            return 0
        tmp = os.path.join(os.path.dirname(target), "." + os.path.basename(target) + ".tmp")
        try:
            with open(tmp, "wb") as out:
                out.write(data)
            os.replace(tmp, target)
        finally:
            if os.path.exists(tmp):
                os.remove(tmp)
    except OSError:
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
