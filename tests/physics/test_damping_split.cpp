// The bulk/shear split of the viscous stress (issue 17),
//   sigma_v = eta_b (tr D / 2) I + eta_s dev D,  dev D = D - (tr D / 2) I,
// measured on the free vibration of a roller-sided strip (docs/physics.md,
// "Damping ratio of a wave"). A P mode (u_y(y), rollers u_x = 0) has
// D = diag(0, e'), so sigma_v,yy = (eta_b + eta_s)/2 e': a Kelvin-Voigt
// solid of viscous P modulus (eta_b + eta_s)/2 and
//   xi_p = ((eta_b + eta_s) / 2) omega / (2 (lambda_f + 2 mu));
// an S mode (u_x(y), rollers u_y = 0) has tr D = 0, D_xy = g'/2, so
// sigma_v,xy = (eta_s / 2) g': viscous shear modulus eta_s / 2 and
//   xi_s = eta_s omega / (4 mu)
// (Kelvin-Voigt mode: rho u'' = G u_yy + eta_G u'_yy gives 2 xi omega =
// eta_G k^2 / rho, xi = eta_G omega / (2 G); Chopra, Dynamics of Structures,
// 2012, sec. 11.4, for stiffness-proportional damping).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>

#include "fdem/solver/simulation.hpp"
#include "support/simulation.hpp"
#include "support/structured_mesh.hpp"

namespace fdem {
namespace {

constexpr double kWidth = 2e-3, kLength = 20e-3;

using test::condition;

/// The displacement component `comp` of the top-left node at every step.
class TopDisplacement : public StepObserver {
 public:
  TopDisplacement(const Mesh& mesh, int comp) : comp_(comp) {
    for (std::size_t n = 0; n < mesh.node_count(); ++n)
      if (std::abs(mesh.y[n] - kLength) < 1e-12 && std::abs(mesh.x[n]) < 1e-12) node_ = n;
  }
  void observe(const StateView& sim) override {
    t.push_back(sim.time());
    u.push_back(sim.displacement()[2 * node_ + comp_]);
  }
  std::vector<double> t, u;

 private:
  int comp_;
  std::size_t node_ = 0;
};

/// A damped mode measured from its maxima: omega0 [rad/s] and xi [-].
struct ModalDamping {
  double omega0 = 0, xi = 0;
};

/// From the maxima of u (each refined by the parabola through its three
/// samples): the logarithmic decrement over `periods` periods after the
/// first maximum past `skip`, delta = ln(u_0 / u_N) / N = 2 pi xi /
/// sqrt(1 - xi^2), so xi = delta / sqrt(4 pi^2 + delta^2), and the damped
/// period T_d, omega0 = (2 pi / T_d) / sqrt(1 - xi^2) (Chopra 2012, sec.
/// 2.2.4).
ModalDamping log_decrement(const TopDisplacement& rec, double skip, int periods) {
  std::vector<double> tp, up;
  for (std::size_t k = 1; k + 1 < rec.u.size(); ++k) {
    const double a = rec.u[k - 1], b = rec.u[k], c = rec.u[k + 1];
    if (rec.t[k] < skip || !(b > a && b >= c)) continue;
    const double curv = a - 2 * b + c, s = 0.5 * (a - c) / curv;  // vertex offset in steps
    tp.push_back(rec.t[k] + s * (rec.t[k + 1] - rec.t[k]));
    up.push_back(b - 0.25 * (a - c) * s);
  }
  if (tp.size() < std::size_t(periods) + 1) return {};
  const double delta = std::log(up[0] / up[periods]) / periods;
  const double xi = delta / std::sqrt(4 * std::numbers::pi * std::numbers::pi + delta * delta);
  const double omega_d = 2 * std::numbers::pi * periods / (tp[periods] - tp[0]);
  return {omega_d / std::sqrt(1 - xi * xi), xi};
}

/// The free vibration of the strip (bottom fixed, top free, rollers on the
/// sides holding `held`), started in the fundamental mode shape of `comp`,
/// v = V sin(pi y / 2L): its measured damping.
ModalDamping strip_mode(char wave, double viscous_damping, std::optional<double> bulk,
                        std::optional<double> shear, double& modulus) {
  Case c;
  c.material.viscous_damping = viscous_damping;
  c.material.bulk_viscosity = bulk;
  c.material.shear_viscosity = shear;
  const int comp = wave == 'P' ? 1 : 0;
  const std::string held = wave == 'P' ? "x" : "y";
  c.boundary_conditions.push_back(condition("bottom", "fixed"));
  c.boundary_conditions.push_back(condition("left", "roller", held));
  c.boundary_conditions.push_back(condition("right", "roller", held));
  const ElasticConstants k = elastic_constants(material_of(c.material));
  modulus = wave == 'P' ? k.p_modulus() : k.mu;
  const double period = 4 * kLength / std::sqrt(modulus / k.density);
  // Six periods: the first is skipped (the higher modes the sin shape
  // excites at O((kh)^2) decay three or more times faster), four measured.
  c.time.duration = 6.5 * period;
  Simulation sim = test::simulation(c, test::structured_rectangle(kWidth, kLength, 4, 80));
  std::vector<double> v(2 * sim.mesh().node_count(), 0.0);
  for (std::size_t n = 0; n < sim.mesh().node_count(); ++n)
    v[2 * n + comp] = 0.01 * std::sin(std::numbers::pi * sim.mesh().y[n] / (2 * kLength));
  sim.set_velocity(v);
  TopDisplacement rec(sim.mesh(), comp);
  sim.add_observer(&rec);
  sim.run();
  return log_decrement(rec, period, 4);
}

// The tolerance, 0.1% of xi: the mode is measured against its own omega0,
// so the spatial dispersion of the mesh drops out (on these uniaxial modes
// the viscous operator is the elastic one times eta_mode / modulus, so every
// discrete mode has xi = eta_mode omega / (2 modulus) exactly). What is left
// is bounded by: the viscous force read at v^{n-1/2}, which changes the
// per-step decay by at most a relative xi omega dt ~ 3e-4; the parabolic
// peaks, (omega dt)^2 / 8 ~ 1e-5; the higher modes left after one period,
// ~1e-4 of the amplitude (kh = 0.02) spread over four periods of decrement
// 0.15-0.19 each; the finite strain of the Munjiza law at 5e-6, below all of
// these. Measured: within 1e-5. A missing split (xi from eta D with eta =
// viscous_damping: -75% for P; from eta_s alone: -50%) or the factor 2 of
// xi_s (eta_s omega / (2 mu): +100%) fails by far.
TEST(DampingSplit, PModeDampingRatioFollowsTheMeanOfBulkAndShearViscosity) {
  double modulus = 0;
  // viscous_damping = 1000 is overridden by both keys: eta_p = 4000 Pa s.
  const ModalDamping m = strip_mode('P', 1000.0, 6000.0, 2000.0, modulus);
  ASSERT_GT(m.xi, 0.0);
  const double expected = 0.5 * (6000.0 + 2000.0) * m.omega0 / (2 * modulus);
  EXPECT_NEAR(m.xi, expected, 1e-3 * expected);
  RecordProperty("xi_p_relative_error", std::to_string(m.xi / expected - 1));
}

// xi_s = eta_s omega / (4 mu), half of eta_s omega / (2 mu): the shear
// viscosity acts on D_xy = gamma'/2. With the split (the bulk viscosity, 5
// times larger, does not act: tr D = 0) and with today's eta D (both
// viscosities = viscous_damping), the same formula. Same tolerance as P.
TEST(DampingSplit, SModeDampingRatioIsShearViscosityOmegaOverFourMu) {
  double modulus = 0;
  const ModalDamping split = strip_mode('S', 0.0, 20000.0, 4000.0, modulus);
  ASSERT_GT(split.xi, 0.0);
  const double expected = 4000.0 * split.omega0 / (4 * modulus);
  EXPECT_NEAR(split.xi, expected, 1e-3 * expected);
  const ModalDamping today = strip_mode('S', 4000.0, std::nullopt, std::nullopt, modulus);
  EXPECT_NEAR(today.xi, expected, 1e-3 * expected);
  RecordProperty("xi_s_relative_error", std::to_string(split.xi / expected - 1));
  RecordProperty("xi_s_eta_D_relative_error", std::to_string(today.xi / expected - 1));
}

}  // namespace
}  // namespace fdem
