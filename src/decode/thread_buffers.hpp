// A thread's scratch buffers of one kind, looked up once a call.
//
// In libmrt.so each use of a thread_local is a call to __tls_get_addr (the
// general-dynamic model a shared library needs, also when the Python
// module dlopens libmrt's code), and GCC computes the address again at each
// use rather than keep it: in loops over pixels and edge points, about 2 M
// instructions a 2048 x 2048 / 64-robot frame (5 %) with the calls'
// register saves. The accessor is never inlined, so its caller gets the
// address once, as a plain reference. Each call site names a Buffers type
// of its own: two sites naming the same type share one set of buffers.
// (Executables linked with the static libraries, such as bench_decode, reach
// thread_locals at a fixed offset and paid far less: 1 %.)
#ifndef MRT_DECODE_THREAD_BUFFERS_HPP
#define MRT_DECODE_THREAD_BUFFERS_HPP

namespace mrt {
namespace decode {

template <typename Buffers>
[[gnu::noinline]] Buffers& thread_buffers() {
  static thread_local Buffers buffers;
  return buffers;
}

}  // namespace decode
}  // namespace mrt

#endif
