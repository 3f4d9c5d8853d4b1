#pragma once
/// \file Renumbering a mesh in space order, for memory locality.
#include "fdem/mesh/mesh.hpp"

namespace fdem {

/// Renumbers nodes by (y, x) and triangles by the (y, x) of their centroids,
/// remapping boundaries, regions and cracks. Neighbours in space become
/// neighbours in memory: an element's nodes sit close together, a node's
/// elements are computed close together in time (its corner forces are
/// still in cache when the node sums them), and the parts of the element
/// set that the threads take are bands of the plate, so the threads do not
/// share cache lines (false sharing made two threads slower than one
/// before this ordering).
void order_spatially(Mesh& mesh);

}  // namespace fdem
