#!/usr/bin/env bash
# Yosys synthesis of the generated Verilog of every shipped spec and architecture for the generic
# gate library and the iCE40, ECP5 and Xilinx 7-series flows; writes the LUT / FF / carry / DSP
# table into README.md between <!-- synth-table:begin --> and <!-- synth-table:end --> (the one
# marker convention of generated sections, magfx::analysis::replace_marked_section).
#
#   scripts/synth-table.sh [BUILD_DIR]          # default build/release; needs target hdl_generate
#   MAGFX_SYNTH_JOBS=2 MAGFX_SYNTH_SPECS="default-16" MAGFX_SYNTH_TARGETS="ice40" scripts/synth-table.sh
#
# Per run the Yosys `stat` report is kept in BUILD_DIR/synth/<spec>-<arch>-<target>.txt and reused
# while the generated Verilog is unchanged (its SHA-256 is stored with it). MAGFX_SYNTH_TIMEOUT
# (seconds, default 0 = none) bounds each Yosys run; a run that exceeds it is reported as such in
# the table, with the time it was given; a run that never happened shows "not run". Serial designs
# run first (they are the small ones). MAGFX_SYNTH_TABLE_ONLY=1 only rewrites the table from the
# kept reports. MAGFX_SYNTH_RUN_SPECS (default: every spec of the table) limits the Yosys runs to
# some specs; a table row without a kept report keeps README.md's current row for it (its own
# Yosys figures, from the date of the run that made it), else it says "not run".
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
jobs=${MAGFX_SYNTH_JOBS:-2}
specs=${MAGFX_SYNTH_SPECS:-"default-16 low-power-12 precise-24 dual-16 accel-16 rounded-16"}
run_specs=${MAGFX_SYNTH_RUN_SPECS:-$specs}
archs=${MAGFX_SYNTH_ARCHS:-"serial pipelined"}
timeout_s=${MAGFX_SYNTH_TIMEOUT:-0}
targets=${MAGFX_SYNTH_TARGETS:-"generic ice40 ecp5 xilinx"}
command -v yosys >/dev/null || { echo "synth-table.sh: yosys not found (scripts/deps.sh)" >&2; exit 1; }
table_only=${MAGFX_SYNTH_TABLE_ONLY:-0}  # 1: only rebuild the table from the kept reports
[[ $table_only == 1 ]] || cmake --build "$build" --target hdl_generate -j2 >/dev/null
gen="$build/tests/hdl/hdl_generate"
out="$build/synth"
mkdir -p "$out"

script_for() {  # yosys commands of target $1
  case "$1" in
    generic) echo "synth -flatten -top magfx_heading" ;;
    ice40) echo "synth_ice40 -dsp -top magfx_heading" ;;
    ecp5) echo "synth_ecp5 -top magfx_heading" ;;
    xilinx) echo "synth_xilinx -family xc7 -top magfx_heading" ;;
  esac
}

run_one() {  # spec arch target
  local spec=$1 arch=$2 target=$3 dir="$out/$1-$2" t0 t1 rc=0 hash
  local rep="$out/$spec-$arch-$target.txt"
  local srcs
  srcs=$(sed "s|^|$dir/|" "$dir/magfx_sources.f" | tr '\n' ' ')
  # shellcheck disable=SC2086  # the file list, one word per file
  hash=$(cat $srcs | sha256sum | cut -c1-64)
  if [[ -f $rep ]] && grep -q "^design $hash" "$rep"; then
    echo "  $spec $arch $target: unchanged design, report reused" >&2
    return 0
  fi
  t0=$(date +%s)
  timeout "$timeout_s" yosys -q -p "read_verilog $srcs; $(script_for "$target"); tee -o $rep.tmp stat" \
    >"$out/$spec-$arch-$target.log" 2>&1 || rc=$?
  t1=$(date +%s)
  if [[ $rc -ne 0 ]]; then
    echo "failed $rc $((t1 - t0))" >"$rep"
    echo "  $spec $arch $target: yosys exit $rc after $((t1 - t0)) s (124 = timeout)" >&2
    return 0
  fi
  { echo "seconds $((t1 - t0))"; echo "design $hash"; } >>"$rep.tmp"
  mv "$rep.tmp" "$rep"
  echo "  $spec $arch $target: $((t1 - t0)) s" >&2
}
export -f run_one script_for
export out timeout_s

if [[ $table_only != 1 ]]; then
  for spec in $run_specs; do
    for arch in $archs; do "$gen" "$spec" "$arch" "$out/$spec-$arch" >/dev/null; done
  done
  echo "synth-table.sh: $(wc -w <<<"$run_specs") specs x $(wc -w <<<"$archs") architectures x $(wc -w <<<"$targets") flows, $jobs at a time" >&2
  for arch in $archs; do for spec in $run_specs; do for t in $targets; do echo "$spec $arch $t"; done; done; done |
    xargs -P "$jobs" -L 1 bash -c 'run_one "$0" "$1" "$2"'
fi

# Counts from a stat report: cell-name regex sums over the whole design (a hierarchical report,
# as synth_xilinx leaves it, is read from its "design hierarchy" totals).
totals() { if grep -q '=== design hierarchy ===' "$1"; then sed -n '/=== design hierarchy ===/,$p' "$1"; else cat "$1"; fi; }
count() { totals "$1" | awk -v re="$2" '$1 ~ re && $2 ~ /^[0-9]+$/ { s += $2 } END { print s + 0 }'; }
table=$(
  echo "| spec | architecture | flow | LUT | FF | carry | DSP | cells | Yosys s |"
  echo "|---|---|---|---:|---:|---:|---:|---:|---:|"
  for spec in $specs; do for arch in $archs; do for t in $targets; do
    r="$out/$spec-$arch-$t.txt"
    kept=$(grep -m1 "^| $spec | $arch | $t | [0-9-]" README.md || true)
    if [[ ! -f $r && -n $kept ]]; then
      echo "$kept"
      continue
    fi
    if [[ ! -f $r ]] || grep -q '^failed' "$r"; then
      why="not run"
      [[ -f $r ]] && why=$(awk '$1 == "failed" { print ($2 == 124 ? "timeout after " $3 " s" : "yosys failed (exit " $2 ")") }' "$r")
      echo "| $spec | $arch | $t | $why | | | | | |"
      continue
    fi
    cells=$(totals "$r" | awk '/Number of cells:/ { n = $4 } END { print n + 0 }')
    secs=$(awk '$1 == "seconds" { print $2 }' "$r")
    case "$t" in
      generic) lut="-"; ff=$(count "$r" '^\$_(S?DFF|DFFE|SDFFE|SDFFCE|ALDFF|DLATCH)'); carry="-"; dsp="-" ;;
      ice40) lut=$(count "$r" '^SB_LUT4$'); ff=$(count "$r" '^SB_DFF'); carry=$(count "$r" '^SB_CARRY$')
             dsp=$(count "$r" '^SB_MAC16$') ;;
      ecp5) lut=$(count "$r" '^LUT4$'); ff=$(count "$r" '^TRELLIS_FF$'); carry=$(count "$r" '^CCU2C$')
            dsp=$(count "$r" '^(MULT18X18D|ALU54B)$') ;;
      xilinx) lut=$(count "$r" '^LUT[1-6]$'); ff=$(count "$r" '^FD[CPRS]E$'); carry=$(count "$r" '^CARRY[48]$')
              dsp=$(count "$r" '^DSP48E1$') ;;
    esac
    echo "| $spec | $arch | $t | $lut | $ff | $carry | $dsp | $cells | $secs |"
  done; done; done
)
note="Generated by \`scripts/synth-table.sh\` with $(yosys -V | cut -d' ' -f1-2) on $(date -u +%Y-%m-%d): \`synth -flatten\` (generic gates: FF = flip-flops, cells = all gates), \`synth_ice40 -dsp\`, \`synth_ecp5\`, \`synth_xilinx -family xc7\`. LUT = LUT4 (iCE40, ECP5) or LUT1..LUT6 (Xilinx); carry = SB_CARRY / CCU2C / CARRY4 cells; DSP = SB_MAC16 / MULT18X18D+ALU54B / DSP48E1."
grep -q '<!-- synth-table:begin -->' README.md && grep -q '<!-- synth-table:end -->' README.md ||
  { echo "synth-table.sh: README.md lacks the synth-table markers" >&2; exit 1; }
printf '\n%s\n\n%s\n' "$note" "$table" >"$out/table.md"
awk -v tf="$out/table.md" '
  /<!-- synth-table:begin -->/ { print; while ((getline l < tf) > 0) print l; skip = 1; next }
  /<!-- synth-table:end -->/ { skip = 0 }
  !skip { print }' README.md >"$out/README.md.new"
mv "$out/README.md.new" README.md
echo "synth-table.sh: README.md synthesis table updated ($out)" >&2
