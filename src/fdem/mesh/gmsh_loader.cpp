/// \file Loading the Gmsh module (gmsh_module.hpp), and mesh_plate and
/// import_msh calling through it.
#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "fdem/core/error.hpp"
#include "fdem/mesh/gmsh_module.hpp"
#include "fdem/mesh/mesh_builder.hpp"

namespace fdem {

namespace {

constexpr const char* kModuleFile = "libfdem_gmsh.so";

const GmshModule* load_module() {
  const std::string path = gmsh_module_path();
  if (path.empty())
    throw InputError("cannot load fdem's Gmsh module, needed to mesh: no " +
                     std::string(kModuleFile) + " beside fdem or at " + FDEM_GMSH_MODULE_PATH +
                     " (set FDEM_GMSH_MODULE to its path)");
  const std::string context = "cannot load fdem's Gmsh module " + path + ", needed to mesh: ";
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw InputError(context + dlerror());
  using Entry = const GmshModule* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(handle, "fdem_gmsh_module"));
  const GmshModule* module = entry ? entry() : nullptr;
  if (!module || module->abi != kGmshModuleAbi) {
    dlclose(handle);
    throw InputError(context + "it is not the Gmsh module of this fdem");
  }
  return module;  // stays loaded for the life of the process
}

}  // namespace

std::string gmsh_module_path() {
  if (const char* env = std::getenv("FDEM_GMSH_MODULE"); env && *env) return env;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec && std::filesystem::exists(exe.parent_path() / kModuleFile, ec))
    return (exe.parent_path() / kModuleFile).string();
  if (std::filesystem::exists(FDEM_GMSH_MODULE_PATH, ec)) return FDEM_GMSH_MODULE_PATH;
  return "";
}

const GmshModule& gmsh_module() {
  static const GmshModule* module = load_module();
  return *module;
}

Mesh mesh_plate(const GeometrySpec& geometry) { return gmsh_module().mesh_plate(geometry); }

Mesh import_msh(const std::string& path) { return gmsh_module().import_msh(path); }

}  // namespace fdem
