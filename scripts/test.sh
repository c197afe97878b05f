#!/usr/bin/env bash
# Builds Relief with warnings as errors and runs every test (the README's test command; .ci/run calls it),
# then the sanitizer run (scripts/sanitize.sh: the sanitize preset, its cpu, cli and gl tests less
# tests/sanitizers/skip.txt) and each fuzz target for 30 s (scripts/fuzz.sh, built in the same sanitize
# tree: one clang build serves both). Extra arguments go to the main ctest run.
# For developers: RELIEF_CI_QUICK=1 stops after the main tests; RELIEF_CI_NO_SANITIZE=1 skips the sanitizer
# tests but still fuzzes (CI sets neither).
set -euo pipefail
cd "$(dirname "$0")/.."
phase_start=$SECONDS
timings=()
phase() { timings+=("$(printf '%-28s %4d s' "$1" $((SECONDS - phase_start)))"); phase_start=$SECONDS; }
report() { printf 'test.sh timings:\n'; printf '  %s\n' "${timings[@]}"; printf '  %-28s %4d s\n' total $SECONDS; }
trap report EXIT

bash scripts/install-deps.sh
bash scripts/check-format.sh
phase "deps + format check"
cmake --preset ci
cmake --build --preset ci
phase "build (ci preset)"
# Viewer tests need an X server: start a private Xvfb unless one is given.
source scripts/xvfb.sh
start_private_xvfb 91 120
trap 'report; [[ -n "${XVFB_PID:-}" ]] && kill "$XVFB_PID" 2> /dev/null || true' EXIT  # xvfb.sh set its own
ctest --preset ci "$@"
phase "tests (ci preset)"
if [[ -n "${RELIEF_CI_QUICK:-}" ]]; then exit 0; fi
# The sanitize preset (clang, ASan + UBSan, every report fatal) builds the libraries, the tests and the
# libFuzzer targets (RELIEF_BUILD_FUZZERS); its cpu, cli and gl tests run less the written skip list.
if [[ -z "${RELIEF_CI_NO_SANITIZE:-}" ]]; then
  bash scripts/sanitize.sh
  phase "sanitize build + tests"
fi
# Fuzzing: each target of the default list for 30 s in the sanitize tree (fuzz.sh builds what is missing).
bash scripts/fuzz.sh 30 build-sanitize
phase "fuzz (30 s per target)"
