#!/usr/bin/env bash
# One DPI scoreboard test: generate magfx_heading for SPEC/ARCH with `magfx hdl`, build it in
# Verilator with magfx_dpi_pkg.sv (PKG_SV), the tb_magfx_scoreboard.sv beside it and
# libmagfx_dpi.so, run it on COUNT seeded random samples. With a last argument PORT:BIT the design
# gets one inverted output bit (flip_output_bit.py) and the run must FAIL naming that port, else
# this script fails.
#   run_scoreboard.sh MAGFX LIBMAGFX_DPI PKG_SV SPEC ARCH WORKDIR COUNT SEED [PORT:BIT]
set -euo pipefail
magfx=$1 lib=$2 pkg=$3 spec=$4 arch=$5 work=$6 count=$7 seed=$8 mutant=${9:-}
here=$(cd "$(dirname "$0")" && pwd)
lib=$(realpath "$lib") pkg=$(realpath "$pkg")
rm -rf "$work"
mkdir -p "$work"
"$magfx" hdl --spec "$spec" --arch "$arch" --out "$work/design" >"$work/hdl.log"
if [[ -n $mutant ]]; then
  python3 "$here/flip_output_bit.py" "$work/design/magfx_heading.v" "${mutant%%:*}" "${mutant##*:}"
fi
defines=()
# The design's files, as `magfx hdl` lists them (names relative to its folder).
mapfile -t design_files < <(sed "s|^|$work/design/|" "$work/design/magfx_sources.f")
grep -qw out_ready "$work/design/magfx_heading.v" && defines+=(+define+MAGFX_HAS_OUT_READY)
# The testbench's 64-bit signals meet spec-width ports: WIDTH warnings are expected.
verilator --binary -Wno-fatal -Wno-lint -Wno-style "${defines[@]}" --top-module tb_magfx_scoreboard \
  -Mdir "$work/obj" -j 2 -MAKEFLAGS "OPT_FAST=-O0 OPT_SLOW=-O0 OPT_GLOBAL=-O0" \
  -LDFLAGS "$lib -Wl,-rpath,$(dirname "$lib")" \
  "$pkg" "${design_files[@]}" \
  "$(dirname "$pkg")/tb_magfx_scoreboard.sv" \
  >"$work/verilator.log" 2>&1 || { cat "$work/verilator.log"; exit 1; }
rc=0
"$work/obj/Vtb_magfx_scoreboard" +spec="$spec" +n="$count" +seed="$seed" >"$work/run.log" 2>&1 || rc=$?
cat "$work/run.log"
if [[ -z $mutant ]]; then
  [[ $rc -eq 0 ]] && grep -q '^PASS' "$work/run.log"
  exit
fi
port=${mutant%%:*}
if [[ $rc -ne 0 ]] && grep -q "^FAIL $port " "$work/run.log"; then
  echo "mutant $mutant: FAIL as expected"
else
  echo "mutant $mutant: the scoreboard did not catch it (exit $rc)"
  exit 1
fi
