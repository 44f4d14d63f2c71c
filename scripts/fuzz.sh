#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang with ASan + UBSan) and runs each for a bounded time
# (issue 18): OBJ, PLY and OFF meshes, PNG/JPEG images, the design document.
#
#   scripts/fuzz.sh [BUILD_DIR] [SECONDS]      (defaults: build-fuzz, 60 per target)
#   VFD_FUZZ_TARGETS="mesh_obj design"         only these targets
#   VFD_FUZZ_JOBS                              parallel build jobs (default: nproc)
#   VFD_FUZZ_CORES                             cores the targets share while they run (default: nproc)
#   VFD_FUZZ_BUDGET=cpu|wall                   SECONDS per target of CPU (default) or of wall time
#                                              (all targets at once, sharing the cores: CI's choice)
#   VFD_FUZZ_SEED                              libFuzzer's seed (default 1: a CI finding
#                                              reproduces with the same seed and time)
#
# Seeds: fuzz/corpus/<target> and the matching files of the bad-input corpus (tests/data/bad);
# what a run adds to the corpus stays in BUILD_DIR/corpus/<target> (reused by the next run there).
# A finding (crash, sanitizer report, leak, uncaught exception other than InvalidInputError or
# IoError, an allocation over 2 GiB, an input taking over 10 s of
# CPU) is written to
# BUILD_DIR/findings/<target>/ and fails the script. Fix it, then add the input to the bad-input
# corpus (tests/data/bad/...) with its expected outcome, so the suite keeps it fixed.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build="${1:-build-fuzz}"
seconds="${2:-60}"
targets=(${VFD_FUZZ_TARGETS:-mesh_obj mesh_ply mesh_off image design})
command -v clang++ > /dev/null || { echo "error: clang++ not found (apt-get install clang)" >&2; exit 2; }

start=$(date +%s)
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g1"
source scripts/lib/generator.sh
vfd_generator "$build"
cmake -S . -B "$build" "${generator[@]}" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_MODULE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DVFD_BUILD_TESTS=OFF -DVFD_BUILD_BENCH=OFF -DVFD_BUILD_STUDIO=OFF -DVFD_BUILD_FUZZ=ON \
  -DVFD_MODULE_NO_UNDEFINED=OFF > /dev/null
cmake --build "$build" -j"${VFD_FUZZ_JOBS:-$(nproc)}" --target "${targets[@]/#/vfd_fuzz_}" > "$build/build.log" 2>&1 ||
  { tail -40 "$build/build.log"; echo "fuzz: BUILD FAILED"; exit 1; }
echo "fuzz: built in $(($(date +%s) - start)) s"

seeds_of() {  # the bad-input corpus files that suit a target
  case "$1" in
    mesh_obj) ls tests/data/bad/meshes/*.obj ;;
    mesh_ply) ls tests/data/bad/meshes/*.ply ;;
    mesh_off) ls tests/data/bad/meshes/*.off ;;
    image) ls tests/data/bad/images/* ;;
    design) ls tests/data/bad/designs/*.json ;;
  esac
}

# intercept_tls_get_addr=0: as in scripts/sanitize.sh, whose comment says why (the leak check's
# guess at the dynamic TLS of dlopen()ed libraries can read an ASan chunk header as a glibc one
# and crash). No fuzz target loads a plugin today (the image target decodes PNG and JPEG only);
# the option keeps the two scripts' leak checks alike.
export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=0:intercept_tls_get_addr=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$root/scripts/sanitizers/lsan.supp"
# One target: fuzz it for $wall s, then write its one-line summary (and the first lines of any
# finding) to $build/fuzz-$t.summary; exit non-zero on a finding.
fuzz_one() {
  local t="$1" corpus="$build/corpus/$1" findings="$build/findings/$1" log="$build/fuzz-$1.log"
  local rc=0 runs cov found cpu
  mkdir -p "$corpus" "$findings"
  cp -n fuzz/corpus/"$t"/* "$corpus"/ 2> /dev/null || true
  seeds_of "$t" | while read -r f; do cp -n "$f" "$corpus/seed_$(basename "$f")"; done
  local TIMEFORMAT='%U %S'
  { time "$build/fuzz/vfd_fuzz_$t" "$corpus" -max_total_time="$wall" -timeout="$input_timeout" -rss_limit_mb=2048 \
    -malloc_limit_mb=2048 -max_len=65536 -seed="${VFD_FUZZ_SEED:-1}" -print_final_stats=1 -artifact_prefix="$findings/" \
    > "$log" 2>&1 || rc=$?; } 2> "$build/fuzz-$t.cpu"
  runs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo "?")
  cov=$(grep -oE 'cov: [0-9]+' "$log" | tail -1 | grep -oE '[0-9]+' || echo "?")
  found=$(find "$findings" -type f | wc -l)
  cpu=$(awk '{printf "%.0f", $1 + $2}' "$build/fuzz-$t.cpu")
  {
    echo "fuzz: $t: ${wall} s, CPU ${cpu} s, $runs inputs, coverage $cov edges, corpus $(ls "$corpus" | wc -l) files, findings $found (exit $rc)"
    if [ "$rc" != 0 ] || [ "$found" != 0 ]; then
      grep -E 'ERROR: |SUMMARY: |runtime error: |==[0-9]+==.*(Sanitizer|deadly|out-of-memory|timeout)' "$log" | head -5
      echo "fuzz: $t: findings in $findings/, log $log"
    fi
  } > "$build/fuzz-$t.summary"
  [ "$rc" = 0 ] && [ "$found" = 0 ]
}

# Each target is one process (libFuzzer runs single-threaded). All of them run at once: with more
# targets than cores (VFD_FUZZ_CORES, default nproc) each gets its share of the cores for
# proportionally longer, so every target still has about $seconds s of CPU, and the last round
# does not leave a core idle (five targets on two cores: 150 s instead of three rounds, 180 s).
# With VFD_FUZZ_BUDGET=wall each runs $seconds s of wall time instead, with its share of the
# cores (five on two: 60 s, about 24 s of CPU each). The per-input timeout (10 s of CPU) stretches
# by the share either way.
cores="${VFD_FUZZ_CORES:-$(nproc)}"
n=${#targets[@]}
wall=$seconds
input_timeout=10
budget="${VFD_FUZZ_BUDGET:-cpu}"
[[ $budget == cpu || $budget == wall ]] || { echo "error: VFD_FUZZ_BUDGET must be cpu or wall, not '$budget'" >&2; exit 2; }
if ((n > cores)); then
  [ "$budget" = cpu ] && wall=$(((seconds * n + cores - 1) / cores))
  input_timeout=$(((10 * n + cores - 1) / cores))
fi
pids=()
for t in "${targets[@]}"; do
  fuzz_one "$t" &
  pids+=($!)
done
status=0
for i in "${!targets[@]}"; do
  wait "${pids[$i]}" || status=1
  cat "$build/fuzz-${targets[$i]}.summary"
done
echo "fuzz: $([ $status = 0 ] && echo ok || echo FINDINGS) ($(($(date +%s) - start)) s in all)"
exit $status
