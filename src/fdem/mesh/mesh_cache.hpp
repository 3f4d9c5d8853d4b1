#pragma once
/// \file A cache of meshed plates in fdem's own format: a plate that Gmsh
/// has meshed once is read back, and the run does not load Gmsh at all
/// (gmsh_module.hpp), which saves the meshing time and about 47 MB of
/// resident memory.
#include <cstdint>
#include <string>

#include "fdem/io/case.hpp"
#include "fdem/mesh/mesh.hpp"

namespace fdem {

/// The cache's folder: $FDEM_MESH_CACHE when set ("off": no cache), else
/// $XDG_CACHE_HOME/fdem/meshes, else $HOME/.cache/fdem/meshes; empty when
/// off or when there is no home.
std::string mesh_cache_dir();

/// mesh_plate(g) (mesh_builder.hpp), read from the cache when it holds the
/// plate, else meshed and stored. The key is every field of `g` that the
/// mesh depends on (not the cracks' aperture or `enabled`, which act after
/// meshing), Gmsh's API version and a hash of the Gmsh module's file, so
/// that a rebuilt mesher never reads an older mesher's plates. A cache file
/// that is unreadable, truncated or fails its checksum counts as missing
/// and is replaced; a cache that cannot be written is skipped. A new plate
/// trims the cache to kMeshCacheBytes. Either way the result is the mesh
/// Gmsh makes, bit for bit.
Mesh cached_mesh_plate(const GeometrySpec& g);

/// The most bytes of plates the cache keeps (a million-element plate is
/// about 31 MB): beyond it, the plates read least recently go first.
constexpr std::uintmax_t kMeshCacheBytes = std::uintmax_t(2) << 30;

/// Removes the plate files of `dir` read or written least recently until
/// they hold at most `max_bytes`, never the file `keep`. Errors (a file
/// another process removed first) are ignored.
void trim_mesh_cache(const std::string& dir, std::uintmax_t max_bytes, const std::string& keep);

}  // namespace fdem
