#pragma once
/// \file The choice of the time step and the length of the run (SPEC 1.7).
#include <cstddef>
#include <optional>

#include "fdem/solver/stable_step.hpp"

namespace fdem {

/// `[time]`, and the values behind the limits, for messages.
struct TimeStepParams {
  double duration = 0;          ///< simulated time [s], > 0
  std::optional<double> dt;     ///< fixed step [s]; empty = automatic
  double safety = 0.5;          ///< automatic dt = safety * stable dt
  bool allow_unstable = false;  ///< accept a fixed dt above the stable estimate
  double penalty = 0;           ///< contact.penalty [Pa]
  double youngs_modulus = 0, density = 0, viscous_damping = 0, mass_damping = 0;
  std::optional<double> bulk_viscosity, shear_viscosity;  ///< as given [Pa s]
};

/// The step: time.dt, which must not exceed stable.dt unless
/// allow_unstable, or safety * stable.dt. Throws InputError naming the
/// keys.
double choose_time_step(const TimeStepParams& p, const StableStep& stable);

/// The most steps of a run: 2^53, below which the step index n, and so
/// t = n dt, is exact in a double.
constexpr double kMaxSteps = 9007199254740992.0;

/// The steps of a run of p.duration at dt [s]: the last step starts
/// before the duration; 1e-9 absorbs round-off in duration / dt so that an
/// exact multiple does not gain a step. Throws InputError above kMaxSteps,
/// naming the keys that gave duration and dt.
std::size_t step_count(const TimeStepParams& p, double dt, const StableStep& stable);

}  // namespace fdem
