#pragma once
/// \file The nodal state of the explicit scheme: what every force term
/// reads and the integrator advances (SPEC 1.1).
#include <cstddef>
#include <vector>

namespace fdem {

/// Nodal fields as flat arrays of 2 values per node, interleaved x, y.
/// Nodes [0, owned) belong to this process; nodes [owned, owned + ghosts)
/// are to be copies of other processes' nodes that a halo exchange fills.
/// Today every process holds arrays of every node (ghosts = 0): a run over
/// MPI ranks (solver/domain_split.hpp) splits the work and the exchange,
/// not this storage; its DomainSplit says which nodes a rank owns and which
/// it receives, and the others go stale there. Force terms read u and v and
/// add to f; only the integrator writes u, v and their next values.
struct NodalState {
  std::size_t owned = 0;   ///< nodes this process integrates
  std::size_t ghosts = 0;  ///< halo copies after them (0 without domain decomposition)
  std::vector<double> reference;  ///< X, the reference coordinates [m]
  std::vector<double> u;          ///< u^n [m]; current coordinates x = X + u
  std::vector<double> u_next;     ///< u^{n+1} once the step has drifted [m]
  std::vector<double> v;          ///< v^{n-1/2} before the kick, v^{n+1/2} after [m/s]
  std::vector<double> v_prev;     ///< v^{n-1/2} after the kick [m/s]
  std::vector<double> f;          ///< nodal forces f^n of the terms that add to nodes [N/m]
  std::vector<double> mass;       ///< lumped mass [kg/m]
  std::vector<double> inv_mass;   ///< 1 / mass [m/kg]

  std::size_t node_count() const { return owned + ghosts; }
  std::size_t dofs() const { return 2 * node_count(); }
};

}  // namespace fdem
