// The compiler's log of a program build, for error messages.
#pragma once

#include <CL/cl.h>

#include <string>

namespace mrt::cl {

// Trailing NULs and newlines trimmed; "" when the driver keeps none.
std::string build_log(cl_program program, cl_device_id device);

}  // namespace mrt::cl
