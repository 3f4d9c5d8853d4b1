#pragma once
/// \file The element forces as a force term, templated on the element law
/// (material/element_laws.hpp): MunjizaLaw, LinearLaw.
#include <vector>

#include "fdem/core/work_split.hpp"
#include "fdem/material/elastic_constants.hpp"
#include "fdem/mesh/mesh.hpp"
#include "fdem/solver/bulk_forces.hpp"
#include "fdem/solver/element_forces.hpp"

namespace fdem {

/// The CST elements of a mesh under law `Law`: owns the element set and
/// its corner slots, and the split of the element parts among the
/// threads, which follows their measured speeds (WorkSplit).
template <class Law>
class ElementForces final : public BulkForceTerm {
 public:
  /// `mass_damping` (alpha of C = alpha M [1/s]) enters the stable-step
  /// estimate only: the integrator applies it.
  ElementForces(const Mesh& mesh, const ElasticConstants& constants, double mass_damping)
      : set_(make_element_set(mesh)),
        constants_(constants),
        slots_(set_.slot_size(), 0.0),
        split_(long(set_.part_count())),
        stable_(stable_time_step(mesh, constants, mass_damping)) {}

  void add_forces_alongside(const StepContext& step, NodalState& state,
                            FunctionRef<void()> alongside) override {
    pass_ = element_corner_forces<Law>(set_, constants_, state.u.data(), state.v.data(),
                                       slots_.data(), step.energy_step, *step.team, split_,
                                       alongside, domain_, rank_sums_);
  }
  // The strain energy at t^n and the viscous loss of the step, sigma_v : D at
  // v^{n-1/2} (the pass's damping power) times dt.
  void add_energy(const StepContext& step, const NodalState&, StepEnergy& e) const override {
    e.damping = pass_.damping_power * step.dt;
    e.strain = pass_.strain_energy;
  }
  void loaded_dofs(std::vector<int32_t>&, bool&) const override {}  // corner slots only
  CornerForces corners() const override { return {&set_, slots_.data()}; }
  bool inverted() const override { return pass_.inverted; }
  long first_inverted(const double* u) const override { return first_inverted_element(set_, u); }
  void stresses(const double* u, const double* v, std::vector<double>& out) const override {
    element_stresses<Law>(set_, constants_, u, v, out);
  }
  const StableStep& stable_step() const override { return stable_; }
  void set_domain(const DomainSplit* domain) override {
    domain_ = domain;
    split_ = WorkSplit(domain ? long(domain->parts.size() + domain->ghost_runs())
                              : long(set_.part_count()));
    rank_sums_.assign(domain ? 3 * set_.part_count() : 0, 0.0);
  }
  std::span<double> rank_sums() override { return rank_sums_; }
  void take_rank_sums() override { pass_ = pass_of_part_sums(rank_sums_); }

 private:
  ElementSet set_;
  ElasticConstants constants_;
  std::vector<double> slots_;
  WorkSplit split_;
  StableStep stable_;
  ElementPass pass_;
  const DomainSplit* domain_ = nullptr;  ///< the parts this rank computes; null: all
  std::vector<double> rank_sums_;        ///< the pass's part sums under a domain split
};

}  // namespace fdem
