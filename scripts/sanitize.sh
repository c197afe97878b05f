#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the sanitize preset (clang, ASan + UBSan with float-cast-overflow and unsigned-integer-overflow,
# every report fatal) and runs its
# cpu, cli and gl tests, less the written skip list tests/sanitizers/skip.txt. Extra arguments go to ctest.
# Leaks inside the GL driver are suppressed by tests/sanitizers/lsan.supp (the test preset sets LSAN_OPTIONS,
# and intercept_tls_get_addr=0 against clang 14's LeakSanitizer tracer crash: docs/FUZZING.md). CI runs this
# (scripts/test.sh; RELIEF_CI_NO_SANITIZE=1 skips it there).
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
