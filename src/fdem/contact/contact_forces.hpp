#pragma once
/// \file The contact model as a force term (SPEC 1.4-1.5, 1.7).
#include <cstddef>

#include "fdem/contact/contact.hpp"
#include "fdem/solver/contact_fields.hpp"
#include "fdem/solver/domain_split.hpp"
#include "fdem/solver/force_term.hpp"

namespace fdem {

/// Contact between the discrete elements of a mesh: the broad phase when
/// the skin is exceeded, then the narrow phase under the model's joint law.
class ContactForces final : public ForceTerm, public ContactFields {
 public:
  explicit ContactForces(Contact contact) : contact_(std::move(contact)) {}

  Phase phase() const override { return Phase::contact_forces; }
  void add_forces(const StepContext& step, NodalState& state) override {
    pass_ = contact_.add_forces(state.u.data(), state.v.data(), step.dt, state.f.data(),
                                *step.team);
    if (!domain_active_) capped_steps_ += pass_.capped_points > 0;
  }
  bool fits_one_thread() const override { return contact_.fits_one_thread(); }
  /// The broad phase's time to contact_detection, the rest to contact_forces.
  void add_time(double seconds, PhaseTimes& phases) const override {
    phases.contact_detection += pass_.detection_s;
    phases.contact_forces += seconds - pass_.detection_s;
  }
  void add_energy(const StepContext&, const NodalState&, StepEnergy& e) const override {
    e.friction = pass_.friction_dissipated;
    e.contact = pass_.potential;
  }
  void loaded_dofs(std::vector<int32_t>& dofs, bool&) const override {
    for (int32_t n : contact_.surface_nodes()) dofs.insert(dofs.end(), {2 * n, 2 * n + 1});
  }
  /// The nodes of the discrete elements, both faces of every crack.
  void read_nodes(std::vector<int32_t>& nodes, bool&) const override {
    nodes.insert(nodes.end(), contact_.surface_nodes().begin(), contact_.surface_nodes().end());
  }
  /// The same nodes: their owners check them for the rebuild, add their
  /// forces to f, and sum the couples.
  void worked_nodes(std::vector<int32_t>& nodes) const override {
    nodes.insert(nodes.end(), contact_.surface_nodes().begin(), contact_.surface_nodes().end());
  }
  double stable_dt(const NodalState& state) const override;
  /// The forces go to this rank's nodes only, and a long candidate list is
  /// divided among the ranks (Contact::divide_among_ranks).
  void set_domain(const DomainSplit& split) override {
    contact_.divide_among_ranks(split.rank, split.ranks, split.node_owner);
    domain_active_ = true;
  }
  /// Under a domain split, kValues values a rank: whether a surface node
  /// of this rank moved past the skin, so that the ranks agree on the next
  /// rebuild in the exchange after the kick, each checking its own nodes
  /// only; and the pass's totals, which rank 0 sums (Contact's
  /// divide_among_ranks: the ranks without surface nodes do not) and every
  /// rank takes from it, before the energy accounting reads them.
  std::size_t values_per_rank() const override { return domain_active_ ? kValues : 0; }
  void put_rank_values(const NodalState& state, std::span<double> mine) override {
    mine[0] = contact_.own_nodes_need_rebuild(state.u_next.data()) ? 1.0 : 0.0;
    mine[1] = pass_.potential;
    mine[2] = pass_.friction_dissipated;
    mine[3] = double(pass_.capped_points);
  }
  void take_rank_values(std::span<const double> all) override {
    bool due = false;
    for (std::size_t r = 0; r < all.size(); r += kValues) due |= all[r] != 0;
    contact_.set_rebuild_due(due);
    pass_.potential = all[1];  // rank 0's, exact copies
    pass_.friction_dissipated = all[2];
    pass_.capped_points = std::size_t(all[3]);
    capped_steps_ += pass_.capped_points > 0;
  }
  void gather_state() override { contact_.gather_history(); }
  void save(BinaryWriter& out) const override { contact_.save(out); }
  void load(BinaryReader& in) override { contact_.load(in); }

  const Contact& contact() const { return contact_; }
  const std::vector<double>& node_force() const override { return contact_.node_force(); }
  const std::vector<uint8_t>& node_in_contact() const override {
    return contact_.node_in_contact();
  }
  std::size_t element_count() const override { return contact_.element_count(); }
  std::size_t list_builds() const override { return contact_.list_builds(); }
  std::size_t couple_count() const override { return contact_.couple_count(); }
  std::size_t capped_steps() const override { return capped_steps_; }
  bool divided_among_ranks() const override { return contact_.divided_among_ranks(); }

 private:
  static constexpr std::size_t kValues = 4;
  Contact contact_;
  bool domain_active_ = false;  ///< under a domain split (set_domain)
  ContactPass pass_;
  std::size_t capped_steps_ = 0;
};

}  // namespace fdem
