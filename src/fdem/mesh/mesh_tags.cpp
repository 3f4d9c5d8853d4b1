#include "fdem/mesh/mesh_tags.hpp"

namespace fdem {

namespace {

/// Sets tags[i] = code for every i of `items` still untagged.
void tag_first(std::vector<int32_t>& tags, const std::vector<int32_t>& items, int32_t code) {
  for (int32_t i : items)
    if (tags[std::size_t(i)] == 0) tags[std::size_t(i)] = code;
}

}  // namespace

MeshTags mesh_tags(const Mesh& mesh) {
  MeshTags t;
  t.region.assign(mesh.element_count(), 0);
  t.boundary.assign(mesh.node_count(), 0);
  t.crack.assign(mesh.node_count(), 0);
  t.crack_face.assign(mesh.node_count(), 0);
  for (const auto& [name, elements] : mesh.regions) {  // std::map: name order
    t.region_names.push_back(name);
    tag_first(t.region, elements, int32_t(t.region_names.size()));
  }
  for (const auto& [name, b] : mesh.boundaries) {
    if (b.role != Boundary::Role::edge) continue;
    t.boundary_names.push_back(name);
    tag_first(t.boundary, b.nodes, int32_t(t.boundary_names.size()));
  }
  for (const CrackFaces& c : mesh.cracks) {
    t.crack_names.push_back(c.name);
    const int32_t code = int32_t(t.crack_names.size());
    for (const auto& [lower, upper] : c.pairs) {
      t.crack[std::size_t(lower)] = t.crack[std::size_t(upper)] = code;
      t.crack_face[std::size_t(lower)] |= kLowerFace;
      t.crack_face[std::size_t(upper)] |= kUpperFace;
    }
  }
  return t;
}

}  // namespace fdem
