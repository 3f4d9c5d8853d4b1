#pragma once
/// \file Triangles that overlap where they share nodes: a duplicated
/// triangle, or one laid over others, in a .msh file. Such a mesh ran and
/// changed the results (the overlapping triangles add their stiffness and
/// mass twice); it is refused instead.
#include <string>

#include "fdem/mesh/mesh.hpp"

namespace fdem {

/// Throws InputError starting with `source`, naming the elements (their
/// triangle_ids), when
/// - two triangles have the same three nodes (a duplicated triangle);
/// - an edge is shared by more than two triangles, or two triangles that
///   share an edge lie on the same side of it (a fold);
/// - the triangles around a node do not form one fan, a single chain of
///   triangles each sharing an edge with the next: they meet only at that
///   node (a triangle laid across others, or pieces joined at one node);
/// - the triangles around a node cover more than a full turn.
/// A crack split into two faces is no overlap: its faces have their own
/// nodes. Precondition: the mesh passed the rest of check_and_orient (node
/// indices in range, every triangle counter-clockwise).
void check_no_overlap(const Mesh& mesh, const std::string& source);

}  // namespace fdem
