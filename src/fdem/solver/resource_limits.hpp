#pragma once
/// \file Resource guards (`[limits]`): a mesh or an output too large stops
/// the run before it starts, with the size and the key that raises the
/// limit.
#include <cstddef>

#include "fdem/io/case.hpp"
#include "fdem/mesh/mesh.hpp"
#include "fdem/solver/simulation.hpp"

namespace fdem {

/// Before meshing a plate (no geometry.mesh): throws InputError when the
/// estimated element count width * height / (sqrt(3)/4 mesh_size^2), the
/// number of equilateral triangles of side mesh_size that tile the plate
/// (within a few % of Gmsh's count), exceeds limits.max_elements.
void check_planned_mesh(const Case& c);

/// After meshing: throws InputError when `mesh` has more elements than
/// limits.max_elements.
void check_mesh_size(const Case& c, const Mesh& mesh);

/// The output a run will write, estimated from its sizes [bytes]: every
/// number as 24 characters (17 significant digits, sign, exponent and a
/// separator), every index by its digits.
struct OutputEstimate {
  std::size_t snapshots = 0;  ///< fields/*.vtu files
  double snapshot = 0;        ///< bytes of one .vtu file
  double csv = 0;             ///< bytes of sensors.csv, energy.csv and crack_*.csv
  /// All of it [bytes].
  double total() const { return double(snapshots) * snapshot + csv; }
};

/// The estimate for `sim`, run to its end with its case's outputs.
OutputEstimate estimate_output(const Simulation& sim);

/// Throws InputError when estimate_output(sim) exceeds
/// limits.max_output_bytes.
void check_output_size(const Simulation& sim);

}  // namespace fdem
