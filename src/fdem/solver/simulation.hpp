#pragma once
/// \file The explicit FDEM simulation: the state, the force terms and one
/// step that reads as the algorithm (SPEC 1.1).
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "fdem/core/execution_context.hpp"
#include "fdem/io/binary_stream.hpp"
#include "fdem/mesh/mesh.hpp"
#include "fdem/probe/step_observer.hpp"
#include "fdem/solver/bulk_forces.hpp"
#include "fdem/solver/contact_fields.hpp"
#include "fdem/solver/energy_ledger.hpp"
#include "fdem/solver/force_scheduler.hpp"
#include "fdem/solver/force_term.hpp"
#include "fdem/solver/leapfrog.hpp"
#include "fdem/solver/nodal_state.hpp"
#include "fdem/solver/phase_times.hpp"
#include "fdem/solver/rank_balance.hpp"
#include "fdem/solver/stable_step.hpp"
#include "fdem/solver/static_relaxation.hpp"
#include "fdem/solver/time_step.hpp"
#include "fdem/solver/velocity_constraint.hpp"

namespace fdem {

/// Everything a simulation is made of: what the model builder
/// (model/model_builder.hpp) makes from a case.
struct SimulationParts {
  Mesh mesh;
  double density = 0;  ///< rho [kg/m^3], for the lumped masses
  std::unique_ptr<BulkForceTerm> bulk;              ///< the element forces
  std::vector<std::unique_ptr<ForceTerm>> nodal;    ///< contact, tractions, absorbing, gravity: step order
  const ContactFields* contact = nullptr;           ///< the contact term's, if any (in `nodal`)
  std::unique_ptr<VelocityConstraint> prescribed;   ///< excitations and supports
  std::vector<double> initial_velocity;             ///< v at t = 0, 2 per node [m/s]
  double mass_damping = 0;                          ///< alpha of C = alpha M [1/s]
  TimeStepParams time;
  int energy_every = 50;  ///< steps between energy steps (energy.csv rows), >= 1
  /// The static problem of a pre-stress (Simulation::relax_prestress): the
  /// nodal terms that take part (the contact and the [[prestress]]
  /// tractions, pointers into `nodal`) and, of them, the load. Empty
  /// without a pre-stress.
  std::vector<ForceTerm*> static_terms, static_loads;
};

/// One run of one model. Nodal fields are flat arrays of 2 values per
/// node, interleaved x, y.
class Simulation {
 public:
  /// Sets up the state (lumped masses, initial velocities), the time step
  /// from the terms' limits and the step count. Throws InputError for a
  /// fixed dt above the stable limit or a run of more than 2^53 steps
  /// (naming time.duration and what set dt). Runs on `exec`'s threads,
  /// which must outlive the simulation.
  Simulation(SimulationParts parts, const ExecutionContext& exec);

  /// Advances one step, t^n -> t^{n+1}:
  ///   1. boundary velocities are those of v^{n-1/2} (set by the last step);
  ///   2. the force terms f^n (ForceScheduler: contact, tractions and
  ///      gravity alongside the elements);
  ///   3. kick and drift: v^{n+1/2} = v^{n-1/2} + dt f^n / m (mass damping
  ///      centred), u^{n+1} = u^n + dt v^{n+1/2}, kept aside;
  ///   4. the prescribed components take v(t^{n+1/2}) (and their u^{n+1}
  ///      follows), the blocks' mass-damping losses; then halo forward:
  ///      under a domain decomposition (enable_domain), the owners'
  ///      u^{n+1}, v^{n+1/2} of the halo and of the shared nodes, and the
  ///      owners' part sums, prescribed forces and damping losses
  ///      (exchange_after_kick; a no-op without);
  ///   5. the energy ledger at t^n;
  ///   6. the observers at t^n (under a domain decomposition, every node
  ///      gathered first when one of them wants every node this step);
  ///   7. u^{n+1} becomes the displacement;
  ///   8. under a domain decomposition that follows the ranks' speeds,
  ///      every kBalanceEvery steps or more, the parts move when that pays
  ///      (RankBalance::look; collective: every node gathered, then
  ///      the new split).
  /// Observers see u^n, v^{n-1/2} and v^{n+1/2}: the one instant where
  /// displacement and synchronised velocity are known at the same time.
  /// Throws InstabilityError on NaN, an inverted element (after step 2;
  /// under a domain decomposition after step 4, where every rank knows of
  /// it, the message the same) or runaway energy.
  void step();

  /// Runs `total_steps()` steps.
  void run();

  /// Replaces the velocity before the first step (2 values per node) [m/s];
  /// prescribed components keep their boundary values.
  void set_velocity(const std::vector<double>& v);

  void add_observer(StepObserver* observer) { observers_.push_back(observer); }

  /// From the next step on, this process is rank `rank` of `ranks` of a
  /// domain decomposition (domain_split.hpp): it computes its share of the
  /// elements and nodes and exchanges the halo and the shared nodes after
  /// each kick, every node it owns, shares or receives staying that of one
  /// process bit for bit. The shared nodes are those the nodal terms and
  /// the observers read (the prescribed dofs need none: every rank sets
  /// their velocities, and their u follows on every rank alike; their
  /// forces come from their owners in the same exchange); a nodal term may divide its own
  /// work among the ranks too (ForceTerm::set_domain: the contact's
  /// couples); the observers then run on rank 0 alone (the others drop
  /// theirs). Call between steps, after
  /// relax_prestress and add_observer, with the same case on every rank;
  /// collective: every rank calls it, then steps together. With
  /// `follow_speeds`, the parts then move between the ranks to follow
  /// their measured speeds (rank_balance.hpp; step 8), every rank's
  /// element-pass time riding in the exchange after the kick; without,
  /// the split stays the one by element count.
  void enable_domain(int rank, int ranks, bool follow_speeds = false);
  /// Under a domain decomposition, brings every node's u, v and v_prev from
  /// its owner to every rank (gather_every_node), and each nodal term's
  /// state from where it is computed (ForceTerm::gather_state), so that
  /// the whole state is the serial one: before a checkpoint or anything
  /// else that reads every node between steps. Collective; a no-op
  /// without.
  void gather_state();
  /// The split; inactive (one rank) unless enable_domain was called.
  const DomainSplit& domain() const { return domain_; }
  /// The values that ride in the exchange after the kick under the split.
  const RankValues& rank_values() const { return rank_values_; }
  /// Whether the split follows the ranks' speeds (enable_domain).
  bool follows_rank_speeds() const { return balance_.moves(); }
  /// Each rank's seconds per element of its element pass at the balance's
  /// last look (RankBalance::costs; 0 before the first, kBalanceEvery
  /// steps in), with or without moves; empty without a domain split.
  const std::vector<double>& rank_costs() const { return balance_.costs(); }
  /// Times the parts moved to follow the ranks' speeds, and this rank's
  /// wall time in those moves [s] (counted in the integration phase).
  std::size_t balance_moves() const { return balance_moves_; }
  double balance_seconds() const { return balance_seconds_; }
  /// Makes this rank's element pass take `factor` times as long
  /// (ForceScheduler::emulate_slowdown): for tests and benchmarks.
  void emulate_slowdown(double factor) { scheduler_.emulate_slowdown(factor); }

  /// What the run around the simulation asks of it after a step: to stop
  /// (the signal, 0 for none) and to gather the state for a checkpoint.
  struct RunWish {
    int signal = 0;
    bool checkpoint = false;
  };
  /// Under a domain decomposition, this rank's wish for after the next
  /// step, which rides in that step's exchange (RankValues) to every rank.
  void set_run_wish(RunWish wish) { run_wish_ = wish; }
  /// After a step under a domain decomposition: every rank's wish of that
  /// step taken together (the largest signal; a checkpoint if any rank
  /// wished one), the same on every rank; without one, this process's.
  RunWish agreed_run_wish() const { return agreed_wish_; }

  /// Between steps: puts u^n and v^{n-1/2} back in the buffers that
  /// state().u and state().v held after construction (each step swaps them
  /// with u_next and v_prev), exchanging the contents with them, so that
  /// nothing changes but where the values live. For views of the state
  /// that outlive a step (the Python module's numpy arrays).
  void pin_field_buffers();

  /// Whether the model has a pre-stress for relax_prestress().
  bool has_prestress() const { return !static_loads_.empty(); }
  /// Before the first step: brings u to the static equilibrium of the
  /// pre-stress (relax_to_equilibrium, static_relaxation.hpp) under the
  /// elements, the contact and the pre-stress loads, with every prescribed
  /// dof (supports and drives) held at rest and the run's dt; the contact's
  /// joint history and candidate list are those the relaxation ends with.
  /// The velocity is then the initial one again (v^{-1/2} as the
  /// constructor set it); dt and the step count are unchanged. Throws
  /// InputError naming `prestress` when there is no equilibrium.
  RelaxationResult relax_prestress(const RelaxationParams& params = kPrestressRelaxation);

  const Mesh& mesh() const { return mesh_; }
  const StableStep& stable() const { return stable_; }
  /// The element loop's instruction set (simd_variant()).
  const std::string& simd() const { return simd_; }
  /// The threads of the run.
  int threads() const { return exec_.threads(); }
  double dt() const { return dt_; }
  std::size_t total_steps() const { return total_steps_; }
  /// Index n of the current step (during observers: the step being taken).
  std::size_t step_index() const { return step_; }
  /// t^n = n dt [s].
  double time() const { return double(step_) * dt_; }
  /// Steps between energy steps.
  int energy_every() const { return energy_every_; }
  const NodalState& state() const { return state_; }
  const std::vector<double>& displacement() const { return state_.u; }
  /// Lumped nodal masses [kg/m].
  const std::vector<double>& masses() const { return state_.mass; }
  /// The view the observers get.
  StateView view() const;
  /// Synchronised velocity (v^{n-1/2} + v^{n+1/2})/2 into `out` (StateView).
  void synchronised_velocity(std::vector<double>& out) const { view().synchronised_velocity(out); }
  /// Cauchy stress of each element in mesh order (xx, yy, xy) [Pa].
  void stresses(std::vector<double>& out) const { view().stresses(out); }
  /// The energy balance; complete on steps where energy_step() is true.
  const EnergyBalance& energy() const { return ledger_.balance(); }
  /// The contact's nodal results; null when the mesh has no contact surface.
  const ContactFields* contact() const { return contact_; }
  /// Whether this step evaluates the strain energy.
  bool energy_step() const { return step_ % std::size_t(energy_every_) == 0; }
  const PhaseTimes& phases() const { return phases_; }

  /// Writes the state between two steps that later steps depend on
  /// (checkpoints, simulation_state.cpp): the step index, u^n, v^{n-1/2},
  /// the energy ledger, each term's state and the phase timings. Boundary
  /// values need nothing: they are functions of t^n = n dt.
  void save_state(BinaryWriter& out) const;
  /// Reads what save_state() wrote, between steps of a simulation built
  /// from the same case and mesh: the next step() then computes what the
  /// saved simulation's next step would have, bit for bit. Throws
  /// InputError when the state does not fit this mesh.
  void restore_state(BinaryReader& in);

 private:
  StepContext context() const;
  /// The split in force from the next step on: the terms told, the ranks'
  /// values laid out for it.
  void apply_split(DomainSplit split);
  /// Step 8: the ranks' element-pass times of the step into the balance,
  /// and at each of its looks (RankBalance::due) the move it makes, if any.
  /// Collective.
  void balance_ranks();
  /// Under a domain decomposition, every node's u, v and v_prev from its
  /// owner to every rank (gather_every_node), the terms' state left where
  /// it is: for the steps that read every node (field snapshots, the
  /// message of an instability). Collective; a no-op without.
  void gather_nodes();
  /// The owners' u^{n+1} and v^{n+1/2} of this rank's halo and of the
  /// shared nodes, and the ranks' values (exchange_after_kick): the element
  /// pass's part sums (BulkForceTerm::rank_sums), the forces at the
  /// prescribed dofs, the blocks' mass-damping losses
  /// (Leapfrog::block_damping), the nodal terms' own values
  /// (ForceTerm::put_rank_values, take_rank_values), the run's wishes
  /// (set_run_wish) and whether rank 0's observers want every node this
  /// step (the return); then an inverted element of any rank's parts
  /// (InstabilityError, on every rank). A no-op without domain
  /// decomposition. No halo goes back: each rank computes its ghost
  /// elements itself, so its nodes' forces are whole.
  bool halo_forward();
  /// f^n at the prescribed dofs, kept before the kick for their reaction;
  /// under a domain decomposition, those of this rank's nodes (0 at the
  /// others' until halo_forward brings them).
  void keep_prescribed_forces();
  /// The work of the supports and excitations over the step: the reaction
  /// R = m dv/dt + alpha m v_bar - f^n at each prescribed dof, times v_bar dt.
  double prescribed_work() const;
  void clear_nodal_forces();
  void account_energy(const StepContext& step);
  /// Collective under a domain decomposition (every rank meets the same
  /// instability, at the same step).
  [[noreturn]] void report_instability(const char* what);

  const ExecutionContext& exec_;
  Mesh mesh_;
  NodalState state_;
  std::unique_ptr<BulkForceTerm> bulk_;
  std::vector<std::unique_ptr<ForceTerm>> nodal_;
  const ContactFields* contact_;
  std::unique_ptr<VelocityConstraint> prescribed_;
  ForceScheduler scheduler_;
  std::string simd_;
  Leapfrog leapfrog_;
  StableStep stable_;
  TimeStepParams time_;
  double dt_ = 0;
  std::size_t total_steps_ = 0;
  std::size_t step_ = 0;
  int energy_every_;

  std::vector<double> prescribed_force_;  ///< f^n at the prescribed dofs, for their reaction
  RankValues rank_values_;                ///< halo_forward's values under a domain split
  /// Where each nodal term's values start in rank_values_, and how many
  /// each rank has.
  std::vector<std::pair<std::size_t, std::size_t>> term_values_;
  std::size_t wish_values_ = 0;  ///< where the ranks' run wishes start in rank_values_, 2 each
  /// Where the ranks' timings start in rank_values_: the element pass's
  /// seconds of the step and the last move's, 2 each.
  std::size_t timing_values_ = 0;
  SharedNodes shared_;       ///< the nodes every rank receives (enable_domain)
  RankBalance balance_;      ///< the ranks' costs under a domain split, and their moves
  std::vector<double> rank_seconds_;  ///< each rank's element pass of the step (balance_ranks)
  double move_seconds_ = 0;  ///< this rank's last move of the parts, or its first split_domain [s]
  std::size_t balance_moves_ = 0;
  double balance_seconds_ = 0;
  RunWish run_wish_, agreed_wish_;
  std::vector<int32_t> loaded_dofs_;      ///< the dofs the nodal terms add to, sorted
  bool every_dof_loaded_ = false;         ///< some nodal term loads every dof (gravity)
  EnergyLedger ledger_;
  PhaseTimes phases_;
  std::vector<StepObserver*> observers_;
  DomainSplit domain_;               ///< one rank unless enable_domain()
  std::vector<double> halo_buffer_;  ///< exchange_after_kick's and gather_every_node's
  std::vector<ForceTerm*> static_terms_, static_loads_;  ///< SimulationParts' (into nodal_)
  const double* u_home_ = nullptr;  ///< state_.u's buffer after construction (pin_field_buffers)
  const double* v_home_ = nullptr;  ///< state_.v's
};

}  // namespace fdem
