#!/usr/bin/env python3
"""Runs gratin-bench-large-meshes (or reads its JSON) and draws how Gratin's and VTK's costs grow
with the triangle count: Documentation/images/large-meshes.png, and a Markdown table on stdout.

    Testing/Benchmarks/plot_large_meshes.py [--json FILE] [--bench PROGRAM] [-o PNG] [ARGS...]

ARGS go to the benchmark (e.g. --triangles=100000,1000000 --size=1280x720). Without a display
the benchmark runs under xvfb-run (VTK renders through GLX). Needs python3-matplotlib."""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 (after the backend is chosen)

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def run_benchmark(program, extra):
    out = tempfile.NamedTemporaryFile(suffix=".json", delete=False).name
    # Three runs of each, one iteration each (a 10 M mesh takes seconds): their medians.
    command = [program, "--benchmark_min_time=0", "--benchmark_repetitions=3",
               "--benchmark_report_aggregates_only=true", "--benchmark_out=" + out,
               "--benchmark_out_format=json"] + extra
    if not os.environ.get("DISPLAY"):
        if not shutil.which("xvfb-run"):
            sys.exit("plot_large_meshes.py: no display and no xvfb-run to make one")
        command = ["xvfb-run", "-a", "-s", "-screen 0 640x480x24 -noreset"] + command
    try:
        subprocess.run(command, check=True)
        with open(out) as f:
            return json.load(f)
    finally:
        os.remove(out)


def series(results):
    """{'Gratin' or 'VTK': sorted [(triangles, counters)]}: the medians of repeated runs, or
    the runs themselves when they were not repeated."""
    found = {"Gratin": [], "VTK": []}
    runs = results["benchmarks"]
    for b in runs:
        if b.get("error_occurred"):
            sys.exit("plot_large_meshes.py: %s failed: %s" % (b["name"], b.get("error_message")))
    if any(b.get("run_type") == "aggregate" for b in runs):
        runs = [b for b in runs if b.get("aggregate_name") == "median"]
    for b in runs:
        who = "Gratin" if b["name"].startswith("BM_GratinLargeMesh") else "VTK"
        found[who].append((b["triangles"], b))
    return {k: sorted(v, key=lambda item: item[0]) for k, v in found.items()}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", help="a benchmark JSON file to plot instead of running it")
    parser.add_argument("--bench", default=os.path.join(ROOT, "build", "bin",
                                                         "gratin-bench-large-meshes"))
    parser.add_argument("-o", "--output",
                        default=os.path.join(ROOT, "Documentation", "images", "large-meshes.png"))
    args, extra = parser.parse_known_args()
    if args.json:
        with open(args.json) as f:
            results = json.load(f)
    else:
        results = run_benchmark(args.bench, extra)
    data = series(results)
    # Only a comparison if both drew the same picture (rasterization may differ by a few pixels).
    for (n, g), (_, v) in zip(data["Gratin"], data["VTK"]):
        if abs(g["covered"] - v["covered"]) > 0.01 * max(g["covered"], 1):
            sys.exit("plot_large_meshes.py: at %d triangles Gratin covers %d pixels, VTK %d: "
                     "not the same view" % (n, g["covered"], v["covered"]))
    size = results["context"].get("size", "")
    figure, (load, frame) = plt.subplots(1, 2, figsize=(8, 3.3), dpi=100)
    style = {"Gratin": dict(color="#c0392b", marker="o"), "VTK": dict(color="#2c3e50", marker="s")}
    for who, points in data.items():
        n = [t for t, _ in points]
        load.plot(n, [b["read_s"] + b["upload_and_first_frame_s"] for _, b in points],
                  label=who + ": file to first frame", **style[who])
        load.plot(n, [b["read_s"] for _, b in points], linestyle="--", label=who + ": read only",
                  color=style[who]["color"], marker=style[who]["marker"], fillstyle="none")
        frame.plot(n, [b["frame_ms"] / 1e3 for _, b in points], label=who, **style[who])
    for axes, title in [(load, "Load, upload and first g-buffer"), (frame, "Each frame after")]:
        axes.set_xscale("log")
        axes.set_yscale("log")
        axes.set_xlabel("triangles")
        axes.set_ylabel("seconds")
        axes.set_title(title + (" (%s)" % size if axes is frame else ""), fontsize=10)
        axes.grid(True, which="both", alpha=0.3)
        axes.legend(fontsize=7)
    figure.tight_layout()
    figure.savefig(args.output)
    print("wrote " + args.output, file=sys.stderr)
    # The table for Documentation/performance.md.
    print("| triangles | Gratin read | Gratin upload + first frame | Gratin frame | VTK read |"
          " VTK upload + first frame | VTK frame | file to first frame, Gratin / VTK |"
          " Gratin mesh on the GPU | resident after load |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for (n, g), (_, v) in zip(data["Gratin"], data["VTK"]):
        ratio = (g["read_s"] + g["upload_and_first_frame_s"]) / (
            v["read_s"] + v["upload_and_first_frame_s"])
        print("| %s | %.2f s | %.2f s | %.0f ms | %.2f s | %.2f s | %.0f ms | %.2f | %.0f MiB |"
              " %.0f MiB |" % (format(int(n), ","), g["read_s"], g["upload_and_first_frame_s"],
                               g["frame_ms"], v["read_s"], v["upload_and_first_frame_s"],
                               v["frame_ms"], ratio, g["gpu_mesh_MiB"], g["resident_MiB"]))


if __name__ == "__main__":
    main()
