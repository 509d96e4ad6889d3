// Bayer pattern names <-> enum, shared by the API, the tools and the tests.
#include <cctype>
#include <cstring>

#include "api/enum_value.hpp"
#include "api/error_state.hpp"
#include "mrt/mrt.h"

namespace {
const char *const kNames[] = {"GRBG", "RGGB", "BGGR", "GBRG"};
}

extern "C" {

mrt_status mrt_bayer_parse(const char *name, mrt_bayer *out) {
  if (!name || !out) return mrt::fail(MRT_INVALID_VALUE, "mrt_bayer_parse: NULL argument");
  for (int i = 0; i < 4; ++i) {
    bool same = std::strlen(name) == 4;
    for (int c = 0; same && c < 4; ++c)
      same = std::toupper(static_cast<unsigned char>(name[c])) == kNames[i][c];
    if (same) {
      *out = static_cast<mrt_bayer>(i);
      mrt::clear_error();  // a call that returns a status clears the last error on success (mrt.h)
      return MRT_SUCCESS;
    }
  }
  return mrt::fail(MRT_INVALID_BAYER_PATTERN,
                   std::string("unknown Bayer pattern '") + name + "' (use GRBG, RGGB, BGGR or GBRG)");
}

const char *mrt_bayer_name(mrt_bayer bayer) {
  const int i = mrt::enum_value(bayer);  // any int a C caller passed
  return (i >= 0 && i < 4) ? kNames[i] : nullptr;
}

}  // extern "C"
