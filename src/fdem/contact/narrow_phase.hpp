#pragma once
/// \file Contact interaction (SPEC 1.5, paper section 2.4): triangle-to-point
/// penalty forces with Coulomb friction, for every candidate couple in both
/// directions.
#include <cstdint>
#include <vector>

#include "fdem/contact/broad_phase.hpp"
#include "fdem/contact/discrete_elements.hpp"
#include "fdem/contact/friction_history.hpp"
#include "fdem/io/case.hpp"

namespace fdem {

/// What one narrow-phase pass sums over the active points.
struct NarrowPass {
  double potential = 0;           ///< sum of A E_p h^2 / (2 H) [J/m]
  double dissipated = 0;          ///< friction work lost to slip this pass [J/m], >= 0
  std::size_t active_points = 0;  ///< (target point, contactor) pairs in contact
};

/// Couple lists shorter than this run on one thread: below it handing the
/// work to the other threads costs more than it saves.
constexpr long kCouplesParallelMin = 512;

/// The penalty forces of the candidate couples. Each couple's two
/// directions are computed into that couple's own slot (in parallel when
/// there are many couples), then the slots are added to the nodes serially
/// in couple order: every node receives the same additions in the same
/// order whatever the thread count, and a couple without an active point
/// adds nothing, so the result does not depend on which inactive couples
/// the list holds either. Allocates nothing once its buffers have grown.
class NarrowPhase {
 public:
  /// `d` and `reference` (X, 2 per node [m]) must outlive the object.
  /// Uses spec.penalty (E_p [Pa]), spec.friction (mu) and
  /// spec.points_per_edge (n_t >= 1).
  NarrowPhase(const DiscreteElements& d, const double* reference, const ContactSpec& spec);

  /// Carries the friction history over to a new candidate list (call after
  /// every rebuild, before the next run()).
  void remap(const std::vector<Couple>& couples);

  /// Contact forces for displacements u and velocities v (2 per node
  /// [m], [m/s]); advances the friction history by dt [s]. Sets node_force
  /// (2 per node [N/m]) and in_contact (1 per node) on the surface nodes,
  /// which are the only entries it touches.
  NarrowPass run(const std::vector<Couple>& couples, const double* u, const double* v, double dt,
                 double* node_force, uint8_t* in_contact);

  /// The friction history, laid out for the last remap().
  const FrictionHistory& history() const { return history_; }
  /// Writes the friction history (checkpoints).
  void save(BinaryWriter& out) const { history_.save(out); }
  /// Reads what save() wrote, laid out for `couples` (the loaded broad
  /// phase's list); throws InputError when it does not fit.
  void load(BinaryReader& in, const std::vector<Couple>& couples);

  /// What one couple contributed in the last pass.
  struct CoupleForces {
    double first[3][2];   ///< force on the nodes of `first` [N/m]
    double second[3][2];  ///< force on the nodes of `second` [N/m]
    double potential;     ///< [J/m]
    double dissipated;    ///< [J/m]
    uint32_t active;      ///< active points of the couple
    uint8_t touched;      ///< bit k: node k of first took a force; bit 3 + k: of second
  };

 private:
  /// Both directions of couple c.
  void couple_forces(std::size_t c, const Couple& couple, const double* u, const double* v,
                     double dt);
  /// Target t against contactor k: forces into ft (t's nodes) and fc (k's
  /// nodes), history in d (t's points).
  void target_against(int32_t t, int32_t k, const double* u, const double* v, double dt, double* d,
                      double ft[3][2], double fc[3][2], CoupleForces& out, int shift_t,
                      int shift_c) const;

  const DiscreteElements& d_;
  const double* reference_;
  double penalty_, friction_;
  int points_per_edge_;
  std::vector<int32_t> points_;  ///< target points of each discrete element
  FrictionHistory history_;
  std::vector<Box> current_;           ///< boxes at the current positions, no margin
  std::vector<CoupleForces> results_;  ///< one slot per couple
};

}  // namespace fdem
