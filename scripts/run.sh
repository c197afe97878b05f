#!/usr/bin/env bash
# Builds Relief and runs its main job: the viewer when a display exists; without one, a headless render of
# the built-in comparison to a PNG (the path is printed).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset dev >/dev/null
cmake --build --preset dev
if [[ -n "${DISPLAY:-}" ]] && ./build/app/relief --help | grep -q '^  view'; then
  exec ./build/app/relief view "$@"
fi
mkdir -p out
./build/app/relief render --techniques flat,phong,bump,normal,gs,tess,pom,truth --layout grid --size 1280x720 \
  --out out/relief-comparison.png "$@"
echo "No display: wrote the built-in comparison to $(pwd)/out/relief-comparison.png"
