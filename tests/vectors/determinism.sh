#!/usr/bin/env bash
# Builds the minimal vectors generator twice, g++ -O0 and clang++ -O3 (both -ffp-contract=off as
# the magfx_vectors target), runs both with the same arguments and requires byte-identical files.
# The sources are the ones CMake's own link of the same tool took (tests/vectors/CMakeLists.txt):
# every magfx_cli source, and each library member its link map names, found in CMake's source
# list; so a new source file of a library needs no change here.
# Usage: determinism.sh SOURCE_DIR WORK_DIR SOURCES_TXT LINK_MAP
set -euo pipefail
src=$1
work=$2
list=$3
map=$4
[[ -f $list && -f $map ]] || {
  echo "determinism: $list or $map missing: build the target vectors_determinism_gen first" >&2
  exit 1
}
rm -rf "$work"
mkdir -p "$work"
sources=("$src"/tests/vectors/tool/vectors_gen.cpp)
while read -r lib path; do
  [[ $lib == magfx_cli ]] && sources+=("$path")
done <"$list"
# "libmagfx_ref.a(json_text.cpp.o)": library magfx_ref, source basename json_text.cpp.
while read -r lib file; do
  mapfile -t hit < <(awk -v l="$lib" -v f="$file" '{ n = split($2, p, "/"); if ($1 == l && p[n] == f) print $2 }' "$list")
  if [[ ${#hit[@]} -ne 1 ]]; then
    echo "determinism: $lib member $file matches ${#hit[@]} sources in $list" >&2
    exit 1
  fi
  sources+=("${hit[0]}")
done < <(grep -o 'lib\(magfx_[a-z_]*\)\.a(\([A-Za-z0-9_]*\.cpp\)\.o)' "$map" |
         sed 's/^lib\(magfx_[a-z_]*\)\.a(\(.*\)\.o)$/\1 \2/' | sort -u)
echo "determinism: ${#sources[@]} sources from CMake's link of vectors_determinism_gen"
flags=(-std=c++20 -ffp-contract=off -I"$src"/fixed/include -I"$src"/analysis/include
       -I"$src"/ref/include -I"$src"/rtl-model/include -I/usr/include/eigen3
       -I"$src"/vectors/include -I"$src"/apps/magfx -DMAGFX_SPECS_DIR=\""$src"/specs\"
       -DMAGFX_INSTALLED_SPECS_DIR=\"/nonexistent\" -DMAGFX_DATA_DIR=\""$src"/data\" -DMAGFX_VECTORS_VERSION=\"check\")
libs=(-lboost_json -lboost_program_options -lcrypto)
build() {  # compiler opt output
  local objs=() i=0
  mkdir -p "$work/$3.o"
  for s in "${sources[@]}"; do
    local o="$work/$3.o/$((i++))-$(basename "$s" .cpp).o"  # numbered: basenames may repeat
    "$1" "$2" "${flags[@]}" -c "$s" -o "$o"
    objs+=("$o")
  done
  "$1" "${objs[@]}" "${libs[@]}" -o "$work/$3"
}
build g++ -O0 gen_gcc_O0 &
pid=$!
build clang++ -O3 gen_clang_O3
wait $pid
sets=(
  "--spec default-16 --scenario random --count 2000 --seed 11"
  "--spec default-16 --scenario sweep --count 720"
  "--spec default-16 --scenario corners"
  "--spec low-power-12 --scenario random --count 500 --seed 3"
  "--spec precise-24 --scenario corners"
  "--spec precise-24 --scenario cordic-sincos --count 500"
  "--spec default-16 --scenario cordic-atan2 --count 1000"
  "--spec default-16 --scenario matvec --count 500"
  "--spec default-16 --scenario exhaustive --bits 5"
)
for bin in gen_gcc_O0 gen_clang_O3; do
  mkdir -p "$work/run_$bin"
  i=0
  for a in "${sets[@]}"; do
    # shellcheck disable=SC2086
    (cd "$work/run_$bin" && "$work/$bin" $a --out "set$i" >/dev/null)
    i=$((i + 1))
  done
done
diff -r "$work/run_gen_gcc_O0" "$work/run_gen_clang_O3"
n=$(find "$work/run_gen_gcc_O0" -type f | wc -l)
echo "determinism: $n files byte-identical between g++ -O0 and clang++ -O3"
