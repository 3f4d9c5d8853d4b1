#pragma once
/// \file The bulk force term: the internal forces of the finite elements
/// (SPEC 1.2), the term that the others may run alongside.
#include <span>
#include <vector>

#include "fdem/core/function_ref.hpp"
#include "fdem/solver/element_set.hpp"
#include "fdem/solver/domain_split.hpp"
#include "fdem/solver/force_term.hpp"
#include "fdem/solver/stable_step.hpp"

namespace fdem {

/// The element forces of a step, kept by corner (element_set.hpp) for the
/// kick to sum node by node: f_n = state.f_n + corner_force(set, slots, n).
struct CornerForces {
  const ElementSet* set = nullptr;
  const double* slots = nullptr;
};

/// The term that owns the mesh's elements. Its pass runs on the run's
/// threads; the scheduler hands it the nodal terms to run on its first
/// thread (`alongside`), so that one split of the threads balances both.
class BulkForceTerm : public ForceTerm {
 public:
  Phase phase() const override { return Phase::elements; }
  bool fits_one_thread() const override { return false; }
  void add_forces(const StepContext& step, NodalState& state) override {
    add_forces_alongside(step, state, [] {});
  }
  /// Computes this term's forces into its corner slots and runs
  /// `alongside` on the first thread before its own share.
  virtual void add_forces_alongside(const StepContext& step, NodalState& state,
                                    FunctionRef<void()> alongside) = 0;
  /// The corner slots of the last pass, for the kick: under a domain split
  /// those of this rank's own and ghost elements, whose rows cover its own
  /// nodes.
  virtual CornerForces corners() const = 0;
  /// The whole mesh's element connectivity and parts, on every rank: what
  /// split_domain reads.
  virtual const ElementSet& topology() const = 0;
  /// Whether the last pass found an element with J <= 0 or a NaN.
  virtual bool inverted() const = 0;
  /// Mesh index of the first element with J <= 0 or a NaN at `u` (of every
  /// node, under a domain split too); -1 if none.
  virtual long first_inverted(const double* u) const = 0;
  /// Cauchy stress (xx, yy, xy) of every element of the mesh [Pa], in mesh
  /// order (under a domain split too, from u and v of every node).
  virtual void stresses(const double* u, const double* v, std::vector<double>& out) const = 0;
  /// The element limit of the time step (SPEC 1.7).
  virtual const StableStep& stable_step() const = 0;
  /// From here on, only the parts of `domain` (domain_split.hpp: this
  /// rank's share of a domain decomposition; null: every part).
  virtual void set_domain(const DomainSplit* domain) = 0;
  /// Under a domain split, after each pass: the pass's sums as this rank
  /// has them (its own entries), for the caller to fill in the other
  /// ranks' entries from their owners (the exchange after the kick);
  /// take_rank_sums() then makes them the pass's totals (energy,
  /// inverted()). rank_sum_owners appends each entry's rank.
  virtual std::span<double> rank_sums() = 0;
  virtual void take_rank_sums() = 0;
  virtual void rank_sum_owners(const DomainSplit& domain, std::vector<int>& owner) const = 0;
};

}  // namespace fdem
