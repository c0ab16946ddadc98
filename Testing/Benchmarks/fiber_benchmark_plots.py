#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Draws FiberRenderBenchmark's JSON lines (--json FILE) as PNG plots.

    /usr/bin/python3 fiber_benchmark_plots.py RESULTS.jsonl OUTPUT_DIR

Writes into OUTPUT_DIR:
  frontier_missed_false.png  missed + false pixel fraction against frame time, per data set
                             and method (the speed/accuracy frontier)
  frontier_rms.png           rms depth error against frame time, same layout
  missed_vs_segment.png      the fiber mapper's missed fraction against segment size
  edit_latency.png           edit CPU work and edit-to-frame-end time against voxels, with
                             Wu et al. 2016 Table 1
  frame_vs_voxels.png        frame time against voxels at a fixed image, with the paper's
                             and the goal's growth per 8x voxels
Needs matplotlib (Debian: python3-matplotlib).
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FLOOR = 1e-5  # zero errors are drawn here on log axes
# Wu et al., VIS 2016, Table 1: polygon-edit update time (s) against voxels, 2^3 macrocells.
PAPER_EDIT = [(1.8e6, 36.0), (16e6, 299.0), (134e6, 2613.0)]

STYLES = {
    # name: (label, colour, marker)
    "fixed": ("fixed segments", "tab:blue", "o"),
    "fixed_norefine": ("fixed, no refinement", "tab:cyan", "v"),
    "guaranteed": ("guaranteed", "tab:green", "*"),
    "bspline": ("B-spline (vs B-spline ref.)", "tab:purple", "s"),
    "bspline_guaranteed": ("B-spline, guaranteed", "tab:pink", "P"),
    "stock": ("stock ray caster, 2D TF band", "tab:red", "x"),
}
# The fiber mapper's backends: filled markers for the GLSL, hollow ones for the CPU backend.
METHODS = {"fiber_mapper": ("fiber GLSL", True), "fiber_cpu": ("fiber CPU backend", False)}
FIBER_METHODS = tuple(METHODS)


def load(path):
    records = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line:
                records.append(json.loads(line))
    return records


def renderer_of(records):
    names = sorted({r.get("gl_renderer") for r in records if r.get("gl_renderer")})
    return ", ".join(names) if names else "unknown OpenGL renderer"


def voxels(r):
    return r["dims"][0] * r["dims"][1] * r["dims"][2]


def style_of(r):
    if r["section"] == "stock":
        return "stock"
    if r["interp"] == "bspline":
        return "bspline_guaranteed" if r["guaranteed"] else "bspline"
    if r["guaranteed"]:
        return "guaranteed"
    return "fixed" if r["refine"] else "fixed_norefine"


def datasets_of(records, sections):
    names = []
    for r in records:
        if r["section"] in sections and r["dataset"] not in names:
            names.append(r["dataset"])
    return names


def grid(n):
    cols = min(3, max(1, n))
    rows = max(1, math.ceil(n / cols))
    return rows, cols


def frontier(records, key, ylabel, path, title):
    names = datasets_of(records, ("fiber", "stock"))
    if not names:
        return
    rows, cols = grid(len(names))
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.4 * rows), squeeze=False)
    handles = {}
    for index, name in enumerate(names):
        ax = axes[index // cols][index % cols]
        subset = [r for r in records if r["dataset"] == name and r["section"] in ("fiber", "stock")]
        for style in STYLES:
            for method in (("stock_2dtf",) if style == "stock" else FIBER_METHODS):
                points = [r for r in subset if style_of(r) == style and r["method"] == method]
                if not points:
                    continue
                label, colour, marker = STYLES[style]
                filled = METHODS.get(method, ("", True))[1]
                if method in METHODS:
                    label = "%s, %s" % (METHODS[method][0], label)
                xs = [r["ms_median"] for r in points]
                ys = [max(FLOOR, key(r)) for r in points]
                if filled or marker in ("x", "+"):
                    h = ax.scatter(xs, ys, c=colour, marker=marker, s=22, alpha=0.8, label=label)
                else:
                    h = ax.scatter(xs, ys, facecolors="none", edgecolors=colour, marker=marker, s=26,
                                   linewidths=1.0, alpha=0.9, label=label)
                handles[label] = h
        if key is missed_false:
            ax.axhline(0.005, color="grey", lw=0.8, ls="--")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(name, fontsize=9)
        ax.grid(True, which="major", alpha=0.3)
        ax.tick_params(labelsize=7)
        if index % cols == 0:
            ax.set_ylabel(ylabel, fontsize=8)
        if index // cols == rows - 1:
            ax.set_xlabel("frame time, ms (median)", fontsize=8)
    for index in range(len(names), rows * cols):
        axes[index // cols][index % cols].axis("off")
    fig.legend(list(handles.values()), list(handles), loc="lower center", ncol=4, fontsize=7, frameon=False)
    fig.suptitle("%s\n(%s; timings of a shared 2-core machine)" % (title, renderer_of(records)), fontsize=10)
    fig.tight_layout(rect=(0, 0.07, 1, 0.96))
    fig.savefig(path, dpi=72)
    plt.close(fig)


def missed_false(r):
    return r["missed_px_frac"] + r["false_px_frac"]


def rms(r):
    return r["rms_depth_err_vox"]


def missed_vs_segment(records, path, method="fiber_mapper"):
    llvmpipe = "llvmpipe" in renderer_of(records)
    fig, ax = plt.subplots(figsize=(6.4, 4.8 if llvmpipe else 4.2))
    for name in datasets_of(records, ("fiber",)):
        points = [r for r in records if r["section"] == "fiber" and r["dataset"] == name and r["interp"] == "linear"
                  and not r["guaranteed"] and r["refine"] and r["method"] == method]
        # the macrocell sweep runs at one segment size; keep the default macrocell's rows
        if not points:
            continue
        macro = max(set(r["macrocell"] for r in points), key=lambda m: sum(p["macrocell"] == m for p in points))
        points = sorted((r for r in points if r["macrocell"] == macro), key=lambda r: r["segment"])
        ax.plot([r["segment"] for r in points], [max(FLOOR, r["missed_px_frac"]) for r in points], marker="o",
                ms=4, label=name)
        guaranteed = [r for r in records if r["section"] == "fiber" and r["dataset"] == name
                      and r["interp"] == "linear" and r["guaranteed"] and r["macrocell"] == macro
                      and r["method"] == method]
        if guaranteed:
            line = ax.lines[-1]
            ax.scatter([guaranteed[0]["segment"] * 4], [max(FLOOR, guaranteed[0]["missed_px_frac"])], marker="*",
                       s=70, color=line.get_color(), zorder=3)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.axhline(0.005, color="grey", lw=0.8, ls="--")
    ax.set_xlabel("segment size, voxels (fixed segments, refinement on)")
    ax.set_ylabel("missed pixel fraction (zero drawn at %g)" % FLOOR)
    ax.set_title("Fiber mapper (GLSL): missed pixels against segment size\n(stars at the right: guaranteed mode; %s)"
                 % renderer_of(records), fontsize=9)
    if llvmpipe:
        fig.text(0.02, 0.01, "llvmpipe ends a shader invocation after 65535 loop iterations (all loops together): rays\n"
                 "that need more samples stop early, so misses rise again at small segments. A limit of the\n"
                 "software renderer, not of the method.", fontsize=7, va="bottom")
    ax.grid(True, which="major", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout(rect=(0, 0.1 if llvmpipe else 0, 1, 1))
    fig.savefig(path, dpi=80)
    plt.close(fig)


def edit_rows_by_method(records):
    """Per fiber method with edit rows: the method and its edit rows, by volume size."""
    for method in FIBER_METHODS:
        edits = sorted((r for r in records if r["section"] == "edit" and r["method"] == method), key=voxels)
        if edits:
            yield method, edits


def edit_latency(records, path):
    if not any(r["section"] == "edit" for r in records):
        return
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for method, edits in edit_rows_by_method(records):
        name = METHODS[method][0]
        ax.plot([voxels(r) for r in edits], [r["edit_ms"] for r in edits], marker="o",
                label="%s: CPU work per edit" % name)
        frame = [r for r in edits if r.get("edit_frame_ms") is not None]
        ax.plot([voxels(r) for r in frame], [r["edit_frame_ms"] for r in frame], marker="s", ls=":",
                label="%s: edit to end of next frame" % name)
    ax.plot([v for v, _ in PAPER_EDIT], [ms for _, ms in PAPER_EDIT], marker="^", color="black",
            label="Wu et al. 2016, Table 1 (GPU, 2^3 macrocells)")
    ax.axhline(5.0, color="grey", lw=0.8, ls="--", label="goal: 5 ms")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("voxels")
    ax.set_ylabel("ms")
    ax.set_title("Polygon-edit latency against volume size\n(this mapper: %s)" % renderer_of(records), fontsize=9)
    ax.grid(True, which="major", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def frame_vs_voxels(records, path):
    if not any(r["section"] == "edit" for r in records):
        return
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    first = True
    for method, edits in edit_rows_by_method(records):
        xs = [voxels(r) for r in edits]
        ax.errorbar(xs, [r["ms_median"] for r in edits],
                    yerr=[[r["ms_median"] - r["ms_min"] for r in edits], [r["ms_max"] - r["ms_median"] for r in edits]],
                    marker="o", capsize=3, label="%s (median, min-max)" % METHODS[method][0])
        base_v, base_ms = xs[0], edits[0]["ms_median"]
        for factor, label, ls in ((1.3, "paper: x1.3 per 8x voxels", "-."), (1.5, "goal: <= x1.5 per 8x voxels", "--")):
            ax.plot(xs, [base_ms * factor ** math.log(v / base_v, 8) for v in xs], color="grey", ls=ls, lw=0.9,
                    label=label if first else None)
        first = False
    edits = sorted((r for r in records if r["section"] == "edit"), key=voxels)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("voxels")
    ax.set_ylabel("frame time, ms")
    ax.set_title("Frame time against volume size (%s, %dx%d image)\n%s" % (
        edits[0]["dataset"], edits[0]["image"], edits[0]["image"], renderer_of(records)), fontsize=9)
    ax.grid(True, which="major", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        return 1
    records = load(sys.argv[1])
    out = sys.argv[2]
    os.makedirs(out, exist_ok=True)
    frontier(records, missed_false, "missed + false pixel fraction", os.path.join(out, "frontier_missed_false.png"),
             "Speed against completeness (dashed: 0.5 %%; zero drawn at %g)" % FLOOR)
    frontier(records, rms, "rms depth error, voxels", os.path.join(out, "frontier_rms.png"),
             "Speed against depth error of the pixels both hit")
    missed_vs_segment(records, os.path.join(out, "missed_vs_segment.png"))
    edit_latency(records, os.path.join(out, "edit_latency.png"))
    frame_vs_voxels(records, os.path.join(out, "frame_vs_voxels.png"))
    for name in sorted(os.listdir(out)):
        if name.endswith(".png"):
            print("%s/%s: %d KB" % (out, name, os.path.getsize(os.path.join(out, name)) // 1024))
    return 0


if __name__ == "__main__":
    sys.exit(main())
