#pragma once
/// \file Per-element data precomputed once: connectivity, the reference edge
/// matrix F0 and its inverse, the reference area, in flat arrays, with the
/// elements grouped by colour for a deterministic threaded assembly.
#include <cstdint>
#include <vector>

#include "fdem/mesh/mesh.hpp"

namespace fdem {

/// Elements in colour order. No two elements of one colour share a node, so
/// a colour's elements add their forces to the nodes in parallel without
/// races, and every node receives its contributions in the same order
/// whatever the thread count: results are bit-identical for 1 or N threads.
struct ElementSet {
  /// Dof indices 2 n of the nodes n0, n1, n2 (CCW): where their x sits in
  /// the interleaved nodal arrays, precomputed for the force kernel.
  std::vector<uint32_t> d0, d1, d2;
  /// Inverse F0^{-1} of the reference edge matrix F0 = [X1 - X0, X2 - X0],
  /// row-major [1/m]. Its rows times -2 A0 are the reference edge normals.
  std::vector<double> g00, g01, g10, g11;
  std::vector<double> area0;   ///< reference area A0 [m^2]
  std::vector<int32_t> mesh_index;  ///< index of the element in Mesh::triangles
  std::vector<std::size_t> colour_begin;  ///< colour c spans [colour_begin[c], colour_begin[c+1])

  std::size_t size() const { return d0.size(); }
  std::size_t colour_count() const { return colour_begin.size() - 1; }
};

/// Builds the element set of an oriented mesh (greedy node-sharing colouring;
/// within a colour, elements keep mesh order).
ElementSet make_element_set(const Mesh& mesh);

}  // namespace fdem
