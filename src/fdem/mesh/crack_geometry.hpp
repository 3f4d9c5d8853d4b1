#pragma once
/// \file The cracks of a plate as segments: each crack of the case clipped
/// to the rectangle [0, width] x [0, height], and the checks the plate
/// mesher needs before it embeds them (SPEC 1.6).
#include <array>
#include <vector>

#include "fdem/io/case.hpp"

namespace fdem {

/// Unit tangent t = (cos angle, sin angle) of a crack, +x for angle 0.
std::array<double, 2> crack_tangent(const CrackSpec& crack);

/// One end of a crack segment inside the plate.
struct CrackEnd {
  std::array<double, 2> point{0.0, 0.0};  ///< position [m]; exactly on a side when on_boundary
  bool on_boundary = false;               ///< the end lies on the plate's outline: no tip there
};

/// The part of a crack that lies inside the plate.
struct CrackSegment {
  std::array<CrackEnd, 2> ends;  ///< in order along the crack tangent
};

/// Clips each crack of `g` (enabled or not: the mesh does not depend on it)
/// to the plate. An end within 1e-9 of the plate's longer side from the
/// outline is moved onto it; an end beyond the outline is cut back to it.
/// Throws InputError naming "geometry.cracks.<i>" for a length that is not
/// > 0, a tip_taper < 0, a name used twice, a crack with no part inside the
/// plate, one that runs along a side, two cracks that cross or touch, and a
/// tip_taper that leaves no uniform part (half the crack or more for a crack
/// with two interior tips). Precondition: width and height > 0.
std::vector<CrackSegment> clip_cracks(const GeometrySpec& g);

}  // namespace fdem
