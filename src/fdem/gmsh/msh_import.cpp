/// \file read_msh: a Gmsh .msh file read through the Gmsh API.
#include <gmsh.h>

#include "fdem/core/error.hpp"
#include "fdem/gmsh/gmsh_session.hpp"
#include "fdem/mesh/gmsh_module.hpp"

namespace fdem {

Mesh read_msh(const std::string& file, const std::string& source) {
  Mesh mesh;
  try {
    GmshSession session;
    gmsh::open(file);
    mesh = read_gmsh_model(source);
  } catch (...) {
    rethrow_as_input_error("geometry.mesh: cannot read '" + source + "': ");
  }
  if (mesh.triangles.empty())
    throw InputError(source + ": no 3-node triangles in the file (is it a meshed 2D .msh?)");
  return mesh;
}

}  // namespace fdem
