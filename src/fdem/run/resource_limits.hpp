#pragma once
/// \file Resource guards (`[limits]`): a mesh or an output too large stops
/// the run before it starts, with the size and the key that raises the
/// limit.
#include <array>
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
  double sensors = 0;         ///< bytes of sensors.csv
  double energy = 0;          ///< bytes of energy.csv
  double cracks = 0;          ///< bytes of all crack_*.csv
  double lines = 0;           ///< bytes of all line_*.csv
  /// Bytes of the harmonics in summary.json: per sensor A_1..A_n and their
  /// ratios, per crack n for the aperture and n for the slip of each pair,
  /// per point of a sensor line n.
  double harmonics = 0;
  /// The CSV files [bytes].
  double csv() const { return sensors + energy + cracks + lines; }
  /// All of it [bytes].
  double total() const { return double(snapshots) * snapshot + csv() + harmonics; }
};

/// The estimate for `sim`, run to its end with the outputs of its case `c`.
OutputEstimate estimate_output(const Case& c, const Simulation& sim);

/// Throws InputError when estimate_output(c, sim) exceeds
/// limits.max_output_bytes, giving each part and the key that shrinks the
/// largest.
void check_output_size(const Case& c, const Simulation& sim);

}  // namespace fdem
