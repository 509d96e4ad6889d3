// Candidate compaction: every score >= threshold becomes a list entry
// (x | y << 16, score | colour << 8). Each work-group counts its candidates,
// reserves its range of the list with ONE global atomic (per-item atomics
// are very slow on CPUs) and writes them after a local prefix sum.
//
// Any number of 1-D groups of MRT_COMPACT_LOCAL items may be launched: the
// num_colors score planes are split into one contiguous chunk per group.
// counter[0] ends as the total found, even beyond capacity, so the host can
// tell that the list saturated; entries past capacity are not written.
// Launch: 1-D, local MRT_COMPACT_LOCAL, counter[0] zeroed beforehand. A few
// pixels per item (8 to 16) keeps the per-group cost small on CPUs.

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
  // Chunks are whole multiples of the group size, so items read side by side.
  uint chunk = (total + groups - 1) / groups;
  chunk = (chunk + MRT_COMPACT_LOCAL - 1) / MRT_COMPACT_LOCAL * MRT_COMPACT_LOCAL;
  uint begin = get_group_id(0) * chunk;
  uint end = mrt_minu(begin + chunk, total);

  // Pass 1: how many candidates each item has.
  uint mine = 0;
  for (uint i = begin + lid; i < end; i += MRT_COMPACT_LOCAL) mine += scores[i] >= threshold;
  scan[lid] = mine;
  barrier(CLK_LOCAL_MEM_FENCE);

  // Inclusive Hillis-Steele scan: log2(MRT_COMPACT_LOCAL) steps.
  for (int off = 1; off < MRT_COMPACT_LOCAL; off <<= 1) {
    uint add = lid >= off ? scan[lid - off] : 0u;
    barrier(CLK_LOCAL_MEM_FENCE);
    scan[lid] += add;
    barrier(CLK_LOCAL_MEM_FENCE);
  }
  if (lid == MRT_COMPACT_LOCAL - 1) {
    uint group_total = scan[lid];
    base = group_total ? atomic_add(counter, group_total) : 0u;
  }
  barrier(CLK_LOCAL_MEM_FENCE);

  // Pass 2: write this item's candidates at its offset in the group's range.
  uint at = base + scan[lid] - mine;
  if (mine == 0 || at >= capacity) return;
  for (uint i = begin + lid; i < end; i += MRT_COMPACT_LOCAL) {
    uint s = scores[i];
    if (s >= (uint)threshold) {
      if (at >= capacity) break;
      uint c = i / plane;
      uint p = i - c * plane;
      uint y = p / (uint)width;
      uint x = p - y * (uint)width;
      list[at] = (uint2)(x | (y << 16), s | (c << 8));
      ++at;
    }
  }
}
