/// \file import_msh: a Gmsh .msh file read through the Gmsh API.
#include <gmsh.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "fdem/core/error.hpp"
#include "fdem/mesh/gmsh_session.hpp"
#include "fdem/mesh/mesh_builder.hpp"

namespace fdem {

Mesh import_msh(const std::string& path) {
  const std::string context = "geometry.mesh: cannot read '" + path + "': ";
  // Gmsh only logs a missing file, so check that it can be read first.
  if (std::filesystem::is_directory(path)) throw InputError(context + "it is a directory");
  if (!std::ifstream(path)) throw InputError(context + std::strerror(errno));

  Mesh mesh;
  try {
    GmshSession session;
    gmsh::open(path);
    mesh = read_gmsh_model(path);
  } catch (...) {
    rethrow_as_input_error(context);
  }
  if (mesh.triangles.empty())
    throw InputError(path + ": no 3-node triangles in the file (is it a meshed 2D .msh?)");
  return mesh;
}

}  // namespace fdem
