// The value a C caller stored in an enum field, read as the int it is: C lets
// any int live there, and loading an out-of-range value as the C++ enum type
// is undefined (UBSan's -fsanitize=enum reports it).
#pragma once

#include <cstring>

namespace mrt {

template <typename Enum>
int enum_value(const Enum &e) {
  static_assert(sizeof(Enum) == sizeof(int), "mrt enums are int-sized");
  int v;
  std::memcpy(&v, &e, sizeof v);
  return v;
}

}  // namespace mrt
