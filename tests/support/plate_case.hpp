#pragma once
// A Gmsh plate case of a given size and mesh with cracks, the rest defaults.
#include <vector>

#include "fdem/io/case.hpp"

namespace fdem::test {

inline Case plate_case(double width, double height, double mesh_size,
                       const std::vector<CrackSpec>& cracks) {
  Case c;
  c.geometry.width = width;
  c.geometry.height = height;
  c.geometry.mesh_size = mesh_size;
  c.geometry.cracks = cracks;
  return c;
}

}  // namespace fdem::test
