#include "cl/device_select.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <sstream>

#include "cl/runtime.hpp"

namespace mrt::cl {

std::string device_info_string(cl_device_id d, cl_device_info what) {
  size_t n = 0;
  if (clGetDeviceInfo(d, what, 0, nullptr, &n) != CL_SUCCESS || n == 0) return {};
  std::string s(n, '\0');
  if (clGetDeviceInfo(d, what, n, s.data(), nullptr) != CL_SUCCESS) return {};
  s.resize(s.find('\0') == std::string::npos ? n : s.find('\0'));
  return s;
}

std::string platform_info_string(cl_platform_id p, cl_platform_info what) {
  size_t n = 0;
  if (clGetPlatformInfo(p, what, 0, nullptr, &n) != CL_SUCCESS || n == 0) return {};
  std::string s(n, '\0');
  if (clGetPlatformInfo(p, what, n, s.data(), nullptr) != CL_SUCCESS) return {};
  s.resize(s.find('\0') == std::string::npos ? n : s.find('\0'));
  return s;
}

std::vector<DeviceEntry> list_devices() {
  std::vector<DeviceEntry> out;
  cl_uint np = 0;
  if (clGetPlatformIDs(0, nullptr, &np) != CL_SUCCESS || np == 0) return out;
  std::vector<cl_platform_id> platforms(np);
  clGetPlatformIDs(np, platforms.data(), nullptr);
  for (cl_uint p = 0; p < np; ++p) {
    cl_uint nd = 0;
    if (clGetDeviceIDs(platforms[p], CL_DEVICE_TYPE_ALL, 0, nullptr, &nd) != CL_SUCCESS) continue;
    std::vector<cl_device_id> devices(nd);
    clGetDeviceIDs(platforms[p], CL_DEVICE_TYPE_ALL, nd, devices.data(), nullptr);
    for (cl_uint d = 0; d < nd; ++d) {
      DeviceEntry e{platforms[p], devices[d], static_cast<int>(p), static_cast<int>(d),
                    platform_info_string(platforms[p], CL_PLATFORM_NAME),
                    device_info_string(devices[d], CL_DEVICE_NAME), 0};
      clGetDeviceInfo(devices[d], CL_DEVICE_TYPE, sizeof(e.type), &e.type, nullptr);
      out.push_back(e);
    }
  }
  return out;
}

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

const char *type_name(cl_device_type t) {
  if (t & CL_DEVICE_TYPE_GPU) return "GPU";
  if (t & CL_DEVICE_TYPE_CPU) return "CPU";
  if (t & CL_DEVICE_TYPE_ACCELERATOR) return "accelerator";
  return "other";
}

// "N" or "N:M" -> indices; false when spec is not of that form.
bool parse_indices(const std::string &spec, int &p, int &d) {
  size_t colon = spec.find(':');
  std::string a = spec.substr(0, colon);
  std::string b = colon == std::string::npos ? "0" : spec.substr(colon + 1);
  auto digits = [](const std::string &s) {
    return !s.empty() && s.size() < 4 &&
           std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
  };
  if (!digits(a) || !digits(b)) return false;
  p = std::atoi(a.c_str());
  d = std::atoi(b.c_str());
  return true;
}

}  // namespace

std::string describe_devices(const std::vector<DeviceEntry> &devices) {
  std::ostringstream o;
  if (devices.empty()) o << "  (no OpenCL platform found: is an ICD such as pocl-opencl-icd installed?)\n";
  for (const auto &e : devices)
    o << "  " << e.platform_index << ":" << e.device_index << "  " << e.platform_name << " / "
      << e.device_name << " (" << type_name(e.type) << ")\n";
  return o.str();
}

DeviceEntry select_device(const std::string &spec_in) {
  const std::vector<DeviceEntry> all = list_devices();
  const std::string spec = lower(spec_in);
  auto first_of_type = [&](cl_device_type t) -> const DeviceEntry * {
    for (const auto &e : all)
      if (e.type & t) return &e;
    return nullptr;
  };
  const DeviceEntry *found = nullptr;
  int pi = 0, di = 0;
  if (spec.empty()) {
    found = first_of_type(CL_DEVICE_TYPE_GPU);
    if (!found && !all.empty()) found = &all.front();
  } else if (spec == "gpu") {
    found = first_of_type(CL_DEVICE_TYPE_GPU);
  } else if (spec == "cpu") {
    found = first_of_type(CL_DEVICE_TYPE_CPU);
  } else if (spec == "accelerator" || spec == "fpga") {
    found = first_of_type(CL_DEVICE_TYPE_ACCELERATOR);
  } else if (parse_indices(spec, pi, di)) {
    for (const auto &e : all)
      if (e.platform_index == pi && e.device_index == di) found = &e;
  } else {
    // "pocl" matches "Portable Computing Language" too, the name PoCL gives.
    for (const auto &e : all) {
      std::string names = lower(e.platform_name + " / " + e.device_name);
      if (spec == "pocl" && names.find("portable computing language") != std::string::npos) names += " pocl";
      if (names.find(spec) != std::string::npos) {
        found = &e;
        break;
      }
    }
  }
  if (!found)
    throw DeviceNotFound("no OpenCL device matches '" + spec_in + "'; found:\n" + describe_devices(all));
  return *found;
}

}  // namespace mrt::cl
