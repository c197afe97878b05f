#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# ctest `install`: installs the build into a temporary prefix, builds tests/install/consumer against it with
# find_package(Relief) and runs it (a normal map from Relief::maps), then runs the installed `relief render`
# from a moved copy of the prefix with the source tree's shader folder out of reach, so the binary can only
# find its shaders relative to itself or through RELIEF_SHADER_DIR.
# usage: run_install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(realpath "$1")
src=$(realpath "$2")
work=$(mktemp -d "${TMPDIR:-/tmp}/relief-install.XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "install test: $*" >&2; exit 1; }
unset RELIEF_SHADER_DIR

cmake --install "$build" --prefix "$work/prefix" > "$work/install.log" || { cat "$work/install.log"; fail "cmake --install failed"; }
for f in bin/relief share/relief/shaders/common/shared_layout.h share/relief/content/README.md \
         include/relief/maps/normal_maps.h include/relief/shaders/common/shared_layout.h \
         include/relief/third_party/glad/glad/gl.h lib/librelief_maps.a lib/libglad.a \
         lib/cmake/Relief/ReliefConfig.cmake lib/cmake/Relief/ReliefTargets.cmake share/doc/relief/LICENSE; do
  [[ -e "$work/prefix/$f" ]] || fail "$f is not installed"
done

# A project of its own: find_package(Relief), link Relief::maps, write a normal map.
generator=()
command -v ninja > /dev/null && generator=(-G Ninja)
cmake -S "$src/tests/install/consumer" -B "$work/consumer" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/consumer.log" 2>&1 || { cat "$work/consumer.log"; fail "consumer configure failed"; }
cmake --build "$work/consumer" > "$work/consumer-build.log" 2>&1 || { cat "$work/consumer-build.log"; fail "consumer build failed"; }
"$work/consumer/make_normal_map" "$work/normals.png" || fail "the consumer's normal map has wrong codes"
[[ "$(head -c 8 "$work/normals.png" | od -An -tx1 | tr -d ' \n')" == 89504e470d0a1a0a ]] || fail "normals.png is not a PNG"

# The installed binary: a moved prefix, no source path inside, and the source shaders hidden.
mv "$work/prefix" "$work/moved"
relief="$work/moved/bin/relief"
if grep -qF "$src/shaders" "$relief"; then fail "bin/relief contains the source path $src/shaders"; fi
"$relief" --version | grep -Eq '^relief [0-9]+\.[0-9]+\.[0-9]+ \(git [^)]+\)$' || fail "relief --version: $("$relief" --version)"
render=("$relief" render --scene sphere --shading blinn-phong --size 64)
hide_source_shaders=()
if unshare -rm true 2> /dev/null; then
  # A private mount namespace with an empty tmpfs over the source shaders (and over the build tree's link).
  hide_source_shaders=(unshare -rm sh -c 'mount -t tmpfs none "$0" && exec "$@"' "$src/shaders")
else
  echo "install test: note: unshare is not permitted here, the source shaders stay visible (the binary holds no path to them)"
fi
(cd "$work" && "${hide_source_shaders[@]}" "${render[@]}" --out "$work/installed.png") || fail "installed relief render failed"
[[ -s "$work/installed.png" ]] || fail "installed relief render wrote nothing"

# Without share/relief/shaders: one line saying where it looked, exit 1; RELIEF_SHADER_DIR then finds them.
mv "$work/moved/share/relief/shaders" "$work/elsewhere"
set +e
err=$(cd "$work" && "${render[@]}" --out "$work/none.png" 2>&1 > /dev/null)
rc=$?
set -e
[[ $rc -eq 1 && "$err" == *"RELIEF_SHADER_DIR"* && $(printf '%s\n' "$err" | wc -l) -eq 1 ]] ||
  fail "without shaders: rc=$rc, stderr: $err"
[[ ! -e "$work/none.png" ]] || fail "a failed render left an output"
(cd "$work" && RELIEF_SHADER_DIR="$work/elsewhere" "${render[@]}" --out "$work/env.png") || fail "RELIEF_SHADER_DIR render failed"
cmp -s "$work/installed.png" "$work/env.png" || fail "the RELIEF_SHADER_DIR render differs from the installed one"
echo "install test: passed"
