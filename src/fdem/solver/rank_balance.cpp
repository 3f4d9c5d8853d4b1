#include "fdem/solver/rank_balance.hpp"

#include <algorithm>

namespace fdem {

void RankBalance::observe(const std::vector<double>& seconds, const DomainSplit& split) {
  for (std::size_t r = 0; r < samples_.size(); ++r) {
    const std::size_t elements = split.loads[r].computed_elements;
    if (elements > 0 && seconds[r] > 0) samples_[r].push_back(seconds[r] / double(elements));
  }
}

double RankBalance::slowest_of(const std::vector<std::size_t>& elements) const {
  double worst = 0;
  for (std::size_t r = 0; r < cost_.size(); ++r)
    worst = std::max(worst, cost_[r] * double(elements[r]));
  return worst;
}

double RankBalance::slowest(const ElementSet& set, const std::vector<int>& part_owner) const {
  return slowest_of(owned_element_counts(set, part_owner, int(cost_.size())));
}

std::vector<int> RankBalance::look(const ElementSet& set, const DomainSplit& split,
                                   double move_seconds, std::size_t steps,
                                   std::size_t total_steps) {
  for (std::size_t r = 0; r < samples_.size(); ++r) {
    std::vector<double>& s = samples_[r];
    if (s.empty()) continue;
    const auto middle = s.begin() + std::ptrdiff_t(s.size() / 2);
    std::nth_element(s.begin(), middle, s.end());
    cost_[r] = *middle;
    s.clear();
  }
  // The last move judged by what the ranks measured since: back to the
  // split before it unless the slowest pass got shorter by at least half
  // the least gain (the cost model does not hold where the costs change
  // with the shares: a small share's pass overhead, its threads'
  // barriers). A move back is judged no further.
  const double now = measured_slowest(split);
  std::vector<int> owner;
  if (!moved_from_.empty() && moved_from_ != split.part_owner &&
      now > (1.0 - 0.5 * kBalanceMinGain) * before_move_) {
    owner.swap(moved_from_);
  } else {
    moved_from_.clear();
    owner = paying_move(set, split, move_seconds, total_steps > steps ? total_steps - steps : 0);
    if (!owner.empty()) {
      moved_from_ = split.part_owner;
      before_move_ = now;
    }
  }
  wait_ = owner.empty() ? std::max(kBalanceEvery, wait_ / 2) : 2 * wait_;
  next_look_ = steps + wait_;
  return owner;
}

double RankBalance::measured_slowest(const DomainSplit& split) const {
  std::vector<std::size_t> computed;
  for (const RankLoad& load : split.loads) computed.push_back(load.computed_elements);
  return slowest_of(computed);
}

std::vector<int> RankBalance::paying_move(const ElementSet& set, const DomainSplit& split,
                                          double move_seconds, std::size_t steps_left) const {
  if (!moves() || std::find(cost_.begin(), cost_.end(), 0.0) != cost_.end()) return {};
  std::vector<double> speeds;
  for (const double c : cost_) speeds.push_back(1.0 / c);
  std::vector<int> owner = part_owners_by_speed(split.part_cost, speeds);
  if (owner == split.part_owner) return {};
  const double now = slowest(set, split.part_owner);
  const double saved = now - slowest(set, owner);
  if (saved < kBalanceMinGain * now || saved * double(steps_left) <= 2.0 * move_seconds) return {};
  return owner;
}

}  // namespace fdem
