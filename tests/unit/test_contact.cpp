// Unit tests of the contact module (SPEC 1.4-1.5): discrete elements, cell
// search against brute force, the triangle-to-point penalty force, Coulomb
// friction with history, the Verlet skin and determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <random>
#include <set>

#include "fdem/contact/broad_phase.hpp"
#include "fdem/contact/contact.hpp"
#include "fdem/contact/contact_forces.hpp"
#include "fdem/contact/discrete_elements.hpp"
#include "fdem/contact/friction_history.hpp"
#include "fdem/core/error.hpp"
#include "support/simulation.hpp"
#include "support/structured_mesh.hpp"

namespace fdem {
namespace {

using Vec = std::array<double, 2>;

// ---------------------------------------------------------------------------
// Meshes built by hand.

/// Appends mesh b to mesh a; b's boundaries are renamed by `rename` (an
/// empty new name drops the boundary).
template <class Rename>
void append(Mesh& a, const Mesh& b, Rename rename) {
  const int32_t shift = int32_t(a.node_count());
  a.x.insert(a.x.end(), b.x.begin(), b.x.end());
  a.y.insert(a.y.end(), b.y.begin(), b.y.end());
  for (auto t : b.triangles) {
    for (int32_t& n : t) n += shift;
    a.triangles.push_back(t);
    a.triangle_ids.push_back(int64_t(a.triangles.size()));
  }
  for (const auto& [name, boundary] : b.boundaries) {
    const std::string to = rename(name);
    if (to.empty()) continue;
    Boundary& out = a.boundaries[to];
    for (auto e : boundary.edges) out.edges.push_back({e[0] + shift, e[1] + shift});
    for (int32_t n : boundary.nodes) out.nodes.push_back(n + shift);
  }
}

/// Two nx x ny blocks [0, w] x [0, h] with separate nodes, the upper one
/// `gap` above the lower in the reference configuration. The lower block's
/// top is "crack:c:lower", the upper block's bottom "crack:c:upper". With
/// `jitter` > 0, nodes move by up to jitter times the spacing: the crack
/// face nodes along x only (the faces stay flat, each with its own nodes),
/// the others in x and y; the block corners stay put.
/// A thread team of one thread.
ThreadTeam& team() { return test::context().team(); }

Mesh crack_blocks(double w, double h, int nx, int ny, double gap, double jitter = 0,
                  unsigned seed = 1) {
  Mesh lower = test::structured_rectangle(w, h, nx, ny);
  Mesh upper = test::structured_rectangle(w, h, nx, ny);
  for (double& y : upper.y) y += h + gap;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> r(-jitter, jitter);
  const double dx = w / nx, dy = h / ny;
  for (Mesh* m : {&lower, &upper}) {
    const double y0 = m == &lower ? 0.0 : h + gap;
    for (std::size_t n = 0; n < m->node_count(); ++n) {
      const bool side = m->x[n] < 0.5 * dx || m->x[n] > w - 0.5 * dx;
      const bool horizontal = m->y[n] < y0 + 0.5 * dy || m->y[n] > y0 + h - 0.5 * dy;
      if (!side) m->x[n] += r(rng) * dx;
      if (!side && !horizontal) m->y[n] += r(rng) * dy;
    }
  }
  Mesh m;
  append(m, lower,
         [](const std::string& n) { return n == "top" ? "crack:c:lower" : "lower:" + n; });
  append(m, upper,
         [](const std::string& n) { return n == "bottom" ? "crack:c:upper" : "upper:" + n; });
  mark_crack_curves(m);
  return m;
}

/// A block rotated by `angle` about its centre and moved to `centre`.
Mesh rotated_block(double w, double h, int nx, int ny, double angle, Vec centre) {
  Mesh m = test::structured_rectangle(w, h, nx, ny);
  const double c = std::cos(angle), s = std::sin(angle);
  for (std::size_t n = 0; n < m.node_count(); ++n) {
    const double x = m.x[n] - 0.5 * w, y = m.y[n] - 0.5 * h;
    m.x[n] = centre[0] + c * x - s * y;
    m.y[n] = centre[1] + s * x + c * y;
  }
  return m;
}

/// A frame: rotation by `angle`, then translation by `offset`, scaled by L.
struct Frame {
  double angle = 0, scale = 1;
  Vec offset{0, 0};
  Vec vector(Vec a) const {  // a rotated and scaled (no offset)
    const double c = std::cos(angle), s = std::sin(angle);
    return {scale * (c * a[0] - s * a[1]), scale * (s * a[0] + c * a[1])};
  }
  Vec point(Vec a) const {
    const Vec r = vector(a);
    return {offset[0] + r[0], offset[1] + r[1]};
  }
};

/// Two triangles in local coordinates (units of the frame's scale):
/// target T = (1, 0), (-1, 0), (0, -1), whose edge 0->1 (on y = 0) is
/// "crack:c:lower", and contactor C = (c0, c1, c2) whose edge 3->4 is
/// "crack:c:upper". Both CCW.
Mesh two_triangles(const Frame& fr, const std::array<Vec, 3>& c) {
  Mesh m;
  for (Vec p : {Vec{1, 0}, Vec{-1, 0}, Vec{0, -1}, c[0], c[1], c[2]}) {
    const Vec q = fr.point(p);
    m.x.push_back(q[0]);
    m.y.push_back(q[1]);
  }
  m.triangles = {{0, 1, 2}, {3, 4, 5}};
  m.triangle_ids = {1, 2};
  m.boundaries["crack:c:lower"] = {{{0, 1}}, {0, 1}};
  m.boundaries["crack:c:upper"] = {{{3, 4}}, {3, 4}};
  mark_crack_curves(m);
  return m;
}

ContactParams spec_of(int points, double friction = 0.5, double skin = 0.0,
                      ContactSurfaces surfaces = ContactSurfaces::cracks) {
  ContactParams s;
  s.penalty = 5e11;
  s.friction = friction;
  s.points_per_edge = points;
  s.skin = skin;
  s.surfaces = surfaces;
  return s;
}

std::vector<double> reference_of(const Mesh& m) {
  std::vector<double> x(2 * m.node_count());
  for (std::size_t n = 0; n < m.node_count(); ++n) x[2 * n] = m.x[n], x[2 * n + 1] = m.y[n];
  return x;
}

double dot(Vec a, Vec b) { return a[0] * b[0] + a[1] * b[1]; }
Vec node_vec(const std::vector<double>& f, int n) { return {f[2 * n], f[2 * n + 1]}; }

// ---------------------------------------------------------------------------
// Discrete elements.

TEST(DiscreteElements, AllBoundaryEdgesOfABlock) {
  // Bottom row (a, b, c) own the bottom edges, top row (a, c, d) the top,
  // the left column (a, c, d) the left, the right column (a, b, c) the
  // right; the two corner elements own two edges each: 2 nx + 2 ny - 2.
  const Mesh m = test::structured_rectangle(8e-3, 2e-3, 8, 2);
  const DiscreteElements d = find_discrete_elements(m, ContactSurfaces::all);
  EXPECT_EQ(d.size(), 2u * 8 + 2u * 2 - 2);
  int edges = 0;
  for (std::size_t i = 0; i < d.size(); ++i) edges += d.edge_count(i);
  EXPECT_EQ(edges, 2 * 8 + 2 * 2);  // every boundary edge exactly once
  // Right triangles with legs 1 mm: H_min = 1 / sqrt(2) mm.
  EXPECT_NEAR(d.min_height, 1e-3 / std::sqrt(2.0), 1e-18);
  EXPECT_NEAR(d.max_target_edge, 1e-3, 1e-18);
}

TEST(DiscreteElements, CrackFacesOnly) {
  const Mesh m = crack_blocks(8e-3, 2e-3, 8, 4, 0.0);
  const DiscreteElements d = find_discrete_elements(m, ContactSurfaces::cracks);
  ASSERT_EQ(d.size(), 16u);  // one element per face edge, 8 per face
  for (std::size_t i = 0; i < d.size(); ++i) {
    EXPECT_EQ(d.edge_count(i), 1);
    if (i > 0) {
      EXPECT_LT(d.element[i - 1], d.element[i]);
    }
    // The target edge is a crack edge, in the triangle's CCW order.
    const int k = std::countr_zero(unsigned(d.target_edges[i]));
    const int32_t a = d.nodes[i][k], b = d.nodes[i][(k + 1) % 3];
    EXPECT_NEAR(m.y[a], m.y[b], 1e-15);
    EXPECT_NEAR(m.y[a], 2e-3, 1e-15);
  }
  // The contact constructor sees the same set.
  EXPECT_EQ(Contact(m, spec_of(3)).element_count(), 16u);
}

TEST(DiscreteElements, BadInput) {
  const Mesh m = crack_blocks(8e-3, 2e-3, 8, 4, 0.0);
  // The values of [contact] are checked once, by validate()
  // (CaseReader tests); the mesh's faces are checked here.
  Mesh bad = m;
  bad.boundaries["crack:x:lower"] = {{{0, 99}}, {0, 99}};  // not an edge of the mesh
  mark_crack_curves(bad);
  EXPECT_THROW(find_discrete_elements(bad, ContactSurfaces::cracks), InputError);
  EXPECT_THROW(Contact(bad, spec_of(3)), InputError);
}

// ---------------------------------------------------------------------------
// Broad phase: the cell search against brute force.

/// Checks that the cell search finds exactly the brute-force couples of the
/// mesh's discrete elements with boxes grown by `margin`, in the same
/// order. Returns the number of couples, and counts in `shared` the
/// overlapping pairs that share a node, so a caller can check that the
/// exclusion was exercised.
std::size_t expect_same_couples(const Mesh& m, ContactSurfaces surfaces, double margin,
                                std::size_t* shared = nullptr, bool* dense = nullptr) {
  const DiscreteElements d = find_discrete_elements(m, surfaces);
  const std::vector<double> x = reference_of(m);
  const std::vector<double> u(x.size(), 0.0);
  std::vector<Box> boxes;
  element_boxes(d, x.data(), u.data(), margin, boxes);
  CellSearch search;
  std::vector<Couple> cells;
  search.find(boxes, d.nodes, cells);
  const std::vector<Couple> brute = brute_force_couples(boxes, d.nodes);
  EXPECT_EQ(cells.size(), brute.size());
  EXPECT_TRUE(cells == brute) << "cell search and brute force differ";
  for (const Couple& c : cells) EXPECT_FALSE(share_node(d.nodes[c.first], d.nodes[c.second]));
  // Cells are at least the largest box, so a box overlaps at most 2 x 2
  // cells: the occupied cells are at most 4 per element.
  double largest = 0;
  for (const Box& b : boxes) largest = std::max({largest, b.x1 - b.x0, b.y1 - b.y0});
  EXPECT_GE(search.cell_size(), largest);
  EXPECT_LE(search.cell_count(), 4 * d.size());
  if (dense) *dense = search.dense_grid();
  if (shared) {
    *shared = 0;
    for (std::size_t i = 0; i < d.size(); ++i)
      for (std::size_t j = i + 1; j < d.size(); ++j)
        *shared += boxes_overlap(boxes[i], boxes[j]) && share_node(d.nodes[i], d.nodes[j]);
  }
  return cells.size();
}

TEST(BroadPhase, CellSearchEqualsBruteForceOnJitteredCracks) {
  // Closed, overlapping (negative gap) and open cracks, several seeds,
  // both surface choices, tiny and large margins.
  for (unsigned seed = 1; seed <= 4; ++seed)
    for (double gap : {0.0, -0.05e-3, 0.3e-3})
      for (double margin : {1e-9, 0.05e-3, 0.4e-3})
        for (const ContactSurfaces surfaces : {ContactSurfaces::cracks, ContactSurfaces::all}) {
          SCOPED_TRACE(testing::Message() << "seed " << seed << " gap " << gap << " margin "
                                          << margin << " " << int(surfaces));
          const Mesh m = crack_blocks(6e-3, 1e-3, 24, 4, gap, 0.2, seed);
          std::size_t shared = 0;
          bool dense = false;
          const std::size_t n = expect_same_couples(m, surfaces, margin, &shared, &dense);
          EXPECT_TRUE(dense);  // a compact set: the dense cell array
          // An open crack with a margin below half the gap has no couple
          // across it, and on one face only node-sharing neighbours
          // overlap: both searches must then agree on an empty list.
          const bool across = gap <= 2 * margin || surfaces == ContactSurfaces::all;
          if (across) {
            EXPECT_GT(n, 0u);
          }
          EXPECT_GT(shared, 0u);  // node-sharing neighbours were there to exclude
        }
}

TEST(BroadPhase, CellSearchEqualsBruteForceOnRotatedBlocks) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(0, 2 * M_PI), pos(0, 6e-3), size(0.5, 2.0);
  for (int trial = 0; trial < 6; ++trial) {
    Mesh m;
    for (int b = 0; b < 5; ++b) {
      // Blocks of different element sizes (the cell side follows the
      // largest), some overlapping, some apart.
      const Mesh block =
          rotated_block(2e-3 * size(rng), 1e-3 * size(rng), 6, 3, angle(rng), {pos(rng), pos(rng)});
      append(m, block, [b](const std::string& n) { return "b" + std::to_string(b) + n; });
    }
    SCOPED_TRACE(testing::Message() << "trial " << trial);
    EXPECT_GT(expect_same_couples(m, ContactSurfaces::all, 0.02e-3), 0u);
    expect_same_couples(m, ContactSurfaces::all, 0.0);
  }
  // Far-apart blocks: many empty cells between them, found through the
  // hash table without a dense grid.
  Mesh m;
  append(m, rotated_block(1e-3, 1e-3, 4, 4, 0.3, {0, 0}), [](const std::string& n) { return n; });
  append(m, rotated_block(1e-3, 1e-3, 4, 4, 0.1, {1.0, 3.0}),
         [](const std::string& n) { return "far" + n; });
  append(m, rotated_block(1e-3, 1e-3, 4, 4, 0.2, {0.4e-3, 0.3e-3}),
         [](const std::string& n) { return "near" + n; });
  bool dense = true;
  EXPECT_GT(expect_same_couples(m, ContactSurfaces::all, 1e-5, nullptr, &dense), 0u);
  EXPECT_FALSE(dense);  // 1e7 cells in the bounding box: the hash table
}

TEST(BroadPhase, ContactListMatchesBruteForceWithSkin) {
  // The list that Contact keeps: boxes grown by skin / 2 (SPEC 1.4).
  const Mesh m = crack_blocks(6e-3, 1e-3, 24, 4, 0.0, 0.2, 3);
  const double skin = 0.03e-3;
  Contact contact(m, spec_of(3, 0.5, skin));
  const std::vector<double> x = reference_of(m);
  std::vector<double> u(x.size(), 0.0), v(x.size(), 0.0), f(x.size(), 0.0);
  contact.add_forces(u.data(), v.data(), 1e-9, f.data(), team());
  const DiscreteElements d = find_discrete_elements(m, ContactSurfaces::cracks);
  std::vector<Box> boxes;
  element_boxes(d, x.data(), u.data(), 0.5 * skin, boxes);
  EXPECT_EQ(contact.couple_count(), brute_force_couples(boxes, d.nodes).size());
}

// ---------------------------------------------------------------------------
// Narrow phase: the normal force.

/// The contactor of the two-triangle tests, whose bottom edge 3->4 lies at
/// local y = g: T's target-edge midpoint (0, 0) is under it, C's own
/// target-edge midpoint (1.25, g) is outside T.
std::array<Vec, 3> contactor_at(double g) { return {Vec{-0.5, g}, Vec{3, g}, Vec{1, 2 + g}}; }

/// Runs one pass of the two-triangle mesh with C displaced by `shift`
/// (local, units of the frame's scale) and velocities v.
struct TwoTriangles {
  Frame frame;
  Mesh mesh;
  Contact contact;
  std::vector<double> u, v, f;
  TwoTriangles(const Frame& fr, double gap, const ContactParams& s)
      : frame(fr),
        mesh(two_triangles(fr, contactor_at(gap))),
        contact(mesh, s),
        u(12, 0.0),
        v(12, 0.0),
        f(12, 0.0) {}
  /// Sets C's displacement and velocity (local vectors, units of scale and
  /// scale per second).
  void move_contactor(Vec shift, Vec velocity = {0, 0}) {
    const Vec du = frame.vector(shift), dv = frame.vector(velocity);
    for (int n = 3; n < 6; ++n) {
      u[2 * n] = du[0], u[2 * n + 1] = du[1];
      v[2 * n] = dv[0], v[2 * n + 1] = dv[1];
    }
  }
  ContactPass pass(double dt = 1e-9) {
    std::fill(f.begin(), f.end(), 0.0);
    return contact.add_forces(u.data(), v.data(), dt, f.data(), team());
  }
};

TEST(NarrowPhase, PenetrationGivesPenaltyForceAlongTheEdgeNormal) {
  // P = midpoint of T's edge (n_t = 1) penetrates depth h (local units) into
  // C = (-0.5, -h), (3, -h), (1, 2 - h) through C's bottom edge: f_N =
  // A E_p h / H with A = l_t = 2 L and H = 2 L, along C's outward bottom
  // normal, local (0, -1) (SPEC 1.5). C starts a gap g above and is
  // displaced down by g + h, so the penetration comes through the
  // displacement, in a rotated, offset frame.
  //
  // Tolerances. Forces: the computed penetration h L is a difference of
  // node coordinates of size |X| ~ (1 + |offset|/L) L, each rounded to
  // eps |X|, so its relative error is ~ eps |X| / (h L) <= 2.2e-16 *
  // 11 / 1e-3 = 2.4e-12 for the smallest h; 1e-12 * max(1, |X|/(h L) /
  // 1000) keeps the bound with a margin and is far below any real error (a
  // wrong H or A is O(h), a wrong edge O(1)). Balance: the resultant and the
  // moment are sums of O(f_N) terms that cancel: 1e-12 relative to f_N and
  // f_N |x| (the brief's bound; the rounding is ~1e-15).
  const double E_p = 5e11, L = 1e-3;
  for (double angle : {0.0, 0.3, 2.0, -2.7})
    for (Vec offset : {Vec{0, 0}, Vec{4e-3, -7e-3}, Vec{-1e-2, 3e-3}})
      for (double h : {1e-3, 0.02, 0.1}) {  // beyond ~0.3 the left edge is nearer
        SCOPED_TRACE(testing::Message() << "angle " << angle << " h " << h);
        const double g = 0.1;
        TwoTriangles s({angle, L, offset}, g, spec_of(1));
        s.move_contactor({0, -(g + h)});
        const ContactPass pass = s.pass();
        const long double H = 2.0L * L, depth = (long double)(h)*L;
        const double f_n = double(2.0L * L * E_p * depth / H);
        const double potential = double(2.0L * L * E_p * depth * depth / (2 * H));
        const Vec n = s.frame.vector({0, -1.0 / L});  // unit: the scale undone
        const double reach = 1 + std::hypot(offset[0], offset[1]) / L;
        const double tol = 1e-12 * std::max(1.0, reach / (h * 1e3));
        const std::vector<double>& nf = s.contact.node_force();
        // Target side: half of f_N n_N at each end of the edge.
        for (int a : {0, 1})
          for (int c : {0, 1})
            EXPECT_NEAR(nf[2 * a + c], 0.5 * f_n * n[c], tol * f_n) << "node " << a;
        EXPECT_EQ(nf[4], 0.0);
        EXPECT_EQ(nf[5], 0.0);
        // Contactor side: -f_N n_N split by P's barycentric coordinates in
        // C, ratios of sub-triangle areas to 2 A_C = 7: lambda_2 = 3.5 h / 7
        // (triangle p0 p1 P), lambda_1 = (1 - 1.5 h) / 7 (triangle p2 p0 P).
        const long double l2 = h / 2.0L;
        const long double l1 = (1.0L - 1.5L * h) / 7.0L;
        const long double lam[3] = {1 - l1 - l2, l1, l2};
        for (int j = 0; j < 3; ++j)
          for (int c : {0, 1})
            EXPECT_NEAR(nf[2 * (3 + j) + c], -double(lam[j]) * f_n * n[c], tol * f_n)
                << "node " << 3 + j;
        EXPECT_NEAR(pass.potential, potential, tol * potential);
        EXPECT_EQ(pass.friction_dissipated, 0.0);
        // Force and moment balance about the origin, in the current
        // configuration.
        double fx = 0, fy = 0, moment = 0, scale = 0;
        for (int k = 0; k < 6; ++k) {
          const double x = s.mesh.x[k] + s.u[2 * k], y = s.mesh.y[k] + s.u[2 * k + 1];
          fx += nf[2 * k], fy += nf[2 * k + 1];
          moment += x * nf[2 * k + 1] - y * nf[2 * k];
          scale = std::max(scale, std::hypot(x, y));
        }
        EXPECT_LE(std::hypot(fx, fy), 1e-12 * f_n);
        EXPECT_LE(std::abs(moment), 1e-12 * f_n * scale);
        // The forces were added to f too, and the right nodes are flagged.
        for (int k = 0; k < 12; ++k) EXPECT_EQ(s.f[k], nf[k]);
        const std::vector<uint8_t> flags = s.contact.node_in_contact();
        EXPECT_EQ(flags, (std::vector<uint8_t>{1, 1, 0, 1, 1, 1}));
      }
}

TEST(NarrowPhase, ContactingEdgeMinimisesDepthOverHeight) {
  // A tiny target (edge half-length 1e-3 L) whose edge midpoint P sits at a
  // random point inside a fixed scalene contactor. The expected edge and
  // force come from point-line distances in long double, independent of
  // the kernel's area formulation. Tolerance: no digits cancel (every
  // barycentric coordinate >= 0.02), ~20 roundings, condition <= 50:
  // 20 * 50 * 1.1e-16 ~ 1e-13; 1e-12 leaves a margin.
  const double E_p = 5e11, L = 1e-3, half = 1e-3;
  const std::array<Vec, 3> c = {Vec{-0.5, 0}, Vec{3, 0}, Vec{1, 2}};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uni(0, 1), ang(-M_PI, M_PI);
  std::set<int> edges_seen;
  for (int trial = 0; trial < 60; ++trial) {
    double l[3] = {uni(rng) + 0.02, uni(rng) + 0.02, uni(rng) + 0.02};
    const double sum = l[0] + l[1] + l[2];
    for (double& x : l) x /= sum;
    const Vec p = {l[0] * c[0][0] + l[1] * c[1][0] + l[2] * c[2][0],
                   l[0] * c[0][1] + l[1] * c[1][1] + l[2] * c[2][1]};
    const Frame fr{ang(rng), L, {0, 0}};
    Mesh m;
    for (Vec q : {Vec{p[0] + half, p[1]}, Vec{p[0] - half, p[1]}, Vec{p[0], p[1] - half}, c[0],
                  c[1], c[2]}) {
      const Vec r = fr.point(q);
      m.x.push_back(r[0]), m.y.push_back(r[1]);
    }
    m.triangles = {{0, 1, 2}, {3, 4, 5}};
    m.triangle_ids = {1, 2};
    m.boundaries["crack:c:lower"] = {{{0, 1}}, {0, 1}};
    m.boundaries["crack:c:upper"] = {{{3, 4}}, {3, 4}};
    mark_crack_curves(m);
    Contact contact(m, spec_of(1));
    std::vector<double> u(12, 0.0), v(12, 0.0), f(12, 0.0);
    contact.add_forces(u.data(), v.data(), 1e-9, f.data(), team());
    // Expected: the edge e minimising h_e / H_e, in local coordinates.
    int best = -1;
    long double best_ratio = 2, best_h = 0, best_H = 0;
    Vec best_n{0, 0};
    for (int e = 0; e < 3; ++e) {
      const Vec a = c[e], b = c[(e + 1) % 3], o = c[(e + 2) % 3];
      const long double ex = b[0] - a[0], ey = b[1] - a[1], len = std::hypot(ex, ey);
      const long double h = std::abs(ex * (p[1] - a[1]) - ey * (p[0] - a[0])) / len;
      const long double H = std::abs(ex * (o[1] - a[1]) - ey * (o[0] - a[0])) / len;
      if (h / H < best_ratio) {
        best = e, best_ratio = h / H, best_h = h, best_H = H;
        // Unit normal of the edge pointing away from the opposite node.
        Vec n{double(ey / len), double(-ex / len)};
        if ((o[0] - a[0]) * n[0] + (o[1] - a[1]) * n[1] > 0) n = {-n[0], -n[1]};
        best_n = n;
      }
    }
    edges_seen.insert(best);
    const double f_n = double(2.0L * half * L * E_p * best_h / best_H);
    const Vec n = fr.vector({best_n[0] / L, best_n[1] / L});
    const Vec on_target = {contact.node_force()[0] + contact.node_force()[2],
                           contact.node_force()[1] + contact.node_force()[3]};
    EXPECT_NEAR(on_target[0], f_n * n[0], 1e-12 * f_n) << "trial " << trial;
    EXPECT_NEAR(on_target[1], f_n * n[1], 1e-12 * f_n) << "trial " << trial;
  }
  EXPECT_EQ(edges_seen.size(), 3u);  // every edge was the contacting one
}

TEST(NarrowPhase, NoForceOutside) {
  // P just outside C (a gap of 1e-9 L above the edge), then exactly on it:
  // no force, no potential, no node flagged.
  // (The touching case is unrotated, so that P lies on the edge exactly.)
  for (auto [angle, g] : {std::pair{0.4, 1e-9}, std::pair{0.0, 0.0}, std::pair{0.4, 0.2}}) {
    TwoTriangles s({angle, 1e-3, {1e-3, 0}}, g, spec_of(3));
    const ContactPass pass = s.pass();
    for (double x : s.contact.node_force()) EXPECT_EQ(x, 0.0);
    for (uint8_t b : s.contact.node_in_contact()) EXPECT_EQ(b, 0);
    EXPECT_EQ(pass.potential, 0.0);
  }
  // P inside C's box but outside C: moved by (0.3, -0.5), C's left edge
  // crosses y = 0 at x = 0.175, right of P = (0, 0), while the box starts
  // at x = -0.2. The couple is looked at, and the point test rejects it.
  TwoTriangles s({0.0, 1e-3, {0, 0}}, 0.0, spec_of(1));
  s.move_contactor({0.3, -0.5});
  s.pass();
  EXPECT_EQ(s.contact.couple_count(), 1u);
  for (double x : s.contact.node_force()) EXPECT_EQ(x, 0.0);
}

TEST(NarrowPhase, SeparatedBlocksFeelNothing) {
  // Jittered blocks 0.1 element apart: candidate couples exist (the gap is
  // inside the skin) but no point is inside a contactor.
  const Mesh m = crack_blocks(6e-3, 1e-3, 24, 4, 0.01e-3, 0.2, 2);
  Contact contact(m, spec_of(3, 0.5, 0.05e-3, ContactSurfaces::all));
  std::vector<double> u(2 * m.node_count(), 0.0), v(u.size(), 1.0), f(u.size(), 0.0);
  const ContactPass pass = contact.add_forces(u.data(), v.data(), 1e-9, f.data(), team());
  EXPECT_GT(contact.couple_count(), 0u);
  for (double x : contact.node_force()) EXPECT_EQ(x, 0.0);
  for (double x : f) EXPECT_EQ(x, 0.0);
  EXPECT_EQ(pass.potential, 0.0);
  EXPECT_EQ(pass.friction_dissipated, 0.0);
}

TEST(NarrowPhase, MaxPointStiffness) {
  // A E_p / H_min with A = 1 mm / 3 (n_t = 3), H_min = 1/sqrt(2) mm.
  const Mesh m = crack_blocks(8e-3, 4e-3, 8, 4, 0.0);
  const Contact contact(m, spec_of(3));
  // A few roundings on each side: 1e-14 relative.
  const double k = 1e-3 / 3 * 5e11 / (1e-3 / std::sqrt(2.0));
  EXPECT_NEAR(contact.max_point_stiffness(), k, 1e-14 * k);
  // The default skin: 0.1 of the smallest altitude.
  const double skin = 0.1e-3 / std::sqrt(2.0);
  EXPECT_NEAR(contact.skin(), skin, 1e-14 * skin);
}

// ---------------------------------------------------------------------------
// Friction.

TEST(Friction, StickThenSlipThenClearAfterSeparation) {
  // P penetrates depth h; C slides along its contacting edge (local +x) at
  // constant V, so h and f_N stay constant and P's velocity relative to C
  // is -V along n_T = +x. After n steps d = -n V dt and the tangential
  // force on P is +min(mu f_N, A E_p n V dt / l_c) along +x (SPEC 1.5,
  // paper eqs. 3-4); once the cap binds, each step dissipates
  // mu f_N V dt, and the total is mu f_N times the slip distance, the
  // relative displacement beyond the elastic d = mu f_N l_c / (A E_p).
  const double E_p = 5e11, L = 1e-3, mu = 0.5, h = 1e-3, dt = 1e-8;
  const double f_n = 2 * L * E_p * h * L / (2 * L);  // H = 2 L
  const double k_t = 2 * L * E_p / (3.5 * L);        // A E_p / l_c, l_c = 3.5 L
  const double reset = mu * f_n / k_t;
  const double step = reset / 10.5;  // the cap binds during step 11
  const double V = step / dt;        // [m/s]
  // A skin of 25 L: the excursions below stay inside it, so the couple stays
  // in the list and its history is cleared by the narrow phase itself.
  TwoTriangles s({0.7, L, {2e-3, 1e-3}}, 0.0, spec_of(1, mu, 25 * L));
  const Vec t = s.frame.vector({1.0 / L, 0});  // unit tangent
  double dissipated = 0, travelled = 0;
  int slipping = 0;
  for (int n = 1; n <= 30; ++n) {
    travelled += step;
    s.move_contactor({travelled / L, -h}, {V / L, 0});
    const ContactPass pass = s.pass(dt);
    const std::vector<double>& nf = s.contact.node_force();
    const double f_t = dot(node_vec(nf, 0), t) + dot(node_vec(nf, 1), t);
    // Tolerances: f_T is k_t |d| with d a sum of n equal terms (relative
    // error ~n eps), or mu f_N (~10 eps): 1e-12 relative is a wide bound;
    // a missed reset or a wrong k_t is O(1).
    const double expected = std::min(mu * f_n, k_t * n * step);
    EXPECT_NEAR(f_t, expected, 1e-12 * mu * f_n) << "step " << n;
    if (k_t * n * step > mu * f_n) {
      ++slipping;
      // Per step mu f_N (|d_trial| - reset): in steady slip |d_trial| =
      // reset + V dt; on the first slipping step n V dt - reset. The
      // difference of two numbers ~10 V dt amplifies the rounding of reset,
      // which carries that of f_N: the penetration h L is 1e-3 of the node
      // coordinates (offset frame), so f_N is good to ~eps * 1e3 * 3 ~
      // 1e-12, times 10.5 ~ 1e-11 of V dt. Bound 1e-10 of the step's
      // dissipation; forgetting the reset would be O(1).
      const double slip = std::min(step, n * step - reset);
      EXPECT_NEAR(pass.friction_dissipated, mu * f_n * slip, 1e-10 * mu * f_n * step);
    } else {
      EXPECT_EQ(pass.friction_dissipated, 0.0) << "step " << n;
    }
    EXPECT_GE(pass.friction_dissipated, 0.0);
    dissipated += pass.friction_dissipated;
  }
  EXPECT_EQ(slipping, 20);
  // The same bound for the total (errors of the 20 slipping steps add).
  EXPECT_NEAR(dissipated, mu * f_n * (travelled - reset), 1e-10 * mu * f_n * travelled);

  // Leave contact, then come back: the history was cleared, so the first
  // step back gives k_t V dt, not the cap. Twice: once lifted far clear of
  // T (the boxes part: the couple is skipped and its history dropped), once
  // moved aside so that P is inside C's box but outside C (the point test
  // clears it).
  for (Vec away : {Vec{travelled / L, 10.0}, Vec{0.3, -0.5}}) {
    s.move_contactor(away, {V / L, 0});
    EXPECT_FALSE(s.pass(dt).rebuilt);
    for (double x : s.contact.node_force()) EXPECT_EQ(x, 0.0);
    travelled += step;
    s.move_contactor({travelled / L, -h}, {V / L, 0});
    s.pass(dt);
    const std::vector<double>& nf = s.contact.node_force();
    const double f_t = dot(node_vec(nf, 0), t) + dot(node_vec(nf, 1), t);
    EXPECT_NEAR(f_t, k_t * step, 1e-12 * mu * f_n);
  }
}

TEST(Friction, HistoryIsKeptAcrossRemaps) {
  // Element 0 and 1 carry 3 points each, element 2 six. Keys survive,
  // new couples start at 0, dropped couples vanish.
  FrictionHistory h({3, 3, 6});
  h.remap({{0, 1}, {1, 2}});
  ASSERT_EQ(h.entry_count(0), 6u);
  ASSERT_EQ(h.entry_count(1), 9u);
  for (std::size_t k = 0; k < 9; ++k) h.entries(1)[k] = double(k + 1);
  h.entries(0)[2] = -4.0;
  h.live(1) = 1;
  h.remap({{0, 2}, {1, 2}});
  EXPECT_EQ(h.entry_count(0), 9u);
  for (std::size_t k = 0; k < 9; ++k) EXPECT_EQ(h.entries(0)[k], 0.0);
  for (std::size_t k = 0; k < 9; ++k) EXPECT_EQ(h.entries(1)[k], double(k + 1));
  EXPECT_EQ(h.live(1), 1);
  EXPECT_EQ(h.live(0), 0);
  EXPECT_EQ(h.nonzero_count(), 9u);
}

// ---------------------------------------------------------------------------
// Verlet skin and determinism.

TEST(Skin, RebuildsOnlyBeyondHalfTheSkin) {
  const Mesh m = crack_blocks(4e-3, 1e-3, 8, 2, 0.0);
  const double skin = 1e-5;
  Contact contact(m, spec_of(3, 0.5, skin));
  const DiscreteElements d = find_discrete_elements(m, ContactSurfaces::cracks);
  std::vector<double> u(2 * m.node_count(), 0.0), v(u.size(), 0.0), f(u.size(), 0.0);
  auto rebuilt = [&] {
    return contact.add_forces(u.data(), v.data(), 1e-9, f.data(), team()).rebuilt;
  };
  EXPECT_TRUE(rebuilt());   // the first pass builds the list
  EXPECT_FALSE(rebuilt());  // nothing moved
  const int32_t node = d.nodes[3][0];
  u[2 * node] = 0.49 * skin;
  EXPECT_FALSE(rebuilt());
  u[2 * node + 1] = -0.1 * skin;  // |u| = 0.500 skin > skin / 2
  EXPECT_TRUE(rebuilt());
  u[2 * node] += 0.45 * skin;  // measured from the last rebuild
  EXPECT_FALSE(rebuilt());
  // Node 0 is at the bottom of the lower block: no discrete element owns it.
  ASSERT_FALSE(std::binary_search(d.surface_nodes.begin(), d.surface_nodes.end(), 0));
  u[0] = 100 * skin;
  EXPECT_FALSE(rebuilt());
}

/// The two jittered blocks of a closed crack under a short sliding and
/// clapping motion. Returns node forces, potential and dissipation of every
/// step, so that runs can be compared bit for bit, and the rebuild count.
struct Trace {
  std::vector<std::vector<double>> forces;
  std::vector<double> potential, dissipated;
  int rebuilds = 0;
};

Trace sliding_run(const Mesh& m, const ContactParams& spec, int steps, int threads = 1) {
  Contact contact(m, spec);
  ThreadTeam& threads_team = test::context(threads).team();
  const std::size_t n = m.node_count();
  std::vector<double> u(2 * n, 0.0), v(2 * n, 0.0), f(2 * n, 0.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> r(-1, 1);
  // The upper block (y > 1 mm) starts pressed 2e-7 m into the lower one
  // and slides along +x; both get a smooth clapping velocity plus noise.
  const double dt = 1e-8;
  std::vector<double> base(2 * n);
  for (std::size_t k = 0; k < n; ++k) {
    const bool upper = k >= n / 2;  // crack_blocks numbers the upper block second
    u[2 * k + 1] = upper ? -2e-7 : 0.0;
    base[2 * k] = (upper ? 2.0 : -1.0) + 0.3 * r(rng);
    base[2 * k + 1] = 0.5 * std::sin(3e3 * m.x[k]) + 0.1 * r(rng);
  }
  Trace t;
  for (int s = 0; s < steps; ++s) {
    for (std::size_t k = 0; k < 2 * n; ++k) {
      v[k] = base[k] * std::cos(0.05 * s);
      u[k] += v[k] * dt;
    }
    std::fill(f.begin(), f.end(), 0.0);
    const ContactPass p = contact.add_forces(u.data(), v.data(), dt, f.data(), threads_team);
    t.forces.push_back(contact.node_force());
    t.potential.push_back(p.potential);
    t.dissipated.push_back(p.friction_dissipated);
    t.rebuilds += p.rebuilt;
  }
  return t;
}

/// Sum of the tangential force magnitudes of the run (x components).
double total_abs_fx(const Trace& t) {
  double s = 0;
  for (const auto& f : t.forces)
    for (std::size_t k = 0; k < f.size(); k += 2) s += std::abs(f[k]);
  return s;
}

TEST(Skin, TinySkinAndDefaultSkinGiveIdenticalResults) {
  // With a tiny skin the list is rebuilt at every step (and the friction
  // history remapped every time); with the default skin not at all over
  // this motion (< 0.4 um against skin/2 = 8.8 um). Bitwise equality shows
  // that the list only decides which couples are looked at, and that the
  // history survives rebuilds.
  const Mesh m = crack_blocks(6e-3, 1e-3, 24, 4, 0.0, 0.2, 4);
  const Trace tiny = sliding_run(m, spec_of(3, 0.3, 1e-15), 40);
  const Trace normal = sliding_run(m, spec_of(3, 0.3, 0.0), 40);
  EXPECT_EQ(tiny.rebuilds, 40);
  EXPECT_EQ(normal.rebuilds, 1);
  for (int s = 0; s < 40; ++s) {
    EXPECT_TRUE(tiny.forces[s] == normal.forces[s]) << "step " << s;
    EXPECT_EQ(tiny.potential[s], normal.potential[s]) << "step " << s;
    EXPECT_EQ(tiny.dissipated[s], normal.dissipated[s]) << "step " << s;
  }
  // The comparison is not vacuous: contact, friction and slip happened.
  double potential = 0, dissipated = 0;
  for (int s = 0; s < 40; ++s) potential += tiny.potential[s], dissipated += tiny.dissipated[s];
  EXPECT_GT(potential, 0.0);
  EXPECT_GT(dissipated, 0.0);
  EXPECT_GT(total_abs_fx(tiny), 0.0);
  // Newton's third law over the whole mesh, each step: the resultant of
  // all contact forces is a cancellation of O(max |f|) terms.
  for (const auto& f : tiny.forces) {
    double fx = 0, fy = 0, big = 0;
    for (std::size_t k = 0; k < f.size(); k += 2)
      fx += f[k], fy += f[k + 1], big = std::max({big, std::abs(f[k]), std::abs(f[k + 1])});
    EXPECT_LE(std::abs(fx) + std::abs(fy), 1e-12 * big * double(f.size()));
  }
}

TEST(Determinism, IdenticalRunsAndThreadCounts) {
  // A long strip, so that the couple list is long enough for the narrow
  // phase to run on several threads.
  const Mesh m = crack_blocks(60e-3, 1e-3, 240, 2, 0.0, 0.2, 9);
  const ContactParams spec = spec_of(3, 0.3, 0.0);
  ASSERT_GT(Contact(m, spec).element_count(), 400u);
  const Trace one = sliding_run(m, spec, 20, 1);
  const Trace again = sliding_run(m, spec, 20, 1);
  const Trace two = sliding_run(m, spec, 20, 2);
  {
    Contact c(m, spec);
    std::vector<double> u(2 * m.node_count(), 0.0), v(u.size(), 0.0), f(u.size(), 0.0);
    c.add_forces(u.data(), v.data(), 1e-9, f.data(), team());
    EXPECT_GT(c.couple_count(), 512u);  // above the narrow phase's serial cut-off
  }
  EXPECT_GT(total_abs_fx(one), 0.0);
  for (int s = 0; s < 20; ++s) {
    EXPECT_TRUE(one.forces[s] == again.forces[s]) << "step " << s;
    EXPECT_TRUE(one.forces[s] == two.forces[s]) << "step " << s;
    EXPECT_EQ(one.potential[s], two.potential[s]);
    EXPECT_EQ(one.dissipated[s], two.dissipated[s]);
  }
}

TEST(Contact, MovesKeepTheState) {
  // The pimpl moves with its history; the moved-to object carries on.
  const Mesh m = crack_blocks(4e-3, 1e-3, 8, 2, 0.0);
  Contact a(m, spec_of(3));
  std::vector<double> u(2 * m.node_count(), 0.0), v(u.size(), 0.0), f(u.size(), 0.0);
  a.add_forces(u.data(), v.data(), 1e-9, f.data(), team());
  const std::size_t couples = a.couple_count();
  Contact b = std::move(a);
  EXPECT_EQ(b.couple_count(), couples);
  EXPECT_FALSE(b.add_forces(u.data(), v.data(), 1e-9, f.data(), team()).rebuilt);
}

// Under a domain split only rank 0 and the owners of surface nodes sum the
// couples; a rank that owns none reports zeros, leaves its f alone, and
// takes rank 0's totals in the exchange after the kick (the rank values),
// so that every rank's energy accounting, and with it the runaway check,
// sees one process's numbers.
TEST(ContactForces, ARankWithoutSurfaceNodesTakesRankZerosTotals) {
  const Mesh m = crack_blocks(4e-3, 1e-3, 8, 2, 0.0, 0.2, 3);
  const ContactParams spec = spec_of(3, 0.3);
  NodalState state;
  state.owned = m.node_count();
  state.u.assign(2 * m.node_count(), 0.0);
  // The upper block (its nodes after the lower block's 9 x 3) pressed in.
  for (std::size_t n = 27; n < m.node_count(); ++n) state.u[2 * n + 1] = -2e-9;
  state.v.assign(state.u.size(), 0.0);
  state.u_next = state.u;
  state.f.assign(state.u.size(), 0.0);
  const StepContext step{0, 0.0, 1e-9, true, &team()};

  ContactForces whole(Contact(m, spec));
  whole.add_forces(step, state);
  const std::vector<double> whole_f = state.f;
  StepEnergy one;
  whole.add_energy(step, state, one);
  ASSERT_GT(one.contact, 0.0);

  DomainSplit split;
  split.ranks = 2;
  split.node_owner.assign(m.node_count(), 0);  // rank 1 owns no node
  std::vector<ContactForces> ranks;
  std::vector<double> values;
  for (int r = 0; r < 2; ++r) {
    split.rank = r;
    ranks.emplace_back(Contact(m, spec));
    ranks[r].set_domain(split);
    state.f.assign(state.u.size(), 0.0);
    ranks[r].add_forces(step, state);
    // Rank 0 adds one process's f; rank 1, which owns no node, adds none.
    EXPECT_EQ(state.f, r == 0 ? whole_f : std::vector<double>(state.u.size(), 0.0));
    std::vector<double> mine(ranks[r].values_per_rank());
    ranks[r].put_rank_values(state, mine);
    values.insert(values.end(), mine.begin(), mine.end());
  }
  StepEnergy before;
  ranks[1].add_energy(step, state, before);
  EXPECT_EQ(before.contact, 0.0);  // rank 1 summed nothing
  for (ContactForces& t : ranks) {
    t.take_rank_values(values);
    StepEnergy e;
    t.add_energy(step, state, e);
    EXPECT_EQ(e.contact, one.contact);
    EXPECT_EQ(e.friction, one.friction);
  }
}

}  // namespace
}  // namespace fdem
