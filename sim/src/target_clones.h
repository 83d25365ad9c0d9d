#pragma once
// A function compiled for AVX-512 (x86-64-v4), AVX2 and the baseline, the one for the CPU chosen
// at load time. Not under ThreadSanitizer (scripts/tsan.sh), which instruments the load-time
// resolver, run before its runtime is up (a crash at start): the baseline alone there.
#ifdef OMNI3D_TSAN
#define OMNI3D_TARGET_CLONES
#else
#define OMNI3D_TARGET_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#endif
