#include "fdem/material/elastic_constants.hpp"

#include <cmath>

namespace fdem {

double ElasticConstants::p_wave_speed() const { return std::sqrt(p_modulus() / density); }

ElasticConstants elastic_constants(const IsotropicMaterial& m) {
  const double e = m.youngs_modulus;
  const double nu = m.poisson_ratio;
  ElasticConstants c;
  c.density = m.density;
  c.mu = e / (2.0 * (1.0 + nu));
  // Plane strain keeps Lame's lambda; plane stress eliminates sigma_zz = 0,
  // which turns lambda into lambda* = E nu / (1 - nu^2) (SPEC 1.2).
  c.lambda = m.plane == Plane::strain ? e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu))
                                 : e * nu / (1.0 - nu * nu);
  c.bulk_viscosity = m.bulk_viscosity.value_or(m.viscous_damping);
  c.shear_viscosity = m.shear_viscosity.value_or(m.viscous_damping);
  return c;
}

}  // namespace fdem
