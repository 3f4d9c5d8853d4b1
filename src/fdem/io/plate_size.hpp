#pragma once
/// \file The sizes of a plate that Gmsh can mesh: checked before Gmsh is
/// called, since Gmsh aborts the process (an exception thrown inside its
/// OpenMP region) on a plate it cannot mesh, for example 1e-12 m wide and
/// 50 mm high.
#include "fdem/io/case.hpp"

namespace fdem {

/// Smallest side of a plate [m]: below it (at 1e-60 m) Gmsh's geometry fails.
constexpr double kMinPlateSide = 1e-9;
/// Largest side of a plate [m]: above it (at 1e17 m) Gmsh's geometry fails.
constexpr double kMaxPlateSide = 1e9;
/// Largest ratio of the longer side to the shorter: Gmsh merges the corners
/// of a plate 8e9 times longer than wide (its geometric tolerance is relative
/// to the plate's size) and fails.
constexpr double kMaxPlateAspect = 1e6;

/// Throws InputError naming the key, "geometry.width: ...", unless width,
/// height and mesh_size are finite and > 0; each side is at least mesh_size
/// (the plate is at least one element across) and within [kMinPlateSide,
/// kMaxPlateSide]; mesh_size is at least 1e-6 of the shorter side; and the
/// longer side is at most kMaxPlateAspect times the shorter. The element
/// count is limits.max_elements' to bound (check_planned_mesh).
void check_plate_size(const GeometrySpec& g);

}  // namespace fdem
