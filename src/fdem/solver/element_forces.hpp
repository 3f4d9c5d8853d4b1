#pragma once
/// \file The element-force kernel: internal forces of every CST element,
/// into per-corner slots that the kick sums node by node (SPEC 1.2).
#include <span>
#include <string>
#include <vector>

#include "fdem/core/function_ref.hpp"
#include "fdem/core/thread_team.hpp"
#include "fdem/core/work_split.hpp"
#include "fdem/material/elastic_constants.hpp"
#include "fdem/solver/element_set.hpp"

namespace fdem {

/// What one pass over the elements reports besides the forces.
struct ElementPass {
  double strain_energy = 0;  ///< sum of A0 W [J/m]; only when asked for
  double damping_power = 0;  ///< sum of A sigma_v : D [W/m]; only with viscosity
  bool inverted = false;     ///< some element has J <= 0 or a NaN
};

/// The internal force f_a = (1/2) T n_a of every element of `elements`,
/// from displacements `u` and velocities `v` (2 values per node,
/// interleaved x, y), into the corner slots `slots`
/// (elements.slot_size() values, element_set.hpp): the caller adds them to
/// its nodes with corner_force() (corner_forces.hpp), the kick on its way.
/// n_a is the length-weighted outward normal of the edge opposite node a,
/// current for Law::current_normals (munjiza), reference otherwise
/// (linear). The threads of `team` take the parts as `split` (of
/// elements.part_count() units) says, and it then follows their measured
/// speeds; the result does not depend on their number. `alongside` runs on
/// the first thread before its parts (on one thread: before all parts) and
/// is timed with them, so that the split balances it too: work that reads
/// u and v and writes no corner slot, such as the contact forces.
/// Allocates nothing once `split` has run (but for a set of more than
/// kMaxParts parts). With a `part_index` (a rank's set of a domain split,
/// element_subset: for each part of `elements`, the part of the whole set
/// it is, or -1 for a ghost run) the pass returns only whether its own
/// parts have an inverted element, and writes each own part's sums into
/// `part_sums` at that whole part (2 per part: damping power, strain
/// energy), 0 for the other parts (the ghost runs' sums are dropped), for
/// the caller to sum over the ranks (exact: one value each) and to add up
/// with pass_of_part_sums, in part order as without. Instantiated for
/// MunjizaLaw and LinearLaw
/// (material/element_laws.hpp).
template <class Law>
ElementPass element_corner_forces(const ElementSet& elements, const ElasticConstants& constants,
                                  const double* u, const double* v, double* slots, bool with_energy,
                                  ThreadTeam& team, WorkSplit& split, FunctionRef<void()> alongside,
                                  std::span<const long> part_index = {},
                                  std::span<double> part_sums = {});

/// The totals of the per-part sums (2 per part) that a pass under a domain
/// split wrote, once summed over the ranks, added in part order (the
/// inverted flag is the caller's: one per rank).
ElementPass pass_of_part_sums(std::span<const double> part_sums);

/// The element loop's instruction set: "avx512", "avx2" or "generic", the
/// best this CPU offers unless the environment variable FDEM_SIMD names a
/// lower one (to compare variants). Throws InputError for a FDEM_SIMD that
/// is unknown or above what the CPU offers.
std::string simd_variant();

/// Cauchy stress (xx, yy, xy) of every element into `stress` (3 per
/// element) [Pa]. Instantiated as element_corner_forces.
template <class Law>
void element_stresses(const ElementSet& elements, const ElasticConstants& constants,
                      const double* u, const double* v, std::vector<double>& stress);

/// Index of the first element with J <= 0 or a NaN; -1 if
/// none. The slow path that names the element after a failed pass.
long first_inverted_element(const ElementSet& elements, const double* u);

}  // namespace fdem
