#!/usr/bin/env bash
# Runs one libFuzzer harness for a while on its corpus, seeded from the shipped files.
#   run_fuzz.sh HARNESS WORKDIR SECONDS MAX_LEN SOURCE_ROOT SEED_GLOB...
# WORKDIR/corpus keeps what the runs found (it grows from run to run), WORKDIR/seeds is rebuilt
# from the globs each time; a crash leaves WORKDIR/crash-<sha1> (see docs/fuzzing.md) and fails.
set -euo pipefail
harness=$1 work=$2 seconds=$3 max_len=$4 root=$5
shift 5
mkdir -p "$work/corpus"
rm -rf "$work/seeds"
mkdir -p "$work/seeds"
shopt -s nullglob
seeds=0
for pattern in "$@"; do
  for file in "$root"/$pattern; do
    # One seed per file, named by its path (cut to max_len by libFuzzer).
    cp "$file" "$work/seeds/$(echo "${file#"$root"/}" | tr / _)"
    seeds=$((seeds + 1))
  done
done
if ((seeds == 0)); then
  echo "run_fuzz.sh: no seed file matches $* under $root" >&2
  exit 2
fi
echo "run_fuzz.sh: $(basename "$harness"), $seeds seed files, $seconds s"
cd "$work"
export TMPDIR=$work  # the harnesses' scratch files
exec "$harness" -max_total_time="$seconds" -max_len="$max_len" -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$work/" "$work/corpus" "$work/seeds"
