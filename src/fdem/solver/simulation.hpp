#pragma once
/// \file The explicit FDEM simulation: state, one readable step, and the
/// energy balance (SPEC 1.1).
#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fdem/bc/boundary_conditions.hpp"
#include "fdem/contact/contact.hpp"
#include "fdem/io/binary_stream.hpp"
#include "fdem/io/case.hpp"
#include "fdem/material/elastic_constants.hpp"
#include "fdem/mesh/mesh.hpp"
#include "fdem/solver/element_forces.hpp"
#include "fdem/solver/element_set.hpp"
#include "fdem/solver/stable_step.hpp"

namespace fdem {

class Simulation;

/// Something that runs after the state of a step is synchronised: probes
/// and writers. Called once per step for all its work (never per element).
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  /// Called at time t^n, when displacement u^n, the contact forces of step
  /// n and the synchronised velocity (v^{n-1/2} + v^{n+1/2})/2 are all
  /// available.
  virtual void observe(const Simulation& sim) = 0;
};

/// The energy balance at a step [J/m] (per unit thickness).
struct EnergyBalance {
  double kinetic = 0;             ///< sum of m v^2 / 2, v synchronised
  double strain = 0;              ///< sum of A0 W
  double contact = 0;             ///< penalty energy of the active contact points
  double damping_dissipated = 0;  ///< eta D:D and alpha M losses so far
  double friction_dissipated = 0; ///< Coulomb slip losses so far
  double external_work = 0;       ///< work of prescribed velocities, tractions, gravity so far
  double reference = 0;           ///< K + U + D - W at step 0 (initial energy)

  /// |W + E0 - (K + U + Uc + D + D_fric)| / max(|W| + |E0|, tiny): SPEC 3.3
  /// with the initial energy E0 counted as input.
  double balance_error() const;
};

/// Wall-clock time spent in each phase of the step [s].
struct PhaseTimes {
  double elements = 0, contact_detection = 0, contact_forces = 0, integration = 0, output = 0;
  double total() const {
    return elements + contact_detection + contact_forces + integration + output;
  }
};

/// One run of one case. Nodal fields are flat arrays of 2 values per node,
/// interleaved x, y.
class Simulation {
 public:
  /// Sets up mesh-dependent data, the time step, boundary conditions and
  /// initial velocities. Throws InputError for bad references (boundary,
  /// region, sensor), a fixed dt above the stable limit, or a run of more
  /// than 2^53 steps (naming time.duration and what set dt).
  Simulation(const Case& c, Mesh mesh);

  /// Advances one step, t^n -> t^{n+1}:
  ///   1. internal forces f^n from u^n and v^{n-1/2};
  ///   2. contact: broad phase when the skin is exceeded, then narrow phase;
  ///   3. external and body forces at t^n;
  ///   4. kick: v^{n+1/2} = v^{n-1/2} + dt f^n / m (mass damping centred),
  ///      with f^n the nodal forces plus the element forces' corner slots,
  ///      and in the same sweep the drift u^{n+1} = u^n + dt v^{n+1/2},
  ///      kept aside until the observers have run;
  ///   5. boundary velocities: prescribed components take v(t^{n+1/2})
  ///      (and their u^{n+1} follows);
  ///   6. energy bookkeeping, then probes and output at t^n;
  ///   7. u^{n+1} becomes the displacement.
  /// Observers see u^n, v^{n-1/2} and v^{n+1/2}: the one instant where
  /// displacement and synchronised velocity are known at the same time.
  /// Throws InstabilityError on NaN, an inverted element or runaway energy.
  void step();

  /// Runs `total_steps()` steps.
  void run();

  /// Replaces the velocity before the first step (2 values per node) [m/s];
  /// prescribed components keep their boundary values.
  void set_velocity(const std::vector<double>& v);

  void add_observer(StepObserver* observer) { observers_.push_back(observer); }

  const Case& config() const { return case_; }
  const Mesh& mesh() const { return mesh_; }
  const ElasticConstants& constants() const { return constants_; }
  LawKind law() const { return law_; }
  const StableStep& stable() const { return stable_; }
  /// The element loop's instruction set (simd_variant()).
  const std::string& simd() const { return simd_; }
  double dt() const { return dt_; }
  std::size_t total_steps() const { return total_steps_; }
  /// Index n of the current step (during observers: the step being taken).
  std::size_t step_index() const { return step_; }
  /// t^n = n dt [s].
  double time() const { return double(step_) * dt_; }
  const std::vector<double>& displacement() const { return u_; }
  /// v^{n+1/2} during observers.
  const std::vector<double>& velocity_half() const { return v_; }
  /// v^{n-1/2} during observers.
  const std::vector<double>& velocity_previous() const { return v_prev_; }
  /// Synchronised velocity (v^{n-1/2} + v^{n+1/2})/2 into `out`.
  void synchronised_velocity(std::vector<double>& out) const;
  /// Cauchy stress of each element in mesh order (xx, yy, xy) [Pa].
  void stresses(std::vector<double>& out) const;
  /// Lumped nodal masses [kg/m].
  const std::vector<double>& masses() const { return mass_; }
  /// The energy balance; complete on steps where energy_step() is true.
  const EnergyBalance& energy() const { return energy_; }
  /// The contact model; null when the mesh has no contact surface.
  const Contact* contact() const { return contact_.get(); }
  /// Whether this step evaluates the strain energy.
  bool energy_step() const { return step_ % std::size_t(case_.output.energy_every) == 0; }
  const PhaseTimes& phases() const { return phases_; }

  /// Writes the state between two steps that later steps depend on
  /// (checkpoints, simulation_state.cpp): the step index, u^n, v^{n-1/2},
  /// the energy accumulators, the contact state and the phase timings.
  /// Boundary values need nothing: they are functions of t^n = n dt.
  void save_state(BinaryWriter& out) const;
  /// Reads what save_state() wrote, between steps of a simulation built
  /// from the same case and mesh: the next step() then computes what the
  /// saved simulation's next step would have, bit for bit. Throws
  /// InputError when the state does not fit this mesh.
  void restore_state(BinaryReader& in);

 private:
  void initial_velocities();
  void kick_and_drift();
  void clear_nodal_forces();
  double kinetic_energy(long begin, long end) const;
  bool has_gravity() const { return gravity_[0] != 0.0 || gravity_[1] != 0.0; }
  /// One past the last node of kick block b.
  long block_end(long b) const {
    return std::min((b + 1) * kNodeBlock, long(mesh_.node_count()));
  }
  void account_energy(const ElementPass& pass, const ContactPass& contact);
  [[noreturn]] void report_instability(const char* what) const;

  Case case_;
  Mesh mesh_;
  ElementSet elements_;
  /// Which thread takes which element parts, and which blocks of
  /// kNodeBlock nodes in the kick: both follow the threads' measured speeds.
  WorkSplit element_split_, node_split_;
  static constexpr long kNodeBlock = 64;
  std::string simd_;
  ElasticConstants constants_;
  LawKind law_;
  BoundaryConditions bcs_;
  std::unique_ptr<Contact> contact_;
  StableStep stable_;
  double dt_ = 0;
  std::size_t total_steps_ = 0;
  std::size_t step_ = 0;

  std::vector<double> mass_;       ///< lumped mass per node [kg/m]
  std::vector<double> inv_mass_;   ///< 1/m per node
  std::vector<double> block_kinetic_;  ///< kinetic energy per kick block, on energy steps [J/m]
  std::vector<long> prescribed_blocks_;  ///< the kick blocks that hold prescribed dofs, sorted
  std::vector<double> u_;          ///< u^n [m]
  std::vector<double> u_next_;     ///< u^{n+1} once the step has drifted [m]
  std::vector<double> v_;          ///< v^{n-1/2} before the kick, v^{n+1/2} after [m/s]
  std::vector<double> v_prev_;     ///< v^{n-1/2} after the kick [m/s]
  std::vector<double> f_;          ///< f^n [N/m], then the element set's corner slots
  std::vector<double> prescribed_force_;  ///< f^n at the prescribed dofs, for their reaction
  std::vector<int32_t> loaded_dofs_;      ///< the dofs contact and tractions add to, sorted
  double mass_damping_ = 0;        ///< alpha [1/s]
  std::array<double, 2> gravity_{};

  EnergyBalance energy_;
  double dissipated_ = 0, friction_ = 0, work_ = 0;  ///< accumulated through the previous step
  PhaseTimes phases_;
  std::vector<StepObserver*> observers_;
};

}  // namespace fdem
