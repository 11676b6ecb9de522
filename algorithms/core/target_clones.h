// SG_TARGET_CLONES_AVX2: compiles a hot loop twice, for AVX2 and for the
// baseline x86-64, and picks one when the program is loaded (GCC/Clang
// function multiversioning: an ifunc whose resolver runs on the CPU).
//
// Not under ThreadSanitizer: TSan instruments the compiler-generated
// resolver (it calls __tsan_func_entry), and the dynamic loader runs
// resolvers while relocating the executable, before the TSan runtime has
// set up its thread state, so the process dies with SIGSEGV before main and
// before TSan can print anything (issue #12: experiments_tests crashed at
// gtest discovery under `./run test --tsan`). TSan builds use the baseline
// clone only; both clones give byte-identical results, so the threading
// behaviour TSan checks is the same.
#pragma once

#if defined(__SANITIZE_THREAD__)
#define SG_NO_TARGET_CLONES 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define SG_NO_TARGET_CLONES 1
#endif
#endif

#if defined(SG_NO_TARGET_CLONES)
#define SG_TARGET_CLONES_AVX2
#else
#define SG_TARGET_CLONES_AVX2 __attribute__((target_clones("avx2", "default")))
#endif
