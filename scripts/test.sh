#!/usr/bin/env bash
# Builds Relief with warnings as errors and runs every test (the README's test command; .ci/run calls it),
# then each fuzz target for 30 s (scripts/fuzz.sh) and, with RELIEF_CI_SANITIZE=1, the sanitizer run
# (scripts/sanitize.sh). Extra arguments go to the main ctest run. RELIEF_CI_QUICK=1 stops after the main tests.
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
# Fuzzing: the fuzz preset (clang, ASan + UBSan, libFuzzer targets only), each target for 30 s.
cmake --preset fuzz > /dev/null
cmake --build --preset fuzz
phase "build (fuzz preset)"
bash scripts/fuzz.sh 30 build-fuzz
phase "fuzz (30 s per target)"
# The sanitizer run of the cpu, cli and gl tests (scripts/sanitize.sh) is opt-in until its full pass is
# measured: RELIEF_CI_SANITIZE=1.
if [[ -n "${RELIEF_CI_SANITIZE:-}" ]]; then
  bash scripts/sanitize.sh
  phase "sanitize build + tests"
fi
