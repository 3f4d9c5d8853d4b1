/// \file import_msh: a Gmsh .msh file read through the Gmsh API.
#include <gmsh.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "fdem/core/error.hpp"
#include "fdem/gmsh/gmsh_session.hpp"
#include "fdem/mesh/mesh_builder.hpp"

namespace fdem {

namespace {

/// Reads the file through Gmsh, as import_msh does, in a child process, and
/// returns an empty string when that child finished (whether or not Gmsh
/// accepted the file: the child exits 0 either way), else what ended it.
/// Gmsh 4.8's MSH readers crash on some malformed files
/// (tests/fuzz/gmsh_crashes, docs/testing.md); the child takes the crash so
/// that fdem can refuse the file with exit 2. The
/// child uses no OpenMP and leaves by _exit, so it neither joins the
/// parent's threads nor flushes the parent's buffers.
std::string crash_of_gmsh_reader(const std::string& path) {
  const pid_t child = fork();
  if (child < 0) return "";  // no process to spare: read in-process, as before
  if (child == 0) {
    try {
      GmshSession session;
      gmsh::open(path);
      read_gmsh_model(path);
    } catch (...) {
    }
    _exit(0);
  }
  int status = 0;
  while (waitpid(child, &status, 0) < 0)
    if (errno != EINTR) return "";
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  // A signal, or (under a sanitizer, which catches the signal and exits)
  // any other exit status: the child read no further than the crash.
  const std::string how = WIFSIGNALED(status)
                              ? std::string(strsignal(WTERMSIG(status)))
                              : "exit status " + std::to_string(WEXITSTATUS(status));
  return "Gmsh's reader crashed on it (" + how + "): the file is malformed";
}

}  // namespace

Mesh import_msh(const std::string& path) {
  const std::string context = "geometry.mesh: cannot read '" + path + "': ";
  // Gmsh only logs a missing file, so check that it can be read first.
  if (std::filesystem::is_directory(path)) throw InputError(context + "it is a directory");
  if (!std::ifstream(path)) throw InputError(context + std::strerror(errno));
  if (const std::string crash = crash_of_gmsh_reader(path); !crash.empty())
    throw InputError(context + crash);

  Mesh mesh;
  try {
    GmshSession session;
    gmsh::open(path);
    mesh = read_gmsh_model(path);
  } catch (...) {
    rethrow_as_input_error(context);
  }
  if (mesh.triangles.empty())
    throw InputError(path + ": no 3-node triangles in the file (is it a meshed 2D .msh?)");
  return mesh;
}

}  // namespace fdem
