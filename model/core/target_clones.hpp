#pragma once
// The target clones of wetdem's vectorised loops, one definition for every kernel file: where GCC or Clang
// targets x86-64 Linux the function is compiled once per instruction set below, and the loader picks the
// widest the CPU has (glibc's ifunc). Elsewhere the macros are empty and the one baseline function remains.
//
// Every file that uses them is built with -ffp-contract=off (no a * b + c contracted into FMA, which the
// AVX-512 clone has), so each clone performs the element operations of the scalar code in its order: add,
// multiply, divide and sqrt round the same in any lane width, and every clone gives the same bits on any CPU
// (the GCC tree's cross-compiler test compares the two compilers' outputs bit for bit).

#if defined(__x86_64__) && defined(__linux__) && defined(__clang__)
// Clang 14 resolves an "arch=x86-64-v4" clone by the CPU's vendor field, never by its features, and so
// never picks it (seen on AMD Zen 5: the AVX2 clone ran). Its AVX-512 clone names the feature instead.
#define WETDEM_CLONE_AVX512 "avx512f"
#elif defined(__x86_64__) && defined(__linux__) && defined(__GNUC__)
#define WETDEM_CLONE_AVX512 "arch=x86-64-v4"
#endif

#ifdef WETDEM_CLONE_AVX512
// AVX-512 (8 doubles a vector, mask registers), AVX2 (4 doubles), the baseline (SSE2).
#define WETDEM_CLONES_AVX512_AVX2 __attribute__((target_clones(WETDEM_CLONE_AVX512, "avx2", "default")))
// AVX2 and the baseline only (the table lookups, whose rows are 4 doubles).
#define WETDEM_CLONES_AVX2 __attribute__((target_clones("avx2", "default")))
#else
#define WETDEM_CLONES_AVX512_AVX2
#define WETDEM_CLONES_AVX2
#endif

// AVX2 and the baseline for a function whose (always inlined) helpers take and return 4-double GNU vectors
// by value (bridge/table_kernels.cpp): GCC only. Clang 14 rejects each such call in the baseline clone ("AVX
// vector argument without 'avx' enabled changes the ABI") although the call is inlined; its build keeps the
// one baseline function.
#if defined(WETDEM_CLONE_AVX512) && !defined(__clang__)
#define WETDEM_CLONES_AVX2_GNU_VECTORS WETDEM_CLONES_AVX2
#else
#define WETDEM_CLONES_AVX2_GNU_VECTORS
#endif
