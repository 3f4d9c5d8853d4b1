// The harmonic growth of a sweep: the log-log slope fit with its 95%
// interval (sweep/log_log_fit), and growth.csv and the fits of sweep.json
// (sweep/growth_table) from points' summaries.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <random>

#include "fdem/sweep/growth_table.hpp"
#include "fdem/sweep/log_log_fit.hpp"
#include "fdem/sweep/sweep_file.hpp"

namespace {

using Json = nlohmann::ordered_json;

// t_{0.975, nu} against SciPy 1.10's scipy.stats.t.ppf(0.975, nu) (printed
// to 17 digits). A&S 26.7.3-4 is exact and the bisection stops at 1e-13
// relative, but SciPy's ppf is not as close: its own cdf at its t_{0.975, 5}
// reads 0.95 + 6e-11, which is t off by 4e-10 relative. Hence 1e-8.
TEST(GrowthFit, StudentQuantilesMatchScipy) {
  const std::pair<std::size_t, double> scipy[] = {
      {1, 12.706204736432095},  {2, 4.302652729911275},   {3, 3.182446305284263},
      {4, 2.7764451051977987},  {5, 2.5705818366147395},  {10, 2.2281388519649385},
      {30, 2.0422724563012373}, {120, 1.9799304050527766}};
  for (const auto& [nu, t] : scipy) EXPECT_NEAR(fdem::student_t_975(nu) / t, 1.0, 1e-8) << nu;
}

/// n amplitudes A_1 from 1e-9 to 1e-6 [m/s], equally spaced in log.
std::vector<double> first_harmonics(std::size_t n) {
  std::vector<double> a1;
  for (std::size_t i = 0; i < n; ++i) a1.push_back(1e-9 * std::pow(1e3, double(i) / double(n - 1)));
  return a1;
}

// A_k = c A_1^k exactly: the slope is k to round-off (the issue asks 1%;
// the logarithms of exact powers give it to 1e-12), and the interval of a
// perfect fit has zero width around it.
TEST(GrowthFit, ExactPowerLawGivesItsExponent) {
  const std::vector<double> a1 = first_harmonics(6);
  for (const int k : {1, 2, 3, 5}) {
    std::vector<double> ak;
    for (const double x : a1) ak.push_back(0.03 * std::pow(x, k));
    const fdem::SlopeFit fit = fdem::fit_log_log_slope(a1, ak);
    ASSERT_TRUE(fit.slope && fit.ci95) << k;
    EXPECT_NEAR(*fit.slope, k, 1e-12 * k);
    EXPECT_NEAR((*fit.ci95)[0], k, 1e-9);
    EXPECT_NEAR((*fit.ci95)[1], k, 1e-9);
    EXPECT_EQ(fit.points, 6u);
  }
}

// A_2 = c A_1^2 e^(sigma z), z standard normal, sigma = 5%: over 12 points
// spanning three decades the slope's standard error is sigma / sqrt(S_xx)
// = 0.05 / 8.1 = 0.006, so it lands within 1% (0.02, three standard
// errors) of 2, inside its interval. Over 2000 such sweeps of only 5 points
// the interval holds the true slope in 95% of them: the binomial standard
// deviation of that share is 0.005, so [0.935, 0.965] is three of them
// either side; the normal quantile 1.96 in place of t_{0.975, 3} = 3.18
// would cover about 85%, and the test fails then.
TEST(GrowthFit, NoisyPowerLawIsRecoveredAndItsIntervalCoversTheSlope) {
  std::mt19937_64 random(16);
  std::normal_distribution<double> z(0.0, 1.0);
  const auto noisy = [&](const std::vector<double>& a1) {
    std::vector<double> a2;
    for (const double x : a1) a2.push_back(0.1 * x * x * std::exp(0.05 * z(random)));
    return a2;
  };
  const std::vector<double> a1 = first_harmonics(12);
  const fdem::SlopeFit fit = fdem::fit_log_log_slope(a1, noisy(a1));
  ASSERT_TRUE(fit.slope && fit.ci95);
  EXPECT_NEAR(*fit.slope, 2.0, 0.02);
  EXPECT_LT((*fit.ci95)[0], 2.0);
  EXPECT_GT((*fit.ci95)[1], 2.0);

  const std::vector<double> few = first_harmonics(5);
  int covered = 0;
  const int trials = 2000;
  for (int i = 0; i < trials; ++i) {
    const fdem::SlopeFit f = fdem::fit_log_log_slope(few, noisy(few));
    covered += (*f.ci95)[0] <= 2.0 && 2.0 <= (*f.ci95)[1];
  }
  EXPECT_NEAR(double(covered) / trials, 0.95, 0.015);
}

// Two points give a slope without an interval, one point no slope; points
// without a logarithm (0, negative, NaN) are left out and not counted.
TEST(GrowthFit, FewPointsGiveNoIntervalOrNoSlope) {
  fdem::SlopeFit two = fdem::fit_log_log_slope({1e-6, 1e-5, 0.0}, {1e-8, 1e-6, 1e-7});
  ASSERT_TRUE(two.slope);
  EXPECT_NEAR(*two.slope, 2.0, 1e-12);
  EXPECT_FALSE(two.ci95);
  EXPECT_EQ(two.points, 2u);
  const fdem::SlopeFit one = fdem::fit_log_log_slope({1e-6, -1.0}, {1e-8, std::nan("")});
  EXPECT_FALSE(one.slope);
  EXPECT_EQ(one.points, 1u);
  EXPECT_FALSE(fdem::fit_log_log_slope({1e-6, 1e-6}, {1e-8, 2e-8}).slope);  // one abscissa
}

/// A summary.json of a complete run whose sensors hold `harmonics`.
Json summary(const std::vector<std::pair<std::string, std::vector<double>>>& sensors) {
  Json j = {{"complete", true}};
  for (const auto& [name, a] : sensors) j["sensors"][name]["vy"]["harmonics"] = a;
  return j;
}

// The drive is the first swept amplitude key of an [[excitation]]; a sweep
// of other keys has none.
TEST(GrowthTable, TheDriveIsTheFirstSweptAmplitude) {
  fdem::Sweep s;
  s.keys = {"geometry.cracks.0.aperture", "excitation.1.stress_amplitude", "excitation.0.strain"};
  EXPECT_EQ(fdem::drive_amplitude_key(s), 1u);
  s.keys = {"excitation.0.frequency", "excitation.x.strain", "excitationz.0.strain"};
  EXPECT_FALSE(fdem::drive_amplitude_key(s));
}

// growth.csv: point, the swept keys, then S.vy.A1..An per sensor, in point
// order, empty cells for a point without harmonics; the fits group the
// points by the other keys and recover A_2 = A_1^2 / 10 (slope 2 against
// A_1 and, with A_1 = drive, against the drive).
TEST(GrowthTable, CsvRowsAndGroupedFits) {
  fdem::Sweep s;
  s.keys = {"geometry.cracks.0.aperture", "excitation.0.strain"};
  const char* strains[] = {"1e-06", "1e-05", "0.0001"};
  for (const char* aperture : {"0.0", "5e-08"})
    for (const char* strain : strains)
      s.points.push_back({"p" + std::to_string(s.points.size()), {aperture, strain}});
  fdem::GrowthTable table(s, 1);
  for (std::size_t i = 0; i < 6; ++i) {
    const double a1 = std::stod(s.points[i].values[1]);
    table.record(i, i != 5, summary({{"s", {a1, 0.1 * a1 * a1}}, {"t", {2 * a1, a1}}}));
  }
  // Each cell the shortest text of its double (std::to_chars: 1e-04, not
  // 0.0001; the digits as python3 repr(0.1 * 1e-6 * 1e-6) gives them).
  EXPECT_EQ(table.csv(),
            "point,geometry.cracks.0.aperture,excitation.0.strain,s.vy.A1,s.vy.A2,t.vy.A1,"
            "t.vy.A2\n"
            "p0,0.0,1e-06,1e-06,9.999999999999999e-14,2e-06,1e-06\n"
            "p1,0.0,1e-05,1e-05,1.0000000000000003e-11,2e-05,1e-05\n"
            "p2,0.0,0.0001,1e-04,1e-09,2e-04,1e-04\n"
            "p3,5e-08,1e-06,1e-06,9.999999999999999e-14,2e-06,1e-06\n"
            "p4,5e-08,1e-05,1e-05,1.0000000000000003e-11,2e-05,1e-05\n"
            "p5,5e-08,0.0001,,,,\n");
  const Json fits = table.fits();
  EXPECT_EQ(fits["drive"], "excitation.0.strain");
  ASSERT_EQ(fits["groups"].size(), 2u);
  const Json& closed = fits["groups"][0];
  EXPECT_EQ(closed["fixed"], Json({{"geometry.cracks.0.aperture", "0.0"}}));
  EXPECT_EQ(closed["points"], Json({"p0", "p1", "p2"}));
  const Json& a2 = closed["sensors"]["s"]["vy"]["A2"];
  EXPECT_NEAR(a2["slope_vs_A1"].get<double>(), 2.0, 1e-9);
  EXPECT_NEAR(a2["slope_vs_drive"].get<double>(), 2.0, 1e-9);
  EXPECT_EQ(a2["ci95_vs_A1"].size(), 2u);
  EXPECT_EQ(a2["points"], 3);
  EXPECT_NEAR(closed["sensors"]["t"]["vy"]["A2"]["slope_vs_A1"].get<double>(), 1.0, 1e-9);
  const Json& a1 = closed["sensors"]["s"]["vy"]["A1"];
  EXPECT_FALSE(a1.contains("slope_vs_A1"));
  EXPECT_NEAR(a1["slope_vs_drive"].get<double>(), 1.0, 1e-9);
  // The open crack's group: its last point failed, two are left, no interval.
  const Json& open = fits["groups"][1]["sensors"]["s"]["vy"]["A2"];
  EXPECT_EQ(open["points"], 2);
  EXPECT_TRUE(open["ci95_vs_A1"].is_null());
  EXPECT_NEAR(open["slope_vs_A1"].get<double>(), 2.0, 1e-9);
}

}  // namespace
