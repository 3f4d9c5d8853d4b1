#pragma once
/// \file Per-element data precomputed once: connectivity, the reference edge
/// matrix F0 and its inverse, the reference area, in flat arrays, and the
/// corner force slots that make the threaded assembly deterministic.
#include <cstdint>
#include <vector>

#include "fdem/mesh/mesh.hpp"

namespace fdem {

/// Elements in mesh order (which order_spatially made space order: element k
/// of the set is triangle k of the mesh). The assembly writes each
/// element's three corner forces to slots of its own, past the nodal forces
/// in the force array: corner a of element k has its x at slot a 2E + k and
/// its y at a 2E + E + k (E elements), so a group of elements stores them as
/// whole vectors. A node pass then sums each node's slots in a fixed order
/// (its corners by element, then corner). No two elements write to the same
/// place and every node adds its terms in the same order whatever the
/// thread count: results are bit-identical for 1 or N threads.
struct ElementSet {
  /// Dof indices 2 n of the nodes n0, n1, n2 (CCW): where their x sits in
  /// the interleaved nodal arrays, for the gathers of u and v.
  std::vector<uint32_t> d0, d1, d2;
  /// Inverse F0^{-1} of the reference edge matrix F0 = [X1 - X0, X2 - X0],
  /// row-major [1/m]. Its rows times -2 A0 are the reference edge normals.
  std::vector<double> g00, g01, g10, g11;
  std::vector<double> area0;  ///< reference area A0 [m^2]
  /// Fixed chunks of elements, each a multiple of 8 long but the last: the
  /// threads take whole parts, and the damping power is summed per part
  /// and then in part order, so it too does not depend on the thread count.
  std::vector<std::size_t> part_begin;  ///< part p spans [part_begin[p], part_begin[p+1])
  std::size_t dofs = 0;                 ///< 2 x node count: the nodal forces come first
  std::vector<uint32_t> node_slot_begin;  ///< node n's corners are [b[n], b[n+1]) of node_slots
  std::vector<uint32_t> node_slots;       ///< x slot (a 2E + k) of each corner of each node

  std::size_t size() const { return d0.size(); }
  std::size_t part_count() const { return part_begin.size() - 1; }
  /// Length of the force array the assembly writes: the nodal forces, then
  /// six slots for each element.
  std::size_t force_size() const { return dofs + 6 * size(); }
};

/// The most parts an element set has.
constexpr std::size_t kMaxParts = 64;

/// The number of parts of a mesh of `elements` triangles: the largest power
/// of two that leaves each part at least 2048 elements, at most kMaxParts
/// (1 below 4096 elements, 4 for the paper's plate).
std::size_t part_count_for(std::size_t elements);

/// Builds the element set of an oriented mesh in `parts` parts (0: as
/// part_count_for chooses; at most kMaxParts).
ElementSet make_element_set(const Mesh& mesh, std::size_t parts = 0);

}  // namespace fdem
