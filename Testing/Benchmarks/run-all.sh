#!/usr/bin/env bash
# Runs every benchmark of Testing/Benchmarks and writes one machine-stamped results folder:
#
#   Testing/Benchmarks/run-all.sh [BUILD_DIR] [OUT_DIR]
#
# BUILD_DIR defaults to build/; OUT_DIR to benchmark-results/HOST-YYYYMMDD-HHMM/ (git-ignored).
# OUT_DIR gets machine.txt (CPU, memory, renderer, commit) and, per program, its JSON and its
# console table; then the plots of plot_scaling.py go to Documentation/images/ unless
# GRATIN_NO_PLOTS=1. The same script runs unchanged on a GPU machine (GRATIN_EGL_DEVICE picks
# the GPU); the renderer each program used is in its JSON's context. Programs that render through
# VTK or Qt need X: without a display they run under xvfb-run. A program that fails is reported
# and the others still run; the exit status is then 1.
set -uo pipefail
cd "$(dirname "$0")/../.."
BUILD=${1:-build}
BIN=$BUILD/bin
OUT=${2:-benchmark-results/$(hostname)-$(date +%Y%m%d-%H%M)}
mkdir -p "$OUT"
DATA=../shared/data

{
    echo "date: $(date -Iseconds)"
    echo "commit: $(git rev-parse --short HEAD 2>/dev/null)$(git diff --quiet 2>/dev/null || echo ' (modified)')"
    echo "host: $(hostname)"
    lscpu | grep -E '^(Model name|CPU\(s\)|Thread|Core|Socket)' || true
    grep MemTotal /proc/meminfo || true
    command -v nvidia-smi > /dev/null && nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader
    echo "build: $(grep -m1 CMAKE_BUILD_TYPE "$BUILD/CMakeCache.txt" 2>/dev/null)"
} > "$OUT/machine.txt"

failed=0
# run NAME X|- ARGS...: one program; X: it needs a display.
run() {
    local name=$1 display=$2
    shift 2
    local program=$BIN/gratin-bench-$name
    if [ ! -x "$program" ]; then
        echo "run-all: $program not built, skipped" | tee -a "$OUT/machine.txt"
        return
    fi
    local command=("$program" "--benchmark_out=$OUT/$name.json" --benchmark_out_format=json "$@")
    if [ "$display" = X ] && [ -z "${DISPLAY:-}" ]; then
        command=(xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "${command[@]}")
    fi
    echo "run-all: $name"
    if ! "${command[@]}" > "$OUT/$name.txt" 2>&1; then
        echo "run-all: $name failed (see $OUT/$name.txt)" | tee -a "$OUT/machine.txt"
        failed=1
    fi
}

# Medians of 3; a program's benchmarks interleaved, so that a disturbance hits each baseline too.
medians=(--benchmark_repetitions=3 --benchmark_report_aggregates_only=true
    --benchmark_enable_random_interleaving=true)
run scheduling - "${medians[@]}"
run pipeline - "${medians[@]}"
run scaling - "${medians[@]}"
run solvers - --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
run terrain - --benchmark_filter=/0/ "${medians[@]}"
run soak -
# The g-buffer's mesh: the shared data's horse (performance.md's figures), else the committed
# statue.
gbuffer_mesh=()
[ -d "$DATA" ] || gbuffer_mesh=(--mesh=Testing/Data/Angel_decimated.vtp)
run gbuffer X --benchmark_filter=InTurns --benchmark_min_time=6 --benchmark_repetitions=5 \
    "${gbuffer_mesh[@]}"
run volume X --benchmark_filter=InTurns --benchmark_min_time=3 "${medians[@]}"
run workbench X "${medians[@]}"
if [ -d "$DATA" ]; then
    run meshes - "${medians[@]}"
    run large-meshes X --benchmark_min_time=0 "${medians[@]}"
else
    echo "run-all: no $DATA: the mesh benchmarks on the shared data sets are skipped" |
        tee -a "$OUT/machine.txt"
fi
[ -x "$BIN/gratin-bench-batch" ] && run batch - --frames=72 --size=768x1152

if [ "${GRATIN_NO_PLOTS:-0}" != 1 ] && [ -f "$OUT/pipeline.json" ] && [ -f "$OUT/scaling.json" ]; then
    /usr/bin/python3 Testing/Benchmarks/plot_scaling.py --pipeline-json "$OUT/pipeline.json" \
        --scaling-json "$OUT/scaling.json" > "$OUT/scaling-tables.md" || failed=1
fi
echo "run-all: results in $OUT"
exit $failed
