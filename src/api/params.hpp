// Defaults and validation of mrt_params, and what they mean for the device
// pipeline. One place, so the header's documented defaults and the checks
// cannot drift apart.
#pragma once

#include <cstring>
#include <string>
#include <vector>

#include "decode/pose_decoder.hpp"
#include "detect/detection_config.hpp"
#include "mrt/mrt.h"

namespace mrt {

// MRT_SUCCESS, or the status and a message naming the bad field.
mrt_status validate_params(const mrt_params &p, std::string &message);

// The caller's params as this library's struct: the fields within the
// caller's struct_size copied, the rest at their defaults; the struct
// sizes checked (MRT_INVALID_PARAMETER naming the field). The other fields
// are not validated here (validate_params).
mrt_status read_params(const mrt_params &caller, mrt_params &out, std::string &message);

// Writes the first `size` bytes of `value` to `dst`: a caller compiled
// against an older header gets the fields its struct has (its size was
// checked by read_params against sizeof(T)).
template <typename T>
void write_prefix(void *dst, const T &value, size_t size);

// Resolved values of the "0 = automatic" fields.
int effective_stride(const mrt_params &p);
int effective_vote_threshold(const mrt_params &p);
float effective_cluster_distance(const mrt_params &p);
// The ring radii reported (0 when radius_px is 0 and the field is too).
float effective_radius_min(const mrt_params &p);
float effective_radius_max(const mrt_params &p);

// radius_px must be set (not 0) for these.
detect::DetectionConfig detection_config(const mrt_params &p);
decode::DecoderConfig decoder_config(const mrt_params &p);

// The radii a tracker with radius_px = 0 tries on a frame to find its
// markers' size: a geometric series whose default ranges (0.8 .. 1.2 x)
// overlap, within radius_min_px .. radius_max_px where those are set.
std::vector<float> radius_search_steps(const mrt_params &p);

template <typename T>
void write_prefix(void *dst, const T &value, size_t size) {
  std::memcpy(dst, &value, size < sizeof(T) ? size : sizeof(T));
}

}  // namespace mrt
