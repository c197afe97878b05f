#!/usr/bin/env bash
# Rewrites chosen golden references from the current renders. Look at the diff images in
# build/test-output/golden/ first: never regenerate a reference to make a failing test pass without
# knowing why it changed.
#   scripts/update-golden.sh scene/sphere_blinn_phong techniques/pom_plane    (or: all)
# RELIEF_BUILD_DIR picks the build folder (default build, the dev preset's; build-ci works too).
set -euo pipefail
cd "$(dirname "$0")/.."
[[ $# -ge 1 ]] || { echo "usage: scripts/update-golden.sh <group/case>... | all" >&2; exit 2; }
build=${RELIEF_BUILD_DIR:-build}
cmake --build "$build" >/dev/null
names=$(IFS=,; echo "$*")
RELIEF_UPDATE_GOLDEN="$names" ctest --test-dir "$build" -L golden -V | grep -E "updated reference|tests passed|FAILED" || true
git status --short tests/golden
