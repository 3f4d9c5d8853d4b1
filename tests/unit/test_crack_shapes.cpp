// Unit tests of crack shapes (issue 17): `waviness` (sinusoidal faces) and
// `points` (a polyline), embedded by Gmsh, split and opened along the
// curve; the monitor pairs along it in their local frames; the bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "fdem/core/error.hpp"
#include "fdem/io/case.hpp"
#include "fdem/mesh/crack_frame.hpp"
#include "fdem/model/case_input.hpp"
#include "fdem/model/mesh_builder.hpp"
#include "fdem/model/validate.hpp"
#include "fdem/probe/crack_monitor.hpp"
#include "support/expect_input_error.hpp"
#include "support/plate_case.hpp"
#include "support/run_fdem.hpp"

namespace fdem {
namespace {

using Point = std::array<double, 2>;
using test::expect_input_error;

constexpr double kWidth = 10e-3, kHeight = 20e-3, kMesh = 0.5e-3;

Case plate(const std::vector<CrackSpec>& cracks) {
  return test::plate_case(kWidth, kHeight, kMesh, cracks);
}

/// A horizontal 6 mm crack through (5, 10) mm with faces of amplitude A
/// and wavelength 2 mm.
CrackSpec wavy(double amplitude, double aperture = 0) {
  CrackSpec k;
  k.name = "wavy";
  k.center = {5e-3, 10e-3};
  k.length = 6e-3;
  k.angle = 20;
  k.waviness = std::array<double, 2>{amplitude, 2e-3};
  k.aperture = aperture;
  k.tip_taper = 0.5e-3;
  return k;
}

/// A polyline with a 60 degree bend: 3 mm along +x, then 3 mm at 60 degrees.
CrackSpec bent(double aperture = 0) {
  CrackSpec k;
  k.name = "bent";
  k.points = {{2e-3, 8e-3}, {5e-3, 8e-3}, {6.5e-3, 8e-3 + 1.5e-3 * std::sqrt(3.0)}};
  k.aperture = aperture;
  k.tip_taper = 0.5e-3;
  return k;
}

double distance_to_segment(const Point& p, const Point& a, const Point& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double u =
      std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(p[0] - a[0] - u * dx, p[1] - a[1] - u * dy);
}

double distance_to_polyline(const Point& p, const std::vector<Point>& line) {
  double d = 1e300;
  for (std::size_t k = 0; k + 1 < line.size(); ++k)
    d = std::min(d, distance_to_segment(p, line[k], line[k + 1]));
  return d;
}

Point node(const Mesh& m, int32_t a) { return {m.x[std::size_t(a)], m.y[std::size_t(a)]}; }

/// Every face edge of the split crack is used by exactly one triangle,
/// in its own order (so the triangle lies on its left: the faces are cut
/// apart, each with its own side), and every triangle keeps a positive
/// area: what a split along a curve must give.
void expect_faces_cut_apart(const Mesh& m, const CrackFaces& c) {
  for (const char* face : {"lower", "upper"}) {
    const Boundary& b = m.boundaries.at("crack:" + c.name + ":" + face);
    for (const auto& e : b.edges) {
      int same = 0, reversed = 0;
      for (const auto& t : m.triangles)
        for (int k = 0; k < 3; ++k) {
          same += t[k] == e[0] && t[(k + 1) % 3] == e[1];
          reversed += t[k] == e[1] && t[(k + 1) % 3] == e[0];
        }
      EXPECT_EQ(same, 1) << face;
      EXPECT_EQ(reversed, 0) << face;
    }
  }
  for (const auto& t : m.triangles) {
    const Point a = node(m, t[0]), b = node(m, t[1]), d = node(m, t[2]);
    ASSERT_GT((b[0] - a[0]) * (d[1] - a[1]) - (d[0] - a[0]) * (b[1] - a[1]), 0);
  }
}

// The split faces of a wavy crack lie on the sinusoid y_local = A sin(2 pi
// u / lambda), u from the crack's first end along the chord. The plate
// mesher embeds the curve's samples, every min(h, lambda / 8) = 0.25 mm,
// as nodes; a node Gmsh would add inside a sample's segment lies on its
// chord, off the curve by at most the sagitta d^2 kappa_max / 8 with
// kappa_max = A (2 pi / lambda)^2: that bound (2e-6 m for A = 0.2 mm) is
// the tolerance. Two amplitudes meshed in turn also show the mesh cache's
// key covers `waviness` (the test cache is on): a stale mesh would follow
// the other sinusoid, 0.1 mm away.
TEST(CrackShapes, WavyFacesFollowTheSinusoid) {
  for (double amplitude : {0.1e-3, 0.2e-3}) {
    const CrackSpec k = wavy(amplitude);
    const Mesh m = build_mesh(plate({k}));
    ASSERT_EQ(m.cracks.size(), 1u);
    const CrackFaces& c = m.cracks[0];
    expect_faces_cut_apart(m, c);
    const double angle = k.angle * std::numbers::pi / 180, wave = 2 * std::numbers::pi / 2e-3;
    const Point t = {std::cos(angle), std::sin(angle)}, n = {-t[1], t[0]};
    const Point start = {k.center[0] - 3e-3 * t[0], k.center[1] - 3e-3 * t[1]};
    const double sagitta = std::pow(0.25e-3, 2) * amplitude * wave * wave / 8;
    ASSERT_GE(c.pairs.size(), 25u);  // 6 mm / 0.25 mm samples and more
    double far = 0;
    for (std::size_t p = 0; p < c.pairs.size(); ++p)
      for (int32_t a : c.pairs[p]) {
        const Point x = node(m, a);
        const double u = (x[0] - start[0]) * t[0] + (x[1] - start[1]) * t[1];
        const double v = (x[0] - start[0]) * n[0] + (x[1] - start[1]) * n[1];
        EXPECT_NEAR(v, amplitude * std::sin(wave * u), sagitta + 1e-12) << "pair " << p;
        far = std::max(far, std::abs(v));
      }
    EXPECT_GT(far, 0.9 * amplitude);  // the faces do wave
    // a = 0: the faces coincide, node for node.
    for (const auto& [lower, upper] : c.pairs) {
      EXPECT_EQ(m.x[std::size_t(lower)], m.x[std::size_t(upper)]);
      EXPECT_EQ(m.y[std::size_t(lower)], m.y[std::size_t(upper)]);
    }
  }
}

// The crack's length is taken along the curve: the positions are arc
// lengths, so the faces' extent is the polyline's length (6 mm for the
// bent crack, to round-off) and the tip taper runs along it. An open crack
// keeps each face edge at a/2 from the reference curve along that edge's
// own normal, on the uniform part (the mitred offset), to 1e-9 of a.
TEST(CrackShapes, PolylineFacesFollowTheSegmentsAndTheirLengthIsAlongThem) {
  const double a = 2e-6;
  const CrackSpec k = bent(a);
  const Mesh m = build_mesh(plate({k}));
  const CrackFaces& c = m.cracks.at(0);
  EXPECT_NEAR(c.position.back() - c.position.front(), 6e-3, 1e-15);
  EXPECT_NEAR(c.uniform_end - c.uniform_begin, 5e-3, 1e-15);
  ASSERT_EQ(c.line.size(), c.pairs.size());
  bool bend_is_a_node = false;
  for (std::size_t p = 0; p < c.line.size(); ++p) {
    EXPECT_LT(distance_to_polyline(c.line[p], k.points), 1e-15) << p;
    bend_is_a_node |= c.line[p] == k.points[1];
  }
  EXPECT_TRUE(bend_is_a_node);
  for (std::size_t p = 0; p + 1 < c.pairs.size(); ++p) {
    if (c.position[p] < c.uniform_begin || c.position[p + 1] > c.uniform_end) continue;
    const Point n = left_normal(edge_tangent(c, p));
    for (std::size_t q : {p, p + 1})
      for (int face = 0; face < 2; ++face) {
        const Point x = node(m, c.pairs[q][std::size_t(face)]);
        const double off = (x[0] - c.line[q][0]) * n[0] + (x[1] - c.line[q][1]) * n[1];
        EXPECT_NEAR(off, (face ? 0.5 : -0.5) * a, 1e-9 * a) << p << " " << q;
      }
  }
  expect_faces_cut_apart(m, c);
}

// The monitor pairs sit at equal arc lengths along the uniform part, on the
// curve, each in the frame of the face edge that holds it: on the bent
// crack the first leg's pairs have t = +x and the second leg's t at 60
// degrees (to 1e-12), where the chord's frame would be off by 30 degrees.
TEST(CrackShapes, MonitorPairsLieAlongTheCurveInItsLocalFrame) {
  const CrackSpec k = bent(0);
  const Mesh m = build_mesh(plate({k}));
  const CrackFaces& c = m.cracks.at(0);
  const int pairs = 10;
  CrackMonitor monitor(m, c, pairs, 1, {0.0, 1.0}, 1e-8, test::scratch_dir("shapes_monitor") / "c.csv");
  ASSERT_FALSE(monitor.straight());
  EXPECT_NEAR(monitor.length(), 6e-3, 1e-15);
  const double step = (c.uniform_end - c.uniform_begin) / pairs;
  for (int i = 0; i < pairs; ++i) {
    const auto [s, x, y] = monitor.pair_positions()[std::size_t(i)];
    EXPECT_NEAR(s, c.uniform_begin + (i + 0.5) * step, 1e-15) << i;
    EXPECT_LT(distance_to_polyline({x, y}, k.points), 1e-15) << i;
    // The bend is at arc length 3 mm from the start: s = 0 on the curve.
    const double angle = s < 0 ? 0.0 : std::numbers::pi / 3;
    const Point t = monitor.pair_tangents()[std::size_t(i)];
    const Point n = monitor.pair_normals()[std::size_t(i)];
    EXPECT_NEAR(t[0], std::cos(angle), 1e-12) << i;
    EXPECT_NEAR(t[1], std::sin(angle), 1e-12) << i;
    EXPECT_NEAR(n[0], -std::sin(angle), 1e-12) << i;
    EXPECT_NEAR(n[1], std::cos(angle), 1e-12) << i;
  }
}

// On a wavy crack each pair's tangent is the direction of the sinusoid's
// chord between the two samples of the mesher that bracket it (to 1e-9:
// the samples are nodes), which by the mean value theorem is the curve's
// tangent somewhere on that chord: within d kappa_max = d A (2 pi /
// lambda)^2 of the tangent at the pair, d = lambda / 8 = 0.25 mm (0.12 rad
// for A = 0.05 mm), while the chord of the whole crack would be off by up
// to atan(2 pi A / lambda) = 0.157 rad.
TEST(CrackShapes, WavyMonitorPairsFollowTheSinusoidsTangent) {
  const double amplitude = 0.05e-3;
  const CrackSpec k = wavy(amplitude);
  const Mesh m = build_mesh(plate({k}));
  CrackMonitor monitor(m, m.cracks.at(0), 15, 1, {0.0, 1.0}, 1e-8,
                       test::scratch_dir("shapes_wavy_monitor") / "c.csv");
  const double angle = k.angle * std::numbers::pi / 180, wave = 2 * std::numbers::pi / 2e-3;
  const Point t = {std::cos(angle), std::sin(angle)}, n = {-t[1], t[0]};
  const Point start = {k.center[0] - 3e-3 * t[0], k.center[1] - 3e-3 * t[1]};
  const double spacing = std::min(kMesh, 2e-3 / 8);
  const double count = std::ceil(k.length / spacing), d = k.length / count;
  const double tolerance = d * amplitude * wave * wave;
  double steepest = 0;
  for (std::size_t i = 0; i < monitor.pair_count(); ++i) {
    const auto [s, x, y] = monitor.pair_positions()[i];
    const double u = (x - start[0]) * t[0] + (y - start[1]) * t[1];
    const double u0 = std::floor(u / d) * d, u1 = u0 + d;
    const double chord = std::atan2(
        amplitude * (std::sin(wave * u1) - std::sin(wave * u0)), u1 - u0);
    const Point pt = monitor.pair_tangents()[i];
    const double local = std::atan2(pt[0] * n[0] + pt[1] * n[1], pt[0] * t[0] + pt[1] * t[1]);
    EXPECT_NEAR(local, chord, 1e-9) << i;
    EXPECT_NEAR(local, std::atan(amplitude * wave * std::cos(wave * u)), tolerance) << i;
    steepest = std::max(steepest, std::abs(local));
  }
  EXPECT_GT(steepest, 0.1);  // the faces slope: the chord's frame (0) fails the 1e-9 check
}

// `fdem mesh` writes a shaped crack's faces as the boundaries
// crack:<name>:lower and :upper of the .msh file, and its VTU tags.
TEST(CrackShapes, FdemMeshWritesTheFaces) {
  const test::fs::path dir = test::scratch_dir("shapes_fdem_mesh");
  test::fs::create_directories(dir);
  const std::string cases = std::string(FDEM_EXAMPLES);
  for (const char* file : {"bent_crack", "wavy_crack"}) {
    const test::Result r = test::fdem("mesh " + cases + "/" + file + ".toml -o " +
                                      (dir / (std::string(file) + ".msh")).string() +
                                      " --set geometry.mesh_size=1e-3");
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string msh = test::read(dir / (std::string(file) + ".msh"));
    EXPECT_NE(msh.find("\"crack:crack:lower\""), std::string::npos) << file;
    EXPECT_NE(msh.find("\"crack:crack:upper\""), std::string::npos) << file;
  }
  const test::Result r = test::fdem("mesh " + cases + "/bent_crack.toml -o " +
                                    (dir / "bent.vtu").string() + " --set geometry.mesh_size=1e-3");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string vtu = test::read(dir / "bent.vtu");
  EXPECT_NE(vtu.find("crack_face"), std::string::npos);
}

// ---- bad input ------------------------------------------------------------------

std::string case_text(const std::string& crack) {
  return "[time]\nduration = 1e-6\n[geometry]\nwidth = 10e-3\nheight = 20e-3\nmesh_size = 0.5e-3\n"
         "[[geometry.cracks]]\n" + crack + "\n";
}

void expect_refused(const std::string& crack, const std::string& message) {
  expect_input_error(
      [&] {
        const Case c = parse_case(case_text(crack), "shape.toml", {}, nullptr);
        build_mesh(c);
      },
      message);
}

TEST(CrackShapes, RejectsBadShapesNamingTheKey) {
  const std::string wave = "center = [5e-3, 10e-3]\nlength = 6e-3\n";
  expect_refused(wave + "waviness = [0.1e-3, 0.9e-3]",
                 "geometry.cracks.0.waviness: the wavelength 9e-04 m must be at least two mesh");
  expect_refused(wave + "waviness = [-1e-5, 2e-3]", "geometry.cracks.0.waviness: must be >= 0");
  expect_refused(wave + "waviness = [0.4e-3, 2e-3]",
                 "geometry.cracks.0.waviness: the amplitude 4e-04 m must be at most");
  expect_refused(wave + "waviness = [0.1e-3]", "geometry.cracks.0.waviness: expected an array of 2");
  expect_refused("points = [[2e-3, 8e-3]]", "geometry.cracks.0.points: needs at least 2 points");
  expect_refused("points = [[2e-3, 8e-3], [5e-3, 8e-3], [2e-3, 8e-3]]",
                 "geometry.cracks.0.points: point 2 (0.002, 0.008) repeats point 0");
  expect_refused("points = [[2e-3, 8e-3], [5e-3, 8e-3], [5e-3, 8e-3]]", "repeats point 1");
  expect_refused("points = [[2e-3, 8e-3], [6e-3, 8e-3], [6e-3, 10e-3], [4e-3, 6e-3]]",
                 "geometry.cracks.0.points: the polyline crosses itself");
  expect_refused("points = [[2e-3, 8e-3], [6e-3, 8e-3], [4e-3, 8e-3]]",
                 "geometry.cracks.0.points: the polyline turns back on itself at point 1");
  expect_refused("points = [[2e-3, 8e-3], [12e-3, 8e-3]]",
                 "geometry.cracks.0.points: the crack's point (0.012, 0.008) m is outside the plate");
  expect_refused("points = [[0.3e-3, 8e-3], [5e-3, 8e-3]]",
                 "geometry.cracks.0.points: the crack's point (0.0003, 0.008) m is 0.0003 m from "
                 "its outline");
  expect_refused("center = [5e-3, 0.7e-3]\nlength = 6e-3\nwaviness = [0.3e-3, 2e-3]",
                 "geometry.cracks.0: the crack's point");
  expect_refused("points = [[2e-3, 8e-3], [5e-3, 8e-3]]\nwaviness = [0.1e-3, 2e-3]",
                 "geometry.cracks.0.waviness: cannot be combined with geometry.cracks.0.points");
  expect_refused("points = [[2e-3, 8e-3], [5e-3, 8e-3]]\nlength = 3e-3",
                 "geometry.cracks.0.length: cannot be combined with geometry.cracks.0.points");
  expect_refused("center = [5e-3, 8e-3]\npoints = [[2e-3, 8e-3], [5e-3, 8e-3]]",
                 "geometry.cracks.0.center: cannot be combined with geometry.cracks.0.points");
}

// Cracks that interact: a polyline that crosses a straight crack, one that
// starts on another (a branch: refused, as touching), and a crack that
// enters a wavy crack's envelope (chord +- amplitude) without touching its
// chord are refused, naming the later crack.
TEST(CrackShapes, RejectsCrossingAndBranchingShapes) {
  const std::string flat = "name = \"flat\"\ncenter = [5e-3, 10e-3]\nlength = 6e-3\n";
  const auto second = [](const std::string& crack) {
    return "\n[[geometry.cracks]]\nname = \"second\"\n" + crack;
  };
  const std::string crosses = "geometry.cracks.1: crack \"second\" crosses or touches crack \"flat\"";
  expect_refused(flat + second("points = [[4e-3, 8e-3], [4e-3, 12e-3], [6e-3, 13e-3]]"), crosses);
  expect_refused(flat + second("points = [[5e-3, 10e-3], [6e-3, 13e-3]]"), crosses);  // a branch
  expect_refused(flat + "waviness = [0.3e-3, 2e-3]" +
                     second("center = [5e-3, 10.25e-3]\nlength = 2e-3"),
                 crosses);
  // Apart by more than the envelope: accepted.
  const Case c = parse_case(case_text(flat + "waviness = [0.3e-3, 2e-3]" +
                                      second("points = [[2e-3, 12e-3], [8e-3, 13e-3]]")),
                            "shape.toml", {}, nullptr);
  EXPECT_EQ(build_mesh(c).cracks.size(), 2u);
}

// The resolved case holds the shape keys as given and no segment keys for a
// polyline, so that it reads back to itself.
TEST(CrackShapes, ResolvedCaseReadsBack) {
  std::string resolved, again;
  parse_case(case_text("points = [[2e-3, 8e-3], [5e-3, 8e-3], [6e-3, 9e-3]]\n"
                       "[[geometry.cracks]]\nname = \"w\"\ncenter = [5e-3, 14e-3]\n"
                       "length = 4e-3\nwaviness = [0.1e-3, 2e-3]"),
             "shape.toml", {}, &resolved);
  EXPECT_EQ(resolved.find("length = 0.0166667"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("points = [[0.002, 0.008], [0.005, 0.008], [0.006, 0.009]]"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("waviness = [1e-04, 0.002]"), std::string::npos) << resolved;
  parse_case(resolved, "shape.toml", {}, &again);
  EXPECT_EQ(again, resolved);
}

}  // namespace
}  // namespace fdem
