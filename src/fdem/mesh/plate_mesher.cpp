/// \file mesh_plate: the rectangular plate, meshed by Gmsh's built-in
/// (geo) kernel and default 2D algorithm.
#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "fdem/core/error.hpp"
#include "fdem/mesh/gmsh_session.hpp"
#include "fdem/mesh/mesh_builder.hpp"

namespace fdem {

namespace {

/// The Gmsh entities of the plate that later steps refer to.
struct PlateEntities {
  int surface = 0;  ///< the plane surface tag
};

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void check_positive(double value, const std::string& key) {
  if (!(value > 0) || !std::isfinite(value))
    throw InputError(key + ": must be > 0 and finite (got " + number(value) + ")");
}

void check_plate(const GeometrySpec& g) {
  check_positive(g.width, "geometry.width");
  check_positive(g.height, "geometry.height");
  check_positive(g.mesh_size, "geometry.mesh_size");
  const double smallest = 1e-6 * std::min(g.width, g.height);
  if (g.mesh_size < smallest)
    throw InputError("geometry.mesh_size: " + number(g.mesh_size) + " is absurdly small for a " +
                     number(g.width) + " x " + number(g.height) +
                     " plate; it must be at least 1e-6 of the shorter side (" + number(smallest) +
                     ")");
}

/// Builds the rectangle [0, width] x [0, height] in the geo kernel, with
/// element size `mesh_size` at its corners, and names its sides (physical
/// curves bottom, right, top, left) and its surface (physical surface
/// "plate"). The model is synchronised on return. Crack curves are to be
/// added after this, embedded in `surface` with gmsh::model::mesh::embed,
/// before the mesh is generated.
PlateEntities add_plate_geometry(const GeometrySpec& g) {
  namespace geo = gmsh::model::geo;
  const double w = g.width, h = g.height, s = g.mesh_size;
  const int p0 = geo::addPoint(0, 0, 0, s);
  const int p1 = geo::addPoint(w, 0, 0, s);
  const int p2 = geo::addPoint(w, h, 0, s);
  const int p3 = geo::addPoint(0, h, 0, s);
  const int bottom = geo::addLine(p0, p1);
  const int right = geo::addLine(p1, p2);
  const int top = geo::addLine(p2, p3);
  const int left = geo::addLine(p3, p0);
  const int loop = geo::addCurveLoop({bottom, right, top, left});
  PlateEntities plate;
  plate.surface = geo::addPlaneSurface({loop});
  geo::synchronize();

  const std::pair<int, const char*> sides[] = {
      {bottom, "bottom"}, {right, "right"}, {top, "top"}, {left, "left"}};
  for (const auto& [curve, name] : sides)
    gmsh::model::setPhysicalName(1, gmsh::model::addPhysicalGroup(1, {curve}), name);
  gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, {plate.surface}), "plate");
  return plate;
}

}  // namespace

Mesh mesh_plate(const GeometrySpec& geometry) {
  check_plate(geometry);
  try {
    GmshSession session;
    gmsh::model::add("plate");
    add_plate_geometry(geometry);
    gmsh::model::mesh::generate(2);
    return read_gmsh_model("plate");
  } catch (...) {
    rethrow_as_input_error("plate: Gmsh failed to mesh the plate: ");
  }
}

}  // namespace fdem
