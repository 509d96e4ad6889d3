// Picks an OpenCL platform/device from the short spec of mrt_context_create.
#pragma once

#include <CL/cl.h>

#include <string>
#include <vector>

namespace mrt::cl {

struct DeviceEntry {
  cl_platform_id platform;
  cl_device_id device;
  int platform_index, device_index;
  std::string platform_name, device_name;
  cl_device_type type;
};

// Every device of every platform, in enumeration order.
std::vector<DeviceEntry> list_devices();

// Text of a device's string property ("" when unknown).
std::string device_info_string(cl_device_id d, cl_device_info what);
std::string platform_info_string(cl_platform_id p, cl_platform_info what);

// The device the spec names (see mrt.h); spec must not be a file path.
// Throws DeviceNotFound with the list of what was found.
DeviceEntry select_device(const std::string &spec);

// "  0:0  Portable Computing Language / pthread-... (CPU)" lines.
std::string describe_devices(const std::vector<DeviceEntry> &devices);

}  // namespace mrt::cl
