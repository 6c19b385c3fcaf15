// Function multiversioning for the solvers' hot loops. A function marked HECTOR_SIMD_CLONES is
// compiled twice, for x86-64-v3 (256-bit AVX2 vectors) and for baseline x86-64, and the loader
// picks the clone the CPU supports (GCC target_clones), so the default build still runs on any
// x86-64 (SPEC section 6) and uses AVX2 where there is one. Files using it are compiled without
// FMA contraction (their CMakeLists.txt), so both clones round alike: results do not depend on
// the CPU. Builds that already target a newer CPU (HECTOR_NATIVE) or other compilers get plain
// functions.
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__AVX2__) && \
    !defined(HECTOR_NO_SIMD_CLONES)
#define HECTOR_SIMD_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#define HECTOR_HAS_SIMD_CLONES 1
#else
#define HECTOR_SIMD_CLONES
#define HECTOR_HAS_SIMD_CLONES 0
#endif

// Loop kernels called from a clone are inlined into it (GCC does not inline a function of
// another target into a clone unless it is always_inline).
#define HECTOR_KERNEL [[gnu::always_inline]] inline
