#!/usr/bin/env bash
# Builds the minimal vectors generator twice, g++ -O0 and clang++ -O3 (both -ffp-contract=off as
# the magfx_vectors target), runs both with the same arguments and requires byte-identical files.
# Usage: determinism.sh SOURCE_DIR WORK_DIR
set -euo pipefail
src=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
sources=("$src"/tests/vectors/tool/vectors_gen.cpp "$src"/analysis/src/spec_json.cpp
         "$src"/apps/magfx/options.cpp "$src"/apps/magfx/vectors_options.cpp
         "$src"/apps/magfx/site_options.cpp)
for f in sha256 hex_io blocks reading_synthesis scenarios generate manifest provenance args start_value; do
  sources+=("$src/vectors/src/$f.cpp")
done
# The JSON text helpers it shares with magfx::ref, the WMM behind --site/--date, and the
# run-time lookup of the shipped specs (share_dir).
for f in json_text json_reader wmm wmm_date wmm_model wmm_site share_dir; do
  sources+=("$src/ref/src/$f.cpp")
done
flags=(-std=c++20 -ffp-contract=off -I"$src"/fixed/include -I"$src"/analysis/include
       -I"$src"/ref/include -I/usr/include/eigen3
       -I"$src"/vectors/include -I"$src"/apps/magfx -DMAGFX_SPECS_DIR=\""$src"/specs\"
       -DMAGFX_INSTALLED_SPECS_DIR=\"/nonexistent\" -DMAGFX_DATA_DIR=\""$src"/data\" -DMAGFX_VECTORS_VERSION=\"check\")
libs=(-lboost_json -lboost_program_options -lcrypto)
build() {  # compiler opt output
  local objs=()
  mkdir -p "$work/$3.o"
  for s in "${sources[@]}"; do
    local o="$work/$3.o/$(basename "$s" .cpp).o"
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
