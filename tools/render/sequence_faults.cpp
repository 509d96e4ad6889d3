#include "sequence_faults.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "rng.hpp"

namespace mrt::render {
namespace {

// The first `take` of a seed-shuffled list of the free slots (frame, robot).
std::vector<std::pair<long, int>> draw_slots(const std::vector<std::vector<bool>>& taken, long take, Rng& rng) {
  std::vector<std::pair<long, int>> free_slots;
  for (long f = 0; f < static_cast<long>(taken.size()); ++f)
    for (int i = 0; i < static_cast<int>(taken[f].size()); ++i)
      if (!taken[f][i]) free_slots.emplace_back(f, i);
  for (size_t k = free_slots.size(); k-- > 1;)
    std::swap(free_slots[k], free_slots[static_cast<size_t>(rng.uniform() * static_cast<double>(k + 1))]);
  free_slots.resize(std::min<size_t>(free_slots.size(), static_cast<size_t>(take)));
  return free_slots;
}

}  // namespace

FaultPlan plan_faults(const SequenceSpec& spec, const std::vector<int>& truth_ids) {
  validate_sequence(spec);
  const int n = static_cast<int>(truth_ids.size());
  const long frames = spec.frames;
  FaultPlan plan;
  plan.hidden.assign(frames, std::vector<bool>(n, false));
  plan.printed_id.assign(frames, std::vector<int>(n, -1));

  for (const HiddenSpan& h : spec.hidden_spans) {
    const auto it = std::find(truth_ids.begin(), truth_ids.end(), h.id);
    if (it == truth_ids.end())
      throw std::invalid_argument("sequence: hidden span names ID " + std::to_string(h.id) +
                                  ", which no robot of this run has");
    for (long f = h.from; f <= h.to; ++f) plan.hidden[f][it - truth_ids.begin()] = true;
  }
  const double slots = static_cast<double>(frames) * n;
  Rng rng = Rng::stream(spec.seed, 0xF4017ull);
  for (const auto& [f, i] : draw_slots(plan.hidden, std::lround(spec.hide_fraction * slots), rng))
    plan.hidden[f][i] = true;

  std::set<int> worn[2];  // 6-bit codes per ring colour
  for (int id : truth_ids) worn[id >= 64 ? 1 : 0].insert(id & 63);
  for (const auto& [f, i] : draw_slots(plan.hidden, std::lround(spec.misprint_fraction * slots), rng)) {
    const int code = truth_ids[i] & 63, colour = truth_ids[i] >= 64 ? 1 : 0;
    std::vector<int> cells;
    for (int b = 0; b < 6; ++b)
      if (!worn[colour].count(code ^ (1 << b))) cells.push_back(b);
    if (cells.empty())
      for (int b = 0; b < 6; ++b) cells.push_back(b);
    plan.printed_id[f][i] = code ^ (1 << cells[rng.below(static_cast<int>(cells.size()))]);
  }
  for (long f = 0; f < frames; ++f)
    for (int i = 0; i < n; ++i) {
      plan.hidden_slots += plan.hidden[f][i];
      plan.misprinted_slots += plan.printed_id[f][i] >= 0;
    }
  return plan;
}

}  // namespace mrt::render
