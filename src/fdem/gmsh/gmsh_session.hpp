#pragma once
/// \file One Gmsh API session: initialisation and clean-up, its errors turned
/// into InputError, and the current Gmsh model read into a Mesh. Internal to
/// the mesh module (plate_mesher.cpp and msh_import.cpp).
#include <mutex>
#include <string>

#include "fdem/mesh/mesh.hpp"

namespace fdem {

/// Holds the Gmsh library for one scope: initialises it quietly (no
/// configuration files read, no FLTK preference file written, General.Terminal
/// = 0, one thread) and finalises it
/// on destruction, also when an exception leaves the scope, restoring the
/// caller's OpenMP thread count (Gmsh's one-thread option changes it). Gmsh is a
/// process-wide singleton, so sessions are serialised by a mutex; do not
/// nest them.
class GmshSession {
 public:
  GmshSession();
  ~GmshSession();
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

 private:
  std::unique_lock<std::mutex> lock_;
  int caller_threads_;  ///< omp_get_max_threads() before the session
};

/// Rethrows the exception being handled as InputError, its message prefixed
/// by `context`. Gmsh throws std::string or std::exception; an InputError
/// passes through unchanged. Call only inside a catch block.
[[noreturn]] void rethrow_as_input_error(const std::string& context);

/// Reads the mesh of the current Gmsh model. Nodes get compact 0-based
/// indices in Gmsh tag order; 3-node triangles keep their Gmsh tags in
/// `triangle_ids`. Physical curves become boundaries and physical surfaces
/// regions, by physical name ("curve<tag>" / "surface<tag>" when unnamed).
/// Any other 2D element, any 3D element, or a mesh that is not in a plane
/// z = const is rejected with an InputError whose message starts with
/// `source`. The result is not yet oriented: see check_and_orient.
Mesh read_gmsh_model(const std::string& source);

}  // namespace fdem
