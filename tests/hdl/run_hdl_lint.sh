#!/usr/bin/env bash
# One lint test (label hdl): the generated Verilog of SPEC/ARCH, every module of magfx_heading and
# the place-and-route wrapper magfx_pnr_top, gives no warning under `verilator --lint-only -Wall`
# and passes Yosys `check -assert` (no undriven or multiply driven net, no combinational loop).
# A planted implicit widening must make the same Verilator call warn (the check can fail).
#   run_hdl_lint.sh GENERATOR SPEC ARCH WORKDIR
set -euo pipefail
gen=$1 spec=$2 arch=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
"$gen" "$spec" "$arch" "$work/design" >/dev/null
mapfile -t srcs < <(sed "s|^|$work/design/|" "$work/design/magfx_sources.f")
srcs+=("$work/design/magfx_pnr_top.v")
lint() {  # log, sources...: 0 when Verilator exits cleanly without a warning
  local log=$1
  shift
  verilator --lint-only -Wall --top-module magfx_pnr_top "$@" >"$log" 2>&1 && ! grep -q '^%Warning' "$log"
}
status=0
if lint "$work/verilator.log" "${srcs[@]}"; then
  echo "verilator -Wall: no warnings ($spec $arch, ${#srcs[@]} files)"
else
  cat "$work/verilator.log"
  echo "FAIL: verilator -Wall warns on the generated $spec $arch design"
  status=1
fi
if yosys -q -p "read_verilog ${srcs[*]}; hierarchy -check -top magfx_pnr_top; proc; check -assert" \
  >"$work/yosys.log" 2>&1; then
  echo "yosys check -assert: passed"
else
  cat "$work/yosys.log"
  echo "FAIL: yosys check -assert on the generated $spec $arch design"
  status=1
fi
# Control: the wrapper with one operand widened implicitly must warn (WIDTH).
sed 's/^endmodule$/  wire [7:0] lint_probe = {in_ready, res_q};\nendmodule/' \
  "$work/design/magfx_pnr_top.v" >"$work/planted_pnr_top.v"
if lint "$work/planted.log" "${srcs[@]:0:${#srcs[@]}-1}" "$work/planted_pnr_top.v"; then
  echo "FAIL: a planted implicit widening gave no Verilator warning"
  status=1
elif grep -q '^%Warning-WIDTH' "$work/planted.log"; then
  echo "control: a planted implicit widening warns (WIDTH)"
else
  cat "$work/planted.log"
  echo "FAIL: the planted copy failed for another reason than WIDTH"
  status=1
fi
exit $status
