#!/usr/bin/env bash
# Writes every output a refactor must keep byte-identical into one folder, so that two builds can
# be compared with `diff -r`:
#   golden/   every golden set of vectors/golden/sets.txt, regenerated (manifest "generator" block,
#             which names the revision and command line, removed)
#   hdl/      `magfx hdl` of every shipped spec and mode-matrix spec (specs/modes/*, as modes-m0 ..),
#             both architectures (and the exhaustive set's --small-atan2-bits variant)
#   readme/   the README's generated tables (budget table at 10^5 samples per spec, to keep it quick)
# Usage: scripts/snapshot-outputs.sh OUT_DIR [path/to/magfx]    (default build/release/apps/magfx)
set -euo pipefail
cd "$(dirname "$0")/.."
final=$(realpath -m "$1")
magfx=$(realpath "${2:-build/release/apps/magfx}")
# Always generate under the same path: the manifests and hex headers record the --out argument.
out=${TMPDIR:-/tmp}/magfx-snapshot
rm -rf "$out" "$final"
mkdir -p "$out/golden" "$out/hdl" "$out/readme"
while read -r spec scenario extra; do
  [[ -z "$spec" || "$spec" == \#* ]] && continue
  dir=$out/golden/$spec/$scenario
  # shellcheck disable=SC2086
  "$magfx" vectors --spec "$spec" --scenario "$scenario" $extra --out "$dir" >/dev/null
  python3 - "$dir/manifest.json" <<'PY'
import json, sys
p = sys.argv[1]
m = json.load(open(p))
m.pop("generator", None)
open(p, "w").write(json.dumps(m, indent=1, sort_keys=True))
PY
done < vectors/golden/sets.txt
for spec in pipeline/specs/*.json specs/*.json; do
  [[ -f $spec ]] || continue
  name=$(basename "$spec" .json)
  for arch in pipelined serial; do
    "$magfx" hdl --spec "$name" --arch "$arch" --out "$out/hdl/$name-$arch" >"$out/hdl/$name-$arch.stdout"
  done
done
# The mode-matrix specs load as modes/m0 ..; their folders are named modes-m0-<arch> ..
for spec in specs/modes/*.json; do
  name=modes/$(basename "$spec" .json)
  for arch in pipelined serial; do
    dir=$out/hdl/${name//\//-}-$arch
    "$magfx" hdl --spec "$name" --arch "$arch" --out "$dir" >"$dir.stdout"
  done
done
"$magfx" hdl --spec default-16 --arch pipelined --small-atan2-bits 6 --out "$out/hdl/default-16-small6" \
  >"$out/hdl/default-16-small6.stdout"
"$magfx" budget --readme-table --count 100000 >"$out/readme/budget-table.md"
sed -n '/<!-- synth-table:begin -->/,/<!-- synth-table:end -->/p' README.md >"$out/readme/synth-table.md"
mv "$out" "$final"
echo "snapshot written to $final"
