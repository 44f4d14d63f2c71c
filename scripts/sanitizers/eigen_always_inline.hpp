// Forced into every source of the sanitizer build (scripts/sanitize.sh). With ASan's and UBSan's
// instrumentation, clang at -O2 stops inlining Eigen's small fixed-size operators (evaluators,
// packet loads, coefficient access), and every such call pays a frame with ASan's stack checks:
// the surface texture-synthesis test ran 54 s of CPU instead of 18 s with this, about 15 times
// its Release time instead of 5. Eigen lets the user define EIGEN_STRONG_INLINE; always_inline
// keeps every instruction instrumented (inlined code is checked in its caller), so nothing the
// sanitizers see is lost.
#pragma once
#define EIGEN_STRONG_INLINE __attribute__((always_inline)) inline
