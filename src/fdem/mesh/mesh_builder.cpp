/// \file build_mesh: the mesh a case asks for, oriented and checked.
#include "fdem/mesh/mesh_builder.hpp"

#include <filesystem>

#include "fdem/mesh/bodies.hpp"

namespace fdem {

Mesh build_mesh(const Case& c) {
  if (c.geometry.mesh.empty()) {
    Mesh mesh = mesh_plate(c.geometry);
    check_and_orient(mesh, "plate");
    add_body_regions(mesh);
    return mesh;
  }
  std::filesystem::path path(c.geometry.mesh);
  if (path.is_relative() && !c.base_dir.empty()) path = std::filesystem::path(c.base_dir) / path;
  const std::string file = path.lexically_normal().string();
  Mesh mesh = import_msh(file);
  check_and_orient(mesh, file);
  add_body_regions(mesh);
  return mesh;
}

}  // namespace fdem
