#pragma once
/// \file The leapfrog's kick and drift over all nodes, in blocks that the
/// threads share, with each block's kinetic energy on energy steps.
#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "fdem/core/thread_team.hpp"
#include "fdem/core/work_split.hpp"
#include "fdem/solver/bulk_forces.hpp"
#include "fdem/solver/domain_split.hpp"
#include "fdem/solver/nodal_state.hpp"

namespace fdem {

/// Central difference with mass-proportional damping C = alpha M, the
/// damping force taken at the mean velocity (v^{n-1/2} + v^{n+1/2})/2:
///   m (v^{n+1/2} - v^{n-1/2}) / dt = f^n - alpha m (v^{n+1/2} + v^{n-1/2})/2
/// (Belytschko, Liu & Moran 2000, sec. 6.2.1), then the drift
///   u^{n+1} = u^n + dt v^{n+1/2}
/// into u_next, so that the observers still see u^n. f^n is the nodal part
/// (state.f) plus the element forces by corner: one sweep over the nodes
/// adds those, kicks and drifts.
class Leapfrog {
 public:
  /// `prescribed`: the sorted prescribed dofs (their blocks' kinetic
  /// energy is summed again after the boundary velocities). `avx512`: the
  /// element loop's variant is "avx512" (kick_drift.hpp).
  Leapfrog(std::size_t nodes, double mass_damping, const std::vector<int32_t>& prescribed,
           bool avx512);

  double mass_damping() const { return alpha_; }

  /// v_prev = v^{n-1/2}; v = v^{n+1/2}; u_next = u^n + dt v^{n+1/2}. On
  /// energy steps, also each block's kinetic energy at t^n.
  void kick_and_drift(NodalState& s, const CornerForces& corners, double dt, bool energy_step,
                      ThreadTeam& team);

  /// The kinetic energy at t^n, sum of m |v_bar|^2 / 2 with v_bar the
  /// synchronised velocity, from the kick's blocks after the blocks that
  /// hold prescribed dofs are summed again (their velocities changed after
  /// the kick). The blocks in order: the same sum for any thread count, and
  /// under a domain split for any rank count (each block from its owner).
  /// Collective under a domain split.
  double kinetic_energy(const NodalState& s);

  /// The mass-damping loss of the step, alpha m v_bar^2 dt, of each block
  /// this process kicks (under a domain split, this rank's), once the
  /// boundary velocities are set: into block_damping(), whose other
  /// blocks' entries the exchange after the kick brings from their owners
  /// (Simulation). Nothing without mass damping.
  void block_damping_losses(const NodalState& s, double dt);
  /// The blocks' losses [J/m]: empty without mass damping.
  std::span<double> block_damping() { return block_damping_; }
  /// Adds the loss of the step to `damping`: the blocks in order, as
  /// kinetic_energy().
  void add_damping_loss(double& damping) const;

  /// From here on, the kick, the kinetic energy and the damping loss take
  /// only the blocks `domain` owns (this rank's share of a domain
  /// decomposition; null: every block), and the block sums come from the
  /// blocks' owners.
  void set_domain(const DomainSplit* domain);

  static constexpr long kNodeBlock = 64;

 private:
  long block_end(long b) const { return std::min((b + 1) * kNodeBlock, nodes_); }
  static double block_kinetic(const NodalState& s, long begin, long end);
  /// The sum of `per_block` over the blocks in order, each from its owner
  /// under a domain split (the others' entries zeroed, then summed over the
  /// ranks: x + 0 is exact).
  double sum_blocks(std::vector<double>& per_block) const;

  long nodes_;
  double alpha_;
  bool avx512_;
  /// Which thread takes which blocks of kNodeBlock nodes: follows the
  /// threads' measured speeds.
  WorkSplit split_;
  std::vector<double> block_kinetic_;    ///< kinetic energy per block, on energy steps [J/m]
  std::vector<double> block_damping_;    ///< mass-damping loss per block [J/m]; none without
  std::vector<long> prescribed_blocks_;  ///< the blocks that hold prescribed dofs, sorted
  const DomainSplit* domain_ = nullptr;
};

}  // namespace fdem
