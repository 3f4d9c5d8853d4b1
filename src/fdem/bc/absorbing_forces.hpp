#pragma once
/// \file Absorbing boundaries as a force term: Lysmer-Kuhlemeyer viscous
/// dashpots (Lysmer & Kuhlemeyer, J. Eng. Mech. Div. ASCE 95, 1969).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "fdem/material/elastic_constants.hpp"
#include "fdem/mesh/mesh.hpp"
#include "fdem/solver/force_term.hpp"

namespace fdem {

/// An absorbing condition on `boundary`.
struct Absorbing {
  std::string boundary;
  std::string key;  ///< the case key that names it, for messages
};

/// The dashpot impedances of the material behind an absorbing boundary.
struct DashpotImpedance {
  double normal = 0;      ///< rho c_p [Pa s/m]
  double tangential = 0;  ///< rho c_s [Pa s/m]
};

/// rho c_p and rho c_s of the material and plane: c_p from the P-wave
/// modulus lambda_f + 2 mu (plane stress or strain, ElasticConstants), c_s
/// = sqrt(mu / rho) (SPEC 4).
DashpotImpedance dashpot_impedance(const ElasticConstants& constants);

/// The viscous boundary of Lysmer & Kuhlemeyer (1969): on each boundary
/// edge, of outward unit normal n, the traction
///   t = -rho c_p (v.n) n - rho c_s (v - (v.n) n),
/// which a plane P or S wave at normal incidence meets as the rest of an
/// unbounded body. Lumped like TractionForces: an edge of reference length
/// l gives each of its two nodes the dashpot (l/2) Z_e, with
///   Z_e = rho c_p n n^T + rho c_s (I - n n^T),
/// so that node i feels f_i = -C_i v_i, C_i the sum over its edges.
/// Dofs that are prescribed take no force.
class AbsorbingForces final : public ForceTerm {
 public:
  /// `prescribed`: the sorted prescribed dofs. `element_dt`: the bulk
  /// term's stable step [s] (StableStep::dt_element), for stable_dt().
  /// Throws InputError naming the key of an unknown boundary or of a crack
  /// face (its dashpots would damp the clapping they are meant to measure).
  AbsorbingForces(const Mesh& mesh, const std::vector<Absorbing>& boundaries,
                  const DashpotImpedance& impedance, const std::vector<int32_t>& prescribed,
                  double element_dt);

  Phase phase() const override { return Phase::loads; }
  /// f_i = -C_i v_i^{n-1/2} at each loaded dof (see the .cpp for why not
  /// the centred velocity).
  void add_forces(const StepContext& step, NodalState& state) override;
  /// The energy the dashpots take out over the step, (C_i v_i^{n-1/2}) .
  /// v_bar dt with v_bar = (v^{n-1/2} + v^{n+1/2}) / 2 (the leapfrog's work
  /// identity, EnergyLedger), into `absorbed`.
  void add_energy(const StepContext& step, const NodalState& state,
                  StepEnergy& energy) const override;
  void loaded_dofs(std::vector<int32_t>& dofs, bool&) const override;
  void read_nodes(std::vector<int32_t>& nodes, bool&) const override {
    nodes.insert(nodes.end(), nodes_.begin(), nodes_.end());
  }
  /// The element limit lowered by the dashpots (see the .cpp).
  double stable_dt(const NodalState& state) const override;
  std::string stable_dt_cause() const override;

 private:
  /// C_i v_i^{n-1/2}, component `comp` of node k of the list.
  double dashpot_force(std::size_t k, int comp, const std::vector<double>& v) const;

  std::vector<int32_t> nodes_;                 ///< each node that carries a dashpot
  std::vector<std::array<double, 3>> matrix_;  ///< its C_i: xx, xy, yy [kg/(m s)]
  std::vector<std::array<bool, 2>> loaded_;    ///< whether its x and y dofs take the force
  std::string keys_;                           ///< the keys, for stable_dt_cause()
  double element_dt_ = 0;                      ///< the bulk term's stable step [s]
};

}  // namespace fdem
