// Defaults and validation of mrt_params, and what they mean for the device
// pipeline. One place, so the header's documented defaults and the checks
// cannot drift apart.
#pragma once

#include <string>

#include "detect/detection_config.hpp"
#include "mrt/mrt.h"

namespace mrt {

// MRT_SUCCESS, or the status and a message naming the bad field.
mrt_status validate_params(const mrt_params &p, std::string &message);

// Resolved values of the "0 = automatic" fields.
int effective_stride(const mrt_params &p);
int effective_vote_threshold(const mrt_params &p);
float effective_cluster_distance(const mrt_params &p);

detect::DetectionConfig detection_config(const mrt_params &p);

}  // namespace mrt
