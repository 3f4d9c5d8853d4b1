// The kick and drift sweep: its four-node AVX-512 path against its scalar
// path, bit for bit, and both against the leapfrog update written out.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "fdem/solver/element_set.hpp"
#include "fdem/solver/kick_drift.hpp"
#include "support/structured_mesh.hpp"

namespace fdem {
namespace {

/// A structured plate, plus a fan of 10 triangles around one node (two rows
/// of corner slots: the vector path hands its group to the scalar one) and
/// one node of no element (no row, as a node of no element of a rank's set
/// has: its group goes the scalar way too). 63 + 11 + 1 nodes: the sweep
/// ends with a group of fewer than four.
Mesh mixed_mesh() {
  Mesh m = test::structured_rectangle(1e-2, 1e-2, 8, 6);
  const int32_t centre = int32_t(m.node_count());
  m.x.push_back(5e-2);
  m.y.push_back(0);
  for (int i = 0; i < 10; ++i) {
    const double a = 2 * M_PI * i / 10;
    m.x.push_back(5e-2 + 1e-3 * std::cos(a));
    m.y.push_back(1e-3 * std::sin(a));
  }
  for (int i = 0; i < 10; ++i)
    m.triangles.push_back({centre, centre + 1 + i, centre + 1 + (i + 1) % 10});
  m.x.push_back(9e-2);  // no element
  m.y.push_back(9e-2);
  return m;
}

struct KickArrays {
  std::vector<double> vp, im, u, f, slots, v, u_next;
  KickDrift k;
};

/// Random state for every array the sweep reads; the zero pair stays zero.
KickArrays random_state(const ElementSet& s, std::size_t nodes) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-1, 1);
  KickArrays a;
  const auto fill = [&](std::vector<double>& x, std::size_t size, double scale) {
    x.resize(size);
    for (double& e : x) e = scale * d(rng);
  };
  fill(a.vp, 2 * nodes, 1e-3);
  fill(a.u, 2 * nodes, 1e-9);
  fill(a.f, 2 * nodes, 1e2);
  fill(a.slots, s.slot_size(), 1e2);
  a.slots[s.zero_slot()] = a.slots[s.zero_slot() + 1] = 0;
  a.im.resize(nodes);
  for (double& e : a.im) e = 1e3 * (1.5 + d(rng));
  a.v.assign(2 * nodes, 0);
  a.u_next.assign(2 * nodes, 0);
  a.k.keep = 0.999;
  a.k.scale = 4e-9 / 1.001;
  a.k.dt = 4e-9;
  a.k.vp = a.vp.data();
  a.k.inv_mass = a.im.data();
  a.k.u = a.u.data();
  a.k.f = a.f.data();
  a.k.slots = a.slots.data();
  a.k.v = a.v.data();
  a.k.u_next = a.u_next.data();
  return a;
}

TEST(KickDrift, FourNodePathGivesTheScalarPathsBits) {
  if (!__builtin_cpu_supports("avx512f") || !__builtin_cpu_supports("avx512dq"))
    GTEST_SKIP() << "this CPU has no AVX-512";
  const Mesh m = mixed_mesh();
  const ElementSet s = make_element_set(m);
  const long nodes = long(m.node_count());
  ASSERT_EQ(s.node_row_begin[64] - s.node_row_begin[63], 2u) << "the fan's centre: two rows";
  ASSERT_EQ(s.node_row_begin[nodes] - s.node_row_begin[nodes - 1], 0u) << "the lone node: no row";
  KickArrays scalar = random_state(s, std::size_t(nodes));
  KickArrays wide = random_state(s, std::size_t(nodes));
  kick_and_drift_nodes(s, scalar.k, 0, nodes, false);
  // In two calls, the first ending inside a group of four.
  kick_and_drift_nodes(s, wide.k, 0, 30, true);
  kick_and_drift_nodes(s, wide.k, 30, nodes, true);
  EXPECT_EQ(std::memcmp(scalar.v.data(), wide.v.data(), 8 * scalar.v.size()), 0);
  EXPECT_EQ(std::memcmp(scalar.u_next.data(), wide.u_next.data(), 8 * scalar.u_next.size()), 0);
}

// v = keep vp + scale f / m and u_next = u + dt v (Belytschko, Liu & Moran
// 2000, sec. 6.2.1), f the nodal force plus every corner force of the node,
// summed here in element order: the sweep sums in a tree, so the two agree
// to the round-off of about ten additions (1e-13 of the largest term).
TEST(KickDrift, IsTheLeapfrogUpdateOfTheSummedForces) {
  const Mesh m = mixed_mesh();
  const ElementSet s = make_element_set(m);
  const std::size_t nodes = m.node_count();
  KickArrays a = random_state(s, nodes);
  const bool avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
  kick_and_drift_nodes(s, a.k, 0, long(nodes), avx512);
  std::vector<double> f = a.f;
  for (std::size_t k = 0; k < m.triangles.size(); ++k)
    for (std::size_t c = 0; c < 3; ++c) {
      const std::size_t n = std::size_t(m.triangles[k][c]), slot = corner_slot(k, c);
      f[2 * n] += a.slots[slot];
      f[2 * n + 1] += a.slots[slot + 1];
    }
  for (std::size_t d = 0; d < 2 * nodes; ++d) {
    const double v = a.k.keep * a.vp[d] + a.k.scale * f[d] * a.im[d / 2];
    EXPECT_NEAR(a.v[d], v, 1e-13 * 1e2 * 4e-9 * 2.5e3 + 1e-16) << "dof " << d;
    EXPECT_NEAR(a.u_next[d], a.u[d] + a.k.dt * a.v[d], 1e-24) << "dof " << d;
  }
}

}  // namespace
}  // namespace fdem
