#include "fdem/core/work_split.hpp"

#include <algorithm>
#include <cmath>

namespace fdem {

namespace {

/// Weight of the newest measurement in a member's smoothed cost: about the
/// last 8 passes count.
constexpr double kSmoothing = 1.0 / 8.0;

}  // namespace

void WorkSplit::split_among(int members) {
  if (int(seconds_.size()) == members) return;
  begin_.resize(std::size_t(members) + 1);
  for (int m = 0; m <= members; ++m) begin_[m] = m * units_ / members;
  seconds_.assign(std::size_t(members), 0.0);
  cost_.assign(std::size_t(members), 0.0);
}

void WorkSplit::rebalance(const std::vector<double>& seconds) {
  const int members = int(cost_.size());
  for (int m = 0; m < members; ++m) {
    const long n = begin_[m + 1] - begin_[m];
    if (n == 0 || !(seconds[m] > 0)) continue;
    double cost = seconds[m] / double(n);
    if (cost_[m] == 0) {
      cost_[m] = cost;
      continue;
    }
    // One interrupted pass (a host tick, a page fault) moves the cost by
    // at most a factor of two before smoothing.
    cost = std::clamp(cost, 0.5 * cost_[m], 2.0 * cost_[m]);
    cost_[m] += kSmoothing * (cost - cost_[m]);
  }
  if (std::find(cost_.begin(), cost_.end(), 0.0) != cost_.end()) return;

  // Member m should get a share of the units proportional to its speed
  // 1 / cost, so that all take the same time. A boundary moves only when its
  // target is a whole unit away, and every member keeps at least one unit.
  double total_speed = 0;
  for (double c : cost_) total_speed += 1.0 / c;
  double speed_before = 0;
  for (int m = 1; m < members; ++m) {
    speed_before += 1.0 / cost_[m - 1];
    const double target = double(units_) * speed_before / total_speed;
    if (std::abs(target - double(begin_[m])) >= 1.0) begin_[m] = std::lround(target);
    begin_[m] = std::clamp(begin_[m], begin_[m - 1] + 1, units_ - (members - m));
  }
}

}  // namespace fdem
