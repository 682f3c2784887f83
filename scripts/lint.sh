#!/usr/bin/env bash
# Style checks by tool, failing on any finding:
#  1. clang-format --dry-run -Werror over every tracked C/C++ file (.clang-format);
#  2. clang-tidy (.clang-tidy, tests/.clang-tidy) over the translation units of the compile database
#     of a configured build (default build/release: `cmake --preset release`); findings in our own
#     headers are reported once, with a count per check at the end.
#
#   scripts/lint.sh                      # format + tidy, whole tree
#   scripts/lint.sh --changed BASE       # format (whole tree) + tidy of the translation units that
#                                        # changed against revision BASE, plus for each changed
#                                        # header one unit that includes it (from the build's
#                                        # header dependencies)
#   scripts/lint.sh --format-only        # only step 1
#   scripts/lint.sh --tidy-only [PATH..] # only step 2, optionally on the sources under PATH..
# Environment: MAGFX_LINT_BUILD (build folder), MAGFX_LINT_JOBS (parallel clang-tidy runs, 2).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build=${MAGFX_LINT_BUILD:-build/release}
jobs=${MAGFX_LINT_JOBS:-2}
do_format=1 do_tidy=1 base=""
paths=()
while (($#)); do
  case "$1" in
    --changed) base=${2:?--changed needs a revision}; shift 2 ;;
    --format-only) do_tidy=0; shift ;;
    --tidy-only) do_format=0; shift ;;
    -h | --help) sed -n '2,15p' "$0" | cut -c3-; exit 0 ;;
    -*) echo "lint.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) paths+=("$1"); shift ;;
  esac
done
status=0

if ((do_format)); then
  mapfile -t sources < <(git ls-files -- '*.cpp' '*.hpp' '*.h' '*.cc')
  echo "== clang-format: ${#sources[@]} tracked files"
  if ! clang-format --dry-run -Werror "${sources[@]}"; then
    echo "lint.sh: clang-format finds files to change (run clang-format -i on them)" >&2
    status=1
  fi
fi

if ((do_tidy)); then
  [[ -f $build/compile_commands.json ]] ||
    { echo "lint.sh: no $build/compile_commands.json (cmake --preset release)" >&2; exit 2; }
  # The translation units to check: every source of the database outside the build folder, or the
  # affected ones (--changed), or those under the given paths.
  changed=""
  if [[ -n $base ]]; then
    changed=$(git diff --name-only "$base" -- | sed "s|^|$root/|")
  fi
  mapfile -t units < <(
    CHANGED_MODE="${base:+1}" CHANGED="$changed" ROOT="$root" BUILD="$build" \
      python3 - "${paths[@]}" <<'PY'
import json, os, subprocess, sys
root, build = os.environ["ROOT"], os.environ["BUILD"]
db = json.load(open(os.path.join(build, "compile_commands.json")))
units = sorted({os.path.normpath(os.path.join(e["directory"], e["file"])) for e in db})
outside = os.path.realpath(build) + "/"
units = [u for u in units if u.startswith(root + "/") and not u.startswith(outside)]
prefixes = [os.path.join(root, p) for p in sys.argv[1:]]
if prefixes:
    units = [u for u in units if any(u.startswith(p) for p in prefixes)]
if os.environ["CHANGED_MODE"]:
    # Header dependencies from ninja's deps log ("object: ..." then the source and its headers
    # indented; without a build only the changed units themselves are found).
    changed = set(os.environ["CHANGED"].split())
    deps = {}
    try:
        log = subprocess.run(["ninja", "-C", build, "-t", "deps"], capture_output=True,
                             text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        log = ""
    files = []
    for line in log.splitlines() + [""]:
        if line.startswith(" "):
            files.append(os.path.normpath(os.path.join(build, line.strip())))
        elif files:
            deps[files[0]] = set(files)
            files = []
    # The changed sources, and for each changed header not yet covered one unit that includes it
    # (a finding in a header shows in every unit that includes it, so one unit is enough; the
    # first in order, for the same choice on every run).
    chosen = [u for u in units if u in changed]
    covered = set().union(*(deps.get(u, set()) for u in chosen)) if chosen else set()
    for header in sorted(changed - set(units)):
        if header in covered:
            continue
        unit = next((u for u in units if header in deps.get(u, set())), None)
        if unit is not None:
            chosen.append(unit)
            covered |= deps[unit]
    units = sorted(chosen)
if units:
    print("\n".join(units))
PY
  )
  if ((${#units[@]} == 0)); then
    echo "== clang-tidy: no translation unit to check${base:+ (none affected by the changes since $base)}"
  else
    echo "== clang-tidy: ${#units[@]} translation units, $jobs at a time ($build)"
    out=$(mktemp -d)
    trap 'rm -rf "$out"' EXIT
    # One log and exit status per unit. A finding is "path:line:col: warning|error: text [check]";
    # one in a header repeats in every unit that includes it, so it is reported once.
    printf '%s\n' "${units[@]}" | xargs -P "$jobs" -I{} sh -c \
      'log="$3/$(echo "$2" | tr / _)"; clang-tidy -p "$1" --quiet "$2" >"$log.log" 2>&1; echo $? >"$log.rc"' \
      _ "$build" {} "$out"
    cat "$out"/*.log | grep -E '^/[^:]+:[0-9]+:[0-9]+: (warning|error): ' | sort -u >"$out/findings" || true
    # A failing run without any finding (a unit that does not parse, a bad option): show its log.
    for rc in "$out"/*.rc; do
      log=${rc%.rc}.log
      if [[ $(cat "$rc") != 0 ]] && ! grep -qE '^/[^:]+:[0-9]+:[0-9]+: (warning|error): ' "$log"; then
        cat "$log"
        status=1
      fi
    done
    if [[ -s $out/findings ]]; then
      sed "s|^$root/||" "$out/findings"
      echo "== clang-tidy findings per check:"
      sed -E 's/.*\[([^]]+)\]$/\1/' "$out/findings" | sed -E 's/,-warnings-as-errors//' |
        sort | uniq -c | sort -rn
      echo "lint.sh: clang-tidy: $(wc -l <"$out/findings") findings" >&2
      status=1
    else
      echo "clang-tidy: no findings"
    fi
  fi
fi
exit $status
