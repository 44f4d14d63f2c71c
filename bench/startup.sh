#!/usr/bin/env bash
# Issue 18: whole-process figures of `vfd` with hyperfine, medians printed.
#
#   bench/startup.sh [BUILD_DIR] [RUNS]        (defaults: build, 30)
#   VFD_BEFORE=/path/to/old/vfd bench/startup.sh   also times that binary, same commands, same run
#
# Per command: median wall time (hyperfine, 3 warm-up runs); median user+system CPU time and
# the peak resident set (median and largest of 5 further runs through vfd_bench_spawn, which
# reports the child's own getrusage). Commands: --version, --help, paint --help, and a whole `vfd paint`
# of a 1280x850 photo (the bundled still_life_coffee.jpg resized with vfd::resize, the same
# input as vfd_bench_cli) in the impressionist style. Goals (issue 18): --version and --help
# under 30 ms and 20 MiB; the paint under 0.25 s.
set -euo pipefail
BUILD=${1:-build}
RUNS=${2:-30}
VFD=$(realpath "$BUILD/app/vfd")
SPAWN=$BUILD/bench/vfd_bench_spawn
TOOL=$BUILD/bench/vfd_paint_bench_tool
SRC=$(cd "$(dirname "$0")/.." && pwd)
for f in "$VFD" "$SPAWN" "$TOOL"; do
  [[ -x $f ]] || { echo "error: $f: not built (cmake --build $BUILD --target vfd vfd_bench_spawn vfd_paint_bench_tool)" >&2; exit 2; }
done
command -v hyperfine >/dev/null || { echo "error: hyperfine not found (apt-get install hyperfine)" >&2; exit 2; }
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

"$TOOL" resize "$SRC/images/samples/still_life_coffee.jpg" 1280 850 "$WORK/photo.jpg"
cat > "$WORK/design.json" <<'EOF'
{"version": 1,
 "domain": {"kind": "plane", "size": [1280, 850], "resolution": 128},
 "elements": [{"type": "ccw_center", "at": [450, 380]},
              {"type": "regular", "at": [1000, 600], "vector": [0.8, 0.6]}]}
EOF

# "peak MiB, median CPU ms" over 5 runs through vfd_bench_spawn
spawned() {
  for _ in 1 2 3 4 5; do "$SPAWN" "$@"; done | python3 -c '
import statistics, sys
runs = [line.split() for line in sys.stdin]
print(f"{max(int(r[1]) for r in runs) / 1024:.1f} {statistics.median(float(r[3]) for r in runs) * 1e3:.1f}")'
}

# one line: NAME, median wall ms, median CPU ms, peak MiB
measure() {
  local name=$1; shift
  local cmd
  cmd=$(printf '%q ' "$@")
  hyperfine -N --warmup 3 --runs "$RUNS" --export-json "$WORK/h.json" "$cmd" > /dev/null 2>&1 ||
    { echo "error: $cmd failed" >&2; exit 1; }
  local rss cpu
  read -r rss cpu < <(spawned "$@")
  python3 - "$WORK/h.json" "$name" "$rss" "$cpu" <<'EOF'
import json, sys
r = json.load(open(sys.argv[1]))["results"][0]
print(f"  {sys.argv[2]:<34} wall {r['median'] * 1e3:8.1f} ms   cpu {float(sys.argv[4]):8.1f} ms"
      f"   peak {float(sys.argv[3]):6.1f} MiB")
EOF
}

bench_one() {
  local vfd=$1 label=$2
  echo "== $label: $vfd ($(ldd "$vfd" | wc -l) objects linked)"
  measure "vfd --version" "$vfd" --version
  measure "vfd --help" "$vfd" --help
  measure "vfd paint --help" "$vfd" paint --help
  measure "vfd paint 1280x850 impressionist" "$vfd" paint "$WORK/photo.jpg" --design "$WORK/design.json" \
    --style impressionist -o "$WORK/painting.png" --quiet
}

echo "machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg); medians of $RUNS runs"
bench_one "$VFD" "this build"
if [[ -n ${VFD_BEFORE:-} ]]; then
  bench_one "$(realpath "$VFD_BEFORE")" "before (VFD_BEFORE)"
fi
