// mrt_device_list (issue 14, item 4): every device, each with the spec that
// opens it; the capacity protocol of the other list calls; an older
// header's smaller element.
#include <cstddef>
#include <cstring>
#include <string>
#include <vector>

#include "api_fixture.hpp"

using namespace mrt_test;

TEST_CASE("mrt_device_list: every device with a spec that opens it", "[devices]") {
  size_t n = 99;
  CHECK(mrt_device_list(nullptr, 0, nullptr) == MRT_INVALID_VALUE);
  CHECK(mrt_device_list(nullptr, 3, &n) == MRT_INVALID_VALUE);
  CHECK(std::string(mrt_last_error()).find("out is NULL") != std::string::npos);
  const mrt_status asked = mrt_device_list(nullptr, 0, &n);
  REQUIRE(n >= 1);  // this machine has PoCL
  CHECK(asked == MRT_CAPACITY_TOO_SMALL);
  std::vector<mrt_device_info> devices(n + 1);
  devices[n].spec[0] = 'Z';
  REQUIRE(mrt_device_list(devices.data(), devices.size(), &n) == MRT_SUCCESS);
  CHECK(std::string(mrt_last_error()).empty());
  CHECK(devices[n].spec[0] == 'Z');  // nothing past *count
  bool pocl = false;
  for (size_t i = 0; i < n; ++i) {
    const mrt_device_info &d = devices[i];
    INFO(d.spec << " " << d.platform << " / " << d.device);
    CHECK(std::string(d.spec) == std::to_string(d.platform_index) + ":" + std::to_string(d.device_index));
    CHECK(std::strlen(d.device) > 0);
    CHECK((d.kind >= MRT_DEVICE_KIND_OTHER && d.kind <= MRT_DEVICE_KIND_ACCELERATOR));
    if (std::string(d.platform).find("Portable Computing Language") == std::string::npos) continue;
    pocl = true;
    CHECK(d.kind == MRT_DEVICE_KIND_CPU);
    // The spec opens the device the list names.
    mrt_context *c = nullptr;
    REQUIRE(mrt_context_create(d.spec, &c) == MRT_SUCCESS);
    CHECK(std::string(mrt_context_device_name(c)) == std::string(d.platform) + " / " + d.device);
    mrt_context_destroy(c);
  }
  CHECK(pocl);
  // Too small an array: the first ones, and how many there are.
  if (n > 1) {
    size_t m = 0;
    CHECK(mrt_device_list(devices.data(), 1, &m) == MRT_CAPACITY_TOO_SMALL);
    CHECK(m == n);
  }
}

TEST_CASE("mrt_device_list_sized: an older header's element, and sizes no header has", "[devices][abi]") {
  // An mrt_device_info of an older header: spec and platform only.
  constexpr size_t kOld = offsetof(mrt_device_info, device);
  size_t n = 0;
  (void)mrt_device_list(nullptr, 0, &n);
  REQUIRE(n >= 1);
  std::vector<unsigned char> raw((n + 1) * kOld, 0xAA);
  REQUIRE(mrt_device_list_sized(reinterpret_cast<mrt_device_info *>(raw.data()), n, &n, kOld) == MRT_SUCCESS);
  std::vector<mrt_device_info> now(n);
  REQUIRE(mrt_device_list(now.data(), n, &n) == MRT_SUCCESS);
  for (size_t i = 0; i < n; ++i) {
    CHECK(std::string(reinterpret_cast<const char *>(&raw[i * kOld])) == now[i].spec);
    CHECK(std::string(reinterpret_cast<const char *>(&raw[i * kOld + offsetof(mrt_device_info, platform)])) ==
          now[i].platform);
  }
  for (size_t b = n * kOld; b < raw.size(); ++b) REQUIRE(raw[b] == 0xAA);
  for (const size_t bad : {size_t(0), size_t(MRT_DEVICE_INFO_MIN_SIZE - 4), sizeof(mrt_device_info) + 4, kOld + 2}) {
    CHECK(mrt_device_list_sized(now.data(), n, &n, bad) == MRT_INVALID_VALUE);
    CHECK(std::string(mrt_last_error()).find("info_size") != std::string::npos);
  }
}
