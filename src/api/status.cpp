// Status strings, the thread-local last-error message and version calls.
#include <string>

#include "api/enum_value.hpp"
#include "api/error_state.hpp"
#include "mrt/mrt.h"

namespace mrt {
namespace {
thread_local std::string last_error_message;
}

mrt_status fail(mrt_status status, const std::string &msg) {
  last_error_message = msg;
  return status;
}

void clear_error() { last_error_message.clear(); }

}  // namespace mrt

extern "C" {

const char *mrt_status_string(mrt_status status) {
  // Read as an int (api/enum_value.hpp): a C caller may pass any int.
  switch (mrt::enum_value(status)) {
    case MRT_SUCCESS: return "MRT_SUCCESS: success";
    case MRT_DEVICE_NOT_FOUND: return "MRT_DEVICE_NOT_FOUND: no OpenCL device matched the spec";
    case MRT_DEVICE_NOT_AVAILABLE: return "MRT_DEVICE_NOT_AVAILABLE: the OpenCL device is not available";
    case MRT_OUT_OF_RESOURCES: return "MRT_OUT_OF_RESOURCES: the device ran out of resources";
    case MRT_OUT_OF_HOST_MEMORY: return "MRT_OUT_OF_HOST_MEMORY: out of host memory";
    case MRT_BUILD_PROGRAM_FAILURE: return "MRT_BUILD_PROGRAM_FAILURE: the kernels failed to build";
    case MRT_INVALID_VALUE: return "MRT_INVALID_VALUE: a NULL pointer or an invalid argument";
    case MRT_INVALID_BINARY: return "MRT_INVALID_BINARY: the program binary does not fit this device or source";
    case MRT_INVALID_BUFFER_SIZE:
      return "MRT_INVALID_BUFFER_SIZE: the buffer is smaller than the frame (stride * (height - 1) + width bytes)";
    case MRT_OPENCL_ERROR: return "MRT_OPENCL_ERROR: an OpenCL call failed";
    case MRT_INVALID_DIMENSIONS: return "MRT_INVALID_DIMENSIONS: width, height or stride are invalid";
    case MRT_INVALID_BAYER_PATTERN: return "MRT_INVALID_BAYER_PATTERN: unknown Bayer pattern";
    case MRT_INVALID_PARAMETER: return "MRT_INVALID_PARAMETER: a tracker parameter is out of range";
    case MRT_CAPACITY_TOO_SMALL: return "MRT_CAPACITY_TOO_SMALL: the pose array is too small";
    case MRT_IO_ERROR: return "MRT_IO_ERROR: a file could not be read or written";
    case MRT_INTERNAL_ERROR: return "MRT_INTERNAL_ERROR: internal error in mrt";
    case MRT_PIPELINE_EMPTY: return "MRT_PIPELINE_EMPTY: no submitted frame is waiting to be collected";
    case MRT_PIPELINE_FULL: return "MRT_PIPELINE_FULL: MRT_PIPELINE_DEPTH frames are in flight: collect one first";
    case MRT_FRAMES_IN_FLIGHT:
      return "MRT_FRAMES_IN_FLIGHT: submitted frames are not yet collected: collect them before a one-frame call";
  }
  return "unknown mrt_status";
}

const char *mrt_last_error(void) { return mrt::last_error_message.c_str(); }

const char *mrt_reject_reason_name(mrt_reject_reason reason) {
  // Read as an int (api/enum_value.hpp): a C caller may pass any int.
  switch (mrt::enum_value(reason)) {
    case MRT_REJECT_NO_RING: return "no ring";
    case MRT_REJECT_RING_FAINT: return "ring too faint";
    case MRT_REJECT_RING_OUTSIDE: return "ring outside the frame";
    case MRT_REJECT_RING_BROKEN: return "ring broken";
    case MRT_REJECT_RADIUS: return "radius out of range";
    case MRT_REJECT_RING_WIDTH: return "ring width off";
    case MRT_REJECT_RING_SHAPE: return "ring shape off";
    case MRT_REJECT_DISC_COLOURED: return "disc coloured";
    case MRT_REJECT_NO_CONTRAST: return "no contrast";
    case MRT_REJECT_NOT_A_MARKER: return "not a marker";
    case MRT_REJECT_DUPLICATE: return "duplicate";
    case MRT_REJECT_OTHER: return "other";
  }
  return nullptr;
}

void mrt_version(int *major, int *minor, int *patch) {
  if (major) *major = MRT_VERSION_MAJOR;
  if (minor) *minor = MRT_VERSION_MINOR;
  if (patch) *patch = MRT_VERSION_PATCH;
}

const char *mrt_version_string(void) { return MRT_VERSION_STRING; }

}  // extern "C"
