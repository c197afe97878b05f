#!/usr/bin/env bash
# Builds Relief with warnings as errors and runs every test (the README's test command; .ci/run calls it).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset ci
cmake --build --preset ci
# Viewer tests need an X server: start a private Xvfb unless one is given.
source scripts/xvfb.sh
start_private_xvfb 91 120
ctest --preset ci "$@"
