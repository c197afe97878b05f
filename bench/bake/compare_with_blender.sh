#!/usr/bin/env bash
# The bake benchmark in one go (docs/BENCHMARKS.md, "Baking"): Relief's bake step in both ray modes (and once
# without huge-page malloc), the Embree floor, then Blender's Cycles bake of the same two OBJ files, and the
# wall-time ratios. Needs `cmake --preset bench && cmake --build build-bench --target bench_bake` and
# `scripts/install-deps.sh --bench` (Blender).   Usage: bench/bake/compare_with_blender.sh OUT_DIR
set -euo pipefail
out=${1:?usage: compare_with_blender.sh OUT_DIR}
cd "$(dirname "$0")/../.."
bench=build-bench/bench/bake/bench_bake
mkdir -p "$out"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); $(date -u '+%Y-%m-%d %H:%M UTC'); load $(cut -d' ' -f1-3 /proc/loadavg)"
[ -f "$out/bench_high.obj" ] || "$bench" "$out" --rays nearest 2>/dev/null | grep -E '^(generate|write)'
run() { BENCH_REUSE=1 "$@" 2>/dev/null | grep -E '^(RESULT|FLOOR|scene|load)'; }
nearest=$(run "$bench" "$out" --rays nearest)
echo "$nearest"
outermost=$(BENCH_SKIP_ASSIMP=1 BENCH_SKIP_FLOOR=1 run "$bench" "$out" --rays outermost)
echo "$outermost"
plain=$(RELIEF_NO_HUGE_PAGES=1 BENCH_SKIP_ASSIMP=1 BENCH_SKIP_FLOOR=1 run "$bench" "$out" --rays nearest)
echo "$plain"
blender_line=$(blender -b --factory-startup -P bench/bake/blender_bake.py -- "$out/bench_low.obj" "$out/bench_high.obj" \
  "$out/bench_blender_normal.png" 1024 4 0.08 2>/dev/null | grep '^BLENDER')
echo "$blender_line"
field() { sed -n "s/.*$1=\([0-9.]*\).*/\1/p" <<<"$2" | head -1; }
blender_s=$(field bake_s "$blender_line")
for mode in nearest outermost; do
  line=$(grep "mode=$mode" <<<"$nearest$outermost" | grep RESULT | head -1)
  s=$(field bake_step_s "$line")
  echo "ratio $mode: Blender $blender_s s / Relief $s s = $(python3 -c "print(f'{$blender_s/$s:.1f}x')")"
done
echo "ratio nearest without huge pages: $(python3 -c "print(f'{$blender_s/$(field bake_step_s "$plain"):.1f}x')")"
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
# The two maps should agree (same tangent basis convention): ImageMagick's mean absolute difference.
if command -v compare >/dev/null; then
  echo "maps: Relief vs Blender MAE $(compare -metric MAE "$out/bench_relief_normal.png" "$out/bench_blender_normal.png" null: 2>&1 || true)"
fi
