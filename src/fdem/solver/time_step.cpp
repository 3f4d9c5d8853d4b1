#include "fdem/solver/time_step.hpp"

#include <cmath>
#include <sstream>

#include "fdem/core/error.hpp"

namespace fdem {

double choose_time_step(const TimeStepParams& p, const StableStep& stable) {
  if (!p.dt) return p.safety * stable.dt;
  const double dt = *p.dt;
  if (dt > stable.dt && !p.allow_unstable) {
    std::ostringstream msg;
    msg.precision(4);
    msg << "time.dt = " << dt << " s is above the stable limit " << stable.dt << " s (";
    if (!stable.nodal_cause.empty())
      msg << stable.nodal_cause;
    else if (stable.dt < stable.dt_element)
      msg << "contact penalty contact.penalty = " << p.penalty << " Pa";
    else
      msg << "element " << stable.critical_id << ", altitude " << stable.min_altitude << " m";
    msg << "); use time.dt <= " << stable.dt
        << ", time.dt = \"auto\", or time.allow_unstable = true";
    throw InputError(msg.str());
  }
  return dt;
}

std::size_t step_count(const TimeStepParams& p, double dt, const StableStep& stable) {
  const double steps = std::ceil(p.duration / dt - 1e-9);
  if (steps <= kMaxSteps) return std::size_t(steps);
  std::ostringstream msg;
  msg.precision(4);
  msg << "time.duration = " << p.duration << " s at ";
  if (p.dt) {
    msg << "time.dt = " << dt << " s";
  } else {
    msg << "the automatic time step " << dt << " s (time.safety = " << p.safety << " x ";
    if (!stable.nodal_cause.empty())
      msg << stable.nodal_cause;
    else if (stable.dt < stable.dt_element)
      msg << "the contact limit of contact.penalty = " << p.penalty << " Pa";
    else {
      msg << "the element limit at element " << stable.critical_id << ", altitude "
          << stable.min_altitude << " m, of material.youngs_modulus = " << p.youngs_modulus
          << " Pa, material.density = " << p.density
          << " kg/m^3, material.viscous_damping = " << p.viscous_damping;
      if (p.bulk_viscosity) msg << " Pa s, material.bulk_viscosity = " << *p.bulk_viscosity;
      if (p.shear_viscosity) msg << " Pa s, material.shear_viscosity = " << *p.shear_viscosity;
      msg << " Pa s and material.mass_damping = " << p.mass_damping << " 1/s";
    }
    msg << ")";
  }
  if (std::isfinite(steps))
    msg << " gives " << steps << " steps,";
  else
    msg << " gives no finite number of steps,";
  msg << " more than 2^53 = " << kMaxSteps
      << " (the step count must stay exact in a double); shorten time.duration";
  if (p.dt) msg << " or raise time.dt";
  throw InputError(msg.str());
}

}  // namespace fdem
