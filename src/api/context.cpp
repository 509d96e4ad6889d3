// mrt_context_*: device selection and kernel build behind the C API.
#include "api/guard.hpp"
#include "api/handles.hpp"

namespace mrt {

mrt_status status_from_cl(cl_int code) {
  switch (code) {
    case CL_DEVICE_NOT_FOUND: return MRT_DEVICE_NOT_FOUND;
    case CL_DEVICE_NOT_AVAILABLE: return MRT_DEVICE_NOT_AVAILABLE;
    case CL_MEM_OBJECT_ALLOCATION_FAILURE:
    case CL_OUT_OF_RESOURCES: return MRT_OUT_OF_RESOURCES;
    case CL_OUT_OF_HOST_MEMORY: return MRT_OUT_OF_HOST_MEMORY;
    case CL_BUILD_PROGRAM_FAILURE: return MRT_BUILD_PROGRAM_FAILURE;
    case CL_INVALID_BINARY: return MRT_INVALID_BINARY;
    case CL_INVALID_BUFFER_SIZE: return MRT_INVALID_BUFFER_SIZE;
    default: return MRT_OPENCL_ERROR;
  }
}

}  // namespace mrt

extern "C" {

mrt_status mrt_context_create(const char *spec, mrt_context **out) {
  return mrt::guard("mrt_context_create", [&] {
    if (!out) return mrt::fail(MRT_INVALID_VALUE, "mrt_context_create: out is NULL");
    *out = nullptr;
    auto ctx = std::make_unique<mrt_context>();
    ctx->runtime = mrt::cl::Runtime::create(spec);
    *out = ctx.release();
    return MRT_SUCCESS;
  });
}

void mrt_context_destroy(mrt_context *ctx) { delete ctx; }

const char *mrt_context_device_name(const mrt_context *ctx) {
  return ctx && ctx->runtime ? ctx->runtime->device_name().c_str() : "";
}

}  // extern "C"
