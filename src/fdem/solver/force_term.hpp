#pragma once
/// \file The force-term interface: each physical contribution to f^n (the
/// elements, contact, tractions, absorbing boundaries, gravity) is one
/// term, called once per step for all its work.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "fdem/core/function_ref.hpp"
#include "fdem/core/thread_team.hpp"
#include "fdem/io/binary_stream.hpp"
#include "fdem/solver/energy_balance.hpp"
#include "fdem/solver/nodal_state.hpp"
#include "fdem/solver/phase_times.hpp"

namespace fdem {

struct DomainSplit;

/// The step a term is called for.
struct StepContext {
  std::size_t step = 0;      ///< n
  double t = 0;              ///< t^n = n dt [s]
  double dt = 0;             ///< [s]
  bool energy_step = false;  ///< the balance is complete at this step (energy.csv row)
  ThreadTeam* team = nullptr;  ///< the threads of the run (ExecutionContext)
};

/// One contribution to the nodal forces. A term adds its f^n to
/// state.f (or, the bulk term, to corner slots of its own), reads u^n and
/// v^{n-1/2} only, and touches no other term's data, so the scheduler may
/// run terms side by side.
class ForceTerm {
 public:
  virtual ~ForceTerm() = default;

  /// The timing phase its time counts to (summary.json performance.phases_s).
  virtual Phase phase() const = 0;

  /// Adds f^n of this term to state.f.
  virtual void add_forces(const StepContext& step, NodalState& state) = 0;

  /// Whether the next add_forces() runs on one thread anyway, so that the
  /// scheduler may run it alongside the bulk term's threads.
  virtual bool fits_one_thread() const { return true; }

  /// Splits the `seconds` its last add_forces() took among the phases (a
  /// term with sub-phases, such as contact detection, says which part went
  /// where); by default all of it to phase().
  virtual void add_time(double seconds, PhaseTimes& phases) const {
    phases[phase()] += seconds;
  }

  /// After the kick, when v^{n-1/2} and v^{n+1/2} are both known: adds this
  /// step's entries of the term to `energy` (each term its own entries).
  virtual void add_energy(const StepContext& step, const NodalState& state,
                          StepEnergy& energy) const = 0;

  /// The dofs add_forces() writes, for the integrator to clear after the
  /// kick; `every` set when it loads every dof.
  virtual void loaded_dofs(std::vector<int32_t>& dofs, bool& every) const = 0;

  /// The nodes whose u and v add_forces() and add_energy() read, for a
  /// domain decomposition to share with every rank (domain_split.hpp);
  /// `every` set when the term reads every node. By default every node: a
  /// term that lists nothing is still computed on the serial state.
  virtual void read_nodes(std::vector<int32_t>& /*nodes*/, bool& every) const { every = true; }
  /// The nodes on which, under a domain decomposition, the term works
  /// each step on their owner only (the contact's surface nodes: its
  /// rebuild check, its forces on f), for the split to weigh them
  /// (domain_split.hpp, kWorkedNodeElements). By default none.
  virtual void worked_nodes(std::vector<int32_t>& /*nodes*/) const {}
  /// Under a domain decomposition (Simulation::enable_domain), this rank's
  /// place in it, for a term that divides its own work among the ranks
  /// (the contact's couples, contact/couple_share.hpp); such a term's
  /// add_forces() is then collective. By default nothing: the term runs
  /// whole on every rank, on the shared nodes.
  virtual void set_domain(const DomainSplit& /*split*/) {}
  /// Under a domain decomposition, brings what the term keeps on the ranks
  /// that compute it (the contact's joint history) to every rank, so that
  /// save() writes the whole state: before a checkpoint (Simulation::
  /// gather_state). Collective. By default nothing.
  virtual void gather_state() {}
  /// Under a domain decomposition: the values of its own that the term has
  /// each rank send to every other in the exchange after the kick (the
  /// step's RankValues, domain_split.hpp), so that it needs no message of
  /// its own; by default none. Asked once, after set_domain().
  virtual std::size_t values_per_rank() const { return 0; }
  /// After the kick and the boundary velocities, before the exchange
  /// (u^{n+1} and v^{n+1/2} of this rank's nodes final): this rank's
  /// values_per_rank() values into `mine`.
  virtual void put_rank_values(const NodalState& /*state*/, std::span<double> /*mine*/) {}
  /// After the exchange: every rank's values, rank by rank.
  virtual void take_rank_values(std::span<const double> /*all*/) {}

  /// The largest stable time step this term allows on its own [s]
  /// (infinite when it sets no limit). Masses are in `state`.
  virtual double stable_dt(const NodalState& /*state*/) const {
    return std::numeric_limits<double>::infinity();
  }
  /// What sets stable_dt(), for the message that refuses a dt above it;
  /// empty for the contact penalty (the message names contact.penalty).
  virtual std::string stable_dt_cause() const { return {}; }

  /// Writes the state that later steps depend on (checkpoints).
  virtual void save(BinaryWriter& /*out*/) const {}
  /// Reads what save() wrote; throws InputError when it does not fit.
  virtual void load(BinaryReader& /*in*/) {}
};

}  // namespace fdem
