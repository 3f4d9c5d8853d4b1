#pragma once
/// \file The ranks' split of a domain decomposition, moved to follow their
/// measured speeds (docs/cluster.md, "The balance of the ranks").
///
/// split_domain() gives each rank about as many elements. Ranks do not all
/// run at one speed: a core shared with another process, a slower node of
/// a cluster, or on this project's two-core machines one core 1.7 times
/// slower than the other for minutes (docs/performance.md, "MPI"). A
/// split by element count then makes every rank wait for the slowest at
/// each exchange. Since results do not depend on the split (every node
/// sums its corner slots in the serial order whoever computes them), the
/// parts can move between ranks at any step: every rank times its element
/// pass, the times ride in the exchange after the kick, and every rank
/// makes the same decision from the same numbers.
#include <cstddef>
#include <vector>

#include "fdem/solver/domain_split.hpp"

namespace fdem {

/// Steps between two looks at the measured speeds; the first after as
/// many steps, so that each rank's cost is smoothed over several.
constexpr std::size_t kBalanceEvery = 64;

/// The least share of a step that a move must save on the slowest rank,
/// so that timing noise moves no part back and forth.
constexpr double kBalanceMinGain = 0.02;

/// Every rank's smoothed cost of its element pass, and the split that
/// would even them out. Fed the same numbers, every rank holds the same.
class RankBalance {
 public:
  RankBalance() = default;
  explicit RankBalance(int ranks) : cost_(std::size_t(ranks), 0.0) {}

  /// One step's element-pass seconds of every rank, each over the
  /// elements it computed under `split` (its parts' and its ghost
  /// elements): each rank's seconds per element, smoothed (smoothed_cost).
  void observe(const std::vector<double>& seconds, const DomainSplit& split);

  /// The parts' owners that would give each rank elements in proportion to
  /// its speed (part_owners_by_speed), if the move pays: the slowest
  /// rank's element pass, predicted from the smoothed costs, gets shorter
  /// by at least kBalanceMinGain, and the time saved over `steps_left`
  /// steps is more than twice `move_seconds` (what the last move took on
  /// the slowest rank; 0 before any). Empty otherwise, or while a rank is
  /// unmeasured.
  std::vector<int> proposal(const ElementSet& set, const DomainSplit& split,
                            double move_seconds, std::size_t steps_left) const;

  /// Each rank's smoothed seconds per element; 0 until measured.
  const std::vector<double>& costs() const { return cost_; }

 private:
  /// The slowest rank's element pass with the parts of `part_owner` [s].
  double slowest(const ElementSet& set, const std::vector<int>& part_owner) const;

  std::vector<double> cost_;
};

}  // namespace fdem
