#!/usr/bin/env bash
# Frame rate of `vfd studio` under Xvfb with Mesa's llvmpipe (issue 15's goal: at
# least 30 fps at 1280x800 with the flow animating on a 128x128-cell plane;
# the team's aim 60). Renders FRAMES frames off screen and prints the median
# and p95 frame time, with and without the flow, and the whole process's wall
# time beside it.
# usage: bench/studio_fps.sh [BUILD] [FRAMES]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
frames="${2:-600}"
vfd="$build/app/vfd"
design=tests/studio/designs/plane_topology.json
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "load: $(uptime | sed 's/.*load/load/')"
for run in 1 2; do
  for flow in "" "--no-flow"; do
    start=$(date +%s.%N)
    line=$(xvfb-run -a -s "-screen 0 1280x1024x24" "$vfd" studio "$design" --size 1280x800 \
             --screenshot "$out/s.png" --frames "$frames" --stats $flow)
    end=$(date +%s.%N)
    printf 'plane 128, 1280x800, flow %-3s run %d: %s; whole process %.2f s\n' \
      "$([ -z "$flow" ] && echo on || echo off)" "$run" "$line" "$(echo "$end - $start" | bc)"
  done
done
