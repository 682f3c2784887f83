#!/usr/bin/env bash
# One HDL test: generate the Verilog of SPEC/ARCH, build it once in SIM (iverilog or verilator),
# run it on every vector set that applies: the committed golden sets of vectors/golden/SPEC
# (whole-pipeline sets with both architectures; block sets cordic-atan2, cordic-sincos, matvec
# and the exhaustive cordic-atan2-small with the pipelined blocks' testbench) and a self-check
# set from fixed/. A copy with one flipped bit in an expected stream, and one in an input stream,
# must both FAIL (and one of a block set). Then the seeded stress run (idle gaps with junk data,
# out_ready stalls, mid-run resets, idle pauses; seed MAGFX_SEED, default 1, printed) on the
# self-check set, whose per-edge trace must agree with the rtl-model (TRACE_TOOL,
# hdl_handshake_trace), and three protocol bugs planted in the design that the stress run must
# FAIL (the old testbench passed all three): in_ready high during reset, one extra output, and
# one missing output.
#   run_hdl_sim.sh SIM GENERATOR SELFCHECK SPEC ARCH WORKDIR GOLDEN_ROOT COUNT TRACE_TOOL
set -euo pipefail
sim=$1 gen=$2 selfcheck=$3 spec=$4 arch=$5 work=$6 golden=$7 count=$8 trace_tool=$9
seed=${MAGFX_SEED:-1}
[[ $seed =~ ^(0x[0-9a-fA-F]+|[0-9]+)$ ]] || { echo "run_hdl_sim.sh: MAGFX_SEED='$seed' is not a decimal or 0x hex number" >&2; exit 2; }
seed=$((seed))
rm -rf "$work"
mkdir -p "$work"
# An exhaustive set (block cordic-atan2-small) needs the narrow heading unit in the block testbench.
small_bits=""
for m in "$golden/$spec"/*/manifest.json; do
  if [[ -f $m ]] && grep -q '"block": *"cordic-atan2-small"' "$m"; then
    small_bits=$(sed -n 's/.*"exhaustive_bits": *\([0-9]*\).*/\1/p' "$m" | head -1)
  fi
done
if [[ $arch == pipelined && -n $small_bits ]]; then
  "$gen" "$spec" "$arch" "$work/design" "$small_bits" >/dev/null
else
  "$gen" "$spec" "$arch" "$work/design" >/dev/null
fi
mapfile -t design_srcs < <(sed "s|^|$work/design/|" "$work/design/magfx_sources.f")
srcs=("${design_srcs[@]}" "$work/design/tb_magfx_heading.sv")
build() {  # top-module name, output name, sources...
  local top=$1 name=$2
  shift 2
  case "$sim" in
    iverilog) iverilog -g2012 -s "$top" -o "$work/$name" "$@" ;;
    verilator)
      # -O0 C++ keeps the model's compile time small; the speed comparison builds its own -O3 model.
      # Unique X values: registers a reset forgets start random, not 0 (Verilator is 2-state).
      verilator --binary -Wno-fatal -Wno-lint -Wno-style --x-assign unique --x-initial unique \
        --top-module "$top" \
        -Mdir "$work/obj-$name" -j 2 -MAKEFLAGS "OPT_FAST=-O0 OPT_SLOW=-O0 OPT_GLOBAL=-O0" \
        "$@" >"$work/verilator-$name.log" 2>&1 || { cat "$work/verilator-$name.log"; exit 1; } ;;
    *) echo "run_hdl_sim.sh: unknown simulator '$sim'" >&2; exit 2 ;;
  esac
}
run() {  # name, plusargs...
  local name=$1
  shift
  case "$sim" in
    iverilog) vvp -n "$work/$name" "$@" ;;
    verilator) "$work/obj-$name/V$(cat "$work/$name.top")" +verilator+rand+reset+2 \
      +verilator+seed+$((seed % 1000 + 1)) "$@" ;;
  esac
}
build tb_magfx_heading top "${srcs[@]}"
echo tb_magfx_heading >"$work/top.top"

kind_of() {  # the manifest's block, else pipeline when the folder has a heading stream
  local k=""
  [[ -f "$1/manifest.json" ]] && k=$(sed -n 's/.*"block": *"\([^"]*\)".*/\1/p' "$1/manifest.json" | head -1)
  [[ -z $k && -f "$1/heading.hex" ]] && k=pipeline
  echo "${k:-unknown}"
}
first_out() {  # a stream that every record of the folder has
  case "$(kind_of "$1")" in
    pipeline) echo heading ;; cordic-atan2|cordic-atan2-small) echo angle ;; cordic-sincos) echo cos ;; matvec) echo out_x ;;
  esac
}
# Runs the right testbench on folder $1 (model $2, default top; more plusargs after it); prints
# its verdict; returns 0 on PASS.
check() {
  local dir=$1 model=${2:-top} kind n out rc=0
  shift $(($# < 2 ? $# : 2))
  kind=$(kind_of "$dir")
  n=$(grep -cv '^//' "$dir/$(first_out "$dir").hex")
  if [[ $kind == pipeline ]]; then
    out=$(run "$model" +n="$n" +vectors="$dir" "$@" 2>&1) || rc=$?
  else
    out=$(run blocks +n="$n" +block="$kind" +vectors="$dir" 2>&1) || rc=$?
  fi
  echo "  $(basename "$(dirname "$dir")")/$(basename "$dir") [$kind]${*:+ $*}: $(grep -m1 -E '^(PASS|FAIL)' <<<"$out" || echo "no verdict") (exit $rc)"
  [[ $rc -eq 0 ]] && grep -q '^PASS' <<<"$out"
}

sets=() block_sets=()
if [[ -d "$golden/$spec" ]]; then
  for d in "$golden/$spec"/*/; do
    d=${d%/}
    case "$(kind_of "$d")" in
      pipeline) sets+=("$d") ;;
      cordic-atan2|cordic-sincos|matvec|cordic-atan2-small)
        if [[ $arch == pipelined ]]; then block_sets+=("$d")
        else echo "  $(basename "$d"): block set, run by the pipelined architecture's block testbench"; fi ;;
      *) echo "  $(basename "$d"): block '$(kind_of "$d")' has no HDL unit of that configuration, not run" ;;
    esac
  done
fi
"$selfcheck" "$spec" "$count" 1 "$work/selfcheck/random" >/dev/null
# Directed records (ties at every rounding site, the 45-degree grid, the atan2 axes and diagonals).
# (One sensor and angle attitude only: the tool says so for the others.)
for kind in directed directed-octant directed-saturate; do
  if "$selfcheck" "$spec" 0 1 "$work/selfcheck/$kind" $kind >"$work/$kind.log" 2>&1; then
    sets+=("$work/selfcheck/$kind")
  else
    echo "  $kind records: $(tail -1 "$work/$kind.log")"
  fi
done
sets+=("$work/selfcheck/random")
if [[ ${#block_sets[@]} -gt 0 ]]; then
  build tb_magfx_blocks blocks "${design_srcs[@]}" "$work/design/tb_magfx_blocks.sv"
  echo tb_magfx_blocks >"$work/blocks.top"
fi

echo "$sim $spec $arch: ${#sets[@]} pipeline vector sets, ${#block_sets[@]} block sets"
fail=0
for d in "${sets[@]}" "${block_sets[@]}"; do check "$d" || fail=1; done

# Corrupted copies: one flipped bit must make the run fail.
flip() {  # flip bit 0 of record $3 of stream $2 in a copy of folder $1 at $4
  rm -rf "$4"; cp -r "$1" "$4"
  awk -v rec="$3" 'BEGIN { r = -1 }
    /^\/\// { print; next }
    { r++; if (r == rec) { d = substr($0, length($0), 1); v = index("0123456789abcdef", tolower(d)) - 1;
        v = (v % 2 == 0) ? v + 1 : v - 1; $0 = substr($0, 1, length($0) - 1) substr("0123456789abcdef", v + 1, 1) } print }' \
    "$1/$2.hex" >"$4/$2.hex"
}
corrupt() {  # folder, stream: a copy with one flipped bit must FAIL
  local to="$work/corrupt-$(basename "$1")-$2"
  flip "$1" "$2" 3 "$to"
  if check "$to" >/dev/null; then
    echo "  $(basename "$1") with one flipped bit in $2: PASSED, expected FAIL"; fail=1
  else
    echo "  $(basename "$1") with one flipped bit in $2: FAIL as expected"
  fi
}
corrupt "${sets[0]}" heading
corrupt "${sets[0]}" mag_x
corrupt "$work/selfcheck/random" status
[[ ${#block_sets[@]} -gt 0 ]] && corrupt "${block_sets[0]}" "$(first_out "${block_sets[0]}")"

# Stress run, and the rtl-model replay of its handshake trace.
self="$work/selfcheck/random"
stress=(+stress=1 +seed="$seed")
check "$self" top "${stress[@]}" +trace="$work/stress.trace" || fail=1
"$trace_tool" "$spec" "$arch" "$self" "$work/stress.trace" || fail=1

# Protocol bugs the stress testbench must catch (the back-to-back golden runs do not).
bug_design() {  # name, perl substitution: builds model bug-<name> of a patched design copy;
  # returns 1 when the substitution matched nothing
  local name=$1 expr=$2 d="$work/bug-$1-src"
  rm -rf "$d"; cp -r "$work/design" "$d"
  perl -0pi -e "$expr" "$d/magfx_heading.v"
  cmp -s "$d/magfx_heading.v" "$work/design/magfx_heading.v" && return 1
  local bug_srcs
  mapfile -t bug_srcs < <(sed "s|^|$d/|" "$d/magfx_sources.f")
  # (called in a condition, so set -e is off here: a build failure ends the test itself)
  build tb_magfx_heading "bug-$name" "${bug_srcs[@]}" "$d/tb_magfx_heading.sv" ||
    { echo "  bug $name: the patched design does not build"; exit 1; }
  echo tb_magfx_heading >"$work/bug-$name.top"
}
mutant() {  # name, perl substitution: a design copy with it applied must FAIL the stress run
  local name=$1
  if ! bug_design "$1" "$2"; then
    echo "  protocol bug $name: the substitution matched nothing"; fail=1; return
  fi
  local b2b=PASS st=PASS
  check "$self" "bug-$name" >/dev/null || b2b=FAIL
  check "$self" "bug-$name" "${stress[@]}" >/dev/null || st=FAIL
  if [[ $st == PASS ]]; then
    echo "  protocol bug $name: the stress run PASSED, expected FAIL (back to back: $b2b)"; fail=1
  else
    echo "  protocol bug $name: the stress run FAILs as expected (back to back: $b2b)"
  fi
}
mutant in-ready-in-reset 's/assign in_ready = !rst && /assign in_ready = /'
if [[ $arch == serial ]]; then  # the result is shown once more when the source is idle
  mutant extra-output 's/reg busy;/reg busy; reg xt = 1\x27b0;/; s/if \(out_ready\) out_valid <= 1\x27b0;/if (out_ready) out_valid <= out_valid && !xt && !in_valid; xt <= out_valid && out_ready && !in_valid;/'
else  # one more out_valid when the pipeline runs empty
  mutant extra-output 's/assign out_valid = pipe_valid \|\| !ob_empty;/reg xt = 1\x27b0;\n  always \@(posedge clk) xt <= pipe_valid && ob_flight == 1 && !accept;\n  assign out_valid = pipe_valid || !ob_empty || xt;/'
fi
# One missing output: a result that finds out_ready low is dropped (back to back never stalls).
if [[ $arch == serial ]]; then
  mutant missing-output 's/if \(out_ready\) out_valid <= 1\x27b0;/out_valid <= 1\x27b0;/'
else
  mutant missing-output 's/wire ob_push = pipe_valid && !\(ob_empty && out_ready\);/wire ob_push = pipe_valid \&\& !ob_empty;/'
fi

# A status bug the vector sets must catch: the weak-field compare (bit 4) off by one. The
# directed set holds records at the threshold and one below it (one sensor, angle attitude).
status_bug() {  # name, perl substitution: a design copy with it applied must FAIL some set
  local name=$1
  if ! bug_design "$1" "$2"; then
    echo "  status bug $name: the substitution matched nothing"; fail=1; return
  fi
  local s
  for s in "$work/selfcheck/directed" "${sets[@]}"; do
    if ! check "$s" "bug-$name" >/dev/null; then
      echo "  status bug $name: FAIL as expected ($(basename "$s"))"; return
    fi
  done
  echo "  status bug $name: PASSED every set, expected FAIL"; fail=1
}
# (Only where the directed search found a record exactly at the threshold: `<` and `<=` differ
# there alone. At fine level formats, precise-24, no random field lands on it; said, not passed.)
if [[ -d "$work/selfcheck/directed" ]]; then
  if grep -q 'weak field edge: .*, [1-9][0-9]* at threshold' "$work/directed.log"; then
    status_bug weak-compare-off-by-one 's/(wire weak_w = \w+) < /$1 <= /'
  else
    echo "  status bug weak-compare-off-by-one: NOT CHECKED (no directed record at the threshold)"
  fi
fi
exit $fail
