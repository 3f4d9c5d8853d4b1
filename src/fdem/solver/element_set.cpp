#include "fdem/solver/element_set.hpp"

#include <algorithm>

namespace fdem {

std::size_t part_count_for(std::size_t elements) {
  if (elements >= kLargeMesh) return kMaxParts;
  return std::clamp<std::size_t>(elements / kPartMin, 1, kSmallMeshParts);
}

std::size_t ElementSet::mesh_element(std::size_t k) const {
  const std::size_t p = std::size_t(std::upper_bound(part_begin.begin(), part_begin.end() - 1, k) -
                                    part_begin.begin()) -
                        1;
  return part_first[p] + (k - part_begin[p]);
}

ElementSet element_topology(const Mesh& mesh, std::size_t parts) {
  const std::size_t ne = mesh.element_count();
  if (parts == 0) parts = part_count_for(ne);
  parts = std::clamp<std::size_t>(parts, 1, kMaxParts);

  ElementSet s;
  s.nodes = mesh.node_count();
  // Part boundaries on multiples of 8 (the widest SIMD group), so that a
  // group never straddles two parts.
  s.part_begin.resize(parts + 1);
  for (std::size_t p = 0; p <= parts; ++p) s.part_begin[p] = std::min(ne, (p * ne / parts + 7) / 8 * 8);
  s.part_begin.back() = ne;
  s.part_first.assign(s.part_begin.begin(), s.part_begin.end() - 1);

  for (auto* v : {&s.d0, &s.d1, &s.d2}) v->resize(ne);
  for (std::size_t k = 0; k < ne; ++k) {
    const auto& t = mesh.triangles[k];
    s.d0[k] = 2 * uint32_t(t[0]);
    s.d1[k] = 2 * uint32_t(t[1]);
    s.d2[k] = 2 * uint32_t(t[2]);
  }
  return s;
}

void element_subset(const ElementSet& whole, const std::vector<double>& x,
                    const std::vector<double>& y, const std::vector<std::size_t>& runs,
                    ElementSet& s) {
  s.nodes = whole.nodes;
  for (auto* v : {&s.d0, &s.d1, &s.d2}) v->clear();
  s.part_first.clear();
  s.part_begin.assign(1, 0);
  for (std::size_t i = 0; i + 1 < runs.size(); i += 2) {
    const std::size_t b = runs[i], e = runs[i + 1];
    s.part_first.push_back(b);
    s.d0.insert(s.d0.end(), whole.d0.begin() + long(b), whole.d0.begin() + long(e));
    s.d1.insert(s.d1.end(), whole.d1.begin() + long(b), whole.d1.begin() + long(e));
    s.d2.insert(s.d2.end(), whole.d2.begin() + long(b), whole.d2.begin() + long(e));
    s.part_begin.push_back(s.d0.size());
  }
  add_element_geometry(s, x, y);
  s.node_row_begin.clear();
  s.node_slots.clear();
}

void add_element_geometry(ElementSet& s, const std::vector<double>& x,
                          const std::vector<double>& y) {
  const std::size_t ne = s.size();
  for (auto* v : {&s.g00, &s.g01, &s.g10, &s.g11, &s.area0}) v->resize(ne);
  for (std::size_t k = 0; k < ne; ++k) {
    const uint32_t n0 = s.d0[k] / 2, n1 = s.d1[k] / 2, n2 = s.d2[k] / 2;
    const double ax = x[n1] - x[n0], ay = y[n1] - y[n0];
    const double bx = x[n2] - x[n0], by = y[n2] - y[n0];
    const double det = ax * by - bx * ay;  // 2 A0 > 0 for a CCW triangle
    // Inverse of [[ax, bx], [ay, by]].
    s.g00[k] = by / det;
    s.g01[k] = -bx / det;
    s.g10[k] = -ay / det;
    s.g11[k] = ax / det;
    s.area0[k] = 0.5 * det;
  }
}

void add_node_rows(ElementSet& s) {
  const std::size_t ne = s.size(), nn = s.nodes;
  std::vector<uint32_t> corners(nn + 1, 0);  // node n's corners start at corners[n]
  for (std::size_t k = 0; k < ne; ++k)
    for (const uint32_t d : {s.d0[k], s.d1[k], s.d2[k]}) ++corners[d / 2 + 1];
  // Each node's corners by element, then corner (the order of its sum), in
  // rows of kRowSlots padded with the zero pair; a node with no corner in
  // the set has no row (every node of a mesh has a corner: check_and_orient).
  s.node_row_begin.assign(nn + 1, 0);
  for (std::size_t n = 0; n < nn; ++n)
    s.node_row_begin[n + 1] = s.node_row_begin[n] + (corners[n + 1] + kRowSlots - 1) / kRowSlots;
  s.node_slots.assign(kRowSlots * s.node_row_begin[nn], uint32_t(s.zero_slot()));
  std::vector<uint32_t> next(nn);
  for (std::size_t n = 0; n < nn; ++n) next[n] = uint32_t(kRowSlots * s.node_row_begin[n]);
  for (std::size_t k = 0; k < ne; ++k) {
    const uint32_t d[3] = {s.d0[k], s.d1[k], s.d2[k]};
    for (std::size_t a = 0; a < 3; ++a) s.node_slots[next[d[a] / 2]++] = corner_slot(k, a);
  }
}

ElementSet make_element_set(const Mesh& mesh, std::size_t parts) {
  ElementSet s = element_topology(mesh, parts);
  add_element_geometry(s, mesh.x, mesh.y);
  add_node_rows(s);
  return s;
}

}  // namespace fdem
