#pragma once
// A structured mesh of right triangles for tests: analytic geometry, known
// element size, no mesher involved.
#include <algorithm>
#include <random>

#include "fdem/mesh/mesh.hpp"

namespace fdem::test {

/// [0, width] x [0, height] cut into nx x ny squares, each split along its
/// diagonal into two CCW triangles. Boundaries bottom, top, left, right;
/// region "plate".
inline Mesh structured_rectangle(double width, double height, int nx, int ny) {
  Mesh m;
  auto node = [&](int i, int j) { return int32_t(j * (nx + 1) + i); };
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      m.x.push_back(width * i / nx);
      m.y.push_back(height * j / ny);
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int32_t a = node(i, j), b = node(i + 1, j), c = node(i + 1, j + 1), d = node(i, j + 1);
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({a, c, d});
    }
  for (std::size_t e = 0; e < m.triangles.size(); ++e) {
    m.triangle_ids.push_back(int64_t(e) + 1);
    m.regions["plate"].push_back(int32_t(e));
  }
  auto side = [&](const char* name, auto at, int count) {
    Boundary& b = m.boundaries[name];
    for (int k = 0; k < count; ++k) b.edges.push_back({at(k), at(k + 1)});
    for (int k = 0; k <= count; ++k) b.nodes.push_back(at(k));
    std::sort(b.nodes.begin(), b.nodes.end());
  };
  side("bottom", [&](int k) { return node(k, 0); }, nx);
  side("top", [&](int k) { return node(k, ny); }, nx);
  side("left", [&](int k) { return node(0, k); }, ny);
  side("right", [&](int k) { return node(nx, k); }, ny);
  return m;
}

/// The nodes of `m` off its bounding box moved by up to `amount` [m] in x
/// and y (uniform, from `seed`): no two elements alike, no right triangle.
inline void jitter_interior(Mesh& m, double amount, unsigned seed) {
  const auto [x0, x1] = std::minmax_element(m.x.begin(), m.x.end());
  const auto [y0, y1] = std::minmax_element(m.y.begin(), m.y.end());
  const double left = *x0, right = *x1, bottom = *y0, top = *y1;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-amount, amount);
  for (std::size_t n = 0; n < m.node_count(); ++n) {
    if (m.x[n] == left || m.x[n] == right || m.y[n] == bottom || m.y[n] == top) continue;
    m.x[n] += jitter(rng);
    m.y[n] += jitter(rng);
  }
}

}  // namespace fdem::test
