#include "fdem/solver/element_set.hpp"

#include <algorithm>

namespace fdem {

std::size_t part_count_for(std::size_t elements) {
  std::size_t parts = 1;
  while (parts < kMaxParts && elements / (2 * parts) >= 2048) parts *= 2;
  return parts;
}

ElementSet make_element_set(const Mesh& mesh, std::size_t parts) {
  const std::size_t ne = mesh.element_count(), nn = mesh.node_count();
  if (parts == 0) parts = part_count_for(ne);
  parts = std::max<std::size_t>(1, std::min({parts, kMaxParts, ne}));

  ElementSet s;
  s.dofs = 2 * nn;
  s.part_begin.resize(parts + 1);
  for (std::size_t p = 0; p <= parts; ++p) s.part_begin[p] = p * ne / parts;

  // Each node's parts, visited in increasing order (parts are contiguous
  // element ranges): a node of two or more parts is a halo node with one
  // slot per part.
  std::vector<int32_t> last_part(nn, -1);
  std::vector<uint32_t> node_parts(nn, 0);
  for (std::size_t p = 0; p < parts; ++p)
    for (std::size_t e = s.part_begin[p]; e < s.part_begin[p + 1]; ++e)
      for (int32_t n : mesh.triangles[e])
        if (last_part[n] != int32_t(p)) {
          last_part[n] = int32_t(p);
          ++node_parts[n];
        }
  std::vector<int32_t> halo_of(nn, -1);
  s.halo_slot_begin.push_back(0);
  for (std::size_t n = 0; n < nn; ++n)
    if (node_parts[n] > 1) {
      halo_of[n] = int32_t(s.halo_dof.size());
      s.halo_dof.push_back(uint32_t(2 * n));
      s.halo_slot_begin.push_back(s.halo_slot_begin.back() + node_parts[n]);
    }

  for (auto* v : {&s.d0, &s.d1, &s.d2, &s.s0, &s.s1, &s.s2}) v->resize(ne);
  for (auto* v : {&s.g00, &s.g01, &s.g10, &s.g11, &s.area0}) v->resize(ne);
  std::fill(last_part.begin(), last_part.end(), -1);
  std::vector<uint32_t> slot(nn, 0);  // the current part's slot of each halo node
  for (std::size_t p = 0; p < parts; ++p)
    for (std::size_t k = s.part_begin[p]; k < s.part_begin[p + 1]; ++k) {
      const auto& t = mesh.triangles[k];
      uint32_t* gather[3] = {&s.d0[k], &s.d1[k], &s.d2[k]};
      uint32_t* scatter[3] = {&s.s0[k], &s.s1[k], &s.s2[k]};
      for (int a = 0; a < 3; ++a) {
        const int32_t n = t[a];
        *gather[a] = uint32_t(2 * n);
        *scatter[a] = uint32_t(2 * n);
        const int32_t h = halo_of[n];
        if (h < 0) continue;
        if (last_part[n] != int32_t(p)) {  // first element of this part at n
          slot[n] = last_part[n] < 0 ? s.halo_slot_begin[h] : slot[n] + 1;
          last_part[n] = int32_t(p);
        }
        *scatter[a] = uint32_t(s.dofs + 2 * slot[n]);
      }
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
