// A kernel whose arguments are bound by name: TypedKernel<SegmentColorsArg>
// is the program's segment_colors and takes only SegmentColorsArg values
// (cl/kernel_args.hpp), so neither a bare position nor another kernel's
// argument can be bound to it; that is a compile error.
#pragma once

#include <CL/cl.h>

#include <cstddef>
#include <string>
#include <type_traits>

#include "cl/cl_check.hpp"
#include "cl/cl_handles.hpp"
#include "cl/kernel_args.hpp"

namespace mrt::cl {

template <typename Arg>
class TypedKernel {
 public:
  // No kernel: for a detector or streaming form that does not use it.
  TypedKernel() = default;
  // The kernel KernelArgs<Arg>::kernel of program; throws ClError.
  explicit TypedKernel(cl_program program) : kernel_(make_kernel(program, KernelArgs<Arg>::kernel)) {}

  // A scalar, a CL vector type (cl_short2 ...) or a cl_mem (null: no
  // buffer), bound as its bytes. Throws ClError naming the kernel and arg.
  template <typename T>
  void set(Arg arg, const T &value) {
    static_assert(std::is_trivially_copyable_v<T>, "a kernel argument is bound as its bytes");
    static_assert(!std::is_pointer_v<T> || std::is_same_v<T, cl_mem>,
                  "a host pointer is no kernel argument: bind a buffer");
    bind(arg, sizeof(T), &value);
  }
  // A buffer (any owned CL object), bound as the object it holds.
  template <typename H, cl_int (*Release)(H)>
  void set(Arg arg, const Handle<H, Release> &handle) {
    const H object = handle.get();
    bind(arg, sizeof(H), &object);
  }
  // No buffer, for the optional buffer arguments (block maps, the list).
  void set(Arg arg, std::nullptr_t) {
    const cl_mem none = nullptr;
    bind(arg, sizeof(none), &none);
  }

  cl_kernel get() const { return kernel_.get(); }
  explicit operator bool() const { return bool(kernel_); }

 private:
  void bind(Arg arg, size_t size, const void *value) {
    const cl_int err = clSetKernelArg(kernel_.get(), cl_uint(arg), size, value);
    // The message is made on failure only: arguments are bound per frame.
    if (err != CL_SUCCESS)
      throw ClError(err, std::string("clSetKernelArg(") + KernelArgs<Arg>::kernel + ", " +
                             std::string(arg_name(arg)) + ")");
  }

  Kernel kernel_;
};

}  // namespace mrt::cl
