#pragma once
/// \file Contact between discrete elements: MRCK-style cell search with a
/// Verlet skin (SPEC 1.4) and triangle-to-point penalty forces with Coulomb
/// friction (SPEC 1.5), both directions of every couple.
#include <cstdint>
#include <memory>
#include <vector>

#include "fdem/contact/contact_params.hpp"
#include "fdem/contact/narrow_phase.hpp"
#include "fdem/core/thread_team.hpp"
#include "fdem/io/binary_stream.hpp"
#include "fdem/mesh/mesh.hpp"

namespace fdem {

/// What one contact pass reports.
struct ContactPass {
  double potential = 0;            ///< energy stored in the joints of the active points [J/m]
  double friction_dissipated = 0;  ///< work the joints lost during this step [J/m], >= 0
  std::size_t capped_points = 0;   ///< active points past their joint law's cap
  bool rebuilt = false;            ///< the candidate list was rebuilt this step
  double detection_s = 0;          ///< wall time of the broad phase [s]
  double forces_s = 0;             ///< wall time of the narrow phase [s]
};

/// The contact model of a mesh.
class Contact {
 public:
  /// The narrow phase of a joint law for these discrete elements.
  using NarrowFactory = std::unique_ptr<NarrowBase> (*)(const DiscreteElements&,
                                                        const double* reference,
                                                        const ContactParams&);
  /// Discrete elements: every element that owns an edge of a contact
  /// surface. params.surfaces = cracks: the crack faces
  /// (Boundary::Role::crack_face); all: every boundary edge of the mesh
  /// (edges used by one triangle). The forces of each active point come
  /// from the joint law that `narrow` makes (make_narrow_phase<Law>; the
  /// model builder's table of joint laws names them). Throws InputError for
  /// a crack edge that is not the edge of exactly one triangle. Keeps no
  /// reference to `mesh`. `params` must be checked (check_contact_params).
  Contact(const Mesh& mesh, const ContactParams& params,
          NarrowFactory narrow = &make_narrow_phase<PenaltyCoulomb>);
  ~Contact();                              ///< frees the contact state
  Contact(Contact&&) noexcept;             ///< moves the whole state, history included
  Contact& operator=(Contact&&) noexcept;  ///< moves the whole state, history included

  /// Adds the contact forces for displacements u and velocities v (2 per
  /// node, interleaved; x = X + u) to f, and advances the joint history by
  /// dt [s]. Also fills node_force() and node_in_contact(). Long couple
  /// lists run on `team`. Deterministic: the result does not depend on the
  /// thread count.
  ContactPass add_forces(const double* u, const double* v, double dt, double* f,
                         ThreadTeam& team);

  /// The nodes add_forces() adds to: every node of a discrete element,
  /// sorted.
  const std::vector<int32_t>& surface_nodes() const;
  /// Number of discrete elements.
  std::size_t element_count() const;
  /// n_t, the target points per contact edge.
  int points_per_edge() const;
  /// Number of candidate couples in the current list.
  std::size_t couple_count() const;
  /// Builds of the candidate list so far (BroadPhase::rebuild_count).
  std::size_t list_builds() const;
  /// Whether the next add_forces() would run on one thread anyway (few
  /// couples for this rank to compute: a short list, or this rank's share
  /// of a divided one), so it can run alongside other work.
  bool fits_one_thread() const;
  /// Contact force on each node from the last pass (2 per node) [N/m].
  const std::vector<double>& node_force() const;
  /// 1 where a node took part in an active contact in the last pass: the
  /// two nodes of an active point's target edge and the three nodes of its
  /// contactor (the nodes that receive its force).
  const std::vector<uint8_t>& node_in_contact() const;
  /// Largest stiffness of a target point [N/m^2: N/m of force per m of
  /// penetration, per unit thickness], for the contact time-step limit
  /// (SPEC 1.7), as the joint law bounds it: for penalty_coulomb A E_p / H
  /// in the reference geometry, bounded above by the longest target edge
  /// l_t (A = l_t / n_t) over H_min, the smallest altitude of any discrete
  /// element; for the rough laws (rough_joints.hpp) (A / 2) times their
  /// capped tangent. 0 without discrete elements.
  double max_point_stiffness() const;
  /// The Verlet skin in use [m]: params.skin, or 0.1 of the smallest
  /// reference altitude of a discrete element when params.skin = 0.
  double skin() const;

  /// The joint history, laid out for the current candidate list.
  const FrictionHistory& history() const;

  /// Under a domain decomposition, this process is rank `rank` of `ranks`
  /// and owns the nodes n with node_owner[n] == rank: add_forces() then
  /// adds to f at its own nodes only (the others' f is their owners' to
  /// kick), and a candidate list of kCouplesDividedMin couples or more is
  /// divided among the ranks (couple_share.hpp), add_forces() computing
  /// this rank's couples and receiving the others', with the same forces,
  /// energies and node fields on every rank as on one process, where they
  /// are read. Only rank 0 and the ranks that own surface nodes sum the
  /// couples: on the others add_forces() reports zero energies and leaves
  /// node_force() and node_in_contact() stale, and rank 0's totals reach
  /// them after the kick (ContactForces' rank values). Every rank must
  /// call add_forces() at the same steps (it is collective). Called
  /// again with new owners (the ranks' split moved), only the nodes change
  /// hands: the couples stay with their ranks.
  void divide_among_ranks(int rank, int ranks, const std::vector<int>& node_owner);
  /// Under a domain decomposition, after the kick of the step before:
  /// whether a surface node this rank owns has moved past the skin at
  /// `u_next` (u^{n+1}), for the ranks to agree on the rebuild of the next
  /// pass without a message of their own (ContactForces' rank values).
  bool own_nodes_need_rebuild(const double* u_next) const;
  /// What the ranks agreed (some rank's own_nodes_need_rebuild): the next
  /// add_forces() rebuilds exactly then, without checking every surface
  /// node itself (the same decision: each node's test, or-ed). Without it
  /// add_forces() checks them all.
  void set_rebuild_due(bool due);
  /// Brings every couple's joint history to every rank: what save() writes
  /// is then the whole history. Collective; a no-op unless divided.
  void gather_history();
  /// Whether the couples are divided among the ranks (from some pass on).
  bool divided_among_ranks() const;

  /// Writes the state that later passes depend on: the candidate list, the
  /// displacements of its last rebuild and the joint history
  /// (checkpoints). Forces are recomputed every pass and are not saved.
  void save(BinaryWriter& out) const;
  /// Reads what save() wrote; throws InputError when it does not fit this
  /// mesh.
  void load(BinaryReader& in);

 private:
  struct Impl;  // contact.cpp: discrete elements, broad and narrow phase
  std::unique_ptr<Impl> impl_;
};

}  // namespace fdem
