#pragma once
// Internal: VFD_CPU_CLONES before a function with a plain, vectorisable loop
// builds it twice on x86-64, for the baseline (SSE2) and for AVX2, and the
// loader picks the one the CPU runs (GCC's target_clones, an ifunc). Integer
// loops, and floating-point ones without fused multiply-adds (the library is
// built with -ffp-contract=off), give the same bits either way.
#if defined(__x86_64__) && defined(__GNUC__)
#define VFD_CPU_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define VFD_CPU_CLONES
#endif
