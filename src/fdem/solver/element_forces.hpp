#pragma once
/// \file The element-force kernel: internal forces of every CST element,
/// into per-corner slots summed node by node (SPEC 1.2).
#include <string>
#include <vector>

#include "fdem/core/function_ref.hpp"
#include "fdem/core/work_split.hpp"
#include "fdem/material/elastic_constants.hpp"
#include "fdem/solver/element_set.hpp"

namespace fdem {

/// The element law, chosen by the case key `material.law`.
enum class LawKind { munjiza, linear };

/// Parses "munjiza" or "linear" (already validated by the case reader).
LawKind law_kind(const std::string& key);

/// What one pass over the elements reports besides the forces.
struct ElementPass {
  double strain_energy = 0;  ///< sum of A0 W [J/m]; only when asked for
  double damping_power = 0;  ///< sum of A eta D:D [W/m]; only when eta > 0
  bool inverted = false;     ///< some element has J <= 0 or a NaN
};

/// Adds the internal force f_a += (1/2) T n_a of every element to `f` from
/// displacements `u` and velocities `v` (2 values per node, interleaved x,
/// y). `f` has `elements.force_size()` values: the nodal forces in the same
/// layout, then the corner slots, scratch space that the pass overwrites. n_a
/// is the length-weighted outward normal of the edge opposite node a,
/// current for `munjiza`, reference for `linear`. Runs on the step team's
/// threads (the `--threads` option), an even split of the parts; the result
/// does not depend on their number.
ElementPass add_element_forces(LawKind law, const ElementSet& elements,
                               const ElasticConstants& constants, const double* u,
                               const double* v, double* f, bool with_energy);

/// As add_element_forces, but leaves the nodal forces alone: the element
/// forces stay in the corner slots of `f`, for the caller to add with
/// corner_force() (corner_forces.hpp) on its own pass over the nodes. The
/// threads take the parts as `split` (of elements.part_count() units)
/// says, and it then follows their measured speeds. `alongside` runs on the
/// first thread before its parts (on one thread: before all parts) and is
/// timed with them, so that the split balances it too: work that reads u
/// and v and writes no corner slot, such as the contact forces. Allocates
/// nothing once `split` has run.
ElementPass element_corner_forces(LawKind law, const ElementSet& elements,
                                  const ElasticConstants& constants, const double* u,
                                  const double* v, double* f, bool with_energy,
                                  WorkSplit& split, FunctionRef<void()> alongside);

/// The element loop's instruction set: "avx512", "avx2" or "generic", the
/// best this CPU offers unless the environment variable FDEM_SIMD names a
/// lower one (to compare variants). Throws InputError for a FDEM_SIMD that
/// is unknown or above what the CPU offers.
std::string simd_variant();

/// Cauchy stress (xx, yy, xy) of every element into `stress` (3 per
/// element) [Pa].
void element_stresses(LawKind law, const ElementSet& elements, const ElasticConstants& constants,
                      const double* u, const double* v, std::vector<double>& stress);

/// Index of the first element with J <= 0 or a NaN; -1 if
/// none. The slow path that names the element after a failed pass.
long first_inverted_element(const ElementSet& elements, const double* u);

}  // namespace fdem
