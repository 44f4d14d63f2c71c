#!/usr/bin/env bash
# The style check CI runs (docs/style.md): clang-format on every tracked C++ file, and
# clang-tidy's readability-identifier-naming check (.clang-tidy) on the project's code, every
# header and the sources that need the parser (scripts/style_units.py says which and why).
# Needs a configured tree only (cmake, no build): compile_commands.json gives the flags. It is
# configured without the unity build (VFD_UNITY=OFF): clang-tidy checks sources, not batches.
#
# usage: scripts/check-style.sh [--format-only | --naming-only]
#   VFD_STYLE_JOBS   parallel clang-tidy processes (default: nproc)
#   VFD_STYLE_BUILD  configure-only build folder (default: build-style)
#   VFD_STYLE_ONLY   a file listing paths: name-check only those (scripts/style_units.py)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
mode="${1:-all}"
jobs="${VFD_STYLE_JOBS:-$(nproc)}"
status=0

for tool in clang-format clang-tidy cmake python3 git; do
  command -v "$tool" >/dev/null || { echo "error: $tool not found (scripts/setup.sh installs it)" >&2; exit 2; }
done

if [ "$mode" != --naming-only ]; then
  start=$(date +%s)
  mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h')
  log=$(mktemp)
  if ! clang-format --dry-run --Werror "${files[@]}" 2> "$log"; then
    grep -E '^[^ ].*: (warning|error):' "$log" | cut -d: -f1 | sort | uniq -c |
      awk '{print "format: " $2 ": " $1 " places differ from .clang-format (clang-format -i " $2 ")"}'
    status=1
  fi
  rm -f "$log"
  echo "style: clang-format, ${#files[@]} files: $([ $status = 0 ] && echo ok || echo FAILED) ($(($(date +%s) - start)) s)"
fi
[ "$mode" = --format-only ] && exit $status

start=$(date +%s)
build="${VFD_STYLE_BUILD:-build-style}"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DVFD_BUILD_TESTS=ON -DVFD_BUILD_BENCH=ON -DVFD_UNITY=OFF \
  -DCMAKE_EXPORT_COMPILE_COMMANDS=ON >/dev/null
# The same tree as a unity build, configured only for its batch lists: the sources that need
# the parser go to clang-tidy in the batches CI's build compiles them in.
cmake -S . -B "$build-unity" -DCMAKE_BUILD_TYPE=Release -DVFD_BUILD_TESTS=ON -DVFD_BUILD_BENCH=ON \
  -DVFD_UNITY=ON >/dev/null
units="$build/style-units"
rm -rf "$units"; mkdir -p "$units"
read -r nsrc nhdr nall < <(python3 scripts/style_units.py "$root" "$build" "$units" "$build-unity")

# One log per unit ($units/logs: the unit's path with / as _), so that a merged unit that does
# not compile can be replaced.
mkdir -p "$units/logs"
logof() { printf '%s/logs/%s.tidy' "$units" "$(printf %s "$1" | tr / _)"; }
tidy() {  # tidy DB_DIR: every unit of DB_DIR/compile_commands.json, in parallel
  python3 -c "import json,sys; [print(e['file']) for e in json.load(open(sys.argv[1]))]" \
      "$1/compile_commands.json" |
    xargs -P "$jobs" -I{} sh -c 'clang-tidy -p "$1" --quiet --header-filter="$2" "$3" \
      > "$4/logs/$(printf %s "$3" | tr / _).tidy" 2>/dev/null; true' _ "$1" "^$root/[^/]+/" {} "$units"
}
tidy "$units"
# The program's batches are checked as one merged unit (scripts/style_units.py says why); when
# two of its targets' private names clash it does not compile, and its batches are checked one
# by one instead, with the same result, only slower.
python3 - "$units" <<'PY' | while IFS= read -r merged; do
import json, os, re, sys
units = sys.argv[1]
for unit, parts in json.load(open(os.path.join(units, 'fallback.json'))).items():
    log = os.path.join(units, 'logs', unit.replace('/', '_') + '.tidy')
    if re.search(r'error: .*\[clang-diagnostic-error\]', open(log).read()):
        os.makedirs(os.path.join(units, 'fallback'), exist_ok=True)
        json.dump(parts, open(os.path.join(units, 'fallback', 'compile_commands.json'), 'w'))
        print(unit)
PY
  first=$(grep -m1 -E 'error: .*\[clang-diagnostic-error\]' "$(logof "$merged")" | sed "s#^$root/##")
  echo "style: the merged unit of the program's sources does not compile ($first); checking its batches one by one"
  rm -f "$(logof "$merged")"
  tidy "$units/fallback"
done
# (No logs at all when a landing's VFD_STYLE_ONLY names no unit.)
find "$units/logs" -name '*.tidy' -exec cat {} + > "$units/tidy.log"

# A unit that does not compile checks nothing: a failure too.
broken=$(grep -E 'error: .*\[clang-diagnostic-error\]' "$units/tidy.log" | sed "s#^$root/##" | sort -u || true)
if [ -n "$broken" ]; then
  echo "$broken" | head -20
  echo "style: the units above do not compile for clang, so they are not checked"
  status=1
fi
# One line per problem (a header's problem is reported by every unit that includes it).
problems=$(grep -E ': (warning|error): .*\[readability-identifier-naming' "$units/tidy.log" |
           sed -e "s#^$root/##" -e 's/ \[readability-identifier-naming.*//' | sort -u || true)
count=$(printf '%s' "$problems" | grep -c . || true)
[ "$count" -gt 0 ] && { echo "$problems"; status=1; }
echo "style: naming, $nsrc of $nall sources and $nhdr header units: $([ "$count" = 0 ] && echo ok || echo "$count problems") ($(($(date +%s) - start)) s, $jobs jobs)"
exit $status
