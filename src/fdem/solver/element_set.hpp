#pragma once
/// \file Per-element data precomputed once: connectivity, the reference edge
/// matrix F0 and its inverse, the reference area, in flat arrays, with the
/// elements split into parts for a deterministic threaded assembly.
#include <cstdint>
#include <vector>

#include "fdem/mesh/mesh.hpp"

namespace fdem {

/// Elements in mesh order (which order_spatially made space order: element k
/// of the set is triangle k of the mesh), split
/// into a fixed number of contiguous parts. A node that elements of two or
/// more parts share is a halo node: each part adds its forces on it to a
/// slot of its own, past the nodal forces in the force array, and the slots
/// are summed afterwards in part order. Parts therefore never write to the
/// same place, one thread can run each part without waiting for the others,
/// and every node receives its contributions in the same order whatever the
/// thread count: results are bit-identical for 1 or N threads. The number of
/// parts depends on the mesh only.
struct ElementSet {
  /// Dof indices 2 n of the nodes n0, n1, n2 (CCW): where their x sits in
  /// the interleaved nodal arrays, for the gathers of u and v.
  std::vector<uint32_t> d0, d1, d2;
  /// Where each corner's force goes in the force array: 2 n for a node of
  /// one part only, the part's slot for a halo node.
  std::vector<uint32_t> s0, s1, s2;
  /// Inverse F0^{-1} of the reference edge matrix F0 = [X1 - X0, X2 - X0],
  /// row-major [1/m]. Its rows times -2 A0 are the reference edge normals.
  std::vector<double> g00, g01, g10, g11;
  std::vector<double> area0;   ///< reference area A0 [m^2]
  std::vector<std::size_t> part_begin;  ///< part p spans [part_begin[p], part_begin[p+1])
  std::size_t dofs = 0;        ///< 2 x node count: the nodal forces come first
  std::vector<uint32_t> halo_dof;         ///< dof 2 n of each halo node
  std::vector<uint32_t> halo_slot_begin;  ///< halo node h has slots [b[h], b[h+1]), in part order

  std::size_t size() const { return d0.size(); }
  std::size_t part_count() const { return part_begin.size() - 1; }
  /// Length of the force array the assembly writes: the nodal forces, then
  /// two values for each halo slot.
  std::size_t force_size() const { return dofs + 2 * std::size_t(halo_slot_begin.back()); }
};

/// The most parts an element set has.
constexpr std::size_t kMaxParts = 64;

/// The number of parts of a mesh of `elements` triangles: the largest power
/// of two that leaves each part at least 2048 elements, at most 64 (1 below
/// 4096 elements, 4 for the paper's plate).
std::size_t part_count_for(std::size_t elements);

/// Builds the element set of an oriented mesh in `parts` parts (0: as
/// part_count_for chooses; at most kMaxParts and the element count).
ElementSet make_element_set(const Mesh& mesh, std::size_t parts = 0);

}  // namespace fdem
