// SG_SIMD_CLONES: function multi-versioning for the per-pixel kernels of the
// front end (normals, features, two-pass comparator). The compiler builds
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
#pragma once

#if defined(__clang__)
#pragma clang fp contract(off)
#define SG_SIMD_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define SG_SIMD_CLONES                                                        \
  __attribute__((target_clones("arch=x86-64-v4", "avx2", "default"),          \
                 optimize("fp-contract=off")))
#endif
