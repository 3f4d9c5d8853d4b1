// Unit tests of cracks (SPEC 1.6): embedding in the plate mesh, splitting,
// the aperture offset, and build_mesh with cracks, on the Gmsh plate and on
// imported meshes.
#include <gtest/gtest.h>

#include "support/expect_input_error.hpp"
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "fdem/core/error.hpp"
#include "fdem/io/case.hpp"
#include "fdem/model/mesh_builder.hpp"
#include "support/plate_case.hpp"
#include "support/structured_mesh.hpp"

namespace fdem {
namespace {

constexpr double width = 25e-3, height = 50e-3;  // the paper's plate (SPEC 2)

/// The paper's horizontal crack (SPEC 3.2) with aperture `a`.
CrackSpec paper_crack(double a) {
  CrackSpec k;
  k.name = "crack";
  k.center = {12.5e-3, 25e-3};
  k.length = 16.6667e-3;
  k.angle = 0;
  k.aperture = a;
  k.tip_taper = 1e-3;
  return k;
}

Case plate_case(const std::vector<CrackSpec>& cracks, double mesh_size = 0.48e-3) {
  return test::plate_case(width, height, mesh_size, cracks);
}

double signed_area(const Mesh& m, std::size_t e) {
  const auto& t = m.triangles[e];
  return 0.5 * ((m.x[t[1]] - m.x[t[0]]) * (m.y[t[2]] - m.y[t[0]]) -
                (m.x[t[2]] - m.x[t[0]]) * (m.y[t[1]] - m.y[t[0]]));
}

/// (p - center) . n and (p - center) . t of node a.
double across(const Mesh& m, const CrackFaces& c, int32_t a) {
  return (m.x[a] - c.center[0]) * c.normal[0] + (m.y[a] - c.center[1]) * c.normal[1];
}
double along(const Mesh& m, const CrackFaces& c, int32_t a) {
  return (m.x[a] - c.center[0]) * c.tangent[0] + (m.y[a] - c.center[1]) * c.tangent[1];
}

/// The triangle's centroid across the crack line (times 3).
double centroid_across(const Mesh& m, const CrackFaces& c, std::size_t e) {
  double s = 0;
  for (int32_t a : m.triangles[e]) s += across(m, c, a);
  return s;
}

using test::expect_input_error;

std::size_t shared_tips(const CrackFaces& c) {
  std::size_t tips = 0;
  for (const auto& p : c.pairs) tips += p[0] == p[1];
  return tips;
}

/// What every split crack of a valid mesh satisfies, whatever its shape.
void expect_valid_split(const Mesh& m) {
  for (std::size_t e = 0; e < m.element_count(); ++e)
    ASSERT_GT(signed_area(m, e), 0) << "triangle " << m.triangle_ids[e];
  for (const CrackFaces& c : m.cracks) {
    SCOPED_TRACE("crack " + c.name);
    ASSERT_GE(c.pairs.size(), 2u);
    ASSERT_EQ(c.position.size(), c.pairs.size());
    std::set<int32_t> lower, upper;
    for (std::size_t k = 0; k < c.pairs.size(); ++k) {
      if (k > 0) {
        EXPECT_LT(c.position[k - 1], c.position[k]);
      }
      const auto [l, u] = c.pairs[k];
      // Only an end of the crack may be a shared tip.
      if (k > 0 && k + 1 < c.pairs.size()) {
        EXPECT_NE(l, u) << k;
      }
      if (l == u) continue;
      lower.insert(l);
      upper.insert(u);
    }
    // The faces are disconnected: no triangle on the upper side of the
    // line uses a lower-face node, and none below uses an upper-face node.
    for (std::size_t e = 0; e < m.element_count(); ++e) {
      const bool above = centroid_across(m, c, e) > 0;
      for (int32_t a : m.triangles[e])
        ASSERT_FALSE((above ? lower : upper).count(a))
            << "triangle " << m.triangle_ids[e] << (above ? " above" : " below")
            << " the crack uses node " << a << " of the other face";
    }
    // The face boundaries are paths along the crack with their triangles
    // on the left: +t on the upper face, -t on the lower.
    for (const char* face : {"lower", "upper"}) {
      const Boundary& b = m.boundaries.at("crack:" + c.name + ":" + face);
      const double sense = std::string(face) == "upper" ? 1 : -1;
      ASSERT_EQ(b.edges.size() + 1, c.pairs.size()) << face;
      for (std::size_t k = 0; k < b.edges.size(); ++k) {
        EXPECT_GT(sense * (along(m, c, b.edges[k][1]) - along(m, c, b.edges[k][0])), 0) << face;
        if (k > 0) {
          EXPECT_EQ(b.edges[k][0], b.edges[k - 1][1]) << face;
        }
      }
    }
    EXPECT_FALSE(m.boundaries.count("crack:" + c.name));
  }
}

// ---- the paper's plate and crack ---------------------------------------------

/// The paper's plate with its horizontal crack: the mesh as embedded (not
/// split), and built intact (enabled = false), closed (a = 0) and open
/// (a = 5e-8 m, the paper's 5e-5 mm).
class PaperCrack : public ::testing::Test {
 protected:
  static constexpr double a = 5e-8;
  static void SetUpTestSuite() {
    embedded_ = new Mesh(mesh_plate(plate_case({paper_crack(a)}).geometry));
    check_and_orient(*embedded_, "plate");
    CrackSpec off = paper_crack(a);
    off.enabled = false;
    intact_ = new Mesh(build_mesh(plate_case({off})));
    closed_ = new Mesh(build_mesh(plate_case({paper_crack(0)})));
    open_ = new Mesh(build_mesh(plate_case({paper_crack(a)})));
  }
  static void TearDownTestSuite() {
    for (Mesh* m : {embedded_, intact_, closed_, open_}) delete m;
  }
  static Mesh *embedded_, *intact_, *closed_, *open_;
};
Mesh* PaperCrack::embedded_ = nullptr;
Mesh* PaperCrack::intact_ = nullptr;
Mesh* PaperCrack::closed_ = nullptr;
Mesh* PaperCrack::open_ = nullptr;

TEST_F(PaperCrack, ReportsItsSizeAndFollowsTheCrack) {
  const CrackFaces& c = open_->cracks.at(0);
  std::printf("paper plate with crack: %zu triangles, %zu nodes, %zu crack pairs\n",
              open_->element_count(), open_->node_count(), c.pairs.size());
  // The paper reports 12,894 CST for its cracked plate; as for the intact
  // plate (test_mesh.cpp), Gmsh versions move the count by a few percent.
  EXPECT_NEAR(double(open_->element_count()), 12894.0, 0.05 * 12894.0);
  // Gmsh 4.8's 1D mesher (meshGEdge.cpp) puts floor(L / s + 1.99) nodes
  // on a curve of length L at uniform size s: floor(34.72 + 1.99) = 36.
  EXPECT_EQ(c.pairs.size(), 36u);
  // The ends are the crack's end points, to rounding of 2.5e-2 m (1e-17).
  EXPECT_NEAR(c.position.front(), -16.6667e-3 / 2, 1e-15);
  EXPECT_NEAR(c.position.back(), 16.6667e-3 / 2, 1e-15);
  EXPECT_NEAR(c.uniform_begin, -16.6667e-3 / 2 + 1e-3, 1e-15);
  EXPECT_NEAR(c.uniform_end, 16.6667e-3 / 2 - 1e-3, 1e-15);
  EXPECT_EQ(c.tangent, (std::array<double, 2>{1, 0}));
  EXPECT_EQ(c.normal, (std::array<double, 2>{0, 1}));
  EXPECT_EQ(c.aperture, a);
  EXPECT_EQ(open_->regions.at("body0").size(), open_->element_count());
  EXPECT_FALSE(open_->regions.count("body1"));
}

TEST_F(PaperCrack, NodeCountGrowsByTheNonTipCrackNodes) {
  const std::size_t on_crack = embedded_->boundaries.at("crack:crack").nodes.size();
  EXPECT_EQ(intact_->node_count(), embedded_->node_count());
  EXPECT_EQ(closed_->node_count(), embedded_->node_count() + on_crack - 2);
  EXPECT_EQ(open_->node_count(), closed_->node_count());
  EXPECT_EQ(closed_->cracks.at(0).pairs.size(), on_crack);
}

TEST_F(PaperCrack, IntactClosedAndOpenShareOneMesh) {
  ASSERT_EQ(closed_->element_count(), intact_->element_count());
  ASSERT_EQ(open_->element_count(), intact_->element_count());
  const CrackFaces& c = open_->cracks.at(0);
  std::set<int32_t> on_faces;
  for (const auto& p : c.pairs) on_faces.insert(p.begin(), p.end());
  // Every node keeps its reference position bit for bit, except the face
  // nodes of the open crack; duplicates sit exactly on their originals.
  for (std::size_t n = 0; n < intact_->node_count(); ++n) {
    EXPECT_EQ(closed_->x[n], intact_->x[n]);
    EXPECT_EQ(closed_->y[n], intact_->y[n]);
    if (on_faces.count(int32_t(n))) continue;
    EXPECT_EQ(open_->x[n], intact_->x[n]) << n;
    EXPECT_EQ(open_->y[n], intact_->y[n]) << n;
  }
  // Corner by corner, each triangle has the same reference positions.
  for (std::size_t e = 0; e < intact_->element_count(); ++e)
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(closed_->x[closed_->triangles[e][k]], intact_->x[intact_->triangles[e][k]]) << e;
      ASSERT_EQ(closed_->y[closed_->triangles[e][k]], intact_->y[intact_->triangles[e][k]]) << e;
    }
  EXPECT_TRUE(intact_->cracks.empty());
  EXPECT_FALSE(intact_->boundaries.count("crack:crack"));  // embedded, not a boundary
}

TEST_F(PaperCrack, FacesAreSplitAndDisconnected) {
  expect_valid_split(*closed_);
  expect_valid_split(*open_);
  const CrackFaces& c = closed_->cracks.at(0);
  EXPECT_EQ(shared_tips(c), 2u);
  EXPECT_EQ(c.pairs.front()[0], c.pairs.front()[1]);
  EXPECT_EQ(c.pairs.back()[0], c.pairs.back()[1]);
  // Closed: the two nodes of a pair coincide, on the crack line.
  for (std::size_t k = 0; k < c.pairs.size(); ++k) {
    const auto [l, u] = c.pairs[k];
    EXPECT_EQ(closed_->x[l], closed_->x[u]);
    EXPECT_EQ(closed_->y[l], closed_->y[u]);
    EXPECT_EQ(closed_->y[l], 25e-3);
    EXPECT_EQ(c.position[k], along(*closed_, c, l));
  }
  // Each tip is a corner of triangles on both sides.
  for (int32_t tip : {c.pairs.front()[0], c.pairs.back()[0]}) {
    int above = 0, below = 0;
    for (std::size_t e = 0; e < closed_->element_count(); ++e)
      for (int32_t n : closed_->triangles[e])
        if (n == tip) (centroid_across(*closed_, c, e) > 0 ? above : below)++;
    EXPECT_GT(above, 0);
    EXPECT_GT(below, 0);
  }
}

// The offset moves nodes of y = 25e-3 m by a/2 = 2.5e-8 m; each coordinate
// is rounded to its ulp, 3.5e-18 m, so the gap is exact to ~1e-17 m, far
// inside the 1e-15 m asked for.
TEST_F(PaperCrack, GapIsTheApertureAndTapersLinearlyToTheTips) {
  const CrackFaces& c = open_->cracks.at(0);
  const double begin = c.position.front(), end = c.position.back();
  int tapered = 0;
  for (std::size_t k = 0; k < c.pairs.size(); ++k) {
    const auto [l, u] = c.pairs[k];
    const double p = c.position[k];
    const double gap = (open_->y[u] - open_->y[l]);
    const double to_tip = std::min(p - begin, end - p);
    EXPECT_NEAR(gap, a * std::min(1.0, to_tip / 1e-3), 1e-15) << "position " << p;
    EXPECT_EQ(open_->x[u], open_->x[l]);                // the offset is along n only
    EXPECT_EQ(along(*open_, c, l), p);                  // positions along t do not change
    EXPECT_NEAR(across(*open_, c, u), gap / 2, 1e-17);  // symmetric about the line
    tapered += to_tip < 1e-3 && to_tip > 0;
  }
  // About two elements of 0.48 mm in each 1 mm taper.
  EXPECT_GE(tapered, 2);
}

// ---- other shapes ------------------------------------------------------------

TEST(Cracks, InclinedThirtyDegrees) {
  CrackSpec k = paper_crack(5e-8);
  k.angle = 30;
  const Mesh m = build_mesh(plate_case({k}, 1e-3));
  expect_valid_split(m);
  const CrackFaces& c = m.cracks.at(0);
  EXPECT_NEAR(c.tangent[0], std::sqrt(3.0) / 2, 1e-15);
  EXPECT_NEAR(c.tangent[1], 0.5, 1e-15);
  EXPECT_EQ(shared_tips(c), 2u);
  // The gap across the line and the position along it, as for the
  // horizontal crack; coordinates ~1e-2 m round to ~2e-18 m.
  for (std::size_t k2 = 0; k2 < c.pairs.size(); ++k2) {
    const auto [l, u] = c.pairs[k2];
    const double gap = across(m, c, u) - across(m, c, l);
    const double p = c.position[k2];
    const double to_tip = std::min(p - c.position.front(), c.position.back() - p);
    EXPECT_NEAR(gap, 5e-8 * std::min(1.0, to_tip / 1e-3), 1e-15) << p;
    EXPECT_NEAR(along(m, c, u), p, 1e-15);
  }
}

TEST(Cracks, SurfaceBreakingCrackHasOneTipAndSplitsItsSide) {
  CrackSpec k = paper_crack(5e-8);
  k.center = {0, 25e-3};  // on the left side: half of it is outside
  k.length = 10e-3;
  const Mesh m = build_mesh(plate_case({k}, 1e-3));
  expect_valid_split(m);
  const CrackFaces& c = m.cracks.at(0);
  EXPECT_EQ(shared_tips(c), 1u);
  const auto [l, u] = c.pairs.front();  // on the left side
  EXPECT_NE(l, u);
  EXPECT_EQ(c.position.front(), 0.0);
  EXPECT_NEAR(c.position.back(), 5e-3, 1e-15);
  EXPECT_EQ(c.uniform_begin, 0.0);  // no taper at the surface
  EXPECT_NEAR(c.uniform_end, 4e-3, 1e-15);
  EXPECT_NEAR(m.y[u] - m.y[l], 5e-8, 1e-15);  // fully open at the surface
  const Boundary& left = m.boundaries.at("left");
  EXPECT_TRUE(std::binary_search(left.nodes.begin(), left.nodes.end(), l));
  EXPECT_TRUE(std::binary_search(left.nodes.begin(), left.nodes.end(), u));
  EXPECT_EQ(left.nodes.size(), left.edges.size() + 2);  // two polylines, one name
  for (const auto& e : left.edges) {                    // each edge has both nodes on one side
    EXPECT_EQ(m.x[e[0]], 0.0);
    if (e[0] == u || e[1] == u) {
      EXPECT_GT(m.y[e[0]] + m.y[e[1]], 2 * 25e-3);
    }
    if (e[0] == l || e[1] == l) {
      EXPECT_LT(m.y[e[0]] + m.y[e[1]], 2 * 25e-3);
    }
  }
  EXPECT_FALSE(m.regions.count("body1"));
}

TEST(Cracks, CrackAcrossTheWidthMakesTwoBodies) {
  CrackSpec k = paper_crack(5e-8);
  k.length = 2 * width;  // clipped at both sides
  const Mesh m = build_mesh(plate_case({k}, 1e-3));
  expect_valid_split(m);
  const CrackFaces& c = m.cracks.at(0);
  EXPECT_EQ(shared_tips(c), 0u);
  EXPECT_EQ(c.position.front(), -width / 2);
  EXPECT_EQ(c.position.back(), width / 2);
  ASSERT_TRUE(m.regions.count("body1"));
  EXPECT_FALSE(m.regions.count("body2"));
  EXPECT_EQ(m.regions.at("body0").size() + m.regions.at("body1").size(), m.element_count());
  for (const char* body : {"body0", "body1"}) {
    std::set<bool> sides;
    for (int32_t e : m.regions.at(body)) sides.insert(centroid_across(m, c, e) > 0);
    EXPECT_EQ(sides.size(), 1u) << body;  // each body is on one side
  }
  for (const char* side : {"left", "right"}) {
    const Boundary& b = m.boundaries.at(side);
    const auto& end = std::string(side) == "left" ? c.pairs.front() : c.pairs.back();
    for (int32_t n : end) EXPECT_TRUE(std::binary_search(b.nodes.begin(), b.nodes.end(), n));
  }
}

TEST(Cracks, TwoCracks) {
  CrackSpec a = paper_crack(5e-8), b = paper_crack(0);
  a.name = "low";
  a.center = {12.5e-3, 15e-3};
  a.length = 8e-3;
  b.name = "high";
  b.center = {12.5e-3, 35e-3};
  b.length = 8e-3;
  b.angle = 30;
  const Case c = plate_case({a, b}, 1e-3);
  Mesh embedded = mesh_plate(c.geometry);
  check_and_orient(embedded, "plate");
  const Mesh m = build_mesh(c);
  expect_valid_split(m);
  ASSERT_EQ(m.cracks.size(), 2u);
  EXPECT_EQ(m.cracks[0].name, "low");
  EXPECT_EQ(m.cracks[1].name, "high");
  EXPECT_EQ(m.node_count(), embedded.node_count() +
                                embedded.boundaries.at("crack:low").nodes.size() - 2 +
                                embedded.boundaries.at("crack:high").nodes.size() - 2);
}

TEST(Cracks, CrackEndAtACornerIsSurfaceBreaking) {
  CrackSpec k = paper_crack(0);
  k.center = {0, 0};
  k.angle = 45;
  k.length = 10e-3;
  const Mesh m = build_mesh(plate_case({k}, 1e-3));
  expect_valid_split(m);
  const auto [l, u] = m.cracks.at(0).pairs.front();
  EXPECT_NE(l, u);
  EXPECT_EQ(m.x[l], 0.0);
  EXPECT_EQ(m.y[l], 0.0);
  // The corner's lower copy (below the 45 degree line) is on the bottom,
  // its upper copy on the left.
  const auto& bottom = m.boundaries.at("bottom").nodes;
  const auto& left = m.boundaries.at("left").nodes;
  EXPECT_TRUE(std::binary_search(bottom.begin(), bottom.end(), l));
  EXPECT_TRUE(std::binary_search(left.begin(), left.end(), u));
}

// ---- errors ---------------------------------------------------------------------

TEST(Cracks, RejectsBadCracksNamingTheKey) {
  CrackSpec outside = paper_crack(0);
  outside.name = "far";
  outside.center = {40e-3, 25e-3};
  outside.length = 5e-3;
  expect_input_error(
      [&] {
        build_mesh(plate_case({paper_crack(0), outside}, 1e-3));
      },
      "geometry.cracks.1: the crack has no part inside the plate");

  CrackSpec along_side = paper_crack(0);
  along_side.center = {12.5e-3, 50e-3};
  expect_input_error([&] { build_mesh(plate_case({along_side}, 1e-3)); },
                     "geometry.cracks.0: the crack runs along the top side");

  CrackSpec cross = paper_crack(0);
  cross.name = "cross";
  cross.angle = 90;
  cross.length = 5e-3;
  expect_input_error(
      [&] {
        build_mesh(plate_case({paper_crack(0), cross}, 1e-3));
      },
      "geometry.cracks.1: crack \"cross\" crosses or touches crack \"crack\"");
  cross.center = {12.5e-3, 27.5e-3};  // its lower end on the first crack
  expect_input_error(
      [&] {
        build_mesh(plate_case({paper_crack(0), cross}, 1e-3));
      },
      "crosses or touches");

  CrackSpec taper = paper_crack(0);
  taper.tip_taper = 16.6667e-3 / 2;
  expect_input_error([&] { build_mesh(plate_case({taper}, 1e-3)); },
                     "geometry.cracks.0.tip_taper: 0.00833335 m leaves no uniform aperture");
  taper.enabled = false;  // the same mesh, so the same check
  expect_input_error([&] { build_mesh(plate_case({taper}, 1e-3)); }, "geometry.cracks.0.tip_taper");

  expect_input_error([&] { build_mesh(plate_case({paper_crack(-1e-8)}, 1e-3)); },
                     "geometry.cracks.0.aperture: must be >= 0");
  expect_input_error(
      [&] {
        build_mesh(plate_case({paper_crack(0), paper_crack(0)}, 1e-3));
      },
      "geometry.cracks.1.name");
}

// A crack shorter than an element, without a taper to refuse it, is meshed
// as one edge between two interior tips: nothing splits, and the error
// names the crack (it once named contact, for an edge of two triangles).
TEST(Cracks, RejectsACrackOfOneEdgeNamingIt) {
  CrackSpec tiny = paper_crack(0);
  tiny.length = 1e-5;
  tiny.tip_taper = 0;
  expect_input_error([&] { build_mesh(plate_case({tiny}, 1e-3)); },
                     "geometry.cracks.0: the crack is a single element edge");
  tiny.center = {0.0, 25e-3};  // surface-breaking: its outer end splits
  EXPECT_EQ(build_mesh(plate_case({tiny}, 1e-3)).cracks.size(), 1u);
}

TEST(Cracks, RejectsAnApertureThatInvertsAnElement) {
  // Elements along the crack are about 1 mm tall: a 2 mm aperture pushes
  // each face through the next row of nodes.
  expect_input_error([] { build_mesh(plate_case({paper_crack(2e-3)}, 1e-3)); },
                     "geometry.cracks.0: the aperture 0.002 m of crack \"crack\" inverts element");
  // A tenth of the element size opens cleanly.
  EXPECT_NO_THROW(build_mesh(plate_case({paper_crack(1e-4)}, 1e-3)));
}

// ---- imported meshes -----------------------------------------------------------

/// A temporary .msh file, removed at the end of the test.
struct TempMsh {
  std::string path;
  explicit TempMsh(const Mesh& m, const std::string& name)
      : path((std::filesystem::temp_directory_path() /
              (std::to_string(::getpid()) + "_" + name + ".msh"))
                 .string()) {
    write_msh(m, path);
  }
  ~TempMsh() { std::remove(path.c_str()); }
};

/// A 4 x 2 grid of unit squares, each cut into two triangles, with a curve
/// "crack:<name>" through grid nodes (i, j) given in order.
Mesh grid_with_curve(const std::string& name, const std::vector<std::array<int, 2>>& nodes) {
  Mesh m = test::structured_rectangle(4, 2, 4, 2);
  Boundary& b = m.boundaries["crack:" + name];
  for (std::size_t k = 0; k + 1 < nodes.size(); ++k)
    b.edges.push_back({nodes[k][1] * 5 + nodes[k][0], nodes[k + 1][1] * 5 + nodes[k + 1][0]});
  for (const auto& [i, j] : nodes) b.nodes.push_back(j * 5 + i);
  std::sort(b.nodes.begin(), b.nodes.end());
  return m;
}

Mesh import(const Mesh& m, const std::string& name) {
  const TempMsh file(m, name);
  Case c;
  c.geometry.mesh = file.path;
  return build_mesh(c);
}

TEST(ImportedCracks, CrackCurveIsSplitAndClosed) {
  const Mesh m = import(grid_with_curve("x", {{1, 1}, {2, 1}, {3, 1}}), "interior_crack");
  expect_valid_split(m);
  EXPECT_EQ(m.node_count(), 15u + 1);  // only the middle node is not a tip
  const CrackFaces& c = m.cracks.at(0);
  EXPECT_EQ(c.name, "x");
  EXPECT_EQ(c.center, (std::array<double, 2>{2, 1}));
  EXPECT_EQ(c.tangent, (std::array<double, 2>{1, 0}));
  EXPECT_EQ(c.position, (std::vector<double>{-1, 0, 1}));
  EXPECT_EQ(shared_tips(c), 2u);
  EXPECT_EQ(c.aperture, 0.0);
  EXPECT_EQ(c.uniform_begin, -1.0);  // closed: no taper
  EXPECT_EQ(c.uniform_end, 1.0);
}

TEST(ImportedCracks, CurveAcrossTheMeshGivesTwoBodies) {
  // Listed right to left and vertical: the tangent still points to +x, or +y.
  const Mesh m = import(grid_with_curve("cut", {{4, 1}, {3, 1}, {2, 1}, {1, 1}, {0, 1}}), "cut");
  expect_valid_split(m);
  EXPECT_EQ(m.node_count(), 15u + 5);
  EXPECT_EQ(m.cracks.at(0).tangent, (std::array<double, 2>{1, 0}));
  EXPECT_TRUE(m.regions.count("body1"));
  EXPECT_EQ(m.boundaries.at("left").nodes.size(), 4u);  // 3 nodes, one on both faces

  const Mesh v = import(grid_with_curve("v", {{2, 2}, {2, 1}, {2, 0}}), "vertical");
  EXPECT_EQ(v.cracks.at(0).tangent, (std::array<double, 2>{0, 1}));
  expect_valid_split(v);
}

TEST(ImportedCracks, RejectsCurvesThatAreNotOneStraightSegment) {
  expect_input_error(
      [] {
        import(grid_with_curve("bent", {{1, 1}, {2, 1}, { 3, 2 }}), "bent");
      },
      "curve 'crack:bent' is not straight");
  Mesh branched = grid_with_curve("y", {{1, 1}, {2, 1}, {3, 1}});
  branched.boundaries["crack:y"].edges.push_back({7, 12});  // (2, 1) to (2, 2)
  branched.boundaries["crack:y"].nodes.push_back(12);
  expect_input_error([&] { import(branched, "branched"); },
                     "curve 'crack:y' is not one open chain of edges");
  expect_input_error([] { import(grid_with_curve("z", {{1, 1}, {2, 1}}), "one_edge"); },
                     "curve 'crack:z': the crack is a single element edge");
  // The rule of a case's crack name: crack_<name>_harmonics.png fits 255 bytes.
  const std::string long_name(236, 'k');
  expect_input_error([&] { import(grid_with_curve(long_name, {{1, 1}, {2, 1}, {3, 1}}), "long"); },
                     "': the crack name is 236 bytes long, more than 235");
  EXPECT_EQ(import(grid_with_curve(long_name.substr(1), {{1, 1}, {2, 1}, {3, 1}}), "long")
                .cracks.at(0)
                .name.size(),
            235u);
  // A crack curve on the outline is not between triangles.
  expect_input_error(
      [] {
        import(grid_with_curve("edge", {{0, 0}, { 1, 0 }}), "outline");
      },
      "is on the mesh's outline");
}

}  // namespace
}  // namespace fdem
