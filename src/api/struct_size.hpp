// The check of a struct size field (mrt_params.struct_size, pose_size, ...,
// mrt_filter_params'): the caller's sizeof of an older or the same header,
// so at least the fields every version has had, at most this library's
// struct, and whole 4-byte fields.
#pragma once

#include <cstddef>
#include <string>

namespace mrt {

// "" when size fits, else the message naming `field`; `defaults_call` is
// the call that sets it (mrt_params_default(), ...).
inline std::string struct_size_problem(const char *field, size_t size, size_t min, size_t own,
                                       const char *defaults_call) {
  if (size >= min && size <= own && size % 4 == 0) return {};
  return std::string(field) + " is " + std::to_string(size) +
         ": it must be sizeof of the struct in the mrt.h the program was compiled with, " + std::to_string(min) +
         ".." + std::to_string(own) + " bytes and a multiple of 4, as " + defaults_call + " sets it" +
         (size > own ? " (was the program compiled against a newer mrt.h than this library?)" : "");
}

}  // namespace mrt
