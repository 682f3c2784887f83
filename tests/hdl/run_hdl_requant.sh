#!/usr/bin/env bash
# The exhaustive requantiser test (label hdl): hdl/rtl/magfx_requant.v (the file the generator
# embeds and writes into every design) against fixed::requantize, every input word of every
# parameter set of hdl_requant_exhaustive, y and clipped compared with ==, in Icarus Verilog or
# Verilator. The same simulation with one expected bit flipped must fail (the testbench can fail).
#   run_hdl_requant.sh iverilog|verilator TOOL REQUANT_V WORKDIR
set -euo pipefail
sim=$1 tool=$2 requant=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
"$tool" "$work"
case $sim in
  iverilog)
    iverilog -g2005 -o "$work/sim.vvp" "$work/tb_magfx_requant.v" "$requant"
    run() { vvp -n "$work/sim.vvp" +want="$1"; } ;;
  verilator)
    # One C++ module per parameter set: about 80 s of compiler time, hence the long label.
    verilator --binary --timing -j 2 --top-module tb_magfx_requant -Mdir "$work/obj" \
      "$work/tb_magfx_requant.v" "$requant" >"$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
    run() { "$work/obj/Vtb_magfx_requant" +want="$1"; } ;;
  *) echo "run_hdl_requant.sh: unknown simulator $sim" >&2; exit 2 ;;
esac
run "$work/want.hex" >"$work/sim.log"
cat "$work/sim.log"
if grep -q '^FAIL' "$work/sim.log" || ! grep -q '^PASS' "$work/sim.log"; then
  echo "FAIL: magfx_requant differs from fixed::requantize ($sim)"
  exit 1
fi
# Bit 0 of one word in the middle flipped: exactly that word must be reported.
words=$(wc -l <"$work/want.hex")
python3 - "$work/want.hex" "$work/want-flipped.hex" <<'PY'
import sys
lines = open(sys.argv[1]).read().split()
n = len(lines) // 2
lines[n] = "%03x" % (int(lines[n], 16) ^ 1)
open(sys.argv[2], "w").write("\n".join(lines) + "\n")
PY
run "$work/want-flipped.hex" >"$work/flipped.log"
if ! grep -q "^FAIL: 1 of $words input words differ" "$work/flipped.log"; then
  cat "$work/flipped.log"
  echo "FAIL: a flipped expected bit was not reported ($sim)"
  exit 1
fi
echo "flipped expected bit: reported ($(grep -m1 '^FAIL:' "$work/flipped.log"))"
