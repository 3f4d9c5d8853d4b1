#pragma once
/// \file Renumbering a mesh in space order, for memory locality.
#include "fdem/mesh/mesh.hpp"

namespace fdem {

/// Renumbers nodes by (y, x) and triangles by the (y, x) of their centroids,
/// remapping boundaries, regions and cracks. Neighbours in space become
/// neighbours in memory: an element's nodes sit close together, and when a
/// colour of elements is split between threads each thread writes to its
/// own band of nodes, so the threads do not share cache lines (false
/// sharing made two threads slower than one before this ordering).
void order_spatially(Mesh& mesh);

}  // namespace fdem
