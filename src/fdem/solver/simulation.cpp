#include "fdem/solver/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "fdem/core/error.hpp"
#include "fdem/core/mpi_world.hpp"
#include "fdem/solver/corner_forces.hpp"
#include "fdem/solver/element_forces.hpp"

namespace fdem {

namespace {

using Clock = std::chrono::steady_clock;

/// Adds the seconds since `start` to `phase` and restarts the clock.
void lap(Clock::time_point& start, double& phase) {
  const auto now = Clock::now();
  phase += std::chrono::duration<double>(now - start).count();
  start = now;
}

/// The nodal state of `mesh` at rest: lumped mass, each element adding
/// rho A0 / 3 to each of its nodes (SPEC 1.2). Every node is owned.
NodalState initial_state(const Mesh& mesh, double density) {
  NodalState s;
  s.owned = mesh.node_count();
  const std::size_t dofs = s.dofs();
  s.reference.resize(dofs);
  for (std::size_t n = 0; n < mesh.node_count(); ++n) {
    s.reference[2 * n] = mesh.x[n];
    s.reference[2 * n + 1] = mesh.y[n];
  }
  s.mass.assign(mesh.node_count(), 0.0);
  for (const auto& t : mesh.triangles) {
    const double ax = mesh.x[t[1]] - mesh.x[t[0]], ay = mesh.y[t[1]] - mesh.y[t[0]];
    const double bx = mesh.x[t[2]] - mesh.x[t[0]], by = mesh.y[t[2]] - mesh.y[t[0]];
    const double third = density * 0.5 * (ax * by - bx * ay) / 3.0;
    for (int32_t n : t) s.mass[n] += third;
  }
  s.inv_mass.resize(mesh.node_count());
  for (std::size_t n = 0; n < mesh.node_count(); ++n) s.inv_mass[n] = 1.0 / s.mass[n];
  s.u.assign(dofs, 0.0);
  s.u_next.assign(dofs, 0.0);
  s.v.assign(dofs, 0.0);
  s.v_prev.assign(dofs, 0.0);
  s.f.assign(dofs, 0.0);
  return s;
}

std::vector<ForceTerm*> pointers(const std::vector<std::unique_ptr<ForceTerm>>& terms) {
  std::vector<ForceTerm*> p;
  for (const auto& t : terms) p.push_back(t.get());
  return p;
}

/// The element limit of the bulk term, lowered by any nodal term's own
/// limit (the contact limit, SPEC 1.7; the absorbing dashpots) where that
/// is the smaller.
StableStep stable_step(const BulkForceTerm& bulk,
                       const std::vector<std::unique_ptr<ForceTerm>>& nodal,
                       const NodalState& state) {
  StableStep stable = bulk.stable_step();
  for (const auto& term : nodal) {
    const double dt = term->stable_dt(state);
    if (!(dt < std::numeric_limits<double>::infinity())) continue;
    const std::string cause = term->stable_dt_cause();
    if (cause.empty()) stable.dt_contact = dt;
    if (dt < stable.dt) {
      stable.dt = dt;
      stable.nodal_cause = cause;
    }
  }
  return stable;
}

std::string format_seconds(double s) {
  std::ostringstream o;
  o.precision(4);
  o << s << " s";
  return o.str();
}

}  // namespace

Simulation::Simulation(SimulationParts parts, const ExecutionContext& exec)
    : exec_(exec),
      mesh_(std::move(parts.mesh)),
      state_(initial_state(mesh_, parts.density)),
      bulk_(std::move(parts.bulk)),
      nodal_(std::move(parts.nodal)),
      contact_(parts.contact),
      prescribed_(std::move(parts.prescribed)),
      scheduler_(*bulk_, pointers(nodal_)),
      simd_(simd_variant()),
      leapfrog_(mesh_.node_count(), parts.mass_damping, prescribed_->dofs(), simd_ == "avx512"),
      stable_(stable_step(*bulk_, nodal_, state_)),
      time_(parts.time),
      energy_every_(parts.energy_every),
      static_terms_(std::move(parts.static_terms)),
      static_loads_(std::move(parts.static_loads)) {
  dt_ = choose_time_step(time_, stable_);
  total_steps_ = step_count(time_, dt_, stable_);
  prescribed_force_.assign(prescribed_->dofs().size(), 0.0);
  for (const auto& term : nodal_) term->loaded_dofs(loaded_dofs_, every_dof_loaded_);
  std::sort(loaded_dofs_.begin(), loaded_dofs_.end());
  loaded_dofs_.erase(std::unique(loaded_dofs_.begin(), loaded_dofs_.end()), loaded_dofs_.end());
  set_velocity(parts.initial_velocity);
  u_home_ = state_.u.data();
  v_home_ = state_.v.data();
}

namespace {

/// `field` back in the buffer `home` if the step left it in `spare`'s:
/// the buffers swapped back, then their contents exchanged.
void pin_buffer(std::vector<double>& field, std::vector<double>& spare, const double* home) {
  if (field.data() == home || spare.data() != home) return;
  std::swap(field, spare);
  std::swap_ranges(field.begin(), field.end(), spare.begin());
}

}  // namespace

void Simulation::pin_field_buffers() {
  pin_buffer(state_.u, state_.u_next, u_home_);
  pin_buffer(state_.v, state_.v_prev, v_home_);
}

void Simulation::set_velocity(const std::vector<double>& v) {
  state_.v = v;
  // v^{-1/2}: the leapfrog's first half-step velocity.
  prescribed_->apply(-0.5 * dt_, state_.v.data());
}

RelaxationResult Simulation::relax_prestress(const RelaxationParams& params) {
  const MeshStats box = mesh_stats(mesh_);
  StaticProblem problem{bulk_.get(), static_terms_, static_loads_, prescribed_->dofs(),
                        std::hypot(box.max_x - box.min_x, box.max_y - box.min_y)};
  const std::vector<double> v = state_.v;  // v^{-1/2} of the initial velocity
  const RelaxationResult r =
      relax_to_equilibrium(problem, state_, dt_, simd_ == "avx512", exec_.team(), params);
  state_.v = v;
  return r;
}

StepContext Simulation::context() const {
  return {step_, time(), dt_, energy_step(), &exec_.team()};
}

StateView Simulation::view() const {
  return {mesh_, state_, *bulk_, contact_, ledger_.balance(), step_, dt_, energy_step()};
}

void Simulation::step() {
  auto clock = Clock::now();
  const StepContext step = context();

  // 1. The prescribed components of v^{n-1/2} were set by the last step.
  // 2. The force terms f^n.
  scheduler_.run(step, state_, phases_);
  clock = Clock::now();  // the scheduler timed the terms; the rest is integration
  keep_prescribed_forces();
  if (!domain_.active() && bulk_->inverted()) report_instability("inverted");

  // 3-4. Kick and drift, boundary velocities (every rank sets all of
  // them: the owners send the same), the mass damping of the blocks, then
  // the halo with the ranks' sums.
  leapfrog_.kick_and_drift(state_, bulk_->corners(), dt_, step.energy_step, exec_.team());
  prescribed_->apply(step.t + 0.5 * dt_, state_.v.data());
  for (int32_t d : prescribed_->dofs()) state_.u_next[d] = state_.u[d] + dt_ * state_.v[d];
  leapfrog_.block_damping_losses(state_, dt_);
  const bool every_node_watched = halo_forward();
  clear_nodal_forces();

  // 5-6. Energy, probes and output at t^n.
  account_energy(step);
  if (every_node_watched) gather_nodes();
  lap(clock, phases_.integration);
  const StateView view = this->view();
  for (StepObserver* o : observers_) o->observe(view);
  lap(clock, phases_.output);

  // 7. u^{n+1} becomes the displacement.
  std::swap(state_.u, state_.u_next);
  ++step_;

  // 8. Under a domain split, the ranks' costs measured, and the parts
  // may move to follow their speeds (every rank alike, from the same
  // timings).
  if (domain_.active()) {
    balance_ranks();
    lap(clock, phases_.integration);
  }
}

void Simulation::run() {
  while (step_ < total_steps_) step();
}

void Simulation::enable_domain(int rank, int ranks, bool follow_speeds) {
  shared_ = {};
  for (const auto& term : nodal_) {
    term->read_nodes(shared_.nodes, shared_.every);
    term->worked_nodes(shared_.worked);
  }
  for (const StepObserver* o : observers_) o->watched_nodes(shared_.nodes, shared_.every);
  std::sort(shared_.nodes.begin(), shared_.nodes.end());
  shared_.nodes.erase(std::unique(shared_.nodes.begin(), shared_.nodes.end()), shared_.nodes.end());
  balance_ = RankBalance(ranks, follow_speeds);
  const auto start = Clock::now();
  DomainSplit split = split_domain(bulk_->topology(), rank, ranks, Leapfrog::kNodeBlock, shared_);
  // What a move will cost, before the first: about this split's time (a
  // move adds the few nodes it brings and rebuilds the rank's element data
  // in the buffers of the last split). apply_split is left out: it builds
  // that data in fresh memory here, page faults that a move does not pay
  // (170 ms for half the million elements, where a move's rebuild takes 8).
  move_seconds_ = std::chrono::duration<double>(Clock::now() - start).count();
  apply_split(std::move(split));
  if (rank > 0) observers_.clear();  // rank 0's observers write the outputs
}

void Simulation::apply_split(DomainSplit split) {
  domain_ = std::move(split);
  const int ranks = domain_.ranks;
  bulk_->set_domain(&domain_);
  leapfrog_.set_domain(&domain_);
  for (const auto& term : nodal_) term->set_domain(domain_);
  // The entries of the ranks' values: the bulk term's sums (2 per part
  // and a flag per rank), the forces at the prescribed dofs, the blocks' mass-damping
  // losses (none without), the nodal terms' own, the run's wishes, each
  // rank's element-pass seconds and last move (the balance), rank 0's
  // wish for every node.
  std::vector<int> owner;
  bulk_->rank_sum_owners(domain_, owner);
  for (const int32_t d : prescribed_->dofs())
    owner.push_back(domain_.node_owner[std::size_t(d / 2)]);
  for (std::size_t b = 0; b < leapfrog_.block_damping().size(); ++b)
    owner.push_back(domain_.node_owner[b * std::size_t(Leapfrog::kNodeBlock)]);
  // Then each nodal term's values (ForceTerm::values_per_rank), rank by
  // rank, each rank's run wish (set_run_wish) and its timings.
  term_values_.clear();
  for (const auto& term : nodal_) {
    const std::size_t k = term->values_per_rank();
    term_values_.push_back({owner.size(), k});
    for (int r = 0; r < ranks; ++r) owner.insert(owner.end(), k, r);
  }
  wish_values_ = owner.size();
  for (int r = 0; r < ranks; ++r) owner.insert(owner.end(), 2, r);
  timing_values_ = owner.size();
  for (int r = 0; r < ranks; ++r) owner.insert(owner.end(), 2, r);
  owner.push_back(0);
  rank_values_ = fdem::rank_values(domain_, owner);
}

void Simulation::balance_ranks() {
  const std::vector<double>& values = rank_values_.values;
  std::vector<double>& seconds = rank_seconds_;  // reused: no allocation a step
  seconds.resize(std::size_t(domain_.ranks));
  double move_seconds = 0;
  for (std::size_t r = 0; r < seconds.size(); ++r) {
    seconds[r] = values[timing_values_ + 2 * r];
    move_seconds = std::max(move_seconds, values[timing_values_ + 2 * r + 1]);
  }
  balance_.observe(seconds, domain_);
  if (!balance_.due(step_)) return;
  const ElementSet& set = bulk_->topology();
  std::vector<int> owner = balance_.look(set, domain_, move_seconds, step_, total_steps_);
  if (owner.empty()) return;
  const auto start = Clock::now();
  DomainSplit moved = split_domain(set, domain_.rank, domain_.ranks, Leapfrog::kNodeBlock, shared_,
                                   std::move(owner));
  bring_nodes_for_split(domain_, moved, state_, halo_buffer_);
  apply_split(std::move(moved));
  move_seconds_ = std::chrono::duration<double>(Clock::now() - start).count();
  ++balance_moves_;
  balance_seconds_ += move_seconds_;
}

void Simulation::gather_state() {
  if (!domain_.active()) return;
  gather_nodes();
  for (const auto& term : nodal_) term->gather_state();
}

void Simulation::gather_nodes() {
  if (domain_.active()) gather_every_node(domain_, state_, halo_buffer_);
}

// Under a domain split, only a node's owner has all its corner slots: the
// owner's force of each prescribed dof is the serial one, and it reaches
// the other ranks with the part sums in the exchange after the kick.
void Simulation::keep_prescribed_forces() {
  const std::vector<int32_t>& prescribed = prescribed_->dofs();
  const CornerForces corners = bulk_->corners();
  for (std::size_t k = 0; k < prescribed.size(); ++k) {
    const int32_t d = prescribed[k];
    prescribed_force_[k] =
        domain_.active() && domain_.node_owner[std::size_t(d / 2)] != domain_.rank
            ? 0.0
            : state_.f[d] + corner_force(*corners.set, corners.slots, d / 2)[d % 2];
  }
}

bool Simulation::halo_forward() {
  if (!domain_.active()) {
    agreed_wish_ = run_wish_;  // one process agrees with itself
    return false;
  }
  bool wanted = false;
  for (const StepObserver* o : observers_) wanted |= o->wants_every_node(step_, dt_);
  // Each piece in and out of the values in the order of enable_domain.
  const std::span<double> pieces[] = {bulk_->rank_sums(), prescribed_force_,
                                      leapfrog_.block_damping()};
  std::vector<double>& values = rank_values_.values;
  auto at = values.begin();
  for (const std::span<double> piece : pieces) at = std::copy(piece.begin(), piece.end(), at);
  for (std::size_t i = 0; i < nodal_.size(); ++i) {
    const auto [first, k] = term_values_[i];
    nodal_[i]->put_rank_values(state_,
                               std::span(values).subspan(first + k * std::size_t(domain_.rank), k));
  }
  double* const wishes = values.data() + wish_values_;
  wishes[2 * domain_.rank] = double(run_wish_.signal);
  wishes[2 * domain_.rank + 1] = run_wish_.checkpoint ? 1.0 : 0.0;
  values[timing_values_ + 2 * std::size_t(domain_.rank)] = scheduler_.bulk_seconds();
  values[timing_values_ + 2 * std::size_t(domain_.rank) + 1] = move_seconds_;
  values.back() = wanted ? 1.0 : 0.0;
  exchange_after_kick(domain_, state_, rank_values_, halo_buffer_);
  agreed_wish_ = {};
  for (int r = 0; r < domain_.ranks; ++r) {
    agreed_wish_.signal = std::max(agreed_wish_.signal, int(wishes[2 * r]));
    agreed_wish_.checkpoint |= wishes[2 * r + 1] != 0;
  }
  for (std::size_t i = 0; i < nodal_.size(); ++i) {
    const auto [first, k] = term_values_[i];
    nodal_[i]->take_rank_values(
        std::span<const double>(values).subspan(first, k * std::size_t(domain_.ranks)));
  }
  at = values.begin();
  for (const std::span<double> piece : pieces) {
    std::copy(at, at + std::ptrdiff_t(piece.size()), piece.begin());
    at += std::ptrdiff_t(piece.size());
  }
  bulk_->take_rank_sums();
  // Every rank meets an inverted element here, at the same step, with
  // u^n as the pass saw it (the kick wrote u^{n+1} aside).
  if (bulk_->inverted()) report_instability("inverted");
  return values.back() != 0;
}

// Only the dofs that the nodal terms load carry a nodal force, so they
// alone are cleared: a store to every node in the kick cost 1-4% of a
// 1-thread step (paired runs: 0.958 and 0.985 without it). With gravity,
// every dof is loaded.
void Simulation::clear_nodal_forces() {
  if (every_dof_loaded_) {
    std::fill(state_.f.begin(), state_.f.end(), 0.0);
    return;
  }
  for (int32_t d : loaded_dofs_) state_.f[d] = 0.0;
}

// The reaction R at a prescribed dof closes its equation of motion,
// m (v^{n+1/2} - v^{n-1/2}) / dt = f^n - alpha m v_bar + R, so its work
// over the step is R v_bar dt (the leapfrog's work identity, EnergyLedger);
// f^n holds every term's force there, gravity included, whose own work the
// gravity term counts.
double Simulation::prescribed_work() const {
  const std::vector<int32_t>& prescribed = prescribed_->dofs();
  const double alpha = leapfrog_.mass_damping();
  double work = 0;
  for (std::size_t k = 0; k < prescribed.size(); ++k) {
    const int32_t d = prescribed[k];
    const double vbar = 0.5 * (state_.v[d] + state_.v_prev[d]);
    const double m = state_.mass[d / 2];
    const double reaction =
        m * (state_.v[d] - state_.v_prev[d]) / dt_ + alpha * m * vbar - prescribed_force_[k];
    work += reaction * vbar * dt_;
  }
  return work;
}

// Each step's energy entries, the bulk term's first (the element damping
// before the mass damping, as they are summed), then the work of the
// prescribed dofs and of the nodal terms.
void Simulation::account_energy(const StepContext& step) {
  StepEnergy e;
  bulk_->add_energy(step, state_, e);
  leapfrog_.add_damping_loss(e.damping);
  e.work = prescribed_work();
  for (const auto& term : nodal_) term->add_energy(step, state_, e);
  const double kinetic = step.energy_step ? leapfrog_.kinetic_energy(state_) : 0.0;
  ledger_.record(step_, e, step.energy_step, kinetic);
  if (step.energy_step && ledger_.runaway()) report_instability("runaway energy");
}

void Simulation::report_instability(const char* what) {
  gather_nodes();  // every rank meets the same instability: the state is the same
  std::ostringstream msg;
  msg.precision(6);
  msg << "unstable at step " << step_ << " (t = " << time() << " s): ";
  const long k = bulk_->first_inverted(state_.u.data());
  if (k >= 0) {
    msg << "element " << (mesh_.triangle_ids.empty() ? k : mesh_.triangle_ids[k])
        << " is inverted or NaN (J <= 0)";
  } else {
    msg << what << " (kinetic + strain energy exceeds 10x the energy put in)";
  }
  msg << "; dt = " << format_seconds(dt_) << ", stable estimate "
      << format_seconds(stable_.dt) << ": use time.dt = \"auto\" or a dt below "
      << format_seconds(time_.safety * stable_.dt);
  throw InstabilityError(msg.str());
}

}  // namespace fdem
