#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer, with LeakSanitizer on
# (issue 18). Builds the tests (no benchmarks) with -fsanitize=address,undefined (clang, or GCC
# where clang is missing) in their own folder, then runs every CTest test (under a virtual
# display when xvfb-run exists).
# Any sanitizer report fails the test it happened in: UBSan does not recover
# (-fno-sanitize-recover=all), ASan and LSan exit non-zero. Leaks are suppressed only inside
# third-party libraries, by name, in scripts/sanitizers/lsan.supp.
#
#   scripts/sanitize.sh [BUILD_DIR]     (default build-asan)
#   VFD_SANITIZE_JOBS   parallel build and test jobs (default: nproc)
#   VFD_SANITIZE_OPT    optimisation flag (default -O2)
#   extra arguments after BUILD_DIR go to ctest (e.g. -R vfd_core)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build="${1:-build-asan}"
shift || true
jobs="${VFD_SANITIZE_JOBS:-$(nproc)}"

flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g1"
# Eigen's small operators inlined as in Release (see the header for why and what it costs).
flags+=" -include $root/scripts/sanitizers/eigen_always_inline.hpp"
# The test drivers (tests/, VFD_TEST_DRIVER_OPTIONS) keep ASan and LSan but not UBSan, at -O1.
# UBSan instruments all the code under test: every library, plugin and command module and the
# vfd executable. In the drivers it would check only GoogleTest's and the assertions' own
# arithmetic, and it costs 28 % of their compile (core's first test batch, clang 14 -O2:
# 82 CPU-s with it, 59 without; the drivers are 40 % of this build), which .ci/run's 25 minutes
# cannot spare (issue 18). -O1 compiles that batch in 11 % less CPU than -O2 (46.7 / 52.7 s);
# -O0 would save 60 %, but drivers that compute in their own code then run up to 30 times
# slower (DesignRun.ShowRegionsOutlinesTheRegionOfEachEdit: 1.3 s at -O2, 175 s at -O0).
start=$(date +%s)
# clang where it is installed (.ci/run installs it for the fuzzers): it compiles the tree in
# about three quarters of GCC's time. Its sanitizer runtime lives in the executables, hence
# VFD_MODULE_NO_UNDEFINED=OFF. -O2: at -O1 neither compiler inlines Eigen's small fixed-size
# expressions, and every such call pays ASan's stack checks (the demo's texture synthesis on
# the bunny ran 25 times slower than Release); with -g1's line tables a report at -O2 still
# names every frame, inlined ones included.
compiler=()
command -v clang++ > /dev/null && compiler=(-DCMAKE_CXX_COMPILER=clang++ -DVFD_MODULE_NO_UNDEFINED=OFF)
source scripts/lib/generator.sh
vfd_generator "$build"
cmake -S . -B "$build" "${generator[@]}" "${compiler[@]}" -DCMAKE_BUILD_TYPE=Release -DVFD_BUILD_TESTS=ON -DVFD_BUILD_BENCH=OFF \
  -DCMAKE_CXX_FLAGS_RELEASE="${VFD_SANITIZE_OPT:--O2} -DNDEBUG" -DCMAKE_CXX_FLAGS="$flags" \
  -DVFD_TEST_DRIVER_OPTIONS="-O1;-fno-sanitize=undefined" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_MODULE_LINKER_FLAGS="-fsanitize=address,undefined" > /dev/null
cmake --build "$build" -j"$jobs" > "$build/build.log" 2>&1 || { tail -40 "$build/build.log"; echo "sanitize: BUILD FAILED"; exit 1; }
built=$(date +%s)

# Stack use after return is left at ASan's default (off): its fake stacks cost 12-22 % of the
# CPU of the heaviest tests (texture synthesis on a sphere, planar movement; measured one run each
# on the same build), which .ci/run's 25 minutes cannot spare. What it alone would find, a pointer
# kept to a returned function's locals, the compilers' -Wreturn-stack-address / -Wreturn-local-addr
# catch in the direct cases. Every other check stays on.
# intercept_tls_get_addr=0: LeakSanitizer then does not scan the dynamic TLS blocks of dlopen()ed
# libraries (OpenImageIO's and its dependencies', loaded with the TIFF/EXR plugin, among them),
# which with Debian 12's clang 14 runtime and glibc 2.36 it cannot find anyway: glibc 2.36
# mallocs those blocks, and the runtime sizes a block only when it saw it memalign()ed or when it
# starts 16 bytes into a page (taken for glibc 2.19's header before it); any other block it
# scans as empty. A block that ASan's malloc places 16 bytes into a page has ASan's chunk header
# before it, read as such a header, and the leak check at exit scans from a made-up address:
# "Tracer caught signal 11: addr=0x1e40" after ExactRoundTrip.ExrUnderAThreadLimit had passed
# (libOpenImageIO_Util's block). Which run hits it depends only on how many small allocations
# came before. No root that was scanned before is lost: stacks, static TLS, globals, registers.
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=0:strict_string_checks=1:check_initialization_order=1:detect_odr_violation=1:intercept_tls_get_addr=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$root/scripts/sanitizers/lsan.supp:print_suppressions=1"
status=0
runner=()
command -v xvfb-run > /dev/null && runner=(xvfb-run -a -s "-screen 0 1280x1024x24")
# The studio's tests that open a window (Mesa's llvmpipe under Xvfb) are left out: Mesa leaks in
# libLLVM and unloads it at exit, so the leak's module is unknown by then and cannot be
# suppressed by name (every StudioCli test that opens a window must be named here). The studio's
# headless tests run here as all the others.
gl_tests='^StudioCli\.(PlaneScreenshotShowsTheFlowAndTheTopology|ScreenshotsHaveTheAskedSizeAndThePhotoShows|MeshScreenshotShowsTheFlowOnTheSurfaceOnly|AScriptedCancelIsSavedAndShown|AnAutosaveOutlivesAKilledProcess|APreviewPaneShowsTheCommandsPicture)$'
"${runner[@]}" ctest --test-dir "$build" -j"$jobs" --timeout 1200 --output-on-failure -E "$gl_tests" "$@" \
  > "$build/ctest.log" 2>&1 || status=$?
grep -E 'tests passed|tests failed' "$build/ctest.log" || true
[ $status = 0 ] || { grep -E '^\s*[0-9]+ - |ERROR: (Address|Leak)Sanitizer|runtime error:' "$build/ctest.log" | sort -u | head -40; }
suppressed=$(grep -cE '^ *[0-9]+ +[0-9]+ leak:' "$build/ctest.log" || true)
echo "sanitize: build $((built - start)) s, suite $(($(date +%s) - built)) s; suppressed-leak lines printed: $suppressed; log $build/ctest.log"
[ $status = 0 ] && echo "sanitize: ok" || echo "sanitize: FAILED"
exit $status
