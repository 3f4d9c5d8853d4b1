#pragma once
/// \file A cache of meshed plates in fdem's own format: a plate that Gmsh
/// has meshed once is read back, and the run does not load Gmsh at all
/// (gmsh_module.hpp), which saves the meshing time and about 47 MB of
/// resident memory.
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
/// and is replaced; a cache that cannot be written is skipped. Either way
/// the result is the mesh Gmsh makes, bit for bit.
Mesh cached_mesh_plate(const GeometrySpec& g);

}  // namespace fdem
