// mrt_context_*: device selection and kernel build behind the C API.
#include <string>
#include <vector>

#include "api/guard.hpp"
#include "api/handles.hpp"
#include "mrt/mrt_cl.h"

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

mrt_status mrt_context_create_from_cl(cl_context context, cl_device_id device, cl_command_queue queue,
                                      mrt_context **out) {
  static const char *const kFn = "mrt_context_create_from_cl";
  return mrt::guard(kFn, [&] {
    if (!out) return mrt::fail(MRT_INVALID_VALUE, std::string(kFn) + ": out is NULL");
    *out = nullptr;
    if (!context) return mrt::fail(MRT_INVALID_VALUE, std::string(kFn) + ": context is NULL");
    if (!device) return mrt::fail(MRT_INVALID_VALUE, std::string(kFn) + ": device is NULL");
    size_t bytes = 0;
    cl_int err = clGetContextInfo(context, CL_CONTEXT_DEVICES, 0, nullptr, &bytes);
    if (err != CL_SUCCESS)
      return mrt::fail(MRT_INVALID_VALUE, std::string(kFn) + ": context is not a valid cl_context (" +
                                              mrt::cl::cl_error_name(err) + ")");
    std::vector<cl_device_id> devices(bytes / sizeof(cl_device_id));
    mrt::cl::cl_check(clGetContextInfo(context, CL_CONTEXT_DEVICES, bytes, devices.data(), nullptr),
                      "clGetContextInfo(CL_CONTEXT_DEVICES)");
    bool in_context = false;
    for (cl_device_id d : devices) in_context = in_context || d == device;
    if (!in_context)
      return mrt::fail(MRT_INVALID_VALUE, std::string(kFn) + ": device is not one of context's " +
                                              std::to_string(devices.size()) + " devices");
    if (queue) {
      cl_context queue_context = nullptr;
      cl_device_id queue_device = nullptr;
      cl_command_queue_properties props = 0;
      err = clGetCommandQueueInfo(queue, CL_QUEUE_CONTEXT, sizeof(queue_context), &queue_context, nullptr);
      if (err != CL_SUCCESS)
        return mrt::fail(MRT_INVALID_VALUE, std::string(kFn) + ": queue is not a valid cl_command_queue (" +
                                                mrt::cl::cl_error_name(err) + ")");
      mrt::cl::cl_check(clGetCommandQueueInfo(queue, CL_QUEUE_DEVICE, sizeof(queue_device), &queue_device, nullptr),
                        "clGetCommandQueueInfo(CL_QUEUE_DEVICE)");
      mrt::cl::cl_check(clGetCommandQueueInfo(queue, CL_QUEUE_PROPERTIES, sizeof(props), &props, nullptr),
                        "clGetCommandQueueInfo(CL_QUEUE_PROPERTIES)");
      if (queue_context != context)
        return mrt::fail(MRT_INVALID_VALUE, std::string(kFn) + ": queue belongs to another cl_context than context");
      if (queue_device != device)
        return mrt::fail(MRT_INVALID_VALUE, std::string(kFn) + ": queue is on another device than device");
      // The pipeline's commands depend on each other through the queue's order.
      if (props & CL_QUEUE_OUT_OF_ORDER_EXEC_MODE_ENABLE)
        return mrt::fail(MRT_INVALID_VALUE, std::string(kFn) + ": queue is out of order; mrt needs an in-order queue");
    }
    auto ctx = std::make_unique<mrt_context>();
    ctx->runtime = mrt::cl::Runtime::adopt(context, device, queue);
    *out = ctx.release();
    return MRT_SUCCESS;
  });
}

void mrt_context_destroy(mrt_context *ctx) { delete ctx; }

const char *mrt_context_device_name(const mrt_context *ctx) {
  return ctx && ctx->runtime ? ctx->runtime->device_name().c_str() : "";
}

}  // extern "C"
