#include "fdem/solver/stable_step.hpp"

#include <cmath>
#include <limits>

namespace fdem {

StableStep stable_time_step(const Mesh& mesh, const ElasticConstants& c, double mass_damping) {
  StableStep s;
  s.min_altitude = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < mesh.element_count(); ++e) {
    const double h = min_altitude(mesh, e);
    if (h < s.min_altitude) {
      s.min_altitude = h;
      s.critical_id = mesh.triangle_ids.empty() ? int64_t(e) : mesh.triangle_ids[e];
    }
  }
  s.omega_max = 2.0 * c.p_wave_speed() / s.min_altitude;
  s.damping_ratio = c.stable_step_viscosity() * s.omega_max / (2.0 * c.p_modulus()) +
                    mass_damping / (2.0 * s.omega_max);
  const double xi = s.damping_ratio;
  s.dt = 2.0 / s.omega_max * (std::sqrt(1.0 + xi * xi) - xi);
  s.dt_element = s.dt;
  return s;
}

}  // namespace fdem
