#!/usr/bin/env bash
# The rtl-model against the Verilator model of the generated RTL of the same spec and
# architecture, on the same records (default 10^6), in one run: samples per second of each, the
# ratio, and a heading checksum that must agree (issue 6: the rtl-model must be at least as fast).
#
#   scripts/bench-verilator.sh [BUILD_DIR] [SPEC] [ARCH] [COUNT]
#   defaults: build/release default-16 pipelined 1000000; ARCH "both" runs both architectures
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
spec=${2:-default-16}
archs=${3:-both}
count=${4:-1000000}
[[ $archs == both ]] && archs="pipelined serial"
command -v verilator >/dev/null || { echo "bench-verilator.sh: verilator not found" >&2; exit 1; }
cmake --build "$build" --target hdl_generate hdl_selfcheck_vectors hdl_rtl_speed -j2 >/dev/null
work="$build/bench-verilator/$spec"
mkdir -p "$work"
"$build/tests/hdl/hdl_selfcheck_vectors" "$spec" "$count" 1 "$work/vectors" >/dev/null
status=0
for arch in $archs; do
  d="$work/$arch"
  "$build/tests/hdl/hdl_generate" "$spec" "$arch" "$d/design" >/dev/null
  verilator --cc --exe --build -O3 -Wno-fatal -Wno-lint -Wno-style --top-module magfx_heading \
    -CFLAGS -O3 -Mdir "$d/obj" -o verilator_speed -j 2 \
    $(sed "s|^|$d/design/|" "$d/design/magfx_sources.f") "$PWD/hdl/bench/verilator_speed_main.cpp" \
    >"$d/verilator.log" 2>&1 || { cat "$d/verilator.log"; exit 1; }
  echo "== $spec $arch, $count samples"
  v=$("$d/obj/verilator_speed" "$work/vectors")
  r=$("$build/hdl/hdl_rtl_speed" "$spec" "$arch" "$work/vectors")
  echo "$r"
  echo "$v"
  rate() { sed -E 's/.* ([0-9.]+) samples\/s.*/\1/' <<<"$1"; }
  sum() { sed -E 's/.*checksum ([0-9a-f]+).*/\1/' <<<"$1"; }
  awk -v a="$(rate "$r")" -v b="$(rate "$v")" \
    'BEGIN { verdict = "rtl-model SLOWER"; if (a + 0 >= b + 0) verdict = "rtl-model at least as fast"
             printf "ratio rtl-model / verilator: %.2f (%s)\n", a / b, verdict }'
  if [[ $(sum "$r") != $(sum "$v") ]]; then echo "checksums differ: the two models disagree"; status=1; fi
done
exit $status
