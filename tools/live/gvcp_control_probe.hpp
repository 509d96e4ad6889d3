// Whether another application holds a GigE Vision camera's control
// channel, asked before aravis opens it: aravis opens such a camera anyway
// after seconds of retries (and as long again to let go of it), and every
// write then times out. One GVCP READREG of the Control Channel Privilege
// register (CCP, 0x0A00), which any application may read.
#pragma once

#include <string>

namespace mrt::live {

enum class ControlState { kFree, kHeld, kNoAnswer };

// address: the camera's IPv4 address as text; waits at most timeout_ms.
ControlState probe_control(const std::string& address, int timeout_ms = 300);

}  // namespace mrt::live
