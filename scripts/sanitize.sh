#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the sanitize preset (clang, ASan + UBSan with float-cast-overflow, every report fatal) and runs its
# cpu, cli and gl tests, less the written skip list tests/sanitizers/skip.txt. Extra arguments go to ctest.
# Leaks inside the GL driver are suppressed by tests/sanitizers/lsan.supp (the test preset sets LSAN_OPTIONS).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset sanitize > /dev/null
cmake --build --preset sanitize
skip=$(sed -e 's/#.*//' -e 's/[[:space:]]*$//' tests/sanitizers/skip.txt | grep -v '^$' | paste -sd'|' || true)
if [[ -n "$skip" ]]; then
  ctest --preset sanitize -E "$skip" "$@"
else
  ctest --preset sanitize "$@"
fi
