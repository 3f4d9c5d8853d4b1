#pragma once
/// \file The narrow phase divided among the ranks of a domain decomposition
/// (issue 18, docs/cluster.md): each candidate couple computed by one rank,
/// what it contributed brought to every rank, so that every rank adds the
/// couples up in couple order, as one process does, bit for bit.
///
/// A couple belongs to the rank whose range of discrete elements holds its
/// `first` element. The ranges are cut once, on the first candidate list
/// long enough to divide, so that each rank gets about as many couples;
/// since the list is sorted by `first`, a rank's couples are one run of
/// the list, and a couple keeps its rank through every later rebuild, so
/// its joint history stays where it is computed. Every rank holds the same
/// list (the broad phase runs on every rank, on the crack faces' nodes that
/// every rank receives each step), so every rank cuts the same ranges.
///
/// Each step, after the ranks have computed their couples: the
/// CoupleForces of the couples with an active point, each to every rank
/// (up to kDirectRanks ranks point to point in one round, the receivers
/// reading the lengths off the messages, gather_probed_from_peers; beyond,
/// by MPI_Allgatherv, in one round while no rank has more such couples
/// than expected_records of its count of the step before, which every rank
/// knows; a second round brings the rest when one has); the serial
/// sum of the narrow phase then runs on every rank, over every couple. A
/// couple with no active point adds nothing to that sum, so it need not
/// travel. The joint history of a couple lives on its rank only; before a
/// checkpoint gather_history() brings every couple's to every rank.
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "fdem/contact/broad_phase.hpp"
#include "fdem/contact/friction_history.hpp"

namespace fdem {

/// What one couple contributed in the last pass.
struct CoupleForces {
  double first[3][2];   ///< force on the nodes of `first` [N/m]
  double second[3][2];  ///< force on the nodes of `second` [N/m]
  double potential;     ///< [J/m]
  double dissipated;    ///< [J/m]
  uint32_t active;      ///< active points of the couple
  uint32_t capped;      ///< of those, past their law's cap
  uint8_t touched;      ///< bit k: node k of first took a force; bit 3 + k: of second
};

/// Candidate lists shorter than this stay whole on every rank: dividing
/// them costs a round of messages a step (two beyond kDirectRanks), which
/// the couples' own work must outweigh (docs/performance.md, "MPI": a
/// couple takes about 65 ns on one thread of this machine, the two rounds
/// of the first division 3.7-4.2 us on 2 ranks).
constexpr std::size_t kCouplesDividedMin = 512;

/// Beyond kDirectRanks ranks, the records a rank's first round holds when
/// it had `last` of them the step before: `last` and an eighth, and 2 more,
/// so that a count that grows slowly from step to step needs no second
/// round, at the price of the padding (docs/performance.md, "MPI").
int expected_records(std::size_t last);

/// The first elements' ranges of `ranks` ranks for `couples` (ascending):
/// bounds[r] to bounds[r + 1] (discrete element indices, bounds[0] = 0,
/// bounds[ranks] = `elements`), cut so that each range holds about
/// couples.size() / ranks couples, never inside the couples of one first
/// element.
std::vector<int32_t> balanced_first_bounds(const std::vector<Couple>& couples, int ranks,
                                           std::size_t elements);

/// The couples of one rank of a split and the exchanges that complete the
/// narrow phase on every rank (see the file comment). Inactive on one rank,
/// and until the candidate list first reaches kCouplesDividedMin couples:
/// then every rank computes every couple.
class CoupleShare {
 public:
  CoupleShare() = default;
  /// This process is rank `rank` of `ranks`; `elements` discrete elements.
  CoupleShare(int rank, int ranks, std::size_t elements);

  /// The couples of `couples` that this rank computes, [first, last): all of
  /// them while the list is not divided. Cuts the ranges on the first list
  /// of at least kCouplesDividedMin couples (every rank at the same step).
  std::pair<std::size_t, std::size_t> own_couples(const std::vector<Couple>& couples);
  /// Whether the couples are divided among the ranks.
  bool divided() const { return !bounds_.empty(); }
  /// Whether this is the share of rank `rank` of `ranks`.
  bool of_rank(int rank, int ranks) const { return rank_ == rank && ranks_ == ranks; }
  /// How many of `couples` this rank computes (all of them until divided).
  std::size_t own_count(const std::vector<Couple>& couples) const {
    if (!divided()) return couples.size();
    const auto [first, last] = range_of(couples, rank_);
    return last - first;
  }

  /// Brings the CoupleForces of every other rank's couples with an active
  /// point into `results` (one slot per couple), and clears `touched` of
  /// their other couples, so that `results` is what one process computes.
  /// [first, last) is own_couples(). Collective; a no-op unless divided().
  void exchange(std::size_t first, std::size_t last, std::vector<CoupleForces>& results);

  /// Brings every couple's joint history, and its `live` flag, from the
  /// rank that computes it into every rank's `history` (laid out for
  /// `couples`). Collective; a no-op unless divided().
  void gather_history(const std::vector<Couple>& couples, FrictionHistory& history);

 private:
  /// The couples of rank r, [first, last).
  std::pair<std::size_t, std::size_t> range_of(const std::vector<Couple>& couples, int r) const;

  int rank_ = 0;
  int ranks_ = 1;
  std::size_t elements_ = 0;
  std::vector<int32_t> bounds_;   ///< ranks + 1 first-element bounds; empty: not divided
  std::vector<double> mine_;      ///< this rank's records
  std::vector<double> all_;       ///< every rank's, rank by rank
  std::vector<double> counts_;    ///< records of each rank
  std::vector<int> lengths_;      ///< doubles from each rank
  std::vector<int> room_;         ///< the most doubles each rank sends: a record per couple
  std::vector<int> expected_;  ///< beyond kDirectRanks, the records each rank's first round holds
  std::vector<double> piece_;  ///< beyond kDirectRanks, this rank's first round
};

}  // namespace fdem
