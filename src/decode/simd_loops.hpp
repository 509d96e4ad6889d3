// One body per hot loop, vectorised by the compiler: the loops are plain C++
// written so that GCC and Clang vectorise them (value min/max instead of
// std::min/max, whose reference results block if-conversion; reductions
// under `#pragma omp simd`, built with -fopenmp-simd), and MRT_SIMD_CLONES
// compiles such a function twice, for baseline x86-64 and for x86-64-v3
// (AVX2 + FMA), with the loader picking the clone once at start-up. Other
// CPUs get the one portable build.
#ifndef MRT_DECODE_SIMD_LOOPS_HPP
#define MRT_DECODE_SIMD_LOOPS_HPP

// Not under ThreadSanitizer: a clone's resolver runs while the loader binds
// symbols, before TSan's runtime is up, and TSan instruments the resolvers of
// template clones (direct_sums<...>), which then crash at start-up.
// Not with Clang either: Clang 14 refuses target_clones on the function
// templates (direct_sums<...>); Clang builds get the one portable body.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__ELF__) && \
    !defined(MRT_NO_SIMD_CLONES) && !defined(__SANITIZE_THREAD__)
#define MRT_SIMD_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define MRT_SIMD_CLONES
#endif

namespace mrt {
namespace decode {

inline float vmin(float a, float b) { return a < b ? a : b; }
inline float vmax(float a, float b) { return a > b ? a : b; }
inline float vclamp01(float v) { return vmin(1.0f, vmax(0.0f, v)); }
inline float vclamp(float v, float lo, float hi) { return vmin(hi, vmax(lo, v)); }
inline double vmin(double a, double b) { return a < b ? a : b; }
inline double vmax(double a, double b) { return a > b ? a : b; }
// |v| by clearing the sign bit (one and, not a compare and a blend); it
// differs from v < 0 ? -v : v only on -0, which every caller treats as 0.
inline float vabs(float v) { return __builtin_fabsf(v); }
inline double vabs(double v) { return __builtin_fabs(v); }
inline int vmin(int a, int b) { return a < b ? a : b; }
inline int vmax(int a, int b) { return a > b ? a : b; }

}  // namespace decode
}  // namespace mrt

#endif
