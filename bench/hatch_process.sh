#!/usr/bin/env bash
# Whole-process `vfd hatch` (issue 12): start-up, mesh reading, field design,
# hatching at 1024x1024 with 64 steps and the PNG write, on a generated torus of
# exactly 100,000 faces ("subdivide": 0, three regular elements along the ring)
# and, when the team's shared data is there, on bunny_closed.obj (75,408 faces).
# Prints the median wall and CPU time of RUNS runs, 1 and 2 threads.
# usage: bench/hatch_process.sh [BUILD] [RUNS]
set -euo pipefail
build="${1:-build}"
runs="${2:-7}"
vfd="$(cd "$build" && pwd)/app/vfd"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
python3 - "$work" <<'PY'
import math, sys, json
work = sys.argv[1]
nu, nv, R, r = 500, 100, 1.0, 0.25
with open(f"{work}/torus100k.obj", "w") as f:
    for i in range(nu):
        a = 2 * math.pi * i / nu
        for j in range(nv):
            b = 2 * math.pi * j / nv
            f.write(f"v {(R + r*math.cos(b))*math.cos(a):.6f} {(R + r*math.cos(b))*math.sin(a):.6f} {r*math.sin(b):.6f}\n")
    for i in range(nu):
        for j in range(nv):
            p = lambda u, v: (u % nu) * nv + (v % nv) + 1
            f.write(f"f {p(i,j)} {p(i+1,j)} {p(i+1,j+1)}\nf {p(i,j)} {p(i+1,j+1)} {p(i,j+1)}\n")
els = [{"type": "regular", "at": [1.25*math.cos(2*math.pi*k/3), 1.25*math.sin(2*math.pi*k/3), 0],
        "vector": [-math.sin(2*math.pi*k/3), math.cos(2*math.pi*k/3), 0]} for k in range(3)]
json.dump({"version": 1, "domain": {"kind": "mesh", "path": "torus100k.obj", "subdivide": 0},
           "decay": 0.3, "elements": els}, open(f"{work}/torus.json", "w"))
json.dump({"version": 1, "domain": {"kind": "mesh", "path": "/work/shared/data/meshes/bunny_closed.obj",
           "subdivide": 0}, "elements": [{"type": "source", "at": [-0.03, 0.15, 0.03]}]},
          open(f"{work}/bunny.json", "w"))
PY
designs=(torus.json)
[ -f /work/shared/data/meshes/bunny_closed.obj ] && designs+=(bunny.json)
for design in "${designs[@]}"; do
  for threads in 1 2; do
    walls=(); cpus=()
    for ((i = 0; i < runs; i++)); do
      out=$( { /usr/bin/time -f "%e %U %S" "$vfd" hatch --design "$work/$design" -o "$work/o.png" \
               --size 1024x1024 --steps 64 --threads "$threads" --quiet; } 2>&1 )
      read -r wall user sys <<<"$out"
      walls+=("$wall"); cpus+=("$(echo "$user + $sys" | bc)")
    done
    median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END{print a[int((NR+1)/2)]}'; }
    echo "$design threads=$threads runs=$runs: median wall $(median "${walls[@]}") s, cpu $(median "${cpus[@]}") s"
  done
done
