#pragma once
// Two meshes equal field by field, every coordinate bit for bit.
#include <gtest/gtest.h>

#include "fdem/mesh/mesh.hpp"

namespace fdem::test {

inline void expect_same_mesh(const Mesh& a, const Mesh& b) {
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.triangle_ids, b.triangle_ids);
  EXPECT_EQ(a.regions, b.regions);
  ASSERT_EQ(a.boundaries.size(), b.boundaries.size());
  for (const auto& [name, boundary] : a.boundaries) {
    ASSERT_TRUE(b.boundaries.count(name)) << name;
    EXPECT_EQ(boundary.edges, b.boundaries.at(name).edges) << name;
    EXPECT_EQ(boundary.nodes, b.boundaries.at(name).nodes) << name;
  }
  ASSERT_EQ(a.cracks.size(), b.cracks.size());
  for (std::size_t i = 0; i < a.cracks.size(); ++i) {
    EXPECT_EQ(a.cracks[i].pairs, b.cracks[i].pairs) << a.cracks[i].name;
    EXPECT_EQ(a.cracks[i].position, b.cracks[i].position) << a.cracks[i].name;
  }
}

}  // namespace fdem::test
