#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `relief gen --in photo4k.jpg grayscale normal --out n.png` against the same job in Python + OpenCV
# (gen_peer_opencv.py), whole processes, alternating, ROUNDS rounds each; prints every run, the medians,
# the ratio and both PNG sizes, and how far the two normal maps differ. Besides wall time it records each
# process's CPU time (user + sys, /usr/bin/time): on a machine shared with other jobs the wall time mostly
# measures the scheduler, the CPU time what the work cost.
# usage: bench/maps/gen_vs_opencv.sh RELIEF_BINARY [WORKDIR] [ROUNDS]   (needs Debian's python3-opencv, so /usr/bin/python3: install-deps.sh --bench)
set -euo pipefail
relief=${1:?relief binary}
work=${2:-/tmp/relief-gen-bench}
rounds=${3:-5}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work"
photo=$work/photo4k.jpg
[[ -f $photo ]] || /usr/bin/python3 "$here/make_photo.py" "$photo"
relief_times=() opencv_times=() relief_cpu=() opencv_cpu=()
timed() {  # prints "wall cpu" of the command
  /usr/bin/time -f "%e %U %S" -o "$work/time.txt" "$@" >&2
  awk '{printf "%s %.2f\n", $1, $2 + $3}' "$work/time.txt"
}
for ((i = 1; i <= rounds; i++)); do
  read -r rw rc < <(timed "$relief" gen --in "$photo" grayscale normal --out "$work/n_relief.png" --verbose --quiet)
  read -r ow oc < <(timed /usr/bin/python3 "$here/gen_peer_opencv.py" "$photo" "$work/n_opencv.png")
  relief_times+=("$rw") opencv_times+=("$ow") relief_cpu+=("$rc") opencv_cpu+=("$oc")
  echo "round $i: relief $rw s (cpu $rc s), opencv $ow s (cpu $oc s), load $(cut -d' ' -f1 /proc/loadavg)"
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
mr=$(median "${relief_times[@]}") mo=$(median "${opencv_times[@]}")
cr=$(median "${relief_cpu[@]}") co=$(median "${opencv_cpu[@]}")
echo "median wall: relief $mr s, opencv $mo s, opencv/relief $(echo "scale=2; $mo / $mr" | bc)x"
echo "median cpu:  relief $cr s, opencv $co s, opencv/relief $(echo "scale=2; $co / $cr" | bc)x"
echo "png size: relief $(stat -c %s "$work/n_relief.png") bytes, opencv $(stat -c %s "$work/n_opencv.png") bytes"
"$relief" compare "$work/n_relief.png" "$work/n_opencv.png" --threshold 1 || true
