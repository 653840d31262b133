#pragma once
// MOCAPKF_AVX2_CLONES before a function definition compiles it for AVX2 and for the x86-64
// baseline, the one picked at load time: for hot loops of element-wise arithmetic (no FMA is
// enabled and no sum is reordered, so both give the same bits).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define MOCAPKF_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define MOCAPKF_AVX2_CLONES
#endif
