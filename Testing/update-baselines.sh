#!/usr/bin/env bash
# Promotes the renders of the last ctest run to baselines, after a person has looked at them:
#   Testing/update-baselines.sh [BUILD_DIR] NAME...    e.g. Testing/update-baselines.sh build pattern
# NAME is the regression test name without "regression." (see Testing/Cli/CMakeLists.txt).
set -euo pipefail
cd "$(dirname "$0")/.."
build=build
if [ $# -gt 0 ] && [ -d "$1" ]; then build=$1; shift; fi
[ $# -gt 0 ] || { echo "usage: $0 [BUILD_DIR] NAME..." >&2; exit 2; }
for name in "$@"; do
    render="$build/Testing/Cli/regression/$name.png"
    [ -f "$render" ] || { echo "no render $render: run ctest -R regression.$name first" >&2; exit 1; }
    cp "$render" "Testing/Data/Baseline/$name.png"
    echo "baseline Testing/Data/Baseline/$name.png updated from $render"
done
