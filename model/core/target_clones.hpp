#pragma once
// The target clones of wetdem's vectorised loops, one definition for every kernel file: where GCC or Clang
// targets x86-64 Linux the function is compiled once per instruction set below, and the loader picks the
// widest the CPU has (glibc's ifunc). Elsewhere the macros are empty and the one baseline function remains.
//
// Every file that uses them is built with -ffp-contract=off (no a * b + c contracted into FMA, which the
// AVX-512 clone has), so each clone performs the element operations of the scalar code in its order: add,
// multiply, divide and sqrt round the same in any lane width, and every clone gives the same bits on any CPU
// (the GCC tree's cross-compiler test compares the two compilers' outputs bit for bit).
//
// A cloned function has internal linkage (an unnamed namespace), and what other files call is a plain
// function that calls it. Clang 14 needs the attribute on every declaration: a header's declaration without
// it makes Clang compile the definition once, for the first clone's instruction set, with no resolver and no
// warning (a function that faults on a CPU without AVX-512; tests/clones checks every marked function's
// clones in the library). With the attribute on the header's declaration too, GCC 12's callers in other
// files call the clones by name, which are local to the defining file (undefined at link time), and Clang's
// build segfaulted in the network builder (seen, not analysed): so no declaration in a header carries it.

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
// AVX2 and the baseline only (the table lookups, whose rows are 4 doubles). With Clang 14 no function of
// such a clone may pass a 4-double GNU vector by value to a helper, inlined or not
// (bridge/table_kernels.cpp).
#define WETDEM_CLONES_AVX2 __attribute__((target_clones("avx2", "default")))
#else
#define WETDEM_CLONES_AVX512_AVX2
#define WETDEM_CLONES_AVX2
#endif
