// Simulation set-up: initial velocities by region, body and box; the time
// step choice.
#include <gtest/gtest.h>

#include <cmath>

#include "fdem/core/error.hpp"
#include "fdem/mesh/bodies.hpp"
#include "fdem/solver/simulation.hpp"
#include "support/structured_mesh.hpp"

namespace fdem {
namespace {

Case short_case() {
  Case c;
  c.time.duration = 1e-7;
  return c;
}

TEST(InitialVelocity, BoxSelectsOnlyTheNodesInside) {
  Case c = short_case();
  InitialVelocitySpec iv;
  iv.region = "body0";
  iv.box = std::array<double, 4>{0.0, 0.0, 0.5e-3, 1.0e-3};
  iv.velocity = {2.0, -3.0};
  c.initial_velocity.push_back(iv);
  Mesh m = test::structured_rectangle(1e-3, 1e-3, 4, 4);
  add_body_regions(m);
  Simulation sim(c, m);
  const auto& v = sim.velocity_half();  // v^{-1/2} before any step
  int inside = 0;
  for (std::size_t n = 0; n < m.node_count(); ++n) {
    const bool in = m.x[n] <= 0.5e-3;
    EXPECT_EQ(v[2 * n], in ? 2.0 : 0.0) << n;
    EXPECT_EQ(v[2 * n + 1], in ? -3.0 : 0.0) << n;
    inside += in;
  }
  EXPECT_EQ(inside, 15);
}

TEST(InitialVelocity, UnknownRegionNamesTheKey) {
  Case c = short_case();
  InitialVelocitySpec iv;
  iv.region = "left_half";
  c.initial_velocity.push_back(iv);
  try {
    Simulation sim(c, test::structured_rectangle(1e-3, 1e-3, 2, 2));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("initial_velocity.0.region"), std::string::npos);
  }
}

// "auto" takes time.safety times the stable estimate h_min / c_p; for the
// structured square of side 1e-3/4 the smallest altitude is h / sqrt(2).
TEST(TimeStep, AutoIsSafetyTimesTheCourantLimit) {
  Case c = short_case();
  c.time.safety = 0.4;
  Simulation sim(c, test::structured_rectangle(1e-3, 1e-3, 4, 4));
  const double cp = std::sqrt(10e9 / (2600 * (1 - 0.0625)));
  const double h = 0.25e-3 / std::sqrt(2.0);
  EXPECT_NEAR(sim.stable().dt, h / cp, 1e-12 * h / cp);
  EXPECT_DOUBLE_EQ(sim.dt(), 0.4 * sim.stable().dt);
  EXPECT_EQ(sim.total_steps(), std::size_t(std::ceil(1e-7 / sim.dt() - 1e-9)));
}

}  // namespace
}  // namespace fdem
