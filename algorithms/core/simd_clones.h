// SG_SIMD_CLONES: function multi-versioning for the per-pixel kernels of the
// front end (normals, features, two-pass comparator). GCC compiles the
// function three times — x86-64-v4 (AVX-512), AVX2 and baseline SSE2 — and
// picks one at load time from the CPU's features.
//
// Every clone must give the same bits, so results do not depend on the
// machine: x86-64-v4 includes FMA, and C++ (unlike ISO C) lets GCC contract
// a * b + c into one fused, differently rounded operation, so contraction is
// switched off for these functions. Add, multiply, divide and sqrt are
// correctly rounded in every ISA; the kernels use no other floating-point
// operation that could differ between clones.
#pragma once

#define SG_SIMD_CLONES                                                        \
  __attribute__((target_clones("arch=x86-64-v4", "avx2", "default"),          \
                 optimize("fp-contract=off")))
