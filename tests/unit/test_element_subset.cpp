// A rank's own elements as a set of their own (element_subset, and the
// element term under a domain split, solver/element_force_term.hpp): what
// makes each rank hold the element data of its share only. The claim to
// check is bit-identity with the whole mesh's set: the same data per
// element, the same corner forces at the rank's nodes, the same part sums,
// stresses and inverted element. The end-to-end byte identity of a run
// over ranks is the Mpi.* tests'.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fdem/material/element_laws.hpp"
#include "fdem/solver/corner_forces.hpp"
#include "fdem/solver/domain_split.hpp"
#include "fdem/solver/element_force_term.hpp"
#include "fdem/solver/leapfrog.hpp"
#include "support/simulation.hpp"
#include "support/structured_mesh.hpp"

namespace fdem {
namespace {

/// A 40 x 80 plate (6400 triangles, 25 parts), its interior nodes jittered
/// so that no two elements have the same geometry.
Mesh jittered_plate() {
  Mesh m = test::structured_rectangle(1e-2, 2e-2, 40, 80);
  test::jitter_interior(m, 0.05e-3, 11);
  return m;
}

ElasticConstants viscous_constants() {
  IsotropicMaterial s;
  s.density = 2600;
  s.youngs_modulus = 10e9;
  s.poisson_ratio = 0.25;
  s.viscous_damping = 30;
  return elastic_constants(s);
}

/// Displacements of a few micrometres and velocities of a few mm/s, random.
NodalState random_state(const Mesh& m) {
  NodalState state;
  state.owned = m.node_count();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> du(-2e-6, 2e-6), dv(-3e-3, 3e-3);
  for (std::size_t i = 0; i < 2 * m.node_count(); ++i) {
    state.u.push_back(du(rng));
    state.v.push_back(dv(rng));
  }
  return state;
}

TEST(ElementSubset, EachElementIsTheWholeSetsBitForBit) {
  const Mesh m = jittered_plate();
  const ElementSet whole = make_element_set(m);
  ASSERT_GE(whole.part_count(), 10u);
  // A part, a run of groups inside another part (as a ghost run is), and
  // the set's last part, which ends off a multiple of 8.
  const std::size_t last = whole.part_count() - 1;
  const std::vector<std::size_t> runs = {whole.part_begin[2],      whole.part_begin[3],
                                         whole.part_begin[6] + 16, whole.part_begin[6] + 48,
                                         whole.part_begin[last],   whole.size()};
  ElementSet sub;
  element_subset(whole, m.x, m.y, runs, sub);
  ASSERT_EQ(sub.part_count(), 3u);
  std::size_t k = 0;
  for (std::size_t i = 0; i < runs.size(); i += 2)
    for (std::size_t e = runs[i]; e < runs[i + 1]; ++e, ++k) {
      ASSERT_EQ(sub.mesh_element(k), e);
      EXPECT_EQ(k % 8, e % 8) << "lane";  // the same lane of its group of 8
      EXPECT_EQ(sub.d0[k], whole.d0[e]);
      EXPECT_EQ(sub.d1[k], whole.d1[e]);
      EXPECT_EQ(sub.d2[k], whole.d2[e]);
      // Exact equality: the same formula on the same coordinates.
      EXPECT_EQ(sub.g00[k], whole.g00[e]);
      EXPECT_EQ(sub.g01[k], whole.g01[e]);
      EXPECT_EQ(sub.g10[k], whole.g10[e]);
      EXPECT_EQ(sub.g11[k], whole.g11[e]);
      EXPECT_EQ(sub.area0[k], whole.area0[e]);
    }
  EXPECT_EQ(k, sub.size());
  // Its rows list exactly the corners of its own elements, under their
  // nodes, in element order; a node with none has no row.
  add_node_rows(sub);
  std::vector<std::vector<uint32_t>> expected(m.node_count());
  for (std::size_t e = 0; e < sub.size(); ++e)
    for (std::size_t a = 0; a < 3; ++a)
      expected[(a == 0   ? sub.d0[e]
                : a == 1 ? sub.d1[e]
                         : sub.d2[e]) /
               2]
          .push_back(corner_slot(e, a));
  for (std::size_t n = 0; n < m.node_count(); ++n) {
    std::vector<uint32_t> listed;
    for (uint32_t i = kRowSlots * sub.node_row_begin[n]; i < kRowSlots * sub.node_row_begin[n + 1];
         ++i)
      if (sub.node_slots[i] != sub.zero_slot()) listed.push_back(sub.node_slots[i]);
    EXPECT_EQ(listed, expected[n]) << "node " << n;
  }
}

// For 2, 3 and 5 ranks, each rank's term under its split against the term
// of the whole mesh: every node a rank owns gets the same corner forces,
// the ranks' own part sums together give the same totals, and the
// stresses and the inverted element (computed part by part) are the same.
TEST(ElementSubset, ARankComputesItsNodesAndPartsAsTheWholeSet) {
  const Mesh m = jittered_plate();
  const ElasticConstants c = viscous_constants();
  NodalState state = random_state(m);
  StepContext step;
  step.team = &test::context().team();
  step.energy_step = true;
  step.dt = 1e-9;

  ElementForces<MunjizaLaw> whole(m, c, 0.0);
  whole.add_forces(step, state);
  StepEnergy whole_energy;
  whole.add_energy(step, state, whole_energy);
  ASSERT_GT(whole_energy.strain, 0.0);
  ASSERT_GT(whole_energy.damping, 0.0);
  std::vector<double> whole_stress;
  whole.stresses(state.u.data(), state.v.data(), whole_stress);

  for (const int ranks : {2, 3, 5}) {
    SCOPED_TRACE(std::to_string(ranks) + " ranks");
    std::vector<double> sums;
    for (int r = 0; r < ranks; ++r) {
      ElementForces<MunjizaLaw> term(m, c, 0.0);
      const DomainSplit split = split_domain(term.topology(), r, ranks, Leapfrog::kNodeBlock);
      term.set_domain(&split);
      EXPECT_LT(term.corners().set->size(), whole.corners().set->size());
      term.add_forces(step, state);
      for (std::size_t n = 0; n < m.node_count(); ++n) {
        if (split.node_owner[n] != r) continue;
        const XY mine = corner_force(*term.corners().set, term.corners().slots, long(n));
        const XY all = corner_force(*whole.corners().set, whole.corners().slots, long(n));
        ASSERT_EQ(mine[0], all[0]) << "node " << n;
        ASSERT_EQ(mine[1], all[1]) << "node " << n;
      }
      const std::span<double> own = term.rank_sums();
      sums.resize(own.size(), 0.0);
      for (std::size_t i = 0; i < sums.size(); ++i) sums[i] += own[i];  // one owner each: exact
      std::vector<int> owner;
      term.rank_sum_owners(split, owner);
      ASSERT_EQ(owner.size(), own.size());
      for (std::size_t i = 0; i < own.size(); ++i) {
        if (owner[i] != r) {
          ASSERT_EQ(own[i], 0.0) << "entry " << i;  // another rank's
        }
      }
      std::vector<double> stress;
      term.stresses(state.u.data(), state.v.data(), stress);
      EXPECT_EQ(stress, whole_stress);
    }
    // Every rank's entries in one term, as the exchange after the kick
    // brings them: the whole set's totals, bit for bit.
    ElementForces<MunjizaLaw> term(m, c, 0.0);
    const DomainSplit split = split_domain(term.topology(), ranks - 1, ranks, Leapfrog::kNodeBlock);
    term.set_domain(&split);
    term.add_forces(step, state);
    std::copy(sums.begin(), sums.end(), term.rank_sums().begin());
    term.take_rank_sums();
    StepEnergy energy;
    term.add_energy(step, state, energy);
    EXPECT_EQ(energy.strain, whole_energy.strain);
    EXPECT_EQ(energy.damping, whole_energy.damping);
    EXPECT_FALSE(term.inverted());
  }

  // An element inverted by moving one node across its opposite edge: the
  // same mesh index from the whole set and from any rank of a split.
  const std::size_t victim = 4321;
  const uint32_t node = whole.topology().d0[victim] / 2;
  const uint32_t opposite = whole.topology().d1[victim] / 2;
  state.u[2 * node] += 2 * (m.x[opposite] - m.x[node]);
  state.u[2 * node + 1] += 2 * (m.y[opposite] - m.y[node]);
  const long first = whole.first_inverted(state.u.data());
  ASSERT_GE(first, 0);
  ElementForces<MunjizaLaw> term(m, c, 0.0);
  const DomainSplit split = split_domain(term.topology(), 1, 3, Leapfrog::kNodeBlock);
  term.set_domain(&split);
  EXPECT_EQ(term.first_inverted(state.u.data()), first);
  // Its owner's flag, in the exchange after the kick, tells every rank.
  std::vector<double> flags;
  for (int r = 0; r < 3; ++r) {
    ElementForces<MunjizaLaw> t(m, c, 0.0);
    const DomainSplit d = split_domain(t.topology(), r, 3, Leapfrog::kNodeBlock);
    t.set_domain(&d);
    t.add_forces(step, state);
    flags.resize(t.rank_sums().size(), 0.0);
    for (std::size_t i = 0; i < flags.size(); ++i) flags[i] += t.rank_sums()[i];
  }
  term.add_forces(step, state);
  std::copy(flags.begin(), flags.end(), term.rank_sums().begin());
  term.take_rank_sums();
  EXPECT_TRUE(term.inverted());
}

// A rank's set has its ghost runs for parts besides its own, and may pass
// kMaxParts (a rank with nearly every part, as the balance gives the other
// of a very slow rank): the pass then keeps its part sums on the heap. Here
// every part of a 256-part plate cut in five: 1,280 parts, every corner
// force the whole set's bit for bit, the totals its own to round-off
// (other parts, so other partial sums).
TEST(ElementSubset, APassOfMoreThanMaxParts) {
  const Mesh m = test::structured_rectangle(1e-2, 2e-2, 128, 256);  // 65,536 triangles
  const ElasticConstants c = viscous_constants();
  NodalState state = random_state(m);
  ElementSet whole = make_element_set(m);
  ASSERT_EQ(whole.part_count(), kSmallMeshParts);
  constexpr std::size_t kPieces = 5;
  std::vector<std::size_t> pieces;
  for (std::size_t p = 0; p < whole.part_count(); ++p) {
    const std::size_t b = whole.part_begin[p], e = whole.part_begin[p + 1];
    for (std::size_t i = 0; i < kPieces; ++i)  // cut on groups of 8
      pieces.insert(pieces.end(), {b + (e - b) * i / kPieces / 8 * 8,
                                   i + 1 == kPieces ? e : b + (e - b) * (i + 1) / kPieces / 8 * 8});
  }
  ElementSet cut;
  element_subset(whole, m.x, m.y, pieces, cut);
  add_node_rows(cut);
  ASSERT_EQ(cut.part_count(), kPieces * kSmallMeshParts);
  ASSERT_GT(cut.part_count(), kMaxParts);
  const auto pass = [&](const ElementSet& set, std::vector<double>& slots) {
    slots.assign(set.slot_size(), 0.0);
    WorkSplit split(long(set.part_count()));
    return element_corner_forces<MunjizaLaw>(set, c, state.u.data(), state.v.data(), slots.data(),
                                             true, test::context().team(), split, [] {});
  };
  std::vector<double> whole_slots, cut_slots;
  const ElementPass a = pass(whole, whole_slots), b = pass(cut, cut_slots);
  for (std::size_t n = 0; n < m.node_count(); ++n) {
    const XY x = corner_force(whole, whole_slots.data(), long(n));
    const XY y = corner_force(cut, cut_slots.data(), long(n));
    ASSERT_EQ(x[0], y[0]) << "node " << n;
    ASSERT_EQ(x[1], y[1]) << "node " << n;
  }
  ASSERT_GT(a.strain_energy, 0.0);
  EXPECT_NEAR(b.strain_energy, a.strain_energy, 1e-12 * a.strain_energy);
  EXPECT_NEAR(b.damping_power, a.damping_power, 1e-12 * std::abs(a.damping_power));
}

}  // namespace
}  // namespace fdem
