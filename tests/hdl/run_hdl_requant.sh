#!/usr/bin/env bash
# The exhaustive requantiser test (label hdl): hdl/rtl/magfx_requant.v (the file the generator
# embeds and writes into every design) against fixed::requantize, every input word of every
# parameter set of hdl_requant_exhaustive, y and clipped compared with ==, in Icarus Verilog. The
# same simulation with one expected bit flipped must fail (the testbench can fail).
#   run_hdl_requant.sh TOOL REQUANT_V WORKDIR
set -euo pipefail
tool=$1 requant=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
"$tool" "$work"
iverilog -g2005 -o "$work/sim" "$work/tb_magfx_requant.v" "$requant"
vvp -n "$work/sim" +want="$work/want.hex" >"$work/sim.log"
cat "$work/sim.log"
if grep -q '^FAIL' "$work/sim.log" || ! grep -q '^PASS' "$work/sim.log"; then
  echo "FAIL: magfx_requant differs from fixed::requantize"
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
vvp -n "$work/sim" +want="$work/want-flipped.hex" >"$work/flipped.log"
if ! grep -q "^FAIL: 1 of $words input words differ" "$work/flipped.log"; then
  cat "$work/flipped.log"
  echo "FAIL: a flipped expected bit was not reported"
  exit 1
fi
echo "flipped expected bit: reported ($(grep -m1 '^FAIL:' "$work/flipped.log"))"
