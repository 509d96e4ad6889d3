// mrt_device_list: the devices mrt_context_create can open, each with the
// "N:M" spec that opens it (before this, they were only listed inside the
// message of a spec that matched none).
#include <algorithm>
#include <cstring>
#include <string>

#include "api/guard.hpp"
#include "api/params.hpp"
#include "cl/device_select.hpp"

namespace {

// `text` into a fixed char field, cut to fit, always NUL-terminated.
template <size_t N>
void copy_name(char (&field)[N], const std::string &text) {
  const size_t n = std::min(text.size(), N - 1);
  std::memcpy(field, text.data(), n);
  field[n] = '\0';
}

mrt_device_kind kind_of(cl_device_type type) {
  if (type & CL_DEVICE_TYPE_GPU) return MRT_DEVICE_KIND_GPU;
  if (type & CL_DEVICE_TYPE_ACCELERATOR) return MRT_DEVICE_KIND_ACCELERATOR;
  if (type & CL_DEVICE_TYPE_CPU) return MRT_DEVICE_KIND_CPU;
  return MRT_DEVICE_KIND_OTHER;
}

}  // namespace

extern "C" mrt_status mrt_device_list_sized(mrt_device_info *out, size_t capacity, size_t *count,
                                            size_t info_size) {
  return mrt::guard("mrt_device_list", [&] {
    if (!count) return mrt::fail(MRT_INVALID_VALUE, "mrt_device_list: count is NULL");
    *count = 0;
    if (!out && capacity > 0) return mrt::fail(MRT_INVALID_VALUE, "mrt_device_list: out is NULL but capacity > 0");
    if (info_size < MRT_DEVICE_INFO_MIN_SIZE || info_size > sizeof(mrt_device_info) || info_size % 4 != 0)
      return mrt::fail(MRT_INVALID_VALUE, "mrt_device_list: info_size " + std::to_string(info_size) +
                                              " is not sizeof(mrt_device_info) of any mrt.h (" +
                                              std::to_string(MRT_DEVICE_INFO_MIN_SIZE) + ".." +
                                              std::to_string(sizeof(mrt_device_info)) + ", a multiple of 4)");
    const std::vector<mrt::cl::DeviceEntry> devices = mrt::cl::list_devices();
    *count = devices.size();
    for (size_t i = 0; i < std::min(capacity, devices.size()); ++i) {
      const mrt::cl::DeviceEntry &e = devices[i];
      mrt_device_info info{};
      copy_name(info.spec, std::to_string(e.platform_index) + ":" + std::to_string(e.device_index));
      copy_name(info.platform, e.platform_name);
      copy_name(info.device, e.device_name);
      info.kind = kind_of(e.type);
      info.platform_index = e.platform_index;
      info.device_index = e.device_index;
      mrt::write_prefix(reinterpret_cast<char *>(out) + i * info_size, info, info_size);
    }
    if (capacity < devices.size())
      return mrt::fail(MRT_CAPACITY_TOO_SMALL, "mrt_device_list: the array holds " + std::to_string(capacity) +
                                                   " but there are " + std::to_string(devices.size()) + " devices");
    return MRT_SUCCESS;
  });
}
