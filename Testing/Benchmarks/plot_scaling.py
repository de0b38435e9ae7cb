#!/usr/bin/env python3
"""Runs gratin-bench-pipeline and gratin-bench-scaling (or reads their JSON) and draws how
Gratin's costs grow: Documentation/images/cost-vs-pixels.png, cost-vs-nodes.png and
edit-vs-size.png, with Markdown tables on stdout for Documentation/performance.md.

    Testing/Benchmarks/plot_scaling.py [--build DIR] [--pipeline-json F] [--scaling-json F]

Needs python3-matplotlib."""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 (after the backend is chosen)

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
IMAGES = os.path.join(ROOT, "Documentation", "images")


def run(program, extra):
    out = tempfile.NamedTemporaryFile(suffix=".json", delete=False).name
    try:
        # The console table to stderr: stdout is the Markdown.
        subprocess.run([program, "--benchmark_out=" + out, "--benchmark_out_format=json"] + extra,
                       check=True, stdout=sys.stderr)
        with open(out) as f:
            return json.load(f)
    finally:
        os.remove(out)


def load(path, program, extra):
    if path:
        with open(path) as f:
            return json.load(f)
    return run(program, extra)


def medians(results):
    runs = results["benchmarks"]
    for b in runs:
        if b.get("error_occurred"):
            sys.exit("plot_scaling.py: %s failed: %s" % (b["name"], b.get("error_message")))
    if any(b.get("run_type") == "aggregate" for b in runs):
        runs = [b for b in runs if b.get("aggregate_name") == "median"]
    return runs


def ms(b):
    scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b["time_unit"]]
    return b["real_time"] * scale


def loglog(axes, xlabel, ylabel, title):
    axes.set_xscale("log")
    axes.set_yscale("log")
    axes.set_xlabel(xlabel)
    axes.set_ylabel(ylabel)
    axes.set_title(title, fontsize=10)
    axes.grid(True, which="both", alpha=0.3)
    axes.legend(fontsize=7)


def plot_pixels(results, renderer):
    """Time of the 20-pass pipeline against pixels, Gratin and raw OpenGL."""
    points = {"Gratin": [], "raw OpenGL": []}
    for b in medians(results):
        parts = b["name"].split("/")
        w, h = int(parts[1]), int(parts[2])
        if w != h:
            continue
        who = "Gratin" if parts[0] == "BM_GratinGraph" else "raw OpenGL"
        points[who].append((w * h, ms(b) / b.get("passes", 20)))
    figure, (time, ratio) = plt.subplots(1, 2, figsize=(8, 3.2), dpi=100)
    for who, style in [("Gratin", dict(color="#c0392b", marker="o")),
                       ("raw OpenGL", dict(color="#2c3e50", marker="s", fillstyle="none"))]:
        data = sorted(points[who])
        time.plot([p for p, _ in data], [t for _, t in data], label=who, **style)
        time.plot([p for p, _ in data], [t / p * 1e6 for p, t in data], linestyle=":",
                  color=style["color"], label=who + ": ns per pixel")
    loglog(time, "pixels", "ms per pass (ns per pixel dotted)", "One full-screen pass (%s)" % renderer)
    gratin, raw = sorted(points["Gratin"]), sorted(points["raw OpenGL"])
    ratio.plot([p for p, _ in gratin], [g / r for (_, g), (_, r) in zip(gratin, raw)],
               color="#c0392b", marker="o", label="Gratin / raw OpenGL")
    ratio.set_xscale("log")
    values = [g / r for (_, g), (_, r) in zip(gratin, raw)] + [1.0]
    ratio.set_ylim(min(0.9, min(values) - 0.05), max(1.1, max(values) + 0.05))
    ratio.axhline(1.0, color="#888", linewidth=0.8)
    ratio.set_xlabel("pixels")
    ratio.set_title("Ratio", fontsize=10)
    ratio.grid(True, which="both", alpha=0.3)
    ratio.legend(fontsize=7)
    save(figure, "cost-vs-pixels.png")
    print("| pixels | Gratin, ms per pass | raw OpenGL | ratio |")
    print("|---:|---:|---:|---:|")
    for (p, g), (_, r) in zip(gratin, raw):
        print("| %d² | %.3g | %.3g | %.2f |" % (round(p ** 0.5), g, r, g / r))


def plot_nodes(results):
    """Evaluation time and peak texture memory against the node count."""
    series = {}
    for b in medians(results):
        if not b["name"].startswith("BM_Evaluate/"):
            continue
        parts = b["name"].split("/")
        shape, count, w, h, transient = parts[1], int(parts[2]), parts[3], parts[4], int(parts[5])
        key = (shape, w + "x" + h, transient)
        series.setdefault(key, []).append((count, ms(b), b["peak_MB"]))
    figure, (time, memory) = plt.subplots(1, 2, figsize=(8, 3.2), dpi=100)
    colours = {"chain": "#c0392b", "randomDag": "#2c3e50"}
    for (shape, size, transient), points in sorted(series.items()):
        if size != "256x256":
            continue
        points.sort()
        style = dict(color=colours[shape], marker="o" if transient else "s",
                     linestyle="-" if transient else "--", fillstyle="full" if transient else "none")
        label = "%s, %s" % ("chain" if shape == "chain" else "random DAG",
                            "transient" if transient else "all kept")
        time.plot([c for c, _, _ in points], [t for _, t, _ in points], label=label, **style)
        memory.plot([c for c, _, _ in points], [m for _, _, m in points], label=label, **style)
    loglog(time, "nodes", "ms per evaluation", "Evaluation, 256² passes")
    loglog(memory, "nodes", "peak texture MiB", "Texture memory, 256²")
    save(figure, "cost-vs-nodes.png")
    print("\n| graph | pixels | nodes | outputs | ms per evaluation | peak texture memory |")
    print("|---|---|---:|---|---:|---:|")
    for (shape, size, transient), points in sorted(series.items()):
        for count, t, m in sorted(points):
            print("| %s | %s | %d | %s | %.0f | %.0f MiB |" % (
                shape, size, count, "transient" if transient else "kept", t, m))


def plot_edits(results):
    """Re-evaluation after one edit, of the last node or of the first, against the size."""
    series = {"last": [], "first": []}
    for b in medians(results):
        if b["name"].startswith("BM_EditOne/"):
            parts = b["name"].split("/")
            series[parts[1]].append((int(parts[2]), ms(b)))
    figure, axes = plt.subplots(figsize=(8, 3.0), dpi=100)
    for which, style in [("last", dict(color="#c0392b", marker="o")),
                         ("first", dict(color="#2c3e50", marker="s", fillstyle="none"))]:
        points = sorted(series[which])
        label = {"last": "edit of the last node (it alone re-runs)",
                 "first": "edit of the first node (every node re-runs)"}[which]
        axes.plot([n for n, _ in points], [t for _, t in points], label=label, **style)
    loglog(axes, "nodes in the chain", "ms per re-evaluation", "After one edit, 64² passes")
    save(figure, "edit-vs-size.png")
    print("\n| chain | edit of the last node | edit of the first |")
    print("|---:|---:|---:|")
    for (n, last), (_, first) in zip(sorted(series["last"]), sorted(series["first"])):
        print("| %d | %.3g ms | %.3g ms |" % (n, last, first))


def save(figure, name):
    figure.tight_layout()
    path = os.path.join(IMAGES, name)
    figure.savefig(path)
    print("wrote " + path, file=sys.stderr)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--pipeline-json")
    parser.add_argument("--scaling-json")
    args = parser.parse_args()
    bin_dir = os.path.join(args.build, "bin")
    # Medians of 3, Gratin and raw OpenGL interleaved so that a disturbance hits both.
    repeated = ["--benchmark_repetitions=3", "--benchmark_report_aggregates_only=true",
                "--benchmark_enable_random_interleaving=true"]
    pipeline = load(args.pipeline_json, os.path.join(bin_dir, "gratin-bench-pipeline"),
                    ["--benchmark_filter=/(256|512|1024|2048|4096)/"] + repeated)
    scaling = load(args.scaling_json, os.path.join(bin_dir, "gratin-bench-scaling"), repeated)
    # "EGL device 0 (Mesa software), OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (...)"
    found = re.search(r"llvmpipe|NVIDIA [^,(]*|AMD [^,(]*|Intel[^,(]*",
                      pipeline["context"].get("renderer", ""))
    plot_pixels(pipeline, found.group(0).strip() if found else "this machine")
    plot_nodes(scaling)
    plot_edits(scaling)


if __name__ == "__main__":
    main()
