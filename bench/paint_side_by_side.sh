#!/usr/bin/env bash
# Issue 17: `vfd paint` (the author's reference, impressionist, gradient
# directions) against Hertzmann's own implementation, side by side in one
# session, on the shared raccoon upscaled to 1280x850 and 3840x2160.
#
#   bench/paint_side_by_side.sh [BUILD_DIR] [RUNS]
#
# Prints, per size: the strokes per layer; the median whole-process wall time
# of `vfd paint` (start-up, reading, painting, writing) with 1 and 2 threads and
# of paint() alone (the layers' milliseconds from --report); and, when
# PAINTERJAVA is set, the median wall time of the author's program, the ratio,
# and how far his picture is from ours. PAINTERJAVA is a command that paints
# its first argument (a binary PPM) impressionist into its second, e.g. a
# driver around his Painter and Batch classes; it is not part of this project.
set -euo pipefail
BUILD=${1:-build}
RUNS=${2:-5}
VFD=$BUILD/app/vfd
TOOL=$BUILD/bench/vfd_paint_bench_tool
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
now() { date +%s.%N; }
seconds() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.3f", b - a}'; }

"$TOOL" inputs "$WORK" > /dev/null
echo "vfd: $("$VFD" --version)   machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
for size in 1280x850 3840x2160; do
  in=$WORK/raccoon-$size
  echo
  echo "== $size impressionist, gradient directions, --reference author"
  for threads in 1 2; do
    wall=() paint=()
    for ((r = 0; r < RUNS; r++)); do
      t0=$(now)
      "$VFD" paint "$in.png" --direction gradient --threads "$threads" -o "$WORK/ours-$threads.png" \
        --report "$WORK/report.json" --quiet
      t1=$(now)
      wall+=("$(seconds "$t0" "$t1")")
      paint+=("$(grep -o '"milliseconds": [0-9.]*' "$WORK/report.json" | head -n -1 | awk '{s += $2} END {printf "%.3f", s / 1000}')")
    done
    strokes=$(grep -o '"strokes": [0-9]*' "$WORK/report.json" | head -n -1 | awk '{printf "%s%s", sep, $2; sep = " / "}')
    echo "  vfd paint, $threads thread(s): whole process $(printf '%s\n' "${wall[@]}" | median) s," \
         "paint() $(printf '%s\n' "${paint[@]}" | median) s (medians of $RUNS); strokes $strokes"
    eval "ours_wall_$threads=$(printf '%s\n' "${wall[@]}" | median)"
  done
  if [[ -n "${PAINTERJAVA:-}" ]]; then
    wall=()
    for ((r = 0; r < RUNS; r++)); do
      t0=$(now)
      $PAINTERJAVA "$in.ppm" "$WORK/his.ppm" > "$WORK/his.log" 2>&1
      t1=$(now)
      wall+=("$(seconds "$t0" "$t1")")
    done
    his=$(printf '%s\n' "${wall[@]}" | median)
    strokes=$(grep -o '[0-9]* strokes,' "$WORK/his.log" | awk '{printf "%s%s", sep, $1; sep = " / "}')
    echo "  his program: whole process $his s (median of $RUNS); strokes $strokes"
    echo "  ratio his / ours: $(awk -v h="$his" -v a="$ours_wall_1" -v b="$ours_wall_2" 'BEGIN {printf "%.1fx (1 thread), %.1fx (2 threads)", h / a, h / b}')"
    echo "  his picture vs ours: $("$TOOL" compare "$WORK/his.ppm" "$WORK/ours-2.png")"
  fi
done
