#include "track/id_vote.hpp"

#include <cmath>

namespace mrt::track {

double IdVote::keep_over(double dt, const IdVoteRules &rules) { return std::exp(-dt / rules.memory_s); }

void IdVote::decay(double keep) {
  for (Entry &e : entries_) e.support *= keep;
}

double IdVote::support(int id) const {
  if (id == kUnknown) return 0;
  for (const Entry &e : entries_)
    if (e.id == id) return e.support;
  return 0;
}

int IdVote::runner_up(int except, double min_support, double &support_out) const {
  int best = kUnknown;
  support_out = 0;
  for (const Entry &e : entries_)
    if (e.id != kUnknown && e.id != except && e.support >= min_support && e.support > support_out) {
      best = e.id;
      support_out = e.support;
    }
  return best;
}

void IdVote::add(int id, double confidence, const IdVoteRules &rules) {
  if (id == kUnknown) return;
  // The usual read, the held ID again: it gains support, and no challenger
  // gains, so the election below could not change the held ID.
  if (id == held_) {
    for (Entry &e : entries_)
      if (e.id == id) {
        e.support += confidence;
        return;
      }
  }
  Entry *slot = nullptr;
  for (Entry &e : entries_)
    if (e.id == id) slot = &e;
  if (!slot) {
    // A new ID takes a free entry, else the weakest one that is not held.
    for (Entry &e : entries_)
      if (!(held_ != kUnknown && e.id == held_) && (!slot || e.support < slot->support)) slot = &e;
    slot->id = id;
    slot->support = 0;
  }
  slot->support += confidence;
  // Re-elect: the strongest ID, if it may replace the held one.
  const Entry *best = &entries_[0];
  for (const Entry &e : entries_)
    if (e.support > best->support) best = &e;
  if (best->id == held_ || best->support < rules.min_support) return;
  if (held_ == kUnknown || best->support >= rules.switch_ratio * support(held_)) held_ = best->id;
}

}  // namespace mrt::track
