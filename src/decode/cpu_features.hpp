// Which vector paths the decoder may take on this CPU. The build targets
// baseline x86-64 (or any other CPU); AVX2+FMA versions of the hot loops are
// chosen at run time, and the portable paths remain for everything else.
#ifndef MRT_DECODE_CPU_FEATURES_HPP
#define MRT_DECODE_CPU_FEATURES_HPP

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define MRT_DECODE_HAVE_AVX2_PATHS 1

namespace mrt {
namespace decode {

inline bool cpu_has_avx2() {
  static const bool yes = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return yes;
}

}  // namespace decode
}  // namespace mrt

#endif
#endif
