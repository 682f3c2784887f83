#!/usr/bin/env bash
# Place and route of every shipped spec's serial design on an iCE40 UP5K (package sg48): Yosys
# synth_ice40 -dsp of magfx_pnr_top (the generated wrapper that loads constants and samples
# through shift registers, docs/hdl.md), then nextpnr-ice40 with the generated
# magfx_pnr_up5k.pcf for each seed; writes the logic cell / LUT4 / FF / SB_MAC16 / Fmax table
# into README.md between <!-- pnr-table:begin --> and <!-- pnr-table:end --> (the one marker
# convention of generated sections, magfx::analysis::replace_marked_section). Not in ctest: it
# takes minutes per design (the README's "Place and route" section has the measured time).
#
#   scripts/pnr-table.sh [BUILD_DIR]          # default build/release; needs target hdl_generate
#   MAGFX_PNR_SPECS="default-16" MAGFX_PNR_SEEDS="1 2 3" MAGFX_PNR_JOBS=2 scripts/pnr-table.sh
#   MAGFX_PNR_SEEDS_REST="1" scripts/pnr-table.sh   # all seeds for the first spec, seed 1 for the rest
#
# Per design the Yosys `stat` report and each seed's nextpnr JSON report are kept in
# BUILD_DIR/pnr/ and reused while the generated Verilog is unchanged (its SHA-256 is stored with
# them). MAGFX_PNR_FREQ (MHz, default 24) is the timing target nextpnr optimises for;
# MAGFX_PNR_TABLE_ONLY=1 only rewrites the table from the kept reports.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
specs=${MAGFX_PNR_SPECS:-"default-16 low-power-12 precise-24"}
seeds=${MAGFX_PNR_SEEDS:-"1 2 3"}
seeds_rest=${MAGFX_PNR_SEEDS_REST:-$seeds}  # seeds of every spec after the first
jobs=${MAGFX_PNR_JOBS:-2}
freq=${MAGFX_PNR_FREQ:-24}
table_only=${MAGFX_PNR_TABLE_ONLY:-0}
for tool in yosys nextpnr-ice40 icepack python3; do
  command -v $tool >/dev/null || { echo "pnr-table.sh: $tool not found (scripts/deps.sh)" >&2; exit 1; }
done
[[ $table_only == 1 ]] || cmake --build "$build" --target hdl_generate -j2 >/dev/null
gen="$build/tests/hdl/hdl_generate"
out="$build/pnr"
mkdir -p "$out"

sources() { sed "s|^|$1/|" "$1/magfx_sources.f" | tr '\n' ' '; echo "$1/magfx_pnr_top.v"; }
# shellcheck disable=SC2046  # the file list, one word per file
design_hash() { cat $(sources "$1") "$1/magfx_pnr_up5k.pcf" | sha256sum | cut -c1-64; }

synth_one() {  # spec: Yosys netlist and stat report, unless kept for this design
  local spec=$1 dir="$out/$1" hash t0
  hash=$(design_hash "$dir")
  if [[ -f $dir/stat.txt ]] && grep -q "^design $hash" "$dir/stat.txt"; then return 0; fi
  rm -f "$dir"/seed-*.json
  t0=$(date +%s)
  yosys -q -p "read_verilog $(sources "$dir");
    synth_ice40 -dsp -top magfx_pnr_top -json $dir/netlist.json; tee -o $dir/stat.tmp stat" \
    >"$dir/yosys.log" 2>&1
  { echo "seconds $(($(date +%s) - t0))"; echo "design $hash"; } >>"$dir/stat.tmp"
  mv "$dir/stat.tmp" "$dir/stat.txt"
  echo "  $spec: synthesised in $(($(date +%s) - t0)) s" >&2
}

pnr_one() {  # spec seed: nextpnr report, unless kept for this design
  local spec=$1 seed=$2 dir="$out/$1" hash t0
  hash=$(design_hash "$dir")
  if [[ -f $dir/seed-$seed.json ]] && grep -q "^design $hash" "$dir/seed-$seed.txt" 2>/dev/null; then
    echo "  $spec seed $seed: unchanged design, report reused" >&2
    return 0
  fi
  t0=$(date +%s)
  rm -f "$dir/seed-$seed.json"
  if ! nextpnr-ice40 --up5k --package sg48 --pcf "$dir/magfx_pnr_up5k.pcf" --json "$dir/netlist.json" \
    --freq "$freq" --seed "$seed" --timing-allow-fail --report "$dir/seed-$seed.json" \
    --asc "$dir/seed-$seed.asc" -l "$dir/seed-$seed.log" -q >/dev/null 2>&1; then
    # A design that does not fit the part: the table says why (nextpnr's error).
    echo '{"failed": true}' >"$dir/seed-$seed.json"
    { echo "failed $(grep -m1 '^ERROR' "$dir/seed-$seed.log")"; echo "design $hash"; } >"$dir/seed-$seed.txt"
    echo "  $spec seed $seed: nextpnr failed ($dir/seed-$seed.log)" >&2
    return 0
  fi
  icepack "$dir/seed-$seed.asc" "$dir/seed-$seed.bin"  # the bitstream: the design is complete
  { echo "seconds $(($(date +%s) - t0))"; echo "design $hash"; } >"$dir/seed-$seed.txt"
  echo "  $spec seed $seed: placed and routed in $(($(date +%s) - t0)) s" >&2
}
export -f sources design_hash pnr_one
export out freq

if [[ $table_only != 1 ]]; then
  t_start=$(date +%s)
  for spec in $specs; do
    mkdir -p "$out/$spec"
    "$gen" "$spec" serial "$out/$spec" | awk '{ print $2 }' >"$out/$spec/interval.txt"
    synth_one "$spec"
  done
  first=${specs%% *}
  for spec in $specs; do
    if [[ $spec == "$first" ]]; then s=$seeds; else s=$seeds_rest; fi
    for seed in $s; do echo "$spec $seed"; done
  done |
    xargs -P "$jobs" -L 1 bash -c 'pnr_one "$0" "$1"'
  echo "pnr-table.sh: $(wc -w <<<"$specs") designs x $(wc -w <<<"$seeds") seeds in $(($(date +%s) - t_start)) s" >&2
fi

table=$(python3 - "$out" "$specs" <<'EOF'
import glob, json, os, re, sys
out, specs = sys.argv[1], sys.argv[2].split()

def count(stat, pattern):  # sum of the cell counts whose name matches pattern
    return sum(int(n) for name, n in re.findall(r"^\s+(\S+)\s+(\d+)$", stat, re.M)
               if re.fullmatch(pattern, name))

def register(cell):  # "u_core.lx_SB_DFFE_Q_20_DFFLC" -> "lx"
    return re.sub(r"^u_core\.", "", re.split(r"_SB_|\$", cell)[0])

print("| spec | logic cells | LUT4 | FF | SB_MAC16 | utilisation | Fmax MHz by seed | clocks per sample |"
      " samples/s at the lowest Fmax | critical path (worst seed) |")
print("|---|---:|---:|---:|---:|---:|---|---:|---:|---|")
for spec in specs:
    d = f"{out}/{spec}"
    stat = open(f"{d}/stat.txt").read()
    # the seeds placed and routed for this design (a report with its design hash)
    design = re.search(r"^design (\S+)", stat, re.M).group(1)
    seeds = sorted(int(re.search(r"seed-(\d+)\.json$", f).group(1)) for f in glob.glob(f"{d}/seed-*.json")
                   if os.path.exists(f[:-5] + ".txt") and f"design {design}" in open(f[:-5] + ".txt").read())
    reports = [json.load(open(f"{d}/seed-{s}.json")) for s in seeds]
    if any(r.get("failed") for r in reports):
        why = next(open(f"{d}/seed-{s}.txt").readline()[7:].strip() for s, r in zip(seeds, reports)
                   if r.get("failed"))
        print(f"| {spec} | does not fit | {count(stat, 'SB_LUT4')} | {count(stat, 'SB_DFF.*')} | "
              f"{count(stat, 'SB_MAC16')} | | | {open(f'{d}/interval.txt').read().strip()} | | {why} |")
        continue
    clock = [k for k in reports[0]["fmax"] if k.startswith("clk")][0]
    fmax = [r["fmax"][clock]["achieved"] for r in reports]
    lc = reports[0]["utilization"]["ICESTORM_LC"]
    worst = reports[fmax.index(min(fmax))]
    path = next(p for p in worst["critical_paths"] if p["from"].endswith(clock) and p["to"].endswith(clock))
    steps = path["path"]
    src = next(register(s["net"]) for s in steps if "net" in s)
    logic = sum(s["delay"] for s in steps if s["type"] != "routing")
    total = sum(s["delay"] for s in steps)
    interval = int(open(f"{d}/interval.txt").read())
    print(f"| {spec} | {lc['used']} | {count(stat, 'SB_LUT4')} | {count(stat, 'SB_DFF.*')} | "
          f"{count(stat, 'SB_MAC16')} | {100 * lc['used'] / lc['available']:.0f}% | "
          f"{', '.join(f'{s}: {f:.1f}' for s, f in zip(seeds, fmax))} | {interval} | {min(fmax) * 1e6 / interval:,.0f} | "
          f"{src} -> {register(steps[-1]['to']['cell'])}, {total:.1f} ns ({logic:.1f} logic) |")
EOF
)
note="Generated by \`scripts/pnr-table.sh\` on $(date -u +%Y-%m-%d) with $(yosys -V | cut -d' ' -f1-2) (\`synth_ice40 -dsp\` of \`magfx_pnr_top\`) and $(nextpnr-ice40 --version 2>&1 | sed -n 's/.*(Version \(.*\)).*/nextpnr-ice40 \1/p' | head -1) (\`--up5k --package sg48 --freq $freq\`, the generated \`magfx_pnr_up5k.pcf\`): the serial design of each shipped spec with its shift-register loaders. Logic cells (of 5280) from nextpnr, LUT4 / FF / SB_MAC16 from Yosys; samples/s = the lowest Fmax / clocks per sample; the critical path runs from register to register."
grep -q '<!-- pnr-table:begin -->' README.md && grep -q '<!-- pnr-table:end -->' README.md ||
  { echo "pnr-table.sh: README.md lacks the pnr-table markers" >&2; exit 1; }
printf '\n%s\n\n%s\n' "$note" "$table" >"$out/table.md"
awk -v tf="$out/table.md" '
  /<!-- pnr-table:begin -->/ { print; while ((getline l < tf) > 0) print l; skip = 1; next }
  /<!-- pnr-table:end -->/ { skip = 0 }
  !skip { print }' README.md >"$out/README.md.new"
mv "$out/README.md.new" README.md
echo "pnr-table.sh: README.md place-and-route table updated ($out)" >&2
