#!/usr/bin/env bash
# Mutation testing of the generated Verilog (docs/hdl.md, "Mutation testing"): plants one-line
# mutants in the generated module files (rounding and overflow parameters, shift amounts,
# constants, table entries, operators, reset and valid/handshake logic), runs each through the HDL
# flow in Icarus and Verilator (directed, golden and self-check sets back to back, the seeded
# stress runs, then the block sets for the pipelined units) and prints killed / proven equivalent
# / survived per spec, architecture and simulator. Exit 1 if any mutant survives that is not
# proven equivalent.
#   scripts/mutate-hdl.sh [--build DIR] [--specs a,b] [--archs pipelined,serial]
#                         [--sims iverilog,verilator] [--quick] [--seed N] [--table FILE]
# Needs magfx and the tools hdl_generate, hdl_selfcheck_vectors and hdl_handshake_trace of DIR
# (default build/release).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exec python3 "$here/mutate_hdl.py" "$@"
