#!/usr/bin/env bash
# The install tests (tests/install/CMakeLists.txt).
#   install_test.sh find-package SOURCE_DIR BUILD_DIR
#     cmake --install BUILD_DIR into a temporary prefix, then moves the prefix (so the install
#     path recorded nowhere may matter) and checks that no installed file names the source tree.
#     Then, in a private mount namespace with an empty tmpfs mounted over SOURCE_DIR (the build
#     tree inside it is hidden too): builds tests/install/downstream against the prefix with
#     find_package (every exported target) and with pkg-config, runs it (a shipped spec by name,
#     a vector set from the shipped recording, replayed), configures magfx::fixed alone with
#     Eigen, Boost and OpenSSL disabled, and runs the installed magfx command.
#   install_test.sh add-subdirectory SOURCE_DIR BUILD_DIR
#     configures the downstream project with magfx as a subfolder and no build type (magfx must
#     not force one when it is not the top-level project); then builds it (Release, in
#     BUILD_DIR/../install-subdirectory, kept so that reruns are incremental) and runs it.
# Exit status 77 (ctest: skipped) if no private mount namespace can be made.
set -euo pipefail
mode=$1
src=$(realpath "$2")
build=$(realpath "$3")
work=$(mktemp -d "${TMPDIR:-/tmp}/magfx-install-test.XXXXXX")
trap 'rm -rf "$work"' EXIT
cache_value() { sed -n "s/^$1:[A-Z]*=//p" "$build/CMakeCache.txt"; }
launcher=$(cache_value CMAKE_CXX_COMPILER_LAUNCHER)
cxx=$(cache_value CMAKE_CXX_COMPILER)
cp -r "$src/tests/install/downstream" "$work/downstream"
fail() { echo "FAIL: $*" >&2; exit 1; }

if [[ $mode == add-subdirectory ]]; then
  # No build type given: magfx must not force one when it is not the top-level project.
  cmake -S "$work/downstream" -B "$work/notype" -G Ninja -DMAGFX_SOURCE="$src" \
    -DCMAKE_CXX_COMPILER="$cxx" >"$work/notype.log" ||
    { cat "$work/notype.log"; fail "configure with add_subdirectory"; }
  type=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$work/notype/CMakeCache.txt")
  [[ -z $type ]] || fail "magfx forced CMAKE_BUILD_TYPE=$type under add_subdirectory"
  # The build: kept beside BUILD_DIR (same depth, same flags, so ccache and ninja reuse work).
  sub=$(dirname "$build")/install-subdirectory
  cmake -S "$work/downstream" -B "$sub" -G Ninja -DMAGFX_SOURCE="$src" -DCMAKE_BUILD_TYPE=Release \
    -DMAGFX_WERROR="$(cache_value MAGFX_WERROR)" -DCMAKE_CXX_COMPILER="$cxx" \
    -DCMAKE_CXX_COMPILER_LAUNCHER="$launcher" >"$work/sub.log" ||
    { cat "$work/sub.log"; fail "configure with add_subdirectory"; }
  cmake --build "$sub" -j2 --target downstream >"$work/sub-build.log" ||
    { tail -40 "$work/sub-build.log"; fail "build with add_subdirectory"; }
  # Found from the binary's location: <top build dir>/share/magfx, linked to the sources.
  "$sub/downstream" "$work/out"
  echo "install_test: add_subdirectory use passed"
  exit 0
fi

[[ $mode == find-package ]] || fail "unknown mode $mode"
unshare -m true 2>/dev/null || { echo "no private mount namespace (unshare -m): skipped"; exit 77; }
cmake --install "$build" --prefix "$work/staged" >/dev/null
mv "$work/staged" "$work/prefix"
prefix=$work/prefix
if grep -rlF "$src" "$prefix"; then fail "the installed files above name the source tree $src"; fi
if grep -rlF "$work/staged" "$prefix"; then fail "the installed files above name the install path"; fi

export src prefix work launcher cxx
unshare -m bash -euo pipefail <<'HIDDEN'
fail() { echo "FAIL: $*" >&2; exit 1; }
mount -t tmpfs magfx-hidden "$src"
[[ ! -e $src/CMakeLists.txt && ! -e $src/specs ]] || fail "source tree still visible"
echo "source tree hidden: $src is an empty tmpfs"
d=$work/downstream
common=(-G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx"
        -DCMAKE_CXX_COMPILER_LAUNCHER="$launcher" -DCMAKE_PREFIX_PATH="$prefix")

# magfx::fixed alone: none of Eigen, Boost, OpenSSL may be needed.
cmake -S "$d" -B "$work/fixed" "${common[@]}" -DFIXED_ONLY=ON -DCMAKE_DISABLE_FIND_PACKAGE_Eigen3=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_Boost=ON -DCMAKE_DISABLE_FIND_PACKAGE_OpenSSL=ON >/dev/null
cmake --build "$work/fixed" >/dev/null
"$work/fixed/fixed_only"

# Every exported target through find_package; the program runs outside the prefix.
cmake -S "$d" -B "$work/fp" "${common[@]}" >/dev/null
cmake --build "$work/fp" -j2 >/dev/null
"$work/fp/downstream" "$work/fp-out"

# pkg-config.
export PKG_CONFIG_PATH=$(dirname "$(find "$prefix" -name magfx.pc)")
# pkg-config output is shell-quoted (the share dir is a string macro): eval it, as make would.
eval "\"\$cxx\" -O1 -o \"\$work/pc_fixed\" \"\$d/fixed_only.cpp\" $(pkg-config --cflags magfx-fixed)"
"$work/pc_fixed"
eval "\"\$cxx\" -O1 -o \"\$work/pc_all\" \"\$d/main.cpp\" $(pkg-config --cflags --libs magfx)"
"$work/pc_all" "$work/pc-out"

# The installed command finds its specs and recordings from its own location.
m=$prefix/bin/magfx
"$m" hdl --spec default-16 --arch serial --out "$work/hdl" >/dev/null
[[ -s $work/hdl/magfx_heading.v ]] || fail "magfx hdl wrote no magfx_heading.v"
"$m" vectors --spec default-16 --scenario replay --count 100 --out "$work/cli-vectors" >/dev/null
"$m" replay --vectors "$work/cli-vectors" >/dev/null
"$m" budget --realdata --count 2000 >/dev/null
if "$m" budget --help | grep -F "$src"; then fail "budget --help names the source tree"; fi
# The environment override: a wrong folder is an error naming it; the right one works.
if MAGFX_SHARE_DIR=$work/nowhere "$m" hdl --spec default-16 --arch serial --out "$work/h2" \
    2>"$work/err.txt"; then fail "MAGFX_SHARE_DIR=nowhere accepted"; fi
grep -qF "MAGFX_SHARE_DIR=$work/nowhere" "$work/err.txt" || fail "error does not name MAGFX_SHARE_DIR"
cp -r "$prefix/share/magfx" "$work/elsewhere"
MAGFX_SHARE_DIR=$work/elsewhere "$m" hdl --spec default-16 --arch serial --out "$work/h3" >/dev/null
echo "install_test: find_package, pkg-config and the installed command passed"
HIDDEN
