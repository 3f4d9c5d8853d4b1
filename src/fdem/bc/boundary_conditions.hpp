#pragma once
/// \file Prescribed velocities (excitations, fixed and roller supports) and
/// boundary tractions, resolved onto the nodes of a mesh.
#include <cstdint>
#include <string>
#include <vector>

#include "fdem/bc/waveform.hpp"
#include "fdem/io/case.hpp"
#include "fdem/mesh/mesh.hpp"

namespace fdem {

/// The boundary `name` of `mesh`; InputError naming `key` and listing the
/// boundaries that exist when there is none.
const Boundary& find_boundary(const Mesh& mesh, const std::string& name, const std::string& key);

/// Everything the case imposes on the boundary.
class BoundaryConditions {
 public:
  /// Resolves `[[excitation]]` and `[[boundary_conditions]]` on `mesh`.
  /// A degree of freedom named by several entries takes the last excitation
  /// naming it, else the last support. Throws InputError naming the key.
  BoundaryConditions(const Case& c, const Mesh& mesh);

  /// Overwrites every prescribed velocity component of `v` (interleaved
  /// x, y per node) with its value at time `t` [s]; supports get zero.
  void apply_velocities(double t, double* v);

  /// Adds the nodal forces of the tractions at time `t` to `f` [N/m].
  void add_tractions(double t, double* f) const;

  /// Power of the tractions at time `t` on the mean velocity (v + v_prev)/2
  /// [W/m].
  double traction_power(double t, const double* v, const double* v_prev) const;

  /// The dofs add_tractions() adds to (a dof may appear more than once).
  const std::vector<int32_t>& loaded_dofs() const { return loaded_dofs_; }

  /// Prescribed degrees of freedom (2 node + component), sorted.
  const std::vector<int32_t>& prescribed_dofs() const { return dofs_; }

 private:
  /// Ramp factor of loaded dof k at time t: min(t / ramp, 1), 1 without ramp.
  double ramp(std::size_t k, double t) const;

  std::vector<int32_t> dofs_;          ///< prescribed dofs
  std::vector<int32_t> dof_waveform_;  ///< per prescribed dof: waveform index, -1 = zero
  std::vector<Waveform> waveforms_;
  std::vector<double> waveform_values_;  ///< scratch: each waveform at the current t
  std::vector<int32_t> loaded_dofs_;   ///< dof of each traction load
  std::vector<double> load_;           ///< its full-amplitude nodal force [N/m]
  std::vector<double> load_ramp_;      ///< its ramp time [s], 0 = constant
};

}  // namespace fdem
