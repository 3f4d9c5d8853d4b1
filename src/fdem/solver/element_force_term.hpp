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
///
/// What it holds (docs/cluster.md, "What is decomposed"): the mesh's
/// connectivity and parts (the topology, for the domain split) and its
/// reference coordinates from the start; the element data the pass reads
/// (F0^{-1}, A0, the nodes' rows of corner slots, the slots) only when
/// first needed, for the whole mesh on one rank, and under a domain split
/// for the rank's own and ghost elements alone (element_subset), the whole
/// mesh's never built. The stresses and the inverted element of a split
/// are computed part by part, each part's data built for the moment.
template <class Law>
class ElementForces final : public BulkForceTerm {
 public:
  /// `mass_damping` (alpha of C = alpha M [1/s]) enters the stable-step
  /// estimate only: the integrator applies it.
  ElementForces(const Mesh& mesh, const ElasticConstants& constants, double mass_damping)
      : whole_(element_topology(mesh)),
        x_(mesh.x),
        y_(mesh.y),
        constants_(constants),
        split_(long(whole_.part_count())),
        stable_(stable_time_step(mesh, constants, mass_damping)) {}

  void add_forces_alongside(const StepContext& step, NodalState& state,
                            FunctionRef<void()> alongside) override {
    const ElementSet& set = elements();
    const std::size_t parts = 2 * whole_.part_count();
    pass_ =
        element_corner_forces<Law>(set, constants_, state.u.data(), state.v.data(), slots_.data(),
                                   step.energy_step, *step.team, split_, alongside, part_index_,
                                   std::span(rank_sums_).first(domain_ ? parts : 0));
    if (domain_) rank_sums_[parts + std::size_t(domain_->rank)] = pass_.inverted ? 1.0 : 0.0;
  }
  // The strain energy at t^n and the viscous loss of the step, sigma_v : D at
  // v^{n-1/2} (the pass's damping power) times dt.
  void add_energy(const StepContext& step, const NodalState&, StepEnergy& e) const override {
    e.damping = pass_.damping_power * step.dt;
    e.strain = pass_.strain_energy;
  }
  void loaded_dofs(std::vector<int32_t>&, bool&) const override {}  // corner slots only
  CornerForces corners() const override {
    const ElementSet& set = elements();
    return {&set, slots_.data()};
  }
  const ElementSet& topology() const override { return whole_.part_begin.empty() ? set_ : whole_; }
  bool inverted() const override { return pass_.inverted; }
  long first_inverted(const double* u) const override {
    if (!domain_) return first_inverted_element(elements(), u);
    for (std::size_t p = 0; p < whole_.part_count(); ++p) {
      const ElementSet part = part_set(p);
      if (const long k = first_inverted_element(part, u); k >= 0)
        return long(part.mesh_element(std::size_t(k)));
    }
    return -1;
  }
  void stresses(const double* u, const double* v, std::vector<double>& out) const override {
    if (!domain_) return element_stresses<Law>(elements(), constants_, u, v, out);
    out.assign(3 * whole_.size(), 0.0);
    std::vector<double> part_stress;
    for (std::size_t p = 0; p < whole_.part_count(); ++p) {
      element_stresses<Law>(part_set(p), constants_, u, v, part_stress);
      std::copy(part_stress.begin(), part_stress.end(),
                out.begin() + long(3 * whole_.part_begin[p]));
    }
  }
  const StableStep& stable_step() const override { return stable_; }
  void set_domain(const DomainSplit* domain) override {
    domain_ = domain;
    if (whole_.part_begin.empty()) {  // the whole mesh's set was built: its connectivity kept
      whole_ = std::move(set_);
      for (auto* v : {&whole_.g00, &whole_.g01, &whole_.g10, &whole_.g11, &whole_.area0}) *v = {};
      whole_.node_row_begin = {};
      whole_.node_slots = {};
    }
    part_index_.clear();
    rank_sums_.clear();
    if (!domain) {
      set_ = ElementSet{};  // the whole mesh's, built at the next elements()
      slots_ = {};
      split_ = WorkSplit(long(whole_.part_count()));
      return;
    }
    // The rank's own parts, each a part, and its ghost runs, each a part
    // whose sums are dropped, in mesh order.
    std::vector<std::size_t> runs;
    std::size_t ghost = 0;
    const auto add_ghosts_before = [&](std::size_t end) {
      for (; ghost < domain->ghost_runs() && domain->ghost_bounds[2 * ghost] < end; ++ghost) {
        runs.insert(runs.end(),
                    {domain->ghost_bounds[2 * ghost], domain->ghost_bounds[2 * ghost + 1]});
        part_index_.push_back(-1);
      }
    };
    for (const long p : domain->parts) {
      add_ghosts_before(whole_.part_begin[std::size_t(p)]);
      runs.insert(runs.end(),
                  {whole_.part_begin[std::size_t(p)], whole_.part_begin[std::size_t(p) + 1]});
      part_index_.push_back(p);
    }
    add_ghosts_before(whole_.size());
    element_subset(whole_, x_, y_, runs, set_);  // the last split's buffers reused
    add_node_rows(set_);
    slots_.assign(set_.slot_size(), 0.0);
    split_ = WorkSplit(long(set_.part_count()));
    rank_sums_.assign(2 * whole_.part_count() + std::size_t(domain->ranks), 0.0);
  }
  /// Under a domain split: each part's damping power and strain energy,
  /// from the part's owner, then each rank's flag of an inverted element
  /// among its parts.
  std::span<double> rank_sums() override { return rank_sums_; }
  void take_rank_sums() override {
    const std::span<const double> sums(rank_sums_);
    const std::size_t parts = 2 * whole_.part_count();
    pass_ = pass_of_part_sums(sums.first(parts));
    for (const double flag : sums.subspan(parts)) pass_.inverted |= flag != 0;
  }
  void rank_sum_owners(const DomainSplit& domain, std::vector<int>& owner) const override {
    for (const int p : domain.part_owner) owner.insert(owner.end(), 2, p);
    for (int r = 0; r < domain.ranks; ++r) owner.push_back(r);
  }

 private:
  /// The set the pass computes: under a domain split the rank's own and
  /// ghost elements (set_domain); otherwise the whole mesh's, built at
  /// the first call.
  const ElementSet& elements() const {
    if (!domain_ && set_.part_begin.empty()) {
      set_ = std::move(whole_);  // its connectivity, not copied: topology() is then set_
      whole_ = ElementSet{};
      add_element_geometry(set_, x_, y_);
      add_node_rows(set_);
      slots_.assign(set_.slot_size(), 0.0);
    }
    return set_;
  }
  /// Part p of the whole mesh as a set of its own, without rows.
  ElementSet part_set(std::size_t p) const {
    ElementSet part;
    element_subset(whole_, x_, y_, {whole_.part_begin[p], whole_.part_begin[p + 1]}, part);
    return part;
  }

  /// The whole mesh's connectivity and parts; empty while set_ is the
  /// whole mesh's set, which holds them.
  mutable ElementSet whole_;
  std::vector<double> x_, y_;  ///< the reference coordinates of the nodes [m]
  ElasticConstants constants_;
  mutable ElementSet set_;             ///< what the pass computes (elements())
  mutable std::vector<double> slots_;  ///< its corner slots
  WorkSplit split_;
  StableStep stable_;
  ElementPass pass_;
  const DomainSplit* domain_ = nullptr;  ///< the split this rank computes a share of; null: all
  std::vector<long> part_index_;         ///< set_'s parts in the whole set; -1 a ghost run
  std::vector<double> rank_sums_;        ///< the pass's part sums under a domain split
};

}  // namespace fdem
