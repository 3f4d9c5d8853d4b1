#include "fdem/solver/element_set.hpp"

#include <algorithm>
#include <bit>
#include <numeric>

namespace fdem {

namespace {

/// Greedy colouring: each element takes the smallest colour that no element
/// sharing one of its nodes holds yet. Triangle meshes need about 7-10.
std::vector<int> colour_elements(const Mesh& mesh) {
  const std::size_t ne = mesh.element_count();
  // For each node, a bit mask of the colours its elements already use.
  std::vector<uint64_t> used(mesh.node_count(), 0);
  std::vector<int> colour(ne);
  for (std::size_t e = 0; e < ne; ++e) {
    const auto& t = mesh.triangles[e];
    const uint64_t taken = used[t[0]] | used[t[1]] | used[t[2]];
    const int c = std::countr_one(taken);  // lowest free colour (< 64 always for CST)
    colour[e] = c;
    for (int a = 0; a < 3; ++a) used[t[a]] |= uint64_t{1} << c;
  }
  return colour;
}

}  // namespace

ElementSet make_element_set(const Mesh& mesh) {
  const std::size_t ne = mesh.element_count();
  const std::vector<int> colour = colour_elements(mesh);
  std::vector<int32_t> order(ne);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int32_t a, int32_t b) { return colour[a] < colour[b]; });

  ElementSet s;
  for (auto* v : {&s.d0, &s.d1, &s.d2}) v->resize(ne);
  s.mesh_index.resize(ne);
  for (auto* v : {&s.g00, &s.g01, &s.g10, &s.g11, &s.area0})
    v->resize(ne);
  const int colours = ne ? colour[order.back()] + 1 : 0;
  s.colour_begin.assign(colours + 1, ne);
  s.colour_begin[0] = 0;
  for (std::size_t k = 0; k < ne; ++k) {
    const int32_t e = order[k];
    const auto& t = mesh.triangles[e];
    s.d0[k] = 2 * uint32_t(t[0]);
    s.d1[k] = 2 * uint32_t(t[1]);
    s.d2[k] = 2 * uint32_t(t[2]);
    s.mesh_index[k] = e;
    if (k == 0 || colour[order[k - 1]] != colour[e]) s.colour_begin[colour[e]] = k;
    const double ax = mesh.x[t[1]] - mesh.x[t[0]], ay = mesh.y[t[1]] - mesh.y[t[0]];
    const double bx = mesh.x[t[2]] - mesh.x[t[0]], by = mesh.y[t[2]] - mesh.y[t[0]];
    const double det = ax * by - bx * ay;  // 2 A0 > 0 for a CCW triangle
    // Inverse of [[ax, bx], [ay, by]].
    s.g00[k] = by / det;
    s.g01[k] = -bx / det;
    s.g10[k] = -ay / det;
    s.g11[k] = ax / det;
    s.area0[k] = 0.5 * det;
  }
  return s;
}

}  // namespace fdem
