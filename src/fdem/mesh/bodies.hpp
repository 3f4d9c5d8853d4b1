#pragma once
/// \file Bodies: the connected pieces of a mesh, addressable as regions.
#include "fdem/mesh/mesh.hpp"

namespace fdem {

/// Adds one region per connected piece of the mesh (triangles joined
/// through shared nodes), named "body0", "body1", ... in order of each
/// piece's first triangle. A region of that name already in the mesh is
/// kept and its body is not added. Returns the number of bodies.
std::size_t add_body_regions(Mesh& mesh);

}  // namespace fdem
