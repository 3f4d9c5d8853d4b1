#pragma once
/// \file Building the mesh of a case: a Gmsh plate, or an imported .msh.
#include <string>

#include "fdem/io/case.hpp"
#include "fdem/mesh/mesh.hpp"

namespace fdem {

/// Meshes the rectangle [0, width] x [0, height] with Gmsh (C++ API) at
/// `mesh_size`. Boundaries are named bottom, top, left and right; the
/// region "plate" holds every element. Throws InputError on bad sizes.
Mesh mesh_plate(const GeometrySpec& geometry);

/// Imports a Gmsh .msh file (any format version Gmsh 4.8 reads). Physical
/// curves become boundaries, physical surfaces become regions; 3-node
/// triangles are the only 2D elements accepted. Throws InputError naming
/// the file.
Mesh import_msh(const std::string& path);

/// Writes `mesh` as an ASCII Gmsh .msh 4.1 file: boundaries become named
/// physical curves and regions named physical surfaces, node tags are the
/// indices + 1 and triangle tags are `triangle_ids` (when unique and > 0),
/// so that import_msh reads back the same mesh. Precondition: `mesh` has
/// passed check_and_orient. Throws OutputError naming `path`.
void write_msh(const Mesh& mesh, const std::string& path);

/// The mesh of a case: `geometry.mesh` (relative to the case file's folder)
/// when given, else the plate. The result is oriented and checked, and its
/// connected pieces are regions body0, body1, ... (add_body_regions).
Mesh build_mesh(const Case& c);

}  // namespace fdem
