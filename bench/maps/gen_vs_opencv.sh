#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `relief gen --in photo4k.jpg grayscale normal --out n.png` against the same job in Python + OpenCV
# (gen_peer_opencv.py), whole processes, alternating, ROUNDS rounds each; prints every run, the medians,
# the ratio and both PNG sizes, and how far the two normal maps differ.
# usage: bench/maps/gen_vs_opencv.sh RELIEF_BINARY [WORKDIR] [ROUNDS]   (needs Debian's python3-opencv, so /usr/bin/python3: install-deps.sh --bench)
set -euo pipefail
relief=${1:?relief binary}
work=${2:-/tmp/relief-gen-bench}
rounds=${3:-5}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work"
photo=$work/photo4k.jpg
[[ -f $photo ]] || /usr/bin/python3 "$here/make_photo.py" "$photo"
now() { date +%s.%N; }
relief_times=() opencv_times=()
for ((i = 1; i <= rounds; i++)); do
  t0=$(now); "$relief" gen --in "$photo" grayscale normal --out "$work/n_relief.png" --verbose --quiet; t1=$(now)
  /usr/bin/python3 "$here/gen_peer_opencv.py" "$photo" "$work/n_opencv.png"; t2=$(now)
  r=$(echo "$t1 - $t0" | bc); o=$(echo "$t2 - $t1" | bc)
  relief_times+=("$r") opencv_times+=("$o")
  echo "round $i: relief $r s, opencv $o s"
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
mr=$(median "${relief_times[@]}") mo=$(median "${opencv_times[@]}")
echo "median: relief $mr s, opencv $mo s, opencv/relief $(echo "scale=2; $mo / $mr" | bc)x"
echo "png size: relief $(stat -c %s "$work/n_relief.png") bytes, opencv $(stat -c %s "$work/n_opencv.png") bytes"
"$relief" compare "$work/n_relief.png" "$work/n_opencv.png" --threshold 1 || true
