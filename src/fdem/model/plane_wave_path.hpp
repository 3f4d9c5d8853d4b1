#pragma once
/// \file The path of the plane longitudinal wave that a drive on a straight
/// edge of the plate sends to a sensor: what the acoustic nonlinearity
/// parameter beta needs (spectral/nonlinearity_measures.hpp, acoustic_beta).
#include <cstddef>
#include <optional>

#include "fdem/io/case.hpp"

namespace fdem {

struct PlaneWavePath {
  char component = 'y';   ///< the velocity component along the wave: 'x' or 'y'
  double wavenumber = 0;  ///< k = 2 pi f / c_P at analysis.fundamental f [1/m]
  double distance = 0;    ///< x: from the driven edge to the sensor [m]
};

/// The path to sensor `i` when beta is defined for the case: the first
/// excitation drives one whole straight edge of a generated plate
/// (bottom, top, left or right; no geometry.mesh file, no box) normal to
/// it (component y on bottom and top, x on left and right, or a traction's
/// "normal"), and analysis.fundamental is set. The wave is then the plane
/// P wave of the 2D material, c_P = sqrt(P modulus / rho) (plane stress or
/// strain as the case says), and x is the sensor's distance from the edge.
/// nullopt otherwise: a patch, a shear drive or an imported mesh sends no
/// plane longitudinal wave that the 1D formula describes.
std::optional<PlaneWavePath> plane_wave_path(const Case& c, std::size_t sensor);

}  // namespace fdem
