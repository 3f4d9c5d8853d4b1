#pragma once
/// \file The scheduler of the force terms: which runs where, and the time
/// each takes.
#include <vector>

#include "fdem/solver/bulk_forces.hpp"
#include "fdem/solver/force_term.hpp"
#include "fdem/solver/phase_times.hpp"

namespace fdem {

/// Runs the step's force terms, once each. The nodal terms (contact,
/// tractions, gravity) touch state.f and the bulk term its own corner
/// slots, and all only read u and v, so the nodal terms run on the bulk
/// term's first thread before its share of the elements (the bulk term's
/// split of the threads then balances them too), unless one of them is
/// large enough to use the threads itself: then they run first. Each
/// term's time goes to its phase; the bulk term's time is its pass less
/// the nodal terms run inside it.
class ForceScheduler {
 public:
  /// The terms must outlive the scheduler; `nodal` in the order of the step.
  ForceScheduler(BulkForceTerm& bulk, std::vector<ForceTerm*> nodal);

  /// Every term's f^n for `state`.
  void run(const StepContext& step, NodalState& state, PhaseTimes& phases);

  /// The bulk term's time in the last run() [s] (the elements phase's
  /// share of it), what the ranks' balance measures (rank_balance.hpp).
  double bulk_seconds() const { return bulk_seconds_; }

  /// Makes the bulk term's pass take `factor` (>= 1) times as long, by a
  /// busy wait after it that counts as its time: a slower processor
  /// emulated, for the tests and benchmarks of the ranks' balance
  /// (FDEM_RANK_SLOWDOWN, docs/cluster.md).
  void emulate_slowdown(double factor) { slowdown_ = factor; }

 private:
  BulkForceTerm& bulk_;
  std::vector<ForceTerm*> nodal_;
  std::vector<double> seconds_;  ///< each nodal term's time in the current step [s]
  double bulk_seconds_ = 0;
  double slowdown_ = 1;
};

}  // namespace fdem
