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
///
/// The cost model is one number per rank, seconds per element: what its
/// pass does not spend on elements (the loop's own overhead, the nodal
/// terms it runs alongside) is not modelled, and the cost per element
/// itself changes with the share (the cache, the memory bandwidth the
/// other ranks leave), so the balance settles near the ideal split, not at
/// it (docs/performance.md, "The balance of the ranks").
#include <cstddef>
#include <vector>

#include "fdem/solver/domain_split.hpp"

namespace fdem {

/// The fewest steps between two looks at the measured speeds (each rank's
/// cost is the median of its costs per element over the steps since the
/// last look): after a look that moved the parts the wait doubles, after
/// one that did not it halves again, down to this. Where the costs
/// themselves depend on the split (on this machine, the fast rank's cost
/// per element grew by half as its share grew from half to 70% of
/// tests/cases/many_couples.toml), moves back and forth between
/// neighbouring splits thus grow rare: at most about log2(steps / 64).
constexpr std::size_t kBalanceEvery = 64;

/// The least share of a step that a move must save on the slowest rank,
/// so that timing noise moves no part back and forth.
constexpr double kBalanceMinGain = 0.05;

/// Every rank's costs of its element pass since the last look, and the
/// split that would even them out. Fed the same numbers, every rank holds
/// the same.
class RankBalance {
 public:
  RankBalance() = default;
  /// For `ranks` ranks; with `moves` false it measures the costs but
  /// proposes no move (fdem run --balance count).
  RankBalance(int ranks, bool moves)
      : samples_(std::size_t(ranks)), cost_(std::size_t(ranks), 0.0), moves_(moves) {}

  /// Whether it moves parts: 2 ranks or more, and `moves`.
  bool moves() const { return moves_ && cost_.size() > 1; }

  /// One step's element-pass seconds of every rank, each over the
  /// elements it computed under `split` (its parts' and its ghost
  /// elements): each rank's seconds per element, kept until the next look.
  void observe(const std::vector<double>& seconds, const DomainSplit& split);

  /// Whether `steps` steps done call for a look.
  bool due(std::size_t steps) const { return steps >= next_look_; }

  /// A look, after `steps` of `total_steps` steps: each rank's cost
  /// becomes the median of those observed since the last look (a pass
  /// interrupted by the host, or the strain energy of an energy step,
  /// moves no median), and the parts' owners that would give each rank
  /// parts' costs (DomainSplit::part_cost: elements, and the contact's
  /// nodes weighed) in proportion to its speed (part_owners_by_speed) come
  /// back if the move pays: the slowest rank's element pass, predicted
  /// from the costs and its elements alone (what the ranks time), gets
  /// shorter by at least kBalanceMinGain, and the time saved
  /// over the steps left is more than twice `move_seconds` (what the last
  /// move took on the slowest rank; before any, the first split_domain's time).
  /// But a look right after a move first judges it: unless the slowest
  /// rank's pass as measured got shorter by kBalanceMinGain / 2 or more,
  /// the owners before it come back (a move back, judged no further).
  /// Empty otherwise, while a rank is unmeasured, or without moves(). The
  /// next look is due kBalanceEvery steps on, or more (see there).
  std::vector<int> look(const ElementSet& set, const DomainSplit& split, double move_seconds,
                        std::size_t steps, std::size_t total_steps);

  /// Each rank's seconds per element at the last look; 0 until measured.
  const std::vector<double>& costs() const { return cost_; }

 private:
  /// The slowest rank's element pass at the costs for `elements` a rank [s].
  double slowest_of(const std::vector<std::size_t>& elements) const;

  /// The slowest rank's element pass with the parts of `part_owner` [s].
  double slowest(const ElementSet& set, const std::vector<int>& part_owner) const;

  /// The slowest rank's element pass as measured under `split` [s].
  double measured_slowest(const DomainSplit& split) const;

  /// The parts' owners that balance the costs, if moving to them pays
  /// over `steps_left` steps (look()).
  std::vector<int> paying_move(const ElementSet& set, const DomainSplit& split, double move_seconds,
                               std::size_t steps_left) const;

  std::vector<std::vector<double>> samples_;  ///< each rank's costs since the last look
  std::vector<double> cost_;
  bool moves_ = false;
  /// The parts' owners before the last move while it awaits its judgement
  /// at the next look (empty otherwise), and the slowest pass measured then.
  std::vector<int> moved_from_;
  double before_move_ = 0;
  std::size_t wait_ = kBalanceEvery;       ///< steps from one look to the next
  std::size_t next_look_ = kBalanceEvery;  ///< steps done at the next look
};

}  // namespace fdem
