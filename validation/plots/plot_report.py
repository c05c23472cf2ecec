#!/usr/bin/python3
"""Draws the figures of a haff validation report.

Usage: /usr/bin/python3 plot_report.py PLOT_DATA.json OUTPUT_DIR [FORMATS]

PLOT_DATA.json is written by `haff validate` (validation/report.cpp): {"synthetic": bool,
"figures": [{"id", "title", "xlabel", "ylabel", "xscale", "yscale", "caption", "vlines",
"series": [{"label", "style": "points"|"line"|"dashed", "x", "y", "yerr"}]}]}. Each figure is
written as OUTPUT_DIR/<id>.png and OUTPUT_DIR/<id>.pdf (FORMATS, default "png,pdf"): theory as
lines, simulation as points with error bars. Null values (non-finite numbers) are skipped.
"""
import json
import math
import multiprocessing
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def finite(*values):
    return all(v is not None and math.isfinite(v) for v in values)


def visible(x, y, xscale, yscale):
    return finite(x, y) and (xscale != "log" or x > 0) and (yscale != "log" or y > 0)


def draw(fig_data, synthetic, out_dir, formats=("png", "pdf")):
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    xscale, yscale = fig_data.get("xscale", "linear"), fig_data.get("yscale", "linear")
    drawn = 0
    for s in fig_data["series"]:
        xs, ys = s["x"], s["y"]
        errs = s.get("yerr") or [None] * len(xs)
        keep = [i for i in range(len(xs)) if visible(xs[i], ys[i], xscale, yscale)]
        if not keep:
            continue
        x = [xs[i] for i in keep]
        y = [ys[i] for i in keep]
        if s["style"] == "points":
            e = [errs[i] if finite(errs[i]) else 0.0 for i in keep]
            if yscale == "log":  # keep the lower bar above zero
                lower = [min(ei, 0.999 * yi) for ei, yi in zip(e, y)]
                e = [lower, e]
            ax.errorbar(x, y, yerr=e, fmt="o", ms=3, capsize=2, lw=0.8, label=s["label"])
        else:
            ax.plot(x, y, "--" if s["style"] == "dashed" else "-", lw=1.4, label=s["label"])
        drawn += 1
    for v in fig_data.get("vlines", []):
        if finite(v):
            ax.axvline(v, color="0.6", ls=":", lw=1)
    if xscale == "symlog":
        ax.set_xscale("symlog", linthresh=1.0)
        xs_all = [x for s in fig_data["series"] for x in s["x"] if finite(x)]
        if xs_all and min(xs_all) >= 0:
            ax.set_xlim(left=0)  # no empty negative decade in front of a grid that starts at 0
    elif drawn:
        ax.set_xscale(xscale)
    if yscale == "symlog":
        ax.set_yscale("symlog", linthresh=1e-3)
    elif drawn:
        ax.set_yscale(yscale)
    ax.set_xlabel(fig_data.get("xlabel", ""))
    ax.set_ylabel(fig_data.get("ylabel", ""))
    ax.set_title(fig_data.get("title", ""), fontsize=10)
    if drawn:
        ax.legend(fontsize=7, loc="best")
    else:
        ax.text(0.5, 0.5, "no data", ha="center", va="center", transform=ax.transAxes)
    if synthetic:
        ax.text(0.5, 0.5, "SYNTHETIC", transform=ax.transAxes, ha="center", va="center", fontsize=40,
                color="red", alpha=0.12, rotation=20)
    fig.tight_layout()
    for ext in formats:
        fig.savefig(f"{out_dir}/{fig_data['id']}.{ext}", dpi=90 if ext == "png" else None)
    plt.close(fig)


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    formats = tuple(f for f in (sys.argv[3] if len(sys.argv) == 4 else "png,pdf").split(",") if f)
    for f in formats:
        if f not in ("png", "pdf", "svg"):
            sys.exit(f"unknown figure format {f!r}: use png, pdf or svg")
    with open(sys.argv[1]) as f:
        data = json.load(f)
    jobs = [(f, data.get("synthetic", False), sys.argv[2], formats) for f in data["figures"]]
    # Two processes: drawing is CPU-bound and the machines this runs on have at least two cores.
    with multiprocessing.Pool(2) as pool:
        pool.starmap(draw, jobs, chunksize=4)
    print(f"{len(data['figures'])} figures written to {sys.argv[2]}")


if __name__ == "__main__":
    main()
