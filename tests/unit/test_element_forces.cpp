// Element kernel: patch test, objectivity, small-strain agreement of the two
// laws, energy-force consistency, lumped mass.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fdem/material/element_laws.hpp"
#include "fdem/material/elastic_constants.hpp"
#include "fdem/solver/corner_forces.hpp"
#include "fdem/solver/element_force_term.hpp"
#include "fdem/solver/element_forces.hpp"
#include "fdem/solver/element_set.hpp"
#include "support/simulation.hpp"
#include "support/structured_mesh.hpp"

namespace fdem {
namespace {

/// The structured square with its interior nodes jittered by up to 20% of
/// the spacing, so that no element is a right triangle and the patch test
/// is not helped by symmetry.
Mesh irregular_square() {
  Mesh m = test::structured_rectangle(1e-2, 1e-2, 8, 8);
  test::jitter_interior(m, 0.2e-2 / 8, 7);
  return m;
}

ElasticConstants steel_like(Plane plane = Plane::stress) {
  IsotropicMaterial s;
  s.density = 2600;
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

/// The element forces on each node of `s` as the kick sums them
/// (corner_force), from the production pass into the corner slots.
template <class Law>
ElementPass node_forces(const ElementSet& s, const ElasticConstants& c,
                        const std::vector<double>& u, const std::vector<double>& v,
                        std::vector<double>& f, bool with_energy = false) {
  std::vector<double> slots(s.slot_size(), 0.0);
  WorkSplit split(long(s.part_count()));
  const ElementPass pass = element_corner_forces<Law>(s, c, u.data(), v.data(), slots.data(),
                                                      with_energy, test::context().team(),
                                                      split, [] {});
  f.assign(2 * s.nodes, 0.0);
  for (std::size_t n = 0; n < s.nodes; ++n) {
    const XY xy = corner_force(s, slots.data(), long(n));
    f[2 * n] = xy[0];
    f[2 * n + 1] = xy[1];
  }
  return pass;
}

/// Net internal force on each node for displacement u (velocity zero),
/// through the element force term of the run.
template <class Law>
std::vector<double> forces(const Mesh& m, const ElasticConstants& c,
                           const std::vector<double>& u) {
  ElementForces<Law> term(m, c, 0.0);
  NodalState state;
  state.owned = m.node_count();
  state.u = u;
  state.v.assign(u.size(), 0.0);
  StepContext step;
  step.team = &test::context().team();
  term.add_forces(step, state);
  const CornerForces corners = term.corners();
  std::vector<double> f(u.size());
  for (std::size_t n = 0; n < m.node_count(); ++n) {
    const XY xy = corner_force(*corners.set, corners.slots, long(n));
    f[2 * n] = xy[0];
    f[2 * n + 1] = xy[1];
  }
  return f;
}

/// A uniform finite strain with every displacement perturbed by up to
/// 2e-6 m (random, from `seed`): the uniformity broken, so that the nodal
/// forces are not zero.
std::vector<double> perturbed_gradient(const Mesh& m, unsigned seed) {
  const double g[4] = {0.03, 0.01, 0.02, -0.02};
  std::vector<double> u = uniform_gradient(m, g);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(-2e-6, 2e-6);
  for (double& x : u) x += noise(rng);
  return u;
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
  element_stresses<MunjizaLaw>(s, c, u.data(), v.data(), stress);
  const auto ref = munjiza_reference(c, g);
  const double scale = std::abs(ref[0]) + std::abs(ref[1]) + std::abs(ref[2]);
  for (std::size_t e = 0; e < m.element_count(); ++e)
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(stress[3 * e + k], ref[k], 1e-6 * scale) << e;

  const std::vector<double> f = forces<MunjizaLaw>(m, c, u);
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

// The bulk/shear split of the viscous stress (issue 17) on a uniform rate
// of deformation v = L X with u = 0 (F = I, so D = sym L in both laws):
// sigma_v = eta_b (tr D / 2) I + eta_s dev D in every element, and the
// pass's power is the plate's area times sigma_v : D. Rounding only: the
// stress is a few operations on exact inputs (1e-12 of its scale).
TEST(ViscousSplit, UniformRateGivesSplitStressAndPower) {
  const Mesh m = irregular_square();
  ElasticConstants c = steel_like();
  c.bulk_viscosity = 5000.0;
  c.shear_viscosity = 1500.0;
  const double l[4] = {30.0, -12.0, 4.0, -70.0};  // dF/dt [1/s]
  const double dxx = l[0], dyy = l[3], dxy = 0.5 * (l[1] + l[2]);
  const double p = 0.5 * (dxx + dyy), q = 0.5 * (dxx - dyy);
  const double ref[3] = {5000.0 * p + 1500.0 * q, 5000.0 * p - 1500.0 * q, 1500.0 * dxy};
  const double power =
      5000.0 * (dxx + dyy) * (dxx + dyy) / 2 + 1500.0 * (2 * q * q + 2 * dxy * dxy);
  const std::vector<double> v = uniform_gradient(m, l), u(v.size(), 0.0);
  const ElementSet s = make_element_set(m);
  const double scale = std::abs(ref[0]) + std::abs(ref[1]) + std::abs(ref[2]);
  std::vector<double> stress, f;
  element_stresses<MunjizaLaw>(s, c, u.data(), v.data(), stress);
  for (std::size_t e = 0; e < m.element_count(); ++e)
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(stress[3 * e + k], ref[k], 1e-12 * scale) << e;
  element_stresses<LinearLaw>(s, c, u.data(), v.data(), stress);
  for (std::size_t e = 0; e < m.element_count(); ++e)
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(stress[3 * e + k], ref[k], 1e-12 * scale) << e;
  const double area = 1e-4;  // the 1 cm square
  EXPECT_NEAR(node_forces<MunjizaLaw>(s, c, u, v, f).damping_power, area * power,
              1e-12 * area * power);
  EXPECT_NEAR(node_forces<LinearLaw>(s, c, u, v, f).damping_power, area * power,
              1e-12 * area * power);
  // Equal viscosities: eta D.
  c.bulk_viscosity = c.shear_viscosity;
  element_stresses<MunjizaLaw>(s, c, u.data(), v.data(), stress);
  EXPECT_NEAR(stress[0], 1500.0 * dxx, 1e-12 * scale);
  EXPECT_NEAR(stress[1], 1500.0 * dyy, 1e-12 * scale);
  EXPECT_NEAR(stress[2], 1500.0 * dxy, 1e-12 * scale);
}

TEST(PatchTest, LinearUniformStrainGivesHookeStress) {
  const Mesh m = irregular_square();
  const ElasticConstants c = steel_like(Plane::strain);
  const double g[4] = {1e-4, 3e-5, 1e-5, -2e-4};
  const std::vector<double> u = uniform_gradient(m, g);
  const ElementSet s = make_element_set(m);
  std::vector<double> stress, v(u.size(), 0.0);
  element_stresses<LinearLaw>(s, c, u.data(), v.data(), stress);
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
  element_stresses<MunjizaLaw>(s, c, u.data(), v.data(), stress);
  for (double t : stress) ASSERT_NEAR(t, 0.0, 1e-4);
  element_stresses<LinearLaw>(s, c, u.data(), v.data(), stress);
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
  element_stresses<MunjizaLaw>(s, c, uniform_gradient(m, g).data(), v.data(), stress);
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
  for (const Plane plane : {Plane::stress, Plane::strain}) {
    const ElasticConstants c = steel_like(plane);
    const double g[4] = {1e-6, 0.4e-6, -0.2e-6, -0.6e-6};
    const std::vector<double> u = uniform_gradient(m, g);
    const std::vector<double> fm = forces<MunjizaLaw>(m, c, u);
    const std::vector<double> fl = forces<LinearLaw>(m, c, u);
    double diff = 0, norm = 0;
    for (std::size_t d = 0; d < fm.size(); ++d) {
      diff = std::max(diff, std::abs(fm[d] - fl[d]));
      norm = std::max(norm, std::abs(fl[d]));
    }
    EXPECT_LT(diff / norm, 1e-5) << int(plane);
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
  const std::vector<double> u = perturbed_gradient(m, 3);
  const ElementSet s = make_element_set(m);
  std::vector<double> v(u.size(), 0.0), f, scratch;
  node_forces<MunjizaLaw>(s, c, u, v, f);
  auto energy = [&](std::vector<double>& w) {
    return node_forces<MunjizaLaw>(s, c, w, v, scratch, true).strain_energy;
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

// Every corner of every element has exactly one slot, listed once, under its
// own node, in element order; the slots tile the slot area; parts start on
// multiples of 8 and cover the set.
TEST(ElementSet, EachCornerHasOneSlotUnderItsNode) {
  const Mesh m = irregular_square();
  const ElementSet s = make_element_set(m, 4);
  const std::size_t ne = s.size();
  ASSERT_EQ(ne, m.element_count());
  ASSERT_EQ(s.part_count(), 4u);
  EXPECT_EQ(s.part_begin.front(), 0u);
  EXPECT_EQ(s.part_begin.back(), ne);
  for (std::size_t p = 1; p < s.part_count(); ++p) EXPECT_EQ(s.part_begin[p] % 8, 0u);
  // Slot offset -> (element, corner), from the definition.
  std::vector<long> owner(s.slot_size(), -1);
  for (std::size_t k = 0; k < ne; ++k)
    for (std::size_t a = 0; a < 3; ++a) {
      const uint32_t p = corner_slot(k, a);
      ASSERT_EQ(p % 2, 0u);
      ASSERT_LT(p + 1, owner.size());
      ASSERT_EQ(owner[p], -1) << "two corners share a slot";
      owner[p] = long(3 * k + a);
    }
  ASSERT_EQ(s.zero_slot() + 2, s.slot_size());
  std::vector<int> listed(3 * ne, 0);
  for (std::size_t n = 0; n < m.node_count(); ++n) {
    long previous = -1;
    bool padding = false;
    for (std::size_t i = kRowSlots * s.node_row_begin[n]; i < kRowSlots * s.node_row_begin[n + 1];
         ++i) {
      if (s.node_slots[i] == s.zero_slot()) {
        padding = true;  // only the end of the last row
        continue;
      }
      ASSERT_FALSE(padding) << "node " << n;
      const long corner = owner[s.node_slots[i]];
      ASSERT_GE(corner, 0);
      const std::size_t k = std::size_t(corner) / 3, a = std::size_t(corner) % 3;
      ASSERT_EQ(std::size_t(m.triangles[k][a]), n);
      ASSERT_LT(previous, corner) << "in element order";
      previous = corner;
      ++listed[corner];
    }
  }
  for (int count : listed) ASSERT_EQ(count, 1);
}

// The parts only decide which thread computes an element; a node's sum runs
// over its corners in the same order for any split, so the forces are the
// same bit for bit, and a second pass over the same state gives them again.
TEST(ElementSet, PartsGiveTheSameForcesBitForBit) {
  const Mesh m = irregular_square();
  const ElasticConstants c = steel_like();
  const std::vector<double> u = perturbed_gradient(m, 5);
  const std::vector<double> v(u.size(), 1e-3);
  const ElementSet one = make_element_set(m, 1), four = make_element_set(m, 4);
  std::vector<double> f1, f4;
  node_forces<MunjizaLaw>(one, c, u, v, f1);
  node_forces<MunjizaLaw>(four, c, u, v, f4);
  double largest = 0;
  for (std::size_t d = 0; d < u.size(); ++d) {
    ASSERT_EQ(f4[d], f1[d]) << d;
    largest = std::max(largest, std::abs(f1[d]));
  }
  ASSERT_GT(largest, 0.0);
  const std::vector<double> once = f4;
  node_forces<MunjizaLaw>(four, c, u, v, f4);
  for (std::size_t d = 0; d < u.size(); ++d) ASSERT_EQ(f4[d], once[d]) << d;
}

TEST(ElementSet, PartCountDependsOnTheMeshOnly) {
  EXPECT_EQ(part_count_for(100), 1u);
  EXPECT_EQ(part_count_for(511), 1u);
  EXPECT_EQ(part_count_for(512), 2u);
  EXPECT_EQ(part_count_for(12886), 50u);  // the paper's plate
  EXPECT_EQ(part_count_for(65536), 256u);
  EXPECT_EQ(part_count_for(262143), 256u);  // up to here, the parts before issue 18's finer ones
  EXPECT_EQ(part_count_for(262144), 1024u);
  EXPECT_EQ(part_count_for(973536), 1024u);  // the million-element plate
  EXPECT_EQ(part_count_for(100000000), 1024u);
}

}  // namespace
}  // namespace fdem
