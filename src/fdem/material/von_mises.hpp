#pragma once
/// \file The von Mises equivalent stress of the 2D states fdem computes.
#include <cmath>

namespace fdem {

/// The von Mises equivalent stress [Pa] of a stress state with in-plane
/// components sxx, syy, sxy, out-of-plane normal stress szz and no
/// out-of-plane shear (syz = sxz = 0), all [Pa]:
///   s_vm = sqrt( ((sxx - syy)^2 + (syy - szz)^2 + (szz - sxx)^2) / 2 + 3 sxy^2 ),
/// the second invariant of the deviator, s_vm = sqrt(3 J2) (von Mises 1913;
/// Hill, The Mathematical Theory of Plasticity, 1950, ch. II eq. (7)). For
/// plane stress (szz = 0) it is sqrt(sxx^2 - sxx syy + syy^2 + 3 sxy^2).
inline double von_mises(double sxx, double syy, double sxy, double szz) {
  const double a = sxx - syy, b = syy - szz, c = szz - sxx;
  return std::sqrt(0.5 * (a * a + b * b + c * c) + 3.0 * sxy * sxy);
}

}  // namespace fdem
