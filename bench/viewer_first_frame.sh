#!/usr/bin/env bash
# Time to first frame of `relief view` (the issue's goal: <= 1 s on the 2-core machine under Xvfb), default
# panes and maps, fresh settings each run; peer: `relief info --window` (GLFW window + GL context, no viewer),
# measured in the same run. Prints min and median of RUNS runs.
#   usage: bench/viewer_first_frame.sh [BUILD_DIR] [RUNS]
set -euo pipefail
BUILD=${1:-build}
RUNS=${2:-7}
RELIEF="$BUILD/app/relief"
XVFB_PID=""
if [[ -z "${DISPLAY:-}" ]]; then
  for n in $(seq 121 150); do
    if [[ ! -e /tmp/.X11-unix/X$n && ! -e /tmp/.X$n-lock ]]; then
      Xvfb ":$n" -screen 0 1280x720x24 -nolisten tcp >/dev/null 2>&1 &
      XVFB_PID=$!
      export DISPLAY=":$n"
      for _ in $(seq 50); do [[ -e /tmp/.X11-unix/X$n ]] && break; sleep 0.1; done
      break
    fi
  done
fi
trap '[[ -n "$XVFB_PID" ]] && kill "$XVFB_PID" 2>/dev/null || true' EXIT
tmp=$(mktemp -d)
first=() complete=() peer=()
for i in $(seq "$RUNS"); do
  out=$("$RELIEF" view --settings "$tmp/settings-$i.json" --size 1280x720 --frames 3)
  first+=("$(sed -n 's/.*first frame after \([0-9]*\) ms.*/\1/p' <<<"$out")")
  complete+=("$(sed -n 's/.*first complete frame.* after \([0-9]*\) ms.*/\1/p' <<<"$out")")
  t0=$(date +%s%N)
  "$RELIEF" info --window >/dev/null
  peer+=("$(( ($(date +%s%N) - t0) / 1000000 ))")
done
stats() { printf '%s\n' "$@" | sort -n | awk '{a[NR]=$1} END {printf "min %d ms, median %d ms", a[1], a[int((NR+1)/2)]}'; }
echo "runs: $RUNS   machine: $(nproc) cores, $(glxinfo -B 2>/dev/null | sed -n 's/.*OpenGL renderer string: //p')"
echo "relief view, first frame (window + UI):              $(stats "${first[@]}")"
echo "relief view, first complete frame (4 panes + maps): $(stats "${complete[@]}")"
echo "peer: relief info --window (process + GLFW + GL):   $(stats "${peer[@]}")"
rm -rf "$tmp"
