// The rough-joint laws (contact.law = "barton_bandis", "power_law";
// contact/rough_joints.hpp) against their analytic results: the normal laws
// and their integrals, the Coulomb hysteresis of the tangential part, the
// static closure of two pressed blocks, the plane-wave transmission of a
// pre-stressed joint (Schoenberg 1980), the energy balance of a sliding
// joint, and the per-crack choice of the law.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include "fdem/contact/discrete_elements.hpp"
#include "fdem/contact/rough_joints.hpp"
#include "fdem/solver/simulation.hpp"
#include "support/simulation.hpp"
#include "support/stacked_blocks.hpp"

namespace fdem {
namespace {

constexpr double kBbStiffness = 1e12, kBbMaxClosure = 5e-6;  // k_ni [Pa/m], delta_max [m]
constexpr double kPlCoefficient = 1e15, kPlExponent = 1.5;   // C [Pa/m^1.5], m

JointLawSpec barton_bandis(double k_ni = kBbStiffness, double delta_max = kBbMaxClosure) {
  JointLawSpec j;
  j.law = "barton_bandis";
  j.normal_stiffness = k_ni;
  j.max_closure = delta_max;
  j.shear_stiffness = 1e12;
  return j;
}

JointLawSpec power_law(double c = kPlCoefficient, double m = kPlExponent) {
  JointLawSpec j;
  j.law = "power_law";
  j.coefficient = c;
  j.exponent = m;
  j.shear_stiffness = 1e12;
  return j;
}

/// sigma_n(delta) of the law, from its formula (the test's own).
double analytic_stress(const JointLawSpec& j, double delta) {
  if (*j.law == "barton_bandis")
    return *j.normal_stiffness * delta / (1 - delta / *j.max_closure);  // Bandis et al. 1983
  return *j.coefficient * std::pow(delta, *j.exponent);
}

/// delta(sigma_n), the closure under a pressure: the inverse of the law.
double analytic_closure(const JointLawSpec& j, double p) {
  if (*j.law == "barton_bandis") return p / (*j.normal_stiffness + p / *j.max_closure);
  return std::pow(p / *j.coefficient, 1 / *j.exponent);
}

/// JointSet of [contact] = j alone, A E_p / H_min of a 1e-3 m altitude.
JointSet joint_set(const JointLawSpec& j, double friction = 0.5) {
  Case c;
  c.contact.joint = j;
  c.contact.friction = friction;
  DiscreteElements d;
  d.min_height = 1e-3;
  return JointSet::from(contact_params(c.contact), d);
}

/// A point of share A = 2 (so f = sigma, the half of each direction
/// undone) at depth delta, moved by `slip`.
JointInput point(double delta, double slip = 0) {
  JointInput in;
  in.depth = delta;
  in.area = 2.0;
  in.slip = slip;
  return in;
}

// Each law's stress is its formula to round-off (1e-13), and its stored
// energy is the integral of the stress: Simpson's rule on 2000 panels has
// an error of h^4 f''''/180, below 1e-12 of the integral for the smooth
// Barton-Bandis law (x <= 0.8), and O(h^2.5) for delta^1.5, whose second
// derivative is unbounded at 0 (measured 2e-10): 1e-8 bounds both. Past
// the cap the law continues along its tangent: finite at delta_max and
// beyond, continuous at the cap, and flagged.
TEST(JointLaws, NormalStressAndEnergyAreTheLawAndItsIntegral) {
  for (const JointLawSpec& j : {barton_bandis(), power_law()}) {
    const JointSet set = joint_set(j);
    const double top = 0.8 * kBbMaxClosure;
    for (double delta : {1e-12, 1e-9, 1e-7, 1e-6, top}) {
      double state = 0;
      const JointResponse r = set.respond(point(delta), &state);
      EXPECT_NEAR(r.normal / analytic_stress(j, delta), 1.0, 1e-13) << *j.law << " " << delta;
      EXPECT_FALSE(r.capped);
      const int n = 2000;
      double integral = 0;
      for (int i = 0; i <= n; ++i) {
        const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        integral += w * analytic_stress(j, delta * i / n);
      }
      integral *= delta / (3 * n);
      EXPECT_NEAR(r.potential / integral, 1.0, 1e-8) << *j.law << " " << delta;
    }
  }
  const JointSet bb = joint_set(barton_bandis());
  double state = 0;
  const double cap = 0.9 * kBbMaxClosure;
  const double below = bb.respond(point(cap * (1 - 1e-9)), &state).normal;
  const JointResponse above = bb.respond(point(cap * (1 + 1e-9)), &state);
  EXPECT_TRUE(above.capped);
  EXPECT_NEAR(above.normal / below, 1.0, 1e-6);
  for (double x : {1.0, 2.0, 100.0}) {
    const JointResponse r = bb.respond(point(x * kBbMaxClosure), &state);
    EXPECT_TRUE(std::isfinite(r.normal) && std::isfinite(r.potential)) << x;
    EXPECT_TRUE(r.capped);
  }
}

// The tangential part is a spring k_t with a Coulomb slider of threshold
// mu f_N: cycled between slips +D and -D it traces the parallelogram of
// area 4 mu f_N (D - mu f_N / k_t) (the Jenkins element; e.g. Iwan 1966),
// the energy Coulomb dissipates per cycle. The return mapping adds exactly
// the slip past the threshold, so the sum is that to round-off (1e-9 of
// it, over 4000 increments). The stored energy at the end of a cycle is
// back to its start: the cycle's work is all dissipated.
TEST(JointLaws, TangentialCycleDissipatesTheCoulombWork) {
  for (const JointLawSpec& j : {barton_bandis(), power_law()}) {
    const double mu = 0.5, delta = 1e-6, amplitude = 4e-6;
    const JointSet set = joint_set(j, mu);
    double state = 0;
    const JointResponse at_rest = set.respond(point(delta), &state);
    const double cap = mu * at_rest.normal, k_t = *j.shear_stiffness;  // A / 2 = 1
    ASSERT_GT(amplitude, cap / k_t);
    const int n = 1000;
    const double step = amplitude / n;
    for (int i = 0; i < n; ++i) set.respond(point(delta, step), &state);  // first loading to +D
    double dissipated = 0, work = 0, force = set.respond(point(delta), &state).tangential;
    const double stored = set.respond(point(delta), &state).potential;
    for (int leg = 0; leg < 4; ++leg)  // +D -> -D -> +D: two legs of 2D
      for (int i = 0; i < n; ++i) {
        const double ds = leg < 2 ? -step : step;
        const JointResponse r = set.respond(point(delta, ds), &state);
        work += -0.5 * (force + r.tangential) * ds;  // work done on the point, trapezoid
        force = r.tangential;
        dissipated += r.dissipated;
      }
    const double expected = 4 * cap * (amplitude - cap / k_t);
    EXPECT_NEAR(dissipated / expected, 1.0, 1e-9) << *j.law;
    EXPECT_NEAR(set.respond(point(delta), &state).potential / stored, 1.0, 1e-9) << *j.law;
    EXPECT_NEAR(work / expected, 1.0, 2e-3) << *j.law;  // trapezoid across the slip corners
  }
}

/// Mean closure of the crack's node pairs (lower uy - upper uy) [m].
double mean_closure(const Simulation& sim) { return -test::mean_crack_gap(sim); }

/// Two 4 mm x 2 mm blocks on a roller, the top pressed by p [Pa] ramped
/// over 5 us and held, mass damping 3e5 1/s, run to rest.
Case pressed(const JointLawSpec& j, double p) {
  Case c;
  c.material.law = "linear";
  c.material.mass_damping = 3e5;
  c.contact.joint = j;
  c.contact.friction = 0.0;
  c.output.energy_every = 100;
  BoundaryConditionSpec load = test::condition("top", "traction");
  load.traction = {0.0, -p};
  load.ramp_time = 5e-6;
  c.boundary_conditions = {test::condition("bottom", "roller"), load};
  c.time.duration = 80e-6;
  return c;
}

// Static closure of each law at three pressures against delta(sigma_n) =
// sigma^-1(p): the joint transmits p, so the closure is the law's inverse
// at p, from the nearly linear start to x = 0.44 of delta_max (Barton-
// Bandis). The faces are flat and uniformly pressed, so every point's
// depth is the closure of the node pairs, and what departs from the
// formula is the residual motion of the damped relaxation, exp(-alpha t
// / 2) = 6e-6 of the load after 80 us: 1% is ample. Without the half of
// each direction (f = A sigma_n) the joint carries twice its law and the
// closure is that of p / 2: measured 36% to 48% short.
TEST(JointLaws, StaticClosureFollowsTheLawWithinOnePercent) {
  for (const JointLawSpec& j : {barton_bandis(), power_law()})
    for (double p : {0.5e6, 2e6, 4e6}) {
      Simulation sim =
          test::simulation(pressed(j, p), test::stacked_blocks(4e-3, 2e-3, 2e-3, 0, 8, 4, 4));
      sim.run();
      const double closure = mean_closure(sim), expected = analytic_closure(j, p);
      EXPECT_NEAR(closure / expected, 1.0, 0.01) << *j.law << " at " << p << " Pa";
      std::printf("%s p = %.2g Pa: closure %.6g m, law %.6g m (%.2e off), balance %.2e\n",
                  j.law->c_str(), p, closure, expected, closure / expected - 1,
                  sim.energy().balance_error());
    }
}

/// Amplitude of the component at frequency f of samples (t, x) over whole
/// periods: |2/N sum x e^{-i 2 pi f t}|.
double amplitude_at(const std::vector<double>& t, const std::vector<double>& x, double f) {
  std::complex<double> s = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    s += x[i] * std::exp(std::complex<double>(0, -2 * std::numbers::pi * f * t[i]));
  return 2.0 * std::abs(s) / double(t.size());
}

constexpr double kE = 10e9, kRho = 2600.0, kNu = 0.25, kF = 100e3;
/// Plane wave between rollers in plane stress: c = sqrt(E / (rho (1 - nu^2))).
const double kC = std::sqrt(kE / (kRho * (1 - kNu * kNu)));

struct Transmission {
  double measured, expected, kappa;
};

/// A 0.5 mm strip between x-rollers, a joint of law j at y = 50 mm under the
/// static pre-stress p0 [Pa] ([[prestress]] on the top), driven at its
/// bottom by a 100 kHz sine of stress 0.01 p0 (Hann start over a cycle).
/// The transmitted wave is read 5 mm above the joint over [45, 75] us:
/// after the start and the joint's transient, before the reflections from
/// the driven bottom (76.5 us) and the free top (81.5 us) arrive.
Transmission transmission(const JointLawSpec& j, double p0, double tangent, double penalty) {
  const double low = 50e-3, up = 60e-3, row = 0.5e-3;
  const double z = kRho * kC, v0 = 0.01 * p0 / z;
  Case c;
  c.material.law = "linear";
  c.contact.joint = j;
  c.contact.penalty = penalty;
  c.boundary_conditions = {test::condition("left", "roller", "x"),
                           test::condition("right", "roller", "x")};
  PrestressSpec pre;
  pre.boundary = "top";
  pre.traction = {0.0, -p0};
  c.prestress.push_back(pre);
  ExcitationSpec ex;
  ex.waveform = "sine";
  ex.frequency = kF;
  ex.velocity_amplitude = v0;
  ex.ramp_cycles = 1;
  ex.strain.reset();
  c.excitation.push_back(ex);
  c.time.duration = 75e-6;
  Simulation sim = test::simulation(
      c, test::stacked_blocks(0.5e-3, low, up, 0, 1, int(low / row), int(up / row)));
  sim.relax_prestress();
  // The sensor: the node pair of the upper block's column 5 mm above the joint.
  const Mesh& m = sim.mesh();
  std::vector<int32_t> sensor;
  for (std::size_t n = 0; n < m.node_count(); ++n)
    if (std::abs(m.y[n] - (low + 5e-3)) < 1e-9) sensor.push_back(int32_t(n));
  std::vector<double> t, vy, v;
  while (sim.step_index() < sim.total_steps()) {
    sim.step();
    if (sim.time() < 45e-6) continue;
    sim.synchronised_velocity(v);
    t.push_back(sim.time());
    vy.push_back(0.5 * (v[2 * sensor[0] + 1] + v[2 * sensor[1] + 1]));
  }
  const double ratio = z * kF * 2 * std::numbers::pi / (2 * tangent);  // Z omega / 2k
  return {amplitude_at(t, vy, kF) / v0, 1 / std::sqrt(1 + ratio * ratio), 1 / ratio};
}

// Plane-wave transmission through a linearised joint (Schoenberg 1980, J.
// Acoust. Soc. Am. 68, 1516): |T| = 1 / sqrt(1 + (Z omega / 2k)^2), k the
// law's tangent at the pre-stress closure delta0 = sigma^-1(p0). The drive
// is 1% of p0, so the joint stays closed and its stiffness varies by about
// 1% over a cycle (a second-order change of |T|). kappa = 2k / (Z omega) is
// set near 1, where |T| = 0.7 moves by half the relative error of k. What
// departs from the formula is the mesh: 40 rows per wavelength, the split
// nodes' half masses beside the spring, the window's three periods;
// measured 0.17% (Barton-Bandis) and 0.24% (power law) off; 2% allowed,
// which the joint's secant stiffness in place of its tangent (|T| = 0.62
// and 0.54) or the full law in each direction (measured |T| = 0.85 and
// 0.84, 19% and 21% off) fail.
TEST(JointLaws, PlaneWaveTransmissionMatchesTheSpringInterface) {
  const double p0 = 3e5;
  const double x = analytic_closure(barton_bandis(1e12, 1e-6), p0) / 1e-6;
  const Transmission bb =
      transmission(barton_bandis(1e12, 1e-6), p0, 1e12 / ((1 - x) * (1 - x)), 500e9);
  const double c = 2e15, delta0 = analytic_closure(power_law(c), p0);
  // The power law's cap is E_p / H_min: a lower penalty (2e13 Pa/m over
  // the 0.5 mm rows, still 6 times the tangent) keeps the step long.
  const Transmission pl = transmission(power_law(c), p0, 1.5 * c * std::sqrt(delta0), 5e9);
  for (const auto& [name, r] : {std::pair{"barton_bandis", bb}, std::pair{"power_law", pl}}) {
    EXPECT_NEAR(r.measured / r.expected, 1.0, 0.02) << name;
    std::printf("%s: |T| = %.5f, Schoenberg %.5f at kappa = %.3f (%.2e off)\n", name, r.measured,
                r.expected, r.kappa, r.measured / r.expected - 1);
  }
}

// The energy balance closes with a rough joint that slides: a block pressed
// at 1 MPa on a base and pulled by 0.8 MPa > mu p (mu = 0.5), the pull
// ramped over 20 us; the traction's work goes into motion, strain, the
// joint's stored energy and the Coulomb slips, which take a good part of it.
// The leapfrog's balance error is O(dt) per unit of work; 1% as the
// existing balance tests (test_energy.cpp).
TEST(JointLaws, EnergyBalanceClosesWithASlidingRoughJoint) {
  for (const JointLawSpec& j : {barton_bandis(), power_law()}) {
    Case c = pressed(j, 1e6);
    c.material.mass_damping = 0;
    c.contact.friction = 0.5;
    c.boundary_conditions[0] = test::condition("bottom", "fixed");
    BoundaryConditionSpec pull = test::condition("top", "traction");
    pull.traction = {0.8e6, 0.0};
    pull.ramp_time = 20e-6;
    c.boundary_conditions.push_back(pull);
    c.boundary_conditions[1].ramp_time = 20e-6;
    c.time.duration = 40e-6;
    c.output.energy_every = 1;
    Simulation sim = test::simulation(c, test::stacked_blocks(4e-3, 2e-3, 2e-3, 0, 8, 4, 4));
    sim.run();
    const EnergyBalance e = sim.energy();
    EXPECT_LT(e.balance_error(), 0.01) << *j.law;
    EXPECT_GT(e.friction_dissipated, 0.05 * e.external_work) << *j.law;
    std::printf("%s: balance %.2e, friction %.3g of W = %.3g J/m\n", j.law->c_str(),
                e.balance_error(), e.friction_dissipated / e.external_work, e.external_work);
  }
}

// A crack's own law: the faces of crack "c" are joint group 1 when it is
// named, 0 otherwise, and a plate whose crack overrides [contact] closes
// under its own law, not [contact]'s.
TEST(JointLaws, CrackOverridesTheContactLaw) {
  const Mesh m = test::stacked_blocks(4e-3, 2e-3, 2e-3, 0, 8, 4, 4);
  for (const auto& [names, group] : {std::pair{std::vector<std::string>{"c"}, 1},
                                     std::pair{std::vector<std::string>{"other"}, 0}}) {
    const DiscreteElements d = find_discrete_elements(m, ContactSurfaces::cracks, names);
    for (std::size_t i = 0; i < d.size(); ++i)
      for (int e = 0; e < 3; ++e)
        if (d.target_edges[i] & (1u << e)) {
          EXPECT_EQ(d.edge_group[i][e], group);
        }
  }
  Case c = pressed(barton_bandis(), 2e6);
  CrackSpec crack;
  crack.name = "c";
  crack.joint = power_law();
  c.geometry.cracks.push_back(crack);
  Simulation sim = test::simulation(c, m);
  sim.run();
  EXPECT_NEAR(mean_closure(sim) / analytic_closure(power_law(), 2e6), 1.0, 0.01);
}

}  // namespace
}  // namespace fdem
