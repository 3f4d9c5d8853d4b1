#include "fdem/mesh/bodies.hpp"

#include <numeric>

namespace fdem {

namespace {

/// Union-find root with path halving.
int32_t root(std::vector<int32_t>& parent, int32_t n) {
  while (parent[n] != n) n = parent[n] = parent[parent[n]];
  return n;
}

}  // namespace

std::size_t add_body_regions(Mesh& mesh) {
  std::vector<int32_t> parent(mesh.node_count());
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& t : mesh.triangles)
    for (int a = 1; a < 3; ++a) parent[root(parent, t[a])] = root(parent, t[0]);
  std::vector<int32_t> body_of_root(mesh.node_count(), -1);
  std::vector<std::vector<int32_t>> bodies;
  for (std::size_t e = 0; e < mesh.element_count(); ++e) {
    int32_t& b = body_of_root[root(parent, mesh.triangles[e][0])];
    if (b < 0) {
      b = int32_t(bodies.size());
      bodies.emplace_back();
    }
    bodies[b].push_back(int32_t(e));
  }
  for (std::size_t b = 0; b < bodies.size(); ++b)
    mesh.regions.try_emplace("body" + std::to_string(b), std::move(bodies[b]));
  return bodies.size();
}

}  // namespace fdem
