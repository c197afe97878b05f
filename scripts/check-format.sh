#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Checks that the C++ lines changed since the merge-base with main follow .clang-format (clang-format 14).
# Only changed lines are checked, so older code is reformatted when it is next touched, not all at once.
#   scripts/check-format.sh [BASE]     BASE: a commit (default: the merge-base of HEAD and main; on main
#                                      itself, HEAD~1, i.e. the last commit or merge); RELIEF_FORMAT_BASE too
# Fix what it reports with: git clang-format-14 --extensions cpp,h BASE   (rewrites only the changed lines)
set -euo pipefail
cd "$(dirname "$0")/.."
paths=(core maps mesh bake renderer app tests bench fuzz)  # shaders/common/*.h are GLSL too: not formatted

if ! git rev-parse --git-dir > /dev/null 2>&1; then
  echo "check-format: not a git checkout, skipped"
  exit 0
fi
clang_format=$(command -v clang-format-14 || command -v clang-format || true)
git_clang_format=$(command -v git-clang-format-14 || command -v git-clang-format || true)
if [[ -z "$clang_format" || -z "$git_clang_format" ]]; then
  echo "check-format: clang-format 14 is not installed (scripts/install-deps.sh installs it)" >&2
  exit 1
fi

base=${1:-${RELIEF_FORMAT_BASE:-}}
if [[ -z "$base" ]]; then
  for ref in main origin/main; do
    if git rev-parse -q --verify "$ref^{commit}" > /dev/null; then
      base=$(git merge-base HEAD "$ref" || true)
      break
    fi
  done
  if [[ -z "$base" || "$base" == "$(git rev-parse HEAD)" ]]; then
    base=$(git rev-parse -q --verify 'HEAD~1^{commit}' || true)
  fi
fi
if [[ -z "$base" ]]; then
  echo "check-format: no base commit to compare with (a shallow clone?), skipped"
  exit 0
fi

existing=()
for p in "${paths[@]}"; do [[ -e "$p" ]] && existing+=("$p"); done
out=$("$git_clang_format" --binary "$clang_format" --diff --extensions cpp,h,cc,hpp "$base" -- "${existing[@]}" 2>&1) || true
case "$out" in
  "" | *"no modified files to format"* | *"did not modify any files"*)
    echo "check-format: lines changed since $(git rev-parse --short "$base") follow .clang-format"
    exit 0 ;;
esac
printf '%s\n' "$out"
echo "check-format: the changed lines above do not follow .clang-format; fix them with: git clang-format-14 --extensions cpp,h $(git rev-parse --short "$base")" >&2
exit 1
