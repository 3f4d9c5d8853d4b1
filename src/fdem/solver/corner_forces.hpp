#pragma once
/// \file The sum of a node's corner force slots (element_set.hpp), shared by
/// the assembly's node pass and the simulation's kick, which does it on
/// the way.
#include <cstring>

#include "fdem/solver/element_set.hpp"

namespace fdem {

/// One node's (x, y): two doubles, one 16-byte load or store.
using XY = double __attribute__((vector_size(16)));

inline XY load_xy(const double* p) {
  XY v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline void store_xy(double* p, XY v) { std::memcpy(p, &v, sizeof v); }

/// The element forces on node n: its corner slots in `slots` (the force
/// array past the nodal forces), each row of kRowSlots pairs summed as a
/// fixed tree, the rows in order. The same order for any thread count.
inline XY corner_force(const ElementSet& set, const double* __restrict slots, long n) {
  static_assert(kRowSlots == 8);
  const uint32_t* __restrict slot = set.node_slots.data();
  XY sum{};
  for (uint32_t r = set.node_row_begin[n]; r < set.node_row_begin[n + 1]; ++r) {
    const uint32_t* i = slot + kRowSlots * r;
    const auto at = [&](int j) { return load_xy(slots + i[j]); };
    sum += ((at(0) + at(1)) + (at(2) + at(3))) + ((at(4) + at(5)) + (at(6) + at(7)));
  }
  return sum;
}

}  // namespace fdem
