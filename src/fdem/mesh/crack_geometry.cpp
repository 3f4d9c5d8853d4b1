#include "fdem/mesh/crack_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <sstream>

#include "fdem/core/error.hpp"

namespace fdem {

namespace {

using Point = std::array<double, 2>;

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// Twice the signed area of triangle (o, a, b): > 0 when counter-clockwise.
double cross(const Point& o, const Point& a, const Point& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

/// Distance from p to the segment [a, b].
double distance_to_segment(const Point& p, const Point& a, const Point& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double u =
      std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(p[0] - a[0] - u * dx, p[1] - a[1] - u * dy);
}

/// Whether two segments cross, or come within `tol` of each other. Segments
/// that do not cross are nearest at one of their four end points.
bool segments_meet(const CrackSegment& a, const CrackSegment& b, double tol) {
  const Point &a0 = a.ends[0].point, &a1 = a.ends[1].point;
  const Point &b0 = b.ends[0].point, &b1 = b.ends[1].point;
  if (cross(a0, a1, b0) * cross(a0, a1, b1) < 0 && cross(b0, b1, a0) * cross(b0, b1, a1) < 0)
    return true;
  return std::min({distance_to_segment(a0, b0, b1), distance_to_segment(a1, b0, b1),
                   distance_to_segment(b0, a0, a1), distance_to_segment(b1, a0, a1)}) <= tol;
}

/// The crack p(s) = center + s t, |s| <= length / 2, clipped to the plate by
/// the slab method (Liang & Barsky 1984): each pair of parallel sides
/// bounds s to an interval, and the segment is the intersection.
CrackSegment clip(const CrackSpec& crack, const GeometrySpec& g, double tol,
                  const std::string& key) {
  const Point t = crack_tangent(crack);
  const Point& c = crack.center;
  const double size[2] = {g.width, g.height};
  const char* sides[2][2] = {{"left", "right"}, {"bottom", "top"}};
  double lo = -crack.length / 2, hi = crack.length / 2;
  const std::string outside = key + ": the crack has no part inside the plate [0, " +
                              number(g.width) + "] x [0, " + number(g.height) + "] m";
  for (int i = 0; i < 2; ++i) {
    if (std::abs(t[i]) * crack.length <= tol) {  // parallel to this pair of sides
      if (c[i] < -tol || c[i] > size[i] + tol) throw InputError(outside);
      for (int side = 0; side < 2; ++side)
        if (std::abs(c[i] - side * size[i]) <= tol)
          throw InputError(key + ": the crack runs along the " + sides[i][side] +
                           " side; a crack must lie inside the plate");
      continue;
    }
    const double s0 = -c[i] / t[i], s1 = (size[i] - c[i]) / t[i];
    lo = std::max(lo, std::min(s0, s1));
    hi = std::min(hi, std::max(s0, s1));
  }
  if (!(hi - lo > tol)) throw InputError(outside);

  CrackSegment segment;
  for (int e = 0; e < 2; ++e) {
    const double s = e == 0 ? lo : hi;
    CrackEnd& end = segment.ends[e];
    for (int i = 0; i < 2; ++i) {
      double& x = end.point[i];
      x = c[i] + s * t[i];
      for (double side : {0.0, size[i]}) {
        if (std::abs(x - side) > tol) continue;
        x = side;
        end.on_boundary = true;
      }
    }
  }
  return segment;
}

}  // namespace

std::array<double, 2> crack_tangent(const CrackSpec& crack) {
  const double angle = crack.angle * std::numbers::pi / 180;
  return {std::cos(angle), std::sin(angle)};
}

std::vector<CrackSegment> clip_cracks(const GeometrySpec& g) {
  const double tol = 1e-9 * std::max(g.width, g.height);
  std::vector<CrackSegment> segments;
  std::set<std::string> names;
  for (std::size_t i = 0; i < g.cracks.size(); ++i) {
    const CrackSpec& crack = g.cracks[i];
    const std::string key = "geometry.cracks." + std::to_string(i);
    if (!(crack.length > 0) || !std::isfinite(crack.length))
      throw InputError(key + ".length: must be > 0 and finite (got " + number(crack.length) + ")");
    if (!(crack.tip_taper >= 0))
      throw InputError(key + ".tip_taper: must be >= 0 (got " + number(crack.tip_taper) + ")");
    if (!names.insert(crack.name).second)
      throw InputError(key + ".name: \"" + crack.name + "\" is the name of an earlier crack");

    const CrackSegment segment = clip(crack, g, tol, key);
    for (std::size_t j = 0; j < segments.size(); ++j)
      if (segments_meet(segments[j], segment, tol))
        throw InputError(key + ": crack \"" + crack.name + "\" crosses or touches crack \"" +
                         g.cracks[j].name + "\" (geometry.cracks." + std::to_string(j) +
                         "); cracks must stay apart");

    const int tips = !segment.ends[0].on_boundary + !segment.ends[1].on_boundary;
    const double inside = std::hypot(segment.ends[1].point[0] - segment.ends[0].point[0],
                                     segment.ends[1].point[1] - segment.ends[0].point[1]);
    if (tips > 0 && tips * crack.tip_taper >= inside)
      throw InputError(key + ".tip_taper: " + number(crack.tip_taper) + " m leaves no uniform " +
                       "aperture: it must be shorter than " +
                       (tips == 2 ? "half the crack (" + number(inside / 2)
                                  : "the crack inside the plate (" + number(inside)) +
                       " m) at its " + std::to_string(tips) + " interior tip" +
                       (tips == 2 ? "s" : ""));
    segments.push_back(segment);
  }
  return segments;
}

}  // namespace fdem
