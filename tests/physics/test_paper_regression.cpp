// Shortened regressions of the paper's cases (issue 4): cases/paper/horizontal.toml
// itself, with the calibrated damping, on a 1.5 mm mesh (about 1,300
// triangles instead of 12,900) for 0.6 ms with the spectrum over 0.4-0.6 ms
// (20 cycles, Hann taper: at the auto dt the window is no whole number of
// sample spacings, and with the rectangular taper the cut cycle leaks a
// floor of A2/A1 ~ 3e-3 onto every harmonic). With eta = 2900 Pa s the start-up transient decays in about
// 0.1 ms (damping ratio 0.085 at 100 kHz), so this window is already the
// steady state; on the paper's mesh the same window gives A1..A3 within 2%
// of a 1 ms run (cases/paper/README.md). The coarse mesh still has 13
// elements per wavelength (20 mm at 100 kHz).
//
// The harmonic bounds. A perfect linear elastic bulk makes no harmonics;
// the Munjiza law's geometric nonlinearity makes a second harmonic that
// grows along the path x as in a quadratic medium (Hamilton & Blackstock,
// Nonlinear Acoustics, 1998, ch. 4): v2 / v1 = beta k^2 x u1 / 4. With the
// drive's u1 = A_d, k = 2 pi / 20 mm, x = 30 mm to the sensor and a
// nonlinearity beta <= 10 (3/2 for the Green strain alone), that is at most
// 3.7e-4 at eps = 1e-6 (A_d = 5e-8 m). "No harmonics" is A2/A1 < 1e-3;
// every contact case below measures 1.6e-2 or more (the paper's partial
// contact being the weakest).
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../support/run_fdem.hpp"

namespace fdem {
namespace {

using test::fdem;
using test::read;
using Json = nlohmann::json;
namespace fs = std::filesystem;

constexpr double kNoHarmonics = 1e-3;

/// Runs the shortened horizontal paper case with `sets` on top; returns the
/// output folder.
fs::path run_paper(const std::string& name, const std::string& sets) {
  const fs::path out = test::scratch_dir("fdem_paper_" + name);
  const std::string paper = std::string(FDEM_TEST_DATA) + "/../../cases/paper/horizontal.toml";
  const test::Result r = fdem(
      "run " + paper + " --quiet -o " + out.string() +
      " --set geometry.mesh_size=1.5e-3 --set time.dt='\"auto\"' --set time.duration=0.6e-3" +
      " --set analysis.window=[0.4e-3,0.6e-3] --set analysis.taper='\"hann\"'" +
      " --set analysis.harmonics=3" +
      " --set sensors.0.every=10 --set monitors.every=10 " + sets);
  EXPECT_EQ(r.status, 0) << r.err;
  return out;
}

Json summary_of(const fs::path& out) { return Json::parse(read(out / "summary.json")); }

double ratio(const Json& s, int k) {
  const Json& a = s["sensors"]["sensor"]["vy"]["harmonics"];
  return a[k - 1].get<double>() / a[0].get<double>();
}

// The intact plate at eps = 1e-6: below the bulk's geometric bound.
TEST(PaperRegression, IntactPlateHasNoHarmonics) {
  const Json s = summary_of(run_paper("intact", "--set geometry.cracks.0.enabled=false"));
  EXPECT_FALSE(s.contains("cracks"));
  EXPECT_LT(ratio(s, 2), kNoHarmonics);
  EXPECT_LT(ratio(s, 3), kNoHarmonics);
}

// The closed crack claps even at the smallest drive, eps = 1e-8 (Fig. 6b).
TEST(PaperRegression, ClosedCrackShowsHarmonicsAtTheSmallestStrain) {
  const Json s = summary_of(run_paper("closed", "--set geometry.cracks.0.aperture=0.0"
                                                " --set excitation.0.displacement_amplitude=5e-10"));
  EXPECT_GT(s["cracks"]["crack"]["FN_max"].get<double>(), 0.0);
  EXPECT_GT(ratio(s, 2), 0.1);
  EXPECT_GT(ratio(s, 3), 0.05);
}

// a = 5e-3 mm at eps = 1e-6 (A_d = 5e-5 mm, a hundredth of the aperture):
// the faces never meet, so the contact force is exactly zero (Fig. 7h).
TEST(PaperRegression, WideCrackAtTheMiddleStrainNeverTouches) {
  const Json s = summary_of(run_paper("wide", "--set geometry.cracks.0.aperture=5e-6"));
  const Json& crack = s["cracks"]["crack"];
  EXPECT_EQ(crack["FN_max"].get<double>(), 0.0);
  EXPECT_EQ(crack["FT_max"].get<double>(), 0.0);
  EXPECT_EQ(crack["contact"], "none");
  EXPECT_LT(ratio(s, 2), kNoHarmonics);
}

// Fig. 10: a = 5e-5 mm driven at A_d = 2.5e-5, 5e-5 and 2.5e-4 mm gives no,
// partial and full contact along the crack, with harmonics where it touches.
TEST(PaperRegression, Fig10DrivesGiveNoPartialAndFullContact) {
  const struct {
    const char* name;
    const char* drive;  ///< A_d [m]
    const char* contact;
  } cases[] = {{"fig10_small", "2.5e-8", "none"},
               {"fig10_equal", "5e-8", "partial"},
               {"fig10_large", "2.5e-7", "full"}};
  for (const auto& c : cases) {
    const Json s = summary_of(
        run_paper(c.name, std::string("--set excitation.0.displacement_amplitude=") + c.drive));
    const Json& crack = s["cracks"]["crack"];
    EXPECT_EQ(crack["contact"], c.contact) << c.name;
    if (std::string(c.contact) == "none") {
      EXPECT_EQ(crack["FN_max"].get<double>(), 0.0) << c.name;
      EXPECT_LT(ratio(s, 2), kNoHarmonics) << c.name;
    } else {
      EXPECT_GT(ratio(s, 2), 10 * kNoHarmonics) << c.name;
    }
  }
}

// The inclined crack slides, and at every sample of crack_crack.csv the
// face's total tangential force obeys F_T <= mu F_N up to the misalignment
// of the contacting edges with the crack frame: each point's force obeys
// |f_t| <= mu f_n in its own edge frame, and an edge turned by theta
// projects to F_T / F_N <= (mu + tan theta) / (1 - mu tan theta)
// ~ mu + (1 + mu^2) theta. The edges turn by the tip taper's slope
// a / (2 tip_taper) = 2.5e-5 and by the rotation of the deformed faces,
// bounded by a few times the dynamic strain A_v / c_p = 7.8e-5 (3 x here).
TEST(PaperRegression, InclinedCrackObeysCoulombAtEverySample) {
  const fs::path out = run_paper("inclined", "--set geometry.cracks.0.angle=30.0"
                                             " --set excitation.0.displacement_amplitude=2.5e-7");
  const double mu = 1.0, theta = 2.5e-5 + 3 * 7.8e-5;
  std::istringstream csv(read(out / "crack_crack.csv"));
  std::string line;
  std::getline(csv, line);
  std::size_t rows = 0, touching = 0;
  double worst = 0;
  while (std::getline(csv, line)) {
    const std::size_t last = line.rfind(','), before = line.rfind(',', last - 1);
    const double fn = std::stod(line.substr(before + 1, last - before - 1));
    const double ft = std::stod(line.substr(last + 1));
    ++rows;
    if (fn == 0.0) {
      EXPECT_EQ(ft, 0.0) << line;
      continue;
    }
    ++touching;
    worst = std::max(worst, ft / fn);
  }
  EXPECT_GT(rows, 1000u);
  EXPECT_GT(touching, 100u) << "the drive must close the crack";
  EXPECT_LE(worst, mu + (1 + mu * mu) * theta);
  EXPECT_GT(worst, 0.5 * mu) << "the crack must slide, or the bound tests nothing";
}

}  // namespace
}  // namespace fdem
