#include "fdem/mesh/spatial_order.hpp"

#include <algorithm>
#include <numeric>

namespace fdem {

namespace {

/// Indices 0..n-1 sorted by (y, x) of the points given by `at`.
template <class At>
std::vector<int32_t> sorted_by_position(std::size_t n, At at) {
  std::vector<int32_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int32_t a, int32_t b) {
    const auto pa = at(a), pb = at(b);
    return pa[1] != pb[1] ? pa[1] < pb[1] : pa[0] < pb[0];
  });
  return order;
}

/// new index of each old index, from the list of old indices in new order.
std::vector<int32_t> inverse(const std::vector<int32_t>& order) {
  std::vector<int32_t> inv(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) inv[order[k]] = int32_t(k);
  return inv;
}

}  // namespace

void order_spatially(Mesh& mesh) {
  const auto node_order = sorted_by_position(
      mesh.node_count(), [&](int32_t n) { return std::array<double, 2>{mesh.x[n], mesh.y[n]}; });
  const auto new_node = inverse(node_order);
  std::vector<double> x(mesh.node_count()), y(mesh.node_count());
  for (std::size_t k = 0; k < node_order.size(); ++k) {
    x[k] = mesh.x[node_order[k]];
    y[k] = mesh.y[node_order[k]];
  }
  mesh.x = std::move(x);
  mesh.y = std::move(y);
  renumber_nodes(mesh, new_node);

  const auto element_order = sorted_by_position(mesh.element_count(), [&](int32_t e) {
    const auto& t = mesh.triangles[e];
    return std::array<double, 2>{(mesh.x[t[0]] + mesh.x[t[1]] + mesh.x[t[2]]) / 3,
                                 (mesh.y[t[0]] + mesh.y[t[1]] + mesh.y[t[2]]) / 3};
  });
  const auto new_element = inverse(element_order);
  std::vector<std::array<int32_t, 3>> triangles(mesh.element_count());
  std::vector<int64_t> ids(mesh.triangle_ids.size());
  for (std::size_t k = 0; k < element_order.size(); ++k) {
    triangles[k] = mesh.triangles[element_order[k]];
    if (!ids.empty()) ids[k] = mesh.triangle_ids[element_order[k]];
  }
  mesh.triangles = std::move(triangles);
  mesh.triangle_ids = std::move(ids);
  for (auto& [name, elements] : mesh.regions) {
    for (auto& e : elements) e = new_element[e];
    std::sort(elements.begin(), elements.end());
  }
}

}  // namespace fdem
