#!/usr/bin/env python3
"""Runs the project's benchmarks and prints every speed goal in one table (bench/run).

usage: run_table.py BUILD [--reps N] [--filter REGEX] [--quick] [--json OUT]

Each row is one figure: the issue and goal it belongs to, the benchmark that measures it (a
Google Benchmark of bench/ by its full name), and the goal. A benchmark family (one binary) runs
once with --benchmark_repetitions=N and random interleaving; median, min and max come from the
per-repetition entries (Google Benchmark's aggregates have no min or max; a benchmark that
reports its aggregates only, with its own repetition count, gives its median alone), the CPU
column is the median CPU time per iteration (for a whole-process benchmark the child's own CPU time, its
cpu_ms counter; none where it reports none). The machine's 1-minute load is read before
and after each family. Ratio rows compare two other rows' medians. A benchmark that is missing
(not built, or skipped, e.g. without the shared data) gives a row that says so.
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile

# (issue, figure, binary, benchmark, goal, unit of the goal). goal None: shown, no goal.
# "<" goals: the median must be below it. Times are milliseconds.
ROWS = [
    ("#3", "plane 128², 10 elements: field + singularities, grid mesh built", "vfd_bench_planar",
     "BM_BuildDesignFieldAndSingularities/128/2", 5, "ms"),
    ("#3", "plane 128²: field + singularities on the domain mesh", "vfd_bench_planar",
     "BM_FieldAndSingularities/128/2", 5, "ms"),
    ("#3", "plane 128²: skeleton", "vfd_bench_planar", "BM_Skeleton/128/2", 20, "ms"),
    ("#16", "plane 1025²: grid mesh + field + singularities", "vfd_bench_planar",
     "BM_BuildDesignFieldAndSingularities/1024/2", 150, "ms"),
    ("#16", "plane 1025²: field + singularities, mesh built", "vfd_bench_planar",
     "BM_FieldAndSingularities/1024/2", None, "ms"),
    ("#16", "plane 1025²: the grid mesh alone", "vfd_bench_planar", "BM_PlaneGrid/1024/2", 20,
     "ms"),
    ("#3", "plane 1024²: field picture", "vfd_bench_planar", "BM_FieldPicture/1024/2", 300, "ms"),
    ("#16", "plane 256²: pair cancellation", "vfd_bench_editing", "BM_CancelPair256", 20, "ms"),
    ("#16", "plane 256²: movement", "vfd_bench_editing", "BM_MoveSource256", 20, "ms"),
    ("#4", "region smoothing, 9.8K vertices, factorise + solve", "vfd_bench_editing",
     "BM_SmoothRegion10K_FactoriseAndSolve", 10, "ms"),
    ("#16", "bunny 150.8K: pair cancellation", "vfd_bench_editing", "BM_BunnyCancelPair", 150,
     "ms"),
    ("#16", "bunny 150.8K: movement", "vfd_bench_editing", "BM_BunnyMoveSink", 150, "ms"),
    ("#16", "bunny 150.8K: four edits, singularities kept", "vfd_bench_editing",
     "BM_BunnyFourEditsSingularitiesKept/real_time", None, "ms"),
    ("#11", "Cholesky 10K: multifrontal factorisation, 1 thread", "vfd_bench_editing",
     "BM_Factorise_Multifrontal/0/1", None, "ms"),
    ("#11", "Cholesky 10K: Eigen SimplicialLDLT factorisation", "vfd_bench_editing",
     "BM_Factorise_EigenSimplicialLDLT/0", None, "ms"),
    ("#5", "bunny 150.8K: fast marching, circular", "vfd_bench_surface",
     "BM_BunnyFastMarching/1/process_time/real_time", 75, "ms"),
    ("#5", "bunny 150.8K: fast marching, Kimmel–Sethian", "vfd_bench_surface",
     "BM_BunnyFastMarching/0/process_time/real_time", 75, "ms"),
    ("#16", "bunny 150.8K: fast marching set-up (once per mesh)", "vfd_bench_surface",
     "BM_BunnyFastMarchingSetup", None, "ms"),
    ("#5", "bunny 150.8K: polar map + basis field (shortest path)", "vfd_bench_surface",
     "BM_BunnyPolarMapAndBasisField/0/process_time/real_time", 150, "ms"),
    ("#5", "bunny 150.8K: polar map + basis field (vector heat)", "vfd_bench_surface",
     "BM_BunnyPolarMapAndBasisField/1/process_time/real_time", 150, "ms"),
    ("#16", "bunny 150.8K: heat factorisation (once per mesh)", "vfd_bench_surface",
     "BM_BunnyHeatFactorisation/iterations:1", None, "ms"),
    ("#5", "bunny 150.8K: heat distance, a further element", "vfd_bench_surface",
     "BM_BunnyHeatDistance/process_time/real_time", 30, "ms"),
    ("#5", "bunny 150.8K: all singularities, 2 threads", "vfd_bench_surface",
     "BM_BunnyAllSingularities/2", 100, "ms"),
    ("#5", "fast marching mean error, sphere 40K (circular)", "vfd_bench_surface",
     "BM_FastMarchingAccuracy/1/iterations:1#sphere_mean_rel_err_pct", 1.5, "%"),
    ("#5", "fast marching mean error, open cylinder (circular)", "vfd_bench_surface",
     "BM_FastMarchingAccuracy/1/iterations:1#cylinder_mean_rel_err_pct", 1.5, "%"),
    ("#14", "smoothest: factorisation, bunny 150.8K (once per mesh)", "vfd_bench_surface",
     "BM_SmoothestFactorisation/iterations:1/process_time/real_time", 2000, "ms"),
    ("#14", "smoothest: a drag step of one element, bunny 150.8K", "vfd_bench_surface",
     "BM_SmoothestMoveElement/1/1/process_time/real_time", 60, "ms"),
    ("#14", "smoothest: an element moved to another site (forced ones placed anew)",
     "vfd_bench_surface", "BM_SmoothestMoveElement/1/0/process_time/real_time", 60, "ms"),
    ("#14", "smoothest: a drag step in a 3-element design", "vfd_bench_surface",
     "BM_SmoothestMoveElement/3/1/process_time/real_time", 60, "ms"),
    ("#14", "smoothest: a fourth element added", "vfd_bench_surface",
     "BM_SmoothestAddElement/process_time/real_time", 60, "ms"),
    ("#12", "IBFV advection step 1024², 2 threads", "vfd_bench_hatching", "BM_IbfvStep/1024/2", 2,
     "ms"),
    ("#12", "hatching a 100K-face torus, 64 steps 1024², 2 threads (in process)",
     "vfd_bench_hatching", "BM_HatchTorus100K/2", 600, "ms"),
    ("#6", "paint 1280×850 raccoon, author reference, 2 threads (in process)",
     "vfd_bench_painterly", "BM_PaintRaccoonAuthor/1280/850/2/0/min_time:1.000/real_time", 300,
     "ms"),
    ("#17", "paint 3840×2160 raccoon, author reference, 1 thread (in process)",
     "vfd_bench_painterly", "BM_PaintRaccoonAuthor/3840/2160/1/0/min_time:1.000/real_time", None,
     "ms"),
    ("#17", "paint 3840×2160 raccoon, author reference, 2 threads (in process)",
     "vfd_bench_painterly", "BM_PaintRaccoonAuthor/3840/2160/2/0/min_time:1.000/real_time", 1500,
     "ms"),
    ("#13", "texsynth plane 512² from 128², 2 threads", "vfd_bench_texsynth",
     "BM_Planar512From128/2/real_time", 2000, "ms"),
    ("#13", "texsynth plane 512², whole process", "vfd_bench_texsynth",
     "BM_VfdTexsynth512From128/real_time", 2000, "ms"),
    ("#13", "texsynth bunny 117K points, 2 threads", "vfd_bench_texsynth",
     "BM_SurfaceBunny100KFrom128/2/iterations:1/real_time", 30000, "ms"),
    ("#13", "texsynth bunny, whole process with --render", "vfd_bench_texsynth",
     "BM_VfdTexsynthBunny100K/iterations:1/real_time", 30000, "ms"),
    ("#15", "studio drag on the plane → topology, 2 threads", "vfd_bench_studio",
     "BM_DragPlane/threads:2/cancel:0/real_time", 16, "ms"),
    ("#15", "studio drag on a 92.9K-face mesh (cow s2) → topology, 2 threads", "vfd_bench_studio",
     "BM_DragMesh/mesh:0/threads:2/turn:0/iterations:6/real_time", 60, "ms"),
    ("#18", "vfd --version, whole process", "vfd_bench_cli",
     "BM_VfdVersion/iterations:4/repeats:15/manual_time", 30, "ms"),
    ("#18", "vfd --help, whole process", "vfd_bench_cli",
     "BM_VfdHelp/iterations:4/repeats:15/manual_time", 30, "ms"),
    ("#18", "vfd paint 1280×850 impressionist, whole process", "vfd_bench_cli",
     "BM_VfdPaint1280x850Impressionist/iterations:1/repeats:15/manual_time", 250, "ms"),
]
# (issue, figure, numerator row, denominator row, goal): numerator median / denominator median,
# at least the goal.
RATIOS = [
    ("#17", "paint 4K: 2 threads vs 1 (speed-up)",
     "BM_PaintRaccoonAuthor/3840/2160/1/0/min_time:1.000/real_time",
     "BM_PaintRaccoonAuthor/3840/2160/2/0/min_time:1.000/real_time", 1.6),
]

UNIT_MS = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}


def load():
    with open("/proc/loadavg") as f:
        return float(f.read().split()[0])


def run_family(binary, names, reps, quick):
    """Per benchmark name: list of per-repetition entries (Google Benchmark JSON)."""
    pattern = "^(" + "|".join(re.escape(n) for n in sorted(names)) + ")$"
    with tempfile.NamedTemporaryFile(suffix=".json", delete=False) as f:
        out = f.name
    cmd = [binary, f"--benchmark_filter={pattern}", f"--benchmark_repetitions={reps}",
           "--benchmark_enable_random_interleaving=true", f"--benchmark_out={out}",
           "--benchmark_out_format=json"]
    if quick:
        cmd.append("--benchmark_min_time=0.01")
    before = load()
    proc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    after = load()
    runs = {}
    try:
        with open(out) as f:
            data = json.load(f)
    except (OSError, json.JSONDecodeError):
        data = {"benchmarks": []}
    finally:
        os.unlink(out)
    medians = {}
    for b in data.get("benchmarks", []):
        if b.get("error_occurred"):
            continue
        if b.get("run_type") == "iteration":
            runs.setdefault(b.get("run_name", b["name"]), []).append(b)
        elif b.get("aggregate_name") == "median":
            medians[b.get("run_name", b["name"])] = b
    # A benchmark that reports its aggregates only (its own repetitions) gives its median.
    for name, b in medians.items():
        if name not in runs:
            runs[name] = [dict(b, aggregate_only=True)]
    if proc.returncode != 0 and not runs:
        msg = proc.stderr.strip().splitlines()[-1:] or ["exit %d" % proc.returncode]
        print(f"warning: {os.path.basename(binary)}: {msg[0]}", file=sys.stderr)
    return runs, before, after


def figures(entries, counter):
    """(median, min, max, cpu median) in the row's unit."""
    if counter:
        vals = [float(e[counter]) for e in entries if counter in e]
        if not vals:
            return None
        return statistics.median(vals), min(vals), max(vals), None
    scale = UNIT_MS[entries[0].get("time_unit", "ns")]
    real = [e["real_time"] * scale for e in entries]
    if "cpu_ms" in entries[0]:  # a whole process: the child's own CPU time
        cpu = [float(e["cpu_ms"]) for e in entries]
    elif "manual_time" in entries[0].get("run_name", ""):
        cpu = None  # the parent only waited
    else:
        cpu = [e["cpu_time"] * scale for e in entries]
    cpu_med = statistics.median(cpu) if cpu else None
    if entries[0].get("aggregate_only"):  # its median only: no min or max
        return real[0], None, None, cpu_med
    return statistics.median(real), min(real), max(real), cpu_med


def fmt(x):
    if x is None:
        return "—"
    if abs(x) >= 100:
        return f"{x:,.0f}"
    if abs(x) >= 10:
        return f"{x:.1f}"
    return f"{x:.2f}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("--reps", type=int, default=7)
    ap.add_argument("--filter", default="")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--json")
    a = ap.parse_args()
    sel = re.compile(a.filter) if a.filter else None
    rows = [r for r in ROWS if not sel or sel.search(r[1]) or sel.search(r[3])]
    families = {}
    for r in rows:
        families.setdefault(r[2], set()).add(r[3].split("#")[0])
    results, loads = {}, {}
    for binary, names in families.items():
        path = os.path.join(a.build, "bench", binary)
        if not os.access(path, os.X_OK):
            print(f"warning: {path}: not built", file=sys.stderr)
            continue
        runs, before, after = run_family(path, names, a.reps, a.quick)
        results.update(runs)
        loads[binary] = (before, after)

    print("| issue | figure | goal | median | min | max | CPU median | load before/after | met |")
    print("|---|---|---|---|---|---|---|---|---|")
    table = []
    medians = {}
    for issue, name, binary, bench, goal, unit in rows:
        base, _, counter = bench.partition("#")
        entries = results.get(base)
        f = figures(entries, counter) if entries else None
        ld = loads.get(binary)
        ldtxt = f"{ld[0]:.1f} / {ld[1]:.1f}" if ld else "—"
        goal_txt = f"< {goal:g} {unit}" if goal is not None else "—"
        if f is None:
            print(f"| {issue} | {name} | {goal_txt} | not measured ({base} missing or skipped) "
                  f"| | | | {ldtxt} | — |")
            table.append({"issue": issue, "figure": name, "benchmark": bench, "measured": False})
            continue
        med, lo, hi, cpu = f
        medians[base] = med
        met = "—" if goal is None else ("yes" if med < goal else "**no**")
        print(f"| {issue} | {name} | {goal_txt} | {fmt(med)} {unit} | {fmt(lo)} | {fmt(hi)} | "
              f"{fmt(cpu)} | {ldtxt} | {met} |")
        reps = entries[0].get("repetitions") if entries[0].get("aggregate_only") else len(entries)
        table.append({"issue": issue, "figure": name, "benchmark": bench, "unit": unit,
                      "goal": goal, "median": med, "min": lo, "max": hi, "cpu_median": cpu,
                      "repetitions": reps, "load": ld, "measured": True})
    for issue, name, num, den, goal in RATIOS:
        if sel and not (sel.search(name) or sel.search(num)):
            continue
        if num in medians and den in medians and medians[den] > 0:
            r = medians[num] / medians[den]
            met = "yes" if r >= goal else "**no**"
            print(f"| {issue} | {name} | ≥ {goal:g}× | {fmt(r)}× | | | | | {met} |")
            table.append({"issue": issue, "figure": name, "goal": goal, "ratio": r,
                          "measured": True})
        else:
            print(f"| {issue} | {name} | ≥ {goal:g}× | not measured | | | | | — |")
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"rows": table, "repetitions": a.reps}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
