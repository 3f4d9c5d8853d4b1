#include "fdem/contact/contact.hpp"

#include <chrono>
#include <optional>

#include "fdem/contact/broad_phase.hpp"
#include "fdem/contact/discrete_elements.hpp"
#include "fdem/contact/narrow_phase.hpp"
#include "fdem/core/error.hpp"

namespace fdem {

namespace {

/// SPEC 3.2: skin = 0 means 0.1 of the smallest element size, here the
/// smallest altitude of a discrete element (the only elements the search
/// sees). Without discrete elements any positive value will do.
double skin_of(const ContactParams& s, const DiscreteElements& d) {
  if (s.skin > 0) return s.skin;
  return d.min_height > 0 ? 0.1 * d.min_height : 1.0;
}

std::vector<double> interleaved(const Mesh& m) {
  std::vector<double> x(2 * m.node_count());
  for (std::size_t n = 0; n < m.node_count(); ++n) {
    x[2 * n] = m.x[n];
    x[2 * n + 1] = m.y[n];
  }
  return x;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

/// The whole contact state. Heap-allocated once, so the references that
/// the phases hold to `discrete` and `reference` stay valid when a Contact
/// moves.
struct Contact::Impl {
  ContactParams params;
  DiscreteElements discrete;
  std::vector<double> reference;  ///< X, 2 per node [m]
  BroadPhase broad;
  std::unique_ptr<NarrowBase> narrow;
  std::vector<double> node_force;
  std::vector<uint8_t> in_contact;
  std::vector<int32_t> loaded_nodes;  ///< the surface nodes this rank owns: add_forces' f
  std::vector<int32_t> own_surface;   ///< their positions in discrete.surface_nodes
  std::optional<bool> rebuild_due;    ///< the ranks' agreement for the next pass, if any
  /// Whether the passes sum the couples into node_force, in_contact and
  /// the totals: on one process, and on the ranks that read them (rank 0
  /// for its outputs and the totals, the owners of surface nodes for f).
  bool sums = true;

  Impl(const Mesh& mesh, const ContactParams& p, NarrowFactory make_narrow)
      : params(p),
        discrete(find_discrete_elements(mesh, p.surfaces, p.crack_names)),
        reference(interleaved(mesh)),
        broad(discrete, reference.data(), skin_of(p, discrete)),
        narrow(make_narrow(discrete, reference.data(), p)),
        node_force(2 * mesh.node_count(), 0.0),
        in_contact(mesh.node_count(), 0),
        loaded_nodes(discrete.surface_nodes) {}
};

Contact::Contact(const Mesh& mesh, const ContactParams& params, NarrowFactory narrow)
    : impl_(std::make_unique<Impl>(mesh, params, narrow)) {}
Contact::~Contact() = default;
Contact::Contact(Contact&&) noexcept = default;
Contact& Contact::operator=(Contact&&) noexcept = default;

// One contact pass, as the contact force term calls it (STYLE: step 4): broad
// phase only when the skin is exceeded, then the narrow phase.
ContactPass Contact::add_forces(const double* u, const double* v, double dt, double* f,
                                ThreadTeam& team) {
  Impl& s = *impl_;
  ContactPass pass;
  const auto t0 = std::chrono::steady_clock::now();
  pass.rebuilt = s.rebuild_due ? *s.rebuild_due : s.broad.needs_rebuild(u);
  s.rebuild_due.reset();
  if (pass.rebuilt) {
    s.broad.rebuild(u);
    s.narrow->remap(s.broad.couples());
  }
  pass.detection_s = seconds_since(t0);

  const auto t1 = std::chrono::steady_clock::now();
  const NarrowPass n = s.narrow->run(s.broad.couples(), u, v, dt, s.node_force.data(),
                                     s.in_contact.data(), s.sums, team);
  for (int32_t node : s.loaded_nodes) {
    f[2 * node] += s.node_force[2 * node];
    f[2 * node + 1] += s.node_force[2 * node + 1];
  }
  pass.potential = n.potential;
  pass.friction_dissipated = n.dissipated;
  pass.capped_points = n.capped_points;
  pass.forces_s = seconds_since(t1);
  return pass;
}

void Contact::save(BinaryWriter& out) const {
  out.put(uint64_t(impl_->discrete.size()));
  impl_->broad.save(out);
  impl_->narrow->save(out);
}

void Contact::load(BinaryReader& in) {
  in.expect(impl_->discrete.size(), "discrete elements");
  impl_->broad.load(in);
  impl_->narrow->load(in, impl_->broad.couples());
}

const std::vector<int32_t>& Contact::surface_nodes() const { return impl_->discrete.surface_nodes; }
std::size_t Contact::element_count() const { return impl_->discrete.size(); }
int Contact::points_per_edge() const { return impl_->params.points_per_edge; }
std::size_t Contact::couple_count() const { return impl_->broad.couples().size(); }
std::size_t Contact::list_builds() const { return impl_->broad.rebuild_count(); }
bool Contact::fits_one_thread() const {
  return long(impl_->narrow->own_count(impl_->broad.couples())) < kCouplesParallelMin;
}
const std::vector<double>& Contact::node_force() const { return impl_->node_force; }
const std::vector<uint8_t>& Contact::node_in_contact() const { return impl_->in_contact; }
double Contact::skin() const { return impl_->broad.skin(); }
const FrictionHistory& Contact::history() const { return impl_->narrow->history(); }
void Contact::divide_among_ranks(int rank, int ranks, const std::vector<int>& node_owner) {
  Impl& s = *impl_;
  s.loaded_nodes.clear();
  s.own_surface.clear();
  for (std::size_t k = 0; k < s.discrete.surface_nodes.size(); ++k)
    if (const int32_t n = s.discrete.surface_nodes[k]; node_owner[std::size_t(n)] == rank) {
      s.loaded_nodes.push_back(n);
      s.own_surface.push_back(int32_t(k));
    }
  // The sum in couple order is 5.7 us a step of the million-element plate
  // (docs/performance.md, "MPI"): a rank that owns no surface node, other
  // than rank 0, reads none of it.
  s.sums = rank == 0 || !s.loaded_nodes.empty();
  s.narrow->divide_among_ranks(rank, ranks);
}
bool Contact::own_nodes_need_rebuild(const double* u_next) const {
  return impl_->broad.needs_rebuild(u_next, impl_->own_surface);
}
void Contact::set_rebuild_due(bool due) { impl_->rebuild_due = due; }
bool Contact::divided_among_ranks() const { return impl_->narrow->divided(); }
void Contact::gather_history() { impl_->narrow->gather_history(impl_->broad.couples()); }

// SPEC 1.5 and 1.7: the joint law bounds its points' stiffness in the
// reference geometry (PenaltyCoulomb: A E_p / H with A = l_t / n_t, from the
// longest target edge and the smallest discrete-element altitude).
double Contact::max_point_stiffness() const {
  if (impl_->discrete.size() == 0) return 0.0;
  return impl_->narrow->max_point_stiffness();
}

}  // namespace fdem
