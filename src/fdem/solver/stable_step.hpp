#pragma once
/// \file The stable time step of the explicit scheme (SPEC 1.7).
#include <cstdint>
#include <string>

#include "fdem/material/elastic_constants.hpp"
#include "fdem/mesh/mesh.hpp"

namespace fdem {

/// The stable central-difference step: the element limit, and the contact
/// limit where the mesh has contact surfaces.
struct StableStep {
  double dt = 0;             ///< stable estimate, before time.safety [s]
  double dt_element = 0;     ///< the element limit [s]
  double dt_contact = 0;     ///< the contact limit [s]; 0 without contact
  double min_altitude = 0;   ///< smallest altitude h_min [m]
  int64_t critical_id = -1;  ///< source id of the element with h_min
  double omega_max = 0;      ///< highest frequency bound 2 c_p / h_min [rad/s]
  double damping_ratio = 0;  ///< xi at omega_max [-]
  /// What sets dt when a nodal term other than the contact does
  /// (ForceTerm::stable_dt_cause); empty otherwise.
  std::string nodal_cause;
};

/// Central difference with damping is stable for
///   dt <= (2 / omega_max) (sqrt(1 + xi^2) - xi)
/// (Belytschko, Liu & Moran, Nonlinear Finite Elements, 2000, sec. 6.2),
/// with omega_max = 2 c_p / h_min, the element bound that reduces to the
/// Courant limit h_min / c_p without damping. The damping ratio at
/// omega_max is xi = eta omega_max / (2 (lambda_f + 2 mu)) for the eta D
/// term (Kelvin-Voigt: the viscous P modulus is eta) plus
/// alpha / (2 omega_max) for C = alpha M. For the bulk/shear split eta is
/// max(eta_b, eta_s) (ElasticConstants::stable_step_viscosity): the
/// leapfrog with the viscous force at v^{n-1/2} is stable while
/// 4 M - 2 dt C - dt^2 K is positive definite (the matrix form of the
/// scalar bound above), and the split's C is at most that of eta D with
/// that eta (docs/physics.md, stable time step).
StableStep stable_time_step(const Mesh& mesh, const ElasticConstants& constants,
                            double mass_damping);

}  // namespace fdem
