#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs each libFuzzer target of fuzz/ for SECONDS on its seed corpus and fails on any finding (a crash, a
# sanitizer report, a leak, a hang past 10 s, more than 2 GiB, an unexpected exception).
#   scripts/fuzz.sh [SECONDS] [BUILD_DIR]      SECONDS default 30; BUILD_DIR default build-fuzz (configured
#                                              with the fuzz preset when missing; build-sanitize works too)
# RELIEF_FUZZ_TARGETS="fuzz_obj fuzz_png" picks targets (RELIEF_FUZZ_ALL=1: the default list and the known ones); RELIEF_FUZZ_JOBS (default: the core count) runs that
# many at once. New inputs go to a scratch corpus, not into fuzz/corpus/; findings (reproducers) go to
# BUILD_DIR/fuzz-findings/<target>/ and are listed at the end with the command that replays them.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
build=${2:-build-fuzz}

# The default list (what CI runs). A target that still finds a known, unfixed class of bug is left out
# until the fix lands, with the issue named; RELIEF_FUZZ_ALL=1 runs those too.
targets=(
  fuzz_obj fuzz_gltf fuzz_glb
  fuzz_png fuzz_jpeg fuzz_tiff fuzz_exr fuzz_hgt
  fuzz_pipeline fuzz_set
)
known_unfixed=(
  fuzz_hdr       # issue 15 "Hangs on input": a truncated Radiance .hdr spun in stbi_load (found in < 30 s);
                 # codecs' fix is on main since 36f742c: move it back after a clean run of this target
  fuzz_settings  # issue 14 "Settings JSON with out-of-range numbers": {"window_width": 1e300} is a float-cast-overflow
)
if [[ -n "${RELIEF_FUZZ_ALL:-}" ]]; then targets+=("${known_unfixed[@]}"); fi
if [[ -n "${RELIEF_FUZZ_TARGETS:-}" ]]; then read -r -a targets <<< "$RELIEF_FUZZ_TARGETS"; fi
jobs=${RELIEF_FUZZ_JOBS:-$(nproc)}

if [[ ! -f "$build/CMakeCache.txt" ]]; then
  if [[ "$build" == build-fuzz ]]; then cmake --preset fuzz > /dev/null; else
    echo "fuzz.sh: $build is not configured (cmake --preset fuzz, or --preset sanitize)" >&2; exit 2; fi
fi
cmake --build "$build" --target fuzzers

export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
scratch=$(mktemp -d "${TMPDIR:-/tmp}/relief-fuzz.XXXXXX")
trap 'rm -rf "$scratch"' EXIT

run_one() {  # target -> writes $scratch/<target>.result: "target executions corpus findings"
  local t=$1 work="$scratch/$1" findings="$build/fuzz-findings/$1"
  mkdir -p "$work/corpus" "$findings"
  cp fuzz/corpus/"${t#fuzz_}"/* "$work/corpus/"
  local rc=0
  "$build/fuzz/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$findings/" "$work/corpus" > "$work/log" 2>&1 || rc=$?
  local execs corpus found
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/log" | grep -o '[0-9]*$' || echo "?")
  corpus=$(find "$work/corpus" -type f | wc -l)
  found=$(find "$findings" -type f | wc -l)
  if [[ $rc -ne 0 && $found -eq 0 ]]; then found=1; fi
  echo "$t ${execs:-?} $corpus $found $rc" > "$scratch/$t.result"
  if [[ $found -ne 0 ]]; then
    echo "---- $t: rc=$rc, last lines of its log:" >&2
    grep -E 'ERROR|SUMMARY|runtime error|Test unit written|#[0-9]+ 0x' "$work/log" | head -30 >&2 || tail -30 "$work/log" >&2
  fi
}

echo "fuzz.sh: ${#targets[@]} targets, ${seconds} s each, $jobs at a time ($build)"
running=0
for t in "${targets[@]}"; do
  [[ -x "$build/fuzz/$t" ]] || { echo "fuzz.sh: $build/fuzz/$t is not built" >&2; exit 2; }
  run_one "$t" &
  running=$((running + 1))
  if [[ $running -ge $jobs ]]; then wait -n || true; running=$((running - 1)); fi
done
wait || true

failed=0
printf '%-15s %12s %8s %9s\n' target executions corpus findings
for t in "${targets[@]}"; do
  read -r name execs corpus found rc < "$scratch/$t.result" || { echo "$t: no result" >&2; failed=1; continue; }
  printf '%-15s %12s %8s %9s\n' "$name" "$execs" "$corpus" "$found"
  if [[ "$found" != 0 ]]; then
    failed=1
    for f in "$build"/fuzz-findings/"$t"/*; do [[ -f "$f" ]] && echo "  replay: $build/fuzz/$t $f"; done
  fi
done
exit $failed
