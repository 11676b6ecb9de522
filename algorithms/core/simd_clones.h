// SG_SIMD_CLONES: function multi-versioning for the per-pixel kernels of the
// front end (normals, features, two-pass comparator). SG_AVX2_CLONES: the
// same with AVX2 and baseline only (no FMA in either, so no contraction to
// switch off), for the surfel stage's per-surfel sums (run_sums.h). The compiler builds
// the function three times — x86-64-v4 (AVX-512), AVX2 and baseline SSE2 —
// and one is picked at load time from the CPU's features.
//
// Every clone must give the same bits, so results do not depend on the
// machine: x86-64-v4 includes FMA, and C++ lets GCC (fp-contract=fast) and
// clang (fp-contract=on) fuse a * b + c into one differently rounded
// operation, so contraction is switched off: per function for GCC, and for
// the rest of the including file for clang (it has no per-function switch;
// nothing else in these files is compiled with FMA). Add, multiply, divide
// and sqrt are correctly rounded in every ISA; the kernels use no other
// floating-point operation that could differ between clones.
//
// Not under ThreadSanitizer: TSan instruments the compiler-generated ifunc
// resolver (it calls __tsan_func_entry), and the dynamic loader runs
// resolvers while relocating the executable, before the TSan runtime has set
// up its thread state, so the process died with SIGSEGV before main and
// before TSan could print anything (issue #12: experiments_tests crashed at
// gtest discovery under `./run test --tsan`; gdb: __tsan_func_entry in
// RowComparisons' resolver, called from _dl_relocate_object). TSan builds
// use the baseline code only; every clone gives the same bits, so what TSan
// checks is unchanged.
#pragma once

#if defined(__SANITIZE_THREAD__)
#define SG_NO_SIMD_CLONES 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define SG_NO_SIMD_CLONES 1
#endif
#endif

#if defined(SG_NO_SIMD_CLONES)
#define SG_AVX2_CLONES
#else
#define SG_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#endif

#if defined(SG_NO_SIMD_CLONES)
#define SG_SIMD_CLONES
#elif defined(__clang__)
#pragma clang fp contract(off)
#define SG_SIMD_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define SG_SIMD_CLONES                                                        \
  __attribute__((target_clones("arch=x86-64-v4", "avx2", "default"),          \
                 optimize("fp-contract=off")))
#endif
