// OpenCL error checking: every failing CL call becomes a ClError carrying the
// CL code, so the C boundary can hand the same code back as an mrt_status.
#pragma once

#include <CL/cl.h>

#include <stdexcept>
#include <string>

namespace mrt::cl {

// "CL_INVALID_VALUE" etc.; "CL error N" for codes it does not know.
std::string cl_error_name(cl_int code);

class ClError : public std::runtime_error {
 public:
  ClError(cl_int code, const std::string &what)
      : std::runtime_error(what + ": " + cl_error_name(code)), code_(code) {}
  cl_int code() const { return code_; }

 private:
  cl_int code_;
};

inline void cl_check(cl_int code, const char *what) {
  if (code != CL_SUCCESS) throw ClError(code, what);
}

}  // namespace mrt::cl
