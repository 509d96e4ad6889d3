// Candidate compaction: every score >= threshold becomes a list entry
// (x | y << 16, score | colour << 8). Each work-group counts its candidates,
// reserves its range of the list with ONE global atomic (per-item atomics
// are very slow on CPUs) and writes them after a local prefix sum.
//
// Any number of 1-D groups of MRT_COMPACT_LOCAL items may be launched: the
// num_colors score planes are split into one contiguous chunk per group.
// counter[0] ends as the total found, even beyond capacity, so the host can
// tell that the list saturated; entries past capacity are not written.
// Launch: 1-D, local MRT_COMPACT_LOCAL, counter[0] zeroed beforehand. Items
// read runs of MRT_PIXEL_VEC scores as one vector, so a few hundred pixels
// per item (DeviceTuning::compact_item_pixels) keep the per-group cost (the
// scan) small on CPUs.

__kernel __attribute__((reqd_work_group_size(MRT_COMPACT_LOCAL, 1, 1)))
void compact_candidates(__global const uchar* scores, int width, int height, int num_colors,
                        int threshold, uint capacity, __global uint* counter,
                        __global uint2* list) {
  __local uint scan[MRT_COMPACT_LOCAL];
  __local uint base;

  int lid = get_local_id(0);
  uint plane = (uint)width * (uint)height;
  uint total = plane * (uint)num_colors;
  uint groups = get_num_groups(0);
  // Chunks are whole multiples of the group's span (one vector per item), so
  // items read side by side and every vector is aligned (buffers start at
  // CL_DEVICE_MEM_BASE_ADDR_ALIGN).
  const uint span = MRT_COMPACT_LOCAL * MRT_PIXEL_VEC;
  uint chunk = (total + groups - 1) / groups;
  chunk = (chunk + span - 1) / span * span;
  uint begin = get_group_id(0) * chunk;
  uint end = mrt_minu(begin + chunk, total);

  // Pass 1: how many candidates each item has.
  uint mine = 0;
  for (uint i = begin + lid * MRT_PIXEL_VEC; i < end; i += span) {
    if (i + MRT_PIXEL_VEC <= end) {
      // Most runs are floor (no score passes): a cheap any() skips the sum.
      mrt_vuchar pass = mrt_passes(*(__global const mrt_vuchar*)(scores + i), threshold);
      if (mrt_any_vuchar(pass)) mine += mrt_sum_lanes(pass);
    } else {
      for (uint j = i; j < end; ++j) mine += (int)scores[j] >= threshold;
    }
  }
  uint at = mrt_group_reserve(scan, &base, lid, MRT_COMPACT_LOCAL, mine, counter);

  // Pass 2: write this item's candidates at its offset in the group's range.
  if (mine == 0 || at >= capacity) return;
  for (uint i = begin + lid * MRT_PIXEL_VEC; i < end; i += span) {
    uint n = mrt_minu(MRT_PIXEL_VEC, end - i);
    if (n == MRT_PIXEL_VEC &&
        mrt_sum_lanes(mrt_passes(*(__global const mrt_vuchar*)(scores + i), threshold)) == 0)
      continue;
    for (uint j = i; j < i + n; ++j) {
      uint s = scores[j];
      if ((int)s >= threshold) {
        if (at >= capacity) return;
        uint c = j / plane;
        uint p = j - c * plane;
        uint y = p / (uint)width;
        uint x = p - y * (uint)width;
        list[at] = (uint2)(x | (y << 16), s | (c << 8));
        ++at;
      }
    }
  }
}
