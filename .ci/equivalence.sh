#!/usr/bin/env bash
# The equivalence job of docs/ci.md on the project's own generated Verilog: for each
# architecture, generate the Verilog and a vector set, run a team-style testbench
# (.ci/equivalence_tb.sv, Icarus Verilog) that dumps the DUT's outputs, replay the dump against
# the set, and write JUnit XML per architecture into OUT_DIR (default build/ci-equivalence).
#   .ci/equivalence.sh [MAGFX_BINARY] [OUT_DIR] [RECORDS]
set -euo pipefail
cd "$(dirname "$0")/.."
magfx=$(realpath "${1:-build/release/apps/magfx}")
out=$(realpath -m "${2:-build/ci-equivalence}")
records=${3:-300}
spec=default-16
rm -rf "$out"
mkdir -p "$out"
status=0
for arch in pipelined serial; do
  w=$out/$arch
  # 1. The design and the vectors (a team would take the RTL from its own repository).
  "$magfx" hdl --spec "$spec" --arch "$arch" --out "$w/rtl" >/dev/null
  "$magfx" vectors --spec "$spec" --scenario random --count "$records" --seed 1 --out "$w/vectors" >/dev/null
  # 2. Their simulation: drive the inputs, dump the outputs.
  mapfile -t rtl < <(sed "s|^|$w/rtl/|" "$w/rtl/magfx_sources.f")  # the files magfx hdl wrote
  iverilog -g2012 -s equivalence_tb -o "$w/sim" "${rtl[@]}" \
    .ci/equivalence_tb.sv 2>"$w/iverilog.log"
  mkdir -p "$w/results"
  vvp -n "$w/sim" +vectors="$w/vectors" +results="$w/results" +n="$records" >"$w/sim.log"
  # 3. Replay the dump; the JUnit goes to the CI's test report.
  if "$magfx" replay --vectors "$w/vectors" --results "$w/results" --junit "$out/junit-$arch.xml" \
      >"$w/replay.txt"; then
    echo "equivalence $spec $arch: PASS ($records records, $out/junit-$arch.xml)"
  else
    echo "equivalence $spec $arch: FAIL"
    cat "$w/replay.txt"
    status=1
  fi
done
exit $status
