#pragma once
/// \file Integer tags of a mesh's regions, boundaries and crack faces, as
/// the VTU files carry them (docs/vtu-fields.md).
#include <cstdint>
#include <string>
#include <vector>

#include "fdem/mesh/mesh.hpp"

namespace fdem {

/// The tags of every cell and node of a mesh. A code k > 0 names entry
/// k - 1 of the matching name list; 0 is none.
struct MeshTags {
  /// Per triangle: 1 + the index in `region_names` of the first region (in
  /// name order) that holds it; 0 for a triangle in no region.
  std::vector<int32_t> region;
  /// Per node: 1 + the index in `boundary_names` of the first plain
  /// boundary (Boundary::Role::edge, in name order) through the node; 0
  /// for a node on none. A corner of the plate is on two sides and takes
  /// the first by name (bottom, left, right, top).
  std::vector<int32_t> boundary;
  /// Per node: 1 + the index of its crack in Mesh::cracks (case order); 0
  /// for a node on no crack face.
  std::vector<int32_t> crack;
  /// Per node: 1 on the lower face of a crack, 2 on the upper face, 3 on
  /// both (a crack-tip node that stays shared), 0 on neither.
  std::vector<int32_t> crack_face;
  std::vector<std::string> region_names;    ///< Mesh::regions' names, sorted
  std::vector<std::string> boundary_names;  ///< the plain boundaries' names, sorted
  std::vector<std::string> crack_names;     ///< Mesh::cracks' names, in case order
};

/// Codes of MeshTags::crack_face.
inline constexpr int32_t kLowerFace = 1;
inline constexpr int32_t kUpperFace = 2;

/// The tags of `mesh`.
MeshTags mesh_tags(const Mesh& mesh);

}  // namespace fdem
