#!/usr/bin/env bash
# Frame rate of `vfd studio` under Xvfb with Mesa's llvmpipe (issue 15's goal: at
# least 30 fps at 1280x800 with the flow animating on a 128x128-cell plane and
# on a 100K-face mesh; the team's aim 60). Renders FRAMES frames off screen and
# prints the median and p95 frame time, with and without the flow, and the
# whole process's wall and CPU time beside it (start-up and the first analysis
# included). Meshes: the bundled cow subdivided twice (92,864 faces) and, when
# the shared data is present, the mannequin head subdivided once (103,552
# faces) and the closed bunny subdivided once (301,632 faces).
# usage: bench/studio_fps.sh [BUILD] [FRAMES] [plane|mesh|all]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
frames="${2:-600}"
which="${3:-all}"
vfd="$(pwd)/$build/app/vfd"
shared="${VFD_SHARED_DATA:-/work/shared/data}"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
designs=()
if [ "$which" != mesh ]; then designs+=("plane 128=tests/studio/designs/plane_topology.json"); fi
if [ "$which" != plane ]; then
  sed "s|\"../../../meshes/cow.obj\", \"subdivide\": 0|\"$(pwd)/meshes/cow.obj\", \"subdivide\": 2|" \
    tests/studio/designs/cow_mesh.json > "$out/cow2.json"
  designs+=("cow s2 (92,864 faces)=$out/cow2.json")
  if [ -f "$shared/meshes/mannequin_head.obj" ]; then
    cat > "$out/mannequin1.json" <<JSON
{"version": 1, "domain": {"kind": "mesh", "path": "$shared/meshes/mannequin_head.obj", "subdivide": 1},
 "elements": [{"type": "source", "at": [-2.940816, 9.117884, 17.27602]},
              {"type": "sink", "at": [10.31913, 3.960668, 12.85031]},
              {"type": "regular", "at": [-1.448938, -12.43765, -5.456297], "vector": [1, 0, 0]}]}
JSON
    designs+=("mannequin s1 (103,552 faces)=$out/mannequin1.json")
  fi
  if [ -f "$shared/meshes/bunny_closed.obj" ]; then
    cat > "$out/bunny1.json" <<JSON
{"version": 1, "domain": {"kind": "mesh", "path": "$shared/meshes/bunny_closed.obj", "subdivide": 1},
 "elements": [{"type": "source", "at": [-0.360286, 0.171584, 0.325448]},
              {"type": "sink", "at": [-0.332793, 0.316776, -0.333054]},
              {"type": "regular", "at": [0.0563857, -0.121163, 0.373083], "vector": [1, 0, 0]}]}
JSON
    designs+=("bunny s1 (301,632 faces)=$out/bunny1.json")
  fi
fi
echo "load: $(uptime | sed 's/.*load/load/')"
for run in 1 2; do
  for entry in "${designs[@]}"; do
    name="${entry%%=*}" design="${entry#*=}"
    for flow in "" "--no-flow"; do
      start=$(date +%s.%N)
      line=$( { /usr/bin/time -f "cpu %U+%S s" xvfb-run -a -s "-screen 0 1280x1024x24" "$vfd" \
                  studio "$design" --size 1280x800 --screenshot "$out/s.png" --frames "$frames" \
                  --stats --restore-autosave no $flow; } 2>&1 | tr '\n' ' ')
      end=$(date +%s.%N)
      printf '%s, 1280x800, flow %-3s run %d: %s; whole process %.2f s\n' "$name" \
        "$([ -z "$flow" ] && echo on || echo off)" "$run" "$line" "$(echo "$end - $start" | bc)"
    done
  done
done
