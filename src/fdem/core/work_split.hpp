#pragma once
/// \file A split of a pass's work among the step team that follows the
/// members' measured speeds.
#include <chrono>
#include <vector>

#include "fdem/core/thread_team.hpp"

namespace fdem {

/// Splits `units` units of work (element parts, blocks of nodes) into one
/// contiguous range per member of a thread team and moves the boundaries,
/// pass after pass, so that the members finish together. The two cores of
/// this project's virtual machines do not run at the same speed: measured
/// in one run, the slower member took 1.4 times as long over the same half
/// of the elements, and which one is slower changes from run to run
/// (docs/performance.md). An even split leaves the faster one waiting.
///
/// Which member computes a unit never changes what is computed, so results
/// do not depend on the split. The boundaries move slowly (a smoothed cost
/// per unit, and only when the target has moved a whole unit away), so each
/// member keeps nearly the same data in its cache from pass to pass.
class WorkSplit {
 public:
  explicit WorkSplit(long units) : units_(units) {}

  long units() const { return units_; }

  /// Runs body(begin, end) on every member of `team` over its range of
  /// units, then rebalances; on one thread, body(0, units()). body may
  /// throw on member 0 only (ThreadTeam::run).
  template <class Body>
  void run(ThreadTeam& team, const Body& body) {
    if (team.size() == 1 || units_ < team.size()) {
      body(0L, units_);
      return;
    }
    split_among(team.size());
    team.run([&](int member, int) {
      const auto start = std::chrono::steady_clock::now();
      body(begin_[member], begin_[member + 1]);
      seconds_[member] =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    });
    rebalance(seconds_);
  }

  /// An even split among `members`, costs forgotten, unless the split is
  /// already among that many (run() calls it each pass).
  void split_among(int members);

  /// The first unit of each member, then units(): the current split.
  const std::vector<long>& boundaries() const { return begin_; }

  /// Moves the boundaries toward equal times, given each member's seconds
  /// on its range in the last pass (what run() measured).
  void rebalance(const std::vector<double>& seconds);

 private:
  long units_;
  std::vector<long> begin_;       ///< member m has units [begin_[m], begin_[m + 1])
  std::vector<double> seconds_;   ///< each member's time in the last pass [s]
  std::vector<double> cost_;      ///< each member's smoothed seconds per unit; 0 until measured
};

}  // namespace fdem
