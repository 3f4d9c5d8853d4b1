#pragma once
/// \file Boundary tractions as a force term.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "fdem/mesh/mesh.hpp"
#include "fdem/solver/force_term.hpp"

namespace fdem {

/// A uniform traction on `boundary`, rising linearly over `ramp_time`.
struct Traction {
  std::string boundary;
  std::string key;                         ///< the case key that names it, for messages
  std::array<double, 2> traction = {0, 0};  ///< [Pa] (force per length)
  double ramp_time = 0;                     ///< [s], 0 = constant
};

/// The nodal forces of every traction: a uniform traction t on an edge of
/// reference length l is the force t l / 2 on each end node (the consistent
/// load of a linear edge). Dofs that are prescribed take no load.
class TractionForces final : public ForceTerm {
 public:
  /// `prescribed`: the sorted prescribed dofs. Throws InputError naming the
  /// key of an unknown boundary.
  TractionForces(const Mesh& mesh, const std::vector<Traction>& tractions,
                 const std::vector<int32_t>& prescribed);

  Phase phase() const override { return Phase::loads; }
  void add_forces(const StepContext& step, NodalState& state) override;
  /// The power of the tractions at t^n on the mean velocity
  /// (v^{n-1/2} + v^{n+1/2}) / 2, times dt.
  void add_energy(const StepContext& step, const NodalState& state,
                  StepEnergy& energy) const override;
  void loaded_dofs(std::vector<int32_t>& dofs, bool&) const override {
    dofs.insert(dofs.end(), dofs_.begin(), dofs_.end());
  }
  /// The loaded nodes (the work reads their v).
  void read_nodes(std::vector<int32_t>& nodes, bool&) const override {
    for (const int32_t d : dofs_) nodes.push_back(d / 2);
  }
  /// Whether any dof carries a load.
  bool empty() const { return dofs_.empty(); }

 private:
  /// Ramp factor of load k at time t: min(t / ramp, 1), 1 without ramp.
  double ramp(std::size_t k, double t) const;

  std::vector<int32_t> dofs_;   ///< dof of each load
  std::vector<double> load_;    ///< its full-amplitude nodal force [N/m]
  std::vector<double> ramp_;    ///< its ramp time [s], 0 = constant
};

}  // namespace fdem
