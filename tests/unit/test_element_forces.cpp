// Element kernel: patch test, objectivity, small-strain agreement of the two
// laws, energy-force consistency, lumped mass.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fdem/material/elastic_constants.hpp"
#include "fdem/solver/element_forces.hpp"
#include "fdem/solver/element_set.hpp"
#include "fdem/solver/simulation.hpp"
#include "support/structured_mesh.hpp"

namespace fdem {
namespace {

/// The structured square with its interior nodes jittered by up to 20% of
/// the spacing, so that no element is a right triangle and the patch test
/// is not helped by symmetry.
Mesh irregular_square() {
  Mesh m = test::structured_rectangle(1e-2, 1e-2, 8, 8);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.2e-2 / 8, 0.2e-2 / 8);
  for (std::size_t n = 0; n < m.node_count(); ++n) {
    const bool edge = m.x[n] == 0 || m.y[n] == 0 || m.x[n] > 0.99e-2 || m.y[n] > 0.99e-2;
    if (!edge) {
      m.x[n] += jitter(rng);
      m.y[n] += jitter(rng);
    }
  }
  return m;
}

ElasticConstants steel_like(const std::string& plane = "stress") {
  MaterialSpec s;
  s.youngs_modulus = 10e9;
  s.poisson_ratio = 0.25;
  s.plane = plane;
  return elastic_constants(s);
}

/// u = G X at every node (G row-major).
std::vector<double> uniform_gradient(const Mesh& m, const double g[4]) {
  std::vector<double> u(2 * m.node_count());
  for (std::size_t n = 0; n < m.node_count(); ++n) {
    u[2 * n] = g[0] * m.x[n] + g[1] * m.y[n];
    u[2 * n + 1] = g[2] * m.x[n] + g[3] * m.y[n];
  }
  return u;
}

/// The Munjiza stress of F = I + G evaluated directly from b = F F^T in long
/// double: T = mu/J (b - I) + lambda/2 (J - 1/J) I (SPEC 1.2).
std::array<double, 3> munjiza_reference(const ElasticConstants& c, const double g[4]) {
  const long double f00 = 1.0L + g[0], f01 = g[1], f10 = g[2], f11 = 1.0L + g[3];
  const long double j = f00 * f11 - f01 * f10;
  const long double b00 = f00 * f00 + f01 * f01, b11 = f10 * f10 + f11 * f11;
  const long double b01 = f00 * f10 + f01 * f11;
  const long double vol = 0.5L * c.lambda * (j - 1.0L / j);
  return {double(c.mu / j * (b00 - 1) + vol), double(c.mu / j * (b11 - 1) + vol),
          double(c.mu / j * b01)};
}

/// Net internal force on each node for displacement u (velocity zero).
std::vector<double> forces(LawKind law, const Mesh& m, const ElasticConstants& c,
                           const std::vector<double>& u) {
  const ElementSet s = make_element_set(m);
  std::vector<double> v(u.size(), 0.0), f(s.force_size(), 0.0);
  add_element_forces(law, s, c, u.data(), v.data(), f.data(), false);
  f.resize(u.size());
  return f;
}

bool on_boundary(const Mesh& m, std::size_t n) {
  for (const auto& [name, b] : m.boundaries)
    if (std::binary_search(b.nodes.begin(), b.nodes.end(), int32_t(n))) return true;
  return false;
}

// Patch test: a uniform finite strain gives the exact stress in every element
// and zero net force on every interior node. Round-off in double on stresses
// of order mu * 0.1 = 4e8 Pa allows about 1e-7 Pa; 1e-6 relative is loose
// enough for the long-double reference and tight enough to catch any
// formula error (those are O(strain) = 1e-2 relative).
TEST(PatchTest, MunjizaUniformFiniteStrainGivesExactStressAndBalancedNodes) {
  const Mesh m = irregular_square();
  const ElasticConstants c = steel_like();
  const double g[4] = {0.02, 0.05, -0.01, -0.03};
  const std::vector<double> u = uniform_gradient(m, g);
  const ElementSet s = make_element_set(m);
  std::vector<double> stress, v(u.size(), 0.0);
  element_stresses(LawKind::munjiza, s, c, u.data(), v.data(), stress);
  const auto ref = munjiza_reference(c, g);
  const double scale = std::abs(ref[0]) + std::abs(ref[1]) + std::abs(ref[2]);
  for (std::size_t e = 0; e < m.element_count(); ++e)
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(stress[3 * e + k], ref[k], 1e-6 * scale) << e;

  const std::vector<double> f = forces(LawKind::munjiza, m, c, u);
  // A boundary node carries (stress x edge length) ~ scale * 1.25e-3 N/m.
  const double node_force = scale * 1.25e-3;
  int interior = 0;
  for (std::size_t n = 0; n < m.node_count(); ++n) {
    if (on_boundary(m, n)) continue;
    ++interior;
    EXPECT_NEAR(f[2 * n], 0.0, 1e-9 * node_force);
    EXPECT_NEAR(f[2 * n + 1], 0.0, 1e-9 * node_force);
  }
  EXPECT_EQ(interior, 49);
}

TEST(PatchTest, LinearUniformStrainGivesHookeStress) {
  const Mesh m = irregular_square();
  const ElasticConstants c = steel_like("strain");
  const double g[4] = {1e-4, 3e-5, 1e-5, -2e-4};
  const std::vector<double> u = uniform_gradient(m, g);
  const ElementSet s = make_element_set(m);
  std::vector<double> stress, v(u.size(), 0.0);
  element_stresses(LawKind::linear, s, c, u.data(), v.data(), stress);
  // Plane strain Hooke's law with lambda = E nu / ((1 + nu)(1 - 2 nu)) = 4 GPa.
  const double lambda = 10e9 * 0.25 / (1.25 * 0.5), mu = 10e9 / 2.5;
  const double tr = g[0] + g[3];
  const double ref[3] = {2 * mu * g[0] + lambda * tr, 2 * mu * g[3] + lambda * tr,
                         mu * (g[1] + g[2])};
  for (std::size_t e = 0; e < m.element_count(); ++e)
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(stress[3 * e + k], ref[k], 1e-9 * 2e6) << e;
}

// Objectivity: a rigid rotation by 90 degrees has F F^T = I and J = 1, so the
// Munjiza stress is zero; round-off in H (entries of order 1) leaves about
// 1e-16 E = 1e-6 Pa. The linear law, which is not objective, gives
// stresses of order E: the check is not vacuous.
TEST(Objectivity, MunjizaGivesZeroStressUnderRigidRotation) {
  const Mesh m = irregular_square();
  const ElasticConstants c = steel_like();
  const double g[4] = {-1.0, -1.0, 1.0, -1.0};  // R - I for R = rot(90 deg)
  const std::vector<double> u = uniform_gradient(m, g);
  const ElementSet s = make_element_set(m);
  std::vector<double> stress, v(u.size(), 0.0);
  element_stresses(LawKind::munjiza, s, c, u.data(), v.data(), stress);
  for (double t : stress) ASSERT_NEAR(t, 0.0, 1e-4);
  element_stresses(LawKind::linear, s, c, u.data(), v.data(), stress);
  EXPECT_GT(std::abs(stress[0]), 1e9);
}

TEST(Objectivity, MunjizaStressRotatesWithTheBody) {
  const Mesh m = irregular_square();
  const ElasticConstants c = steel_like();
  const double a = 0.7;  // rad
  const double r[4] = {std::cos(a), -std::sin(a), std::sin(a), std::cos(a)};
  const double st[4] = {1.01, 0.004, 0.004, 0.98};  // symmetric stretch
  // F = R U, G = F - I.
  const double g[4] = {r[0] * st[0] + r[1] * st[2] - 1, r[0] * st[1] + r[1] * st[3],
                       r[2] * st[0] + r[3] * st[2], r[2] * st[1] + r[3] * st[3] - 1};
  const ElementSet s = make_element_set(m);
  std::vector<double> stress, v(2 * m.node_count(), 0.0);
  element_stresses(LawKind::munjiza, s, c, uniform_gradient(m, g).data(), v.data(), stress);
  const double g0[4] = {st[0] - 1, st[1], st[2], st[3] - 1};
  const auto t0 = munjiza_reference(c, g0);  // unrotated stress
  // R T0 R^T
  const double t00 = t0[0], t11 = t0[1], t01 = t0[2];
  const double xx = r[0] * (r[0] * t00 + r[1] * t01) + r[1] * (r[0] * t01 + r[1] * t11);
  const double yy = r[2] * (r[2] * t00 + r[3] * t01) + r[3] * (r[2] * t01 + r[3] * t11);
  const double xy = r[0] * (r[2] * t00 + r[3] * t01) + r[1] * (r[2] * t01 + r[3] * t11);
  EXPECT_NEAR(stress[0], xx, 1e-6 * std::abs(t00));
  EXPECT_NEAR(stress[1], yy, 1e-6 * std::abs(t00));
  EXPECT_NEAR(stress[2], xy, 1e-6 * std::abs(t00));
}

// At strain 1e-6 the laws differ by terms of order strain^2 relative to the
// stress, i.e. 1e-6 relative: 1e-5 is the bound, with margin.
TEST(SmallStrain, MunjizaAndLinearAgree) {
  const Mesh m = irregular_square();
  for (const char* plane : {"stress", "strain"}) {
    const ElasticConstants c = steel_like(plane);
    const double g[4] = {1e-6, 0.4e-6, -0.2e-6, -0.6e-6};
    const std::vector<double> u = uniform_gradient(m, g);
    const std::vector<double> fm = forces(LawKind::munjiza, m, c, u);
    const std::vector<double> fl = forces(LawKind::linear, m, c, u);
    double diff = 0, norm = 0;
    for (std::size_t d = 0; d < fm.size(); ++d) {
      diff = std::max(diff, std::abs(fm[d] - fl[d]));
      norm = std::max(norm, std::abs(fl[d]));
    }
    EXPECT_LT(diff / norm, 1e-5) << plane;
    EXPECT_GT(norm, 0.0);
  }
}

// The nodal forces are minus the gradient of the strain energy (the
// potential documented in docs/physics.md): central differences with a step
// of 1e-9 m on a strain of 3e-2 have truncation and round-off errors near
// 1e-7 relative.
TEST(EnergyConsistency, MunjizaForcesAreMinusEnergyGradient) {
  const Mesh m = irregular_square();
  const ElasticConstants c = steel_like();
  const double g[4] = {0.03, 0.01, 0.02, -0.02};
  std::vector<double> u = uniform_gradient(m, g);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> noise(-2e-6, 2e-6);
  for (double& x : u) x += noise(rng);  // break uniformity: non-zero nodal forces
  const ElementSet s = make_element_set(m);
  std::vector<double> v(u.size(), 0.0), f(s.force_size(), 0.0), scratch(s.force_size());
  add_element_forces(LawKind::munjiza, s, c, u.data(), v.data(), f.data(), false);
  auto energy = [&](std::vector<double>& w) {
    std::fill(scratch.begin(), scratch.end(), 0.0);
    return add_element_forces(LawKind::munjiza, s, c, w.data(), v.data(), scratch.data(), true)
        .strain_energy;
  };
  const double h = 1e-9;
  for (std::size_t d : {std::size_t(20), std::size_t(41), std::size_t(81)}) {
    std::vector<double> up = u, um = u;
    up[d] += h;
    um[d] -= h;
    const double grad = (energy(up) - energy(um)) / (2 * h);
    EXPECT_NEAR(-grad, f[d], 1e-5 * std::abs(f[d]) + 1e-3) << d;
  }
}

// Parts write to disjoint places: a node of one part only takes its own dof,
// every halo node one slot per part, in part order, and no slot is used by two
// parts.
TEST(ElementSet, PartsNeverWriteToTheSamePlace) {
  const Mesh m = irregular_square();
  const ElementSet s = make_element_set(m, 4);
  ASSERT_EQ(s.size(), m.element_count());
  ASSERT_EQ(s.part_count(), 4u);
  std::vector<int> writer(s.force_size(), -1);  // the part that writes each value
  for (std::size_t p = 0; p < s.part_count(); ++p)
    for (std::size_t k = s.part_begin[p]; k < s.part_begin[p + 1]; ++k)
      for (int a = 0; a < 3; ++a) {
        const uint32_t d = (a == 0 ? s.d0 : a == 1 ? s.d1 : s.d2)[k];
        const uint32_t w = (a == 0 ? s.s0 : a == 1 ? s.s1 : s.s2)[k];
        ASSERT_EQ(d % 2, 0u);
        ASSERT_TRUE(w == d || w >= s.dofs) << "a shared node's force goes to a slot";
        ASSERT_TRUE(writer[w] == -1 || writer[w] == int(p)) << "value " << w;
        writer[w] = int(p);
      }
  // Every slot of a halo node is written, by increasing parts.
  EXPECT_FALSE(s.halo_dof.empty());
  for (std::size_t h = 0; h < s.halo_dof.size(); ++h) {
    ASSERT_EQ(writer[s.halo_dof[h]], -1) << "no part writes a halo node's dof itself";
    ASSERT_GE(s.halo_slot_begin[h + 1] - s.halo_slot_begin[h], 2u);
    for (uint32_t slot = s.halo_slot_begin[h]; slot + 1 < s.halo_slot_begin[h + 1]; ++slot)
      ASSERT_LT(writer[s.dofs + 2 * slot], writer[s.dofs + 2 * (slot + 1)]);
  }
}

// Splitting the elements into parts only regroups the sums at the halo
// nodes: forces agree with one part to round-off (a few ulp of the largest
// element force), and the slots come back zero, so a second pass gives the
// same forces bit for bit.
TEST(ElementSet, PartsGiveTheSameForcesAsOnePart) {
  const Mesh m = irregular_square();
  const ElasticConstants c = steel_like();
  const double g[4] = {0.03, 0.01, 0.02, -0.02};
  std::vector<double> u = uniform_gradient(m, g);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> noise(-2e-6, 2e-6);
  for (double& x : u) x += noise(rng);
  const std::vector<double> v(u.size(), 1e-3);
  const ElementSet one = make_element_set(m, 1), four = make_element_set(m, 4);
  ASSERT_EQ(one.force_size(), u.size());
  std::vector<double> f1(one.force_size(), 0.0), f4(four.force_size(), 0.0);
  add_element_forces(LawKind::munjiza, one, c, u.data(), v.data(), f1.data(), false);
  add_element_forces(LawKind::munjiza, four, c, u.data(), v.data(), f4.data(), false);
  double scale = 0;
  for (double x : f1) scale = std::max(scale, std::abs(x));
  ASSERT_GT(scale, 0.0);
  for (std::size_t d = 0; d < u.size(); ++d) ASSERT_NEAR(f4[d], f1[d], 1e-14 * scale) << d;
  for (std::size_t d = u.size(); d < f4.size(); ++d) ASSERT_EQ(f4[d], 0.0) << "slot " << d;
  const std::vector<double> once(f4.begin(), f4.begin() + long(u.size()));
  std::fill(f4.begin(), f4.begin() + long(u.size()), 0.0);
  add_element_forces(LawKind::munjiza, four, c, u.data(), v.data(), f4.data(), false);
  for (std::size_t d = 0; d < u.size(); ++d) ASSERT_EQ(f4[d], once[d]) << d;
}

TEST(ElementSet, PartCountDependsOnTheMeshOnly) {
  EXPECT_EQ(part_count_for(100), 1u);
  EXPECT_EQ(part_count_for(4095), 1u);
  EXPECT_EQ(part_count_for(4096), 2u);
  EXPECT_EQ(part_count_for(12928), 4u);  // the paper's plate
  EXPECT_EQ(part_count_for(1000000), 64u);
}

}  // namespace
}  // namespace fdem
