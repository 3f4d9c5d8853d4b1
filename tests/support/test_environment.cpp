// Every test process, and every fdem it starts, caches its meshed plates in
// the build tree (src/fdem/mesh/mesh_cache.hpp), not in the home folder,
// unless FDEM_MESH_CACHE is already set.
#include <cstdlib>

namespace {

const bool kMeshCacheSet = ::setenv("FDEM_MESH_CACHE", FDEM_TEST_MESH_CACHE, 0) == 0;

}  // namespace
