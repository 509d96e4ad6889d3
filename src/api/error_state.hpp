// Thread-local detail message behind mrt_last_error(), and the one place that
// turns a C++ exception into a status at the C boundary.
#pragma once

#include <string>

#include "mrt/mrt.h"

namespace mrt {

// Remembers msg as this thread's last error and returns status.
mrt_status fail(mrt_status status, const std::string &msg);
// Clears this thread's last error (called on success paths that want it).
void clear_error();

}  // namespace mrt
