// The C boundary: runs a body and turns every C++ exception into a status and
// a last-error message, so no exception ever reaches a C caller.
#pragma once

#include <new>
#include <string>

#include "api/error_state.hpp"
#include "cl/cl_check.hpp"
#include "cl/runtime.hpp"

namespace mrt {

// The mrt_status for an OpenCL error code: the same value where mrt has it.
mrt_status status_from_cl(cl_int code);

template <typename Body>
mrt_status guard(const char *function, Body &&body) noexcept {
  try {
    mrt_status s = body();
    if (s == MRT_SUCCESS) clear_error();
    return s;
  } catch (const cl::DeviceNotFound &e) {
    return fail(MRT_DEVICE_NOT_FOUND, std::string(function) + ": " + e.what());
  } catch (const cl::FileError &e) {
    return fail(MRT_IO_ERROR, std::string(function) + ": " + e.what());
  } catch (const cl::BuildFailure &e) {
    return fail(MRT_BUILD_PROGRAM_FAILURE, std::string(function) + ": " + e.what());
  } catch (const cl::ClError &e) {
    return fail(status_from_cl(e.code()), std::string(function) + ": " + e.what());
  } catch (const std::bad_alloc &) {
    return fail(MRT_OUT_OF_HOST_MEMORY, std::string(function) + ": out of host memory");
  } catch (const std::exception &e) {
    return fail(MRT_INTERNAL_ERROR, std::string(function) + ": " + e.what());
  } catch (...) {
    return fail(MRT_INTERNAL_ERROR, std::string(function) + ": unknown exception");
  }
}

}  // namespace mrt
