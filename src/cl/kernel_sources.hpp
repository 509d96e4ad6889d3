// The kernel program source, embedded at build time by scripts/embed_kernels.py
// from the files listed in kernels/meson.build.
#pragma once

#include <cstddef>
#include <cstdint>

namespace mrt::kernels {
extern const char kSource[];        // NUL-terminated
extern const std::size_t kSourceSize;  // without the NUL
extern const std::uint64_t kSourceHash;  // FNV-1a 64 of the source
}  // namespace mrt::kernels
