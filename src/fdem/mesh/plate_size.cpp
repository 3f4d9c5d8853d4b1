#include "fdem/mesh/plate_size.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "fdem/core/error.hpp"

namespace fdem {

namespace {

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void check_positive(double value, const std::string& key) {
  if (!(value > 0) || !std::isfinite(value))
    throw InputError(key + ": must be > 0 and finite (got " + number(value) + ")");
}

}  // namespace

void check_plate_size(const GeometrySpec& g) {
  check_positive(g.width, "geometry.width");
  check_positive(g.height, "geometry.height");
  check_positive(g.mesh_size, "geometry.mesh_size");
  for (const auto& [key, side] :
       {std::pair{"geometry.width", g.width}, {"geometry.height", g.height}}) {
    if (side < g.mesh_size)
      throw InputError(std::string(key) + ": " + number(side) +
                       " m is less than geometry.mesh_size (" + number(g.mesh_size) +
                       " m); the plate must be at least one element across");
    if (side < kMinPlateSide || side > kMaxPlateSide)
      throw InputError(std::string(key) + ": " + number(side) +
                       " m is outside the sizes of plate that Gmsh meshes, " +
                       number(kMinPlateSide) + " to " + number(kMaxPlateSide) + " m");
  }
  const double shorter = std::min(g.width, g.height), longer = std::max(g.width, g.height);
  if (g.mesh_size < 1e-6 * shorter)
    throw InputError("geometry.mesh_size: " + number(g.mesh_size) + " is absurdly small for a " +
                     number(g.width) + " x " + number(g.height) +
                     " plate; it must be at least 1e-6 of the shorter side (" +
                     number(1e-6 * shorter) + ")");
  if (longer > kMaxPlateAspect * shorter)
    throw InputError(std::string(g.width < g.height ? "geometry.width" : "geometry.height") + ": " +
                     number(shorter) + " m is too narrow for a plate " + number(longer) +
                     " m long; Gmsh meshes plates at most " + number(kMaxPlateAspect) +
                     " times longer than wide");
}

}  // namespace fdem
