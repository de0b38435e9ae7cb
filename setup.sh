#!/usr/bin/env bash
# Gratin set-up on Debian 12: installs the missing Debian packages, configures and builds, then
#   ./setup.sh run    renders the bundled default pipeline headless and prints the image's path,
#                     then opens it in the workbench when a display is present
#   ./setup.sh test   runs every test through ctest (headless; X tests under Xvfb), then each
#                     fuzzer for 30 s (a clang build of its own, build-fuzz/)
#   ./setup.sh sanitize  builds the unit, GL and CLI tests with ASan and UBSan (build-asan/) and
#                     runs them (Documentation/reliability.md)
# Both are idempotent: a second run installs nothing and rebuilds only what changed.
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(
    cmake ninja-build g++ pkg-config
    libepoxy-dev libgl-dev libegl-dev libgl1-mesa-dri libegl-mesa0 mesa-utils
    libglm-dev libeigen3-dev libpugixml-dev libopenexr-dev libpng-dev libjpeg-dev zlib1g-dev
    libvtk9-dev libgdal-dev gdal-bin libssl-dev libfreetype-dev libopenmpi-dev openmpi-bin
    libopenmesh-dev qt6-base-dev libqt6opengl6-dev qt6-qpa-plugins fonts-dejavu-core
    libgtest-dev libbenchmark-dev xvfb xauth ffmpeg clang-format clang-14 libfuzzer-14-dev
    pybind11-dev python3-dev python3-numpy python3-pytest python3-vtk9 python3-matplotlib
    libfftw3-dev
)
BUILD_DIR=${GRATIN_BUILD_DIR:-build}
FUZZ_DIR=${GRATIN_FUZZ_BUILD_DIR:-build-fuzz}
SANITIZE_DIR=${GRATIN_SANITIZE_BUILD_DIR:-build-asan}
DEFAULT_PIPELINE=Examples/pipelines/figure6-max.gratin

install_missing_packages() {
    local missing=()
    for package in "${PACKAGES[@]}"; do
        dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
            missing+=("$package")
    done
    [ ${#missing[@]} -eq 0 ] && return
    echo "setup: installing ${missing[*]}"
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo=sudo
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build() {
    if [ ! -f "$BUILD_DIR/build.ninja" ]; then
        cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
    fi
    cmake --build "$BUILD_DIR"
}

# configure_preset PRESET DIR: the CMakePresets.json build PRESET, in DIR.
configure_preset() {
    [ -f "$2/build.ninja" ] || cmake --preset "$1" -B "$2"
}

case "${1:-}" in
    run)
        install_missing_packages
        build
        "$BUILD_DIR/bin/gratin" render "$DEFAULT_PIPELINE" --output "$BUILD_DIR/default.png"
        # The workbench needs a display; without one the headless render above is the result.
        if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
            "$BUILD_DIR/bin/gratin-workbench" "$DEFAULT_PIPELINE" ||
                echo "setup: the workbench did not start on display '${DISPLAY:-$WAYLAND_DISPLAY}';" \
                    "the headless render is $BUILD_DIR/default.png" >&2
        fi
        ;;
    test)
        install_missing_packages
        build
        [ -d ../shared/data ] || echo "setup: ../shared/data not found: the tests on the shared" \
            "data sets (real meshes, HDR and photos) are skipped; see Testing/README.md"
        # Tests that need X (workbench widgets, VTK windows) get a virtual display. No test runs
        # past its own TIMEOUT, or past 10 minutes when it has none. -noreset: by default Xvfb
        # resets when its last client leaves, and a test connecting meanwhile (ctest runs them
        # in parallel) failed with "bad X server connection".
        xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
            ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" --timeout 600
        # Each fuzzer for 30 s on its seeds (GRATIN_FUZZ_SECONDS for longer runs).
        configure_preset fuzz "$FUZZ_DIR"
        cmake --build "$FUZZ_DIR" --target gratin-fuzzers
        ctest --test-dir "$FUZZ_DIR" --output-on-failure -j "$(nproc)"
        ;;
    sanitize)
        install_missing_packages
        configure_preset sanitize "$SANITIZE_DIR"
        cmake --build "$SANITIZE_DIR"
        # Suppressions and why: Testing/Sanitizers/. No X: the GL tests run on EGL.
        ASAN_OPTIONS=detect_leaks=1 \
            LSAN_OPTIONS="suppressions=$PWD/Testing/Sanitizers/lsan.supp print_suppressions=0" \
            UBSAN_OPTIONS="print_stacktrace=1 halt_on_error=1" \
            ctest --test-dir "$SANITIZE_DIR" --output-on-failure -j "$(nproc)" --timeout 900 \
            -L "unit|gl|cli|fuzz-replay" -LE "vtk|x11" -E "^(example\.|Vtk)"  # these need X
        ;;
    *)
        echo "usage: $0 run|test|sanitize" >&2
        exit 2
        ;;
esac
