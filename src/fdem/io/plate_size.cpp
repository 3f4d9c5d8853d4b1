#include "fdem/io/plate_size.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "fdem/core/error.hpp"
#include "fdem/core/short_number.hpp"

namespace fdem {

namespace {

void check_positive(double value, const std::string& key) {
  if (!(value > 0) || !std::isfinite(value))
    throw InputError(key + ": must be > 0 and finite (got " + short_number(value) + ")");
}

}  // namespace

void check_plate_size(const GeometrySpec& g) {
  check_positive(g.width, "geometry.width");
  check_positive(g.height, "geometry.height");
  check_positive(g.mesh_size, "geometry.mesh_size");
  for (const auto& [key, side] :
       {std::pair{"geometry.width", g.width}, {"geometry.height", g.height}}) {
    if (side < g.mesh_size)
      throw InputError(std::string(key) + ": " + short_number(side) +
                       " m is less than geometry.mesh_size (" + short_number(g.mesh_size) +
                       " m); the plate must be at least one element across");
    if (side < kMinPlateSide || side > kMaxPlateSide)
      throw InputError(std::string(key) + ": " + short_number(side) +
                       " m is outside the sizes of plate that Gmsh meshes, " +
                       short_number(kMinPlateSide) + " to " + short_number(kMaxPlateSide) + " m");
  }
  const double shorter = std::min(g.width, g.height), longer = std::max(g.width, g.height);
  if (g.mesh_size < 1e-6 * shorter)
    throw InputError("geometry.mesh_size: " + short_number(g.mesh_size) + " is absurdly small for a " +
                     short_number(g.width) + " x " + short_number(g.height) +
                     " plate; it must be at least 1e-6 of the shorter side (" +
                     short_number(1e-6 * shorter) + ")");
  if (longer > kMaxPlateAspect * shorter)
    throw InputError(std::string(g.width < g.height ? "geometry.width" : "geometry.height") + ": " +
                     short_number(shorter) + " m is too narrow for a plate " + short_number(longer) +
                     " m long; Gmsh meshes plates at most " + short_number(kMaxPlateAspect) +
                     " times longer than wide");
}

}  // namespace fdem
