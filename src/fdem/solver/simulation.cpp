#include "fdem/solver/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "fdem/core/error.hpp"
#include "fdem/core/parallel.hpp"
#include "fdem/solver/corner_forces.hpp"
#include "fdem/solver/kick_drift.hpp"

namespace fdem {

double EnergyBalance::balance_error() const {
  const double stored = kinetic + strain + contact + damping_dissipated + friction_dissipated;
  const double input = external_work + reference;
  return std::abs(input - stored) / std::max(std::abs(external_work) + std::abs(reference), 1e-300);
}

namespace {

using Clock = std::chrono::steady_clock;

/// Adds the seconds since `start` to `phase` and restarts the clock.
void lap(Clock::time_point& start, double& phase) {
  const auto now = Clock::now();
  phase += std::chrono::duration<double>(now - start).count();
  start = now;
}

/// Lumped mass: each element adds rho A0 / 3 to each of its nodes (SPEC 1.2).
std::vector<double> lumped_masses(const Mesh& mesh, double density) {
  std::vector<double> m(mesh.node_count(), 0.0);
  for (const auto& t : mesh.triangles) {
    const double ax = mesh.x[t[1]] - mesh.x[t[0]], ay = mesh.y[t[1]] - mesh.y[t[0]];
    const double bx = mesh.x[t[2]] - mesh.x[t[0]], by = mesh.y[t[2]] - mesh.y[t[0]];
    const double third = density * 0.5 * (ax * by - bx * ay) / 3.0;
    for (int32_t n : t) m[n] += third;
  }
  return m;
}

/// Whether the case's contact surfaces exist in the mesh: split crack
/// faces, or (surfaces = "all") any boundary.
bool has_contact_surface(const Mesh& mesh, const ContactSpec& spec) {
  if (spec.surfaces == "all") return !mesh.boundaries.empty();
  for (const auto& [name, b] : mesh.boundaries)
    if (name.rfind("crack:", 0) == 0 && !b.edges.empty()) return true;
  return false;
}

/// The contact limit of SPEC 1.7. A target point is a spring of stiffness
/// k = A E_p / H between a face node and the opposite element. A node on a
/// face carries the points of its two face edges (2 n_t halves, n_t points
/// in all) and is itself inside the contactor of the other direction, so
/// at most 2 n_t k acts on it; two such nodes of mass m_min move against
/// each other (reduced mass m_min / 2): omega_c = sqrt(4 n_t k / m_min) and
/// the undamped central-difference limit is dt = 2 / omega_c (Belytschko,
/// Liu & Moran 2000, sec. 6.2). It lowers dt_stable when it is the smaller.
void limit_by_contact(StableStep& stable, double k_point, const ContactSpec& spec,
                      const std::vector<double>& mass) {
  const double m_min = *std::min_element(mass.begin(), mass.end());
  const double omega = std::sqrt(4.0 * spec.points_per_edge * k_point / m_min);
  stable.dt_contact = 2.0 / omega;
  if (stable.dt_contact < stable.dt) stable.dt = stable.dt_contact;
}

/// The most steps of a run: 2^53, below which the step index n, and so
/// t = n dt, is exact in a double.
constexpr double kMaxSteps = 9007199254740992.0;

/// The steps of a run of c.time.duration at dt [s]: the last step starts
/// before `duration`; 1e-9 absorbs round-off in duration / dt so that an
/// exact multiple does not gain a step. Throws InputError above kMaxSteps,
/// naming the keys that gave duration and dt (the automatic dt comes from
/// `stable`, the element or the contact limit).
std::size_t step_count(const Case& c, double dt, const StableStep& stable) {
  const double steps = std::ceil(c.time.duration / dt - 1e-9);
  if (steps <= kMaxSteps) return std::size_t(steps);
  const MaterialSpec& m = c.material;
  std::ostringstream msg;
  msg.precision(4);
  msg << "time.duration = " << c.time.duration << " s at ";
  if (c.time.dt) {
    msg << "time.dt = " << dt << " s";
  } else {
    msg << "the automatic time step " << dt << " s (time.safety = " << c.time.safety << " x ";
    if (stable.dt < stable.dt_element)
      msg << "the contact limit of contact.penalty = " << c.contact.penalty << " Pa";
    else
      msg << "the element limit at element " << stable.critical_id << ", altitude "
          << stable.min_altitude << " m, of material.youngs_modulus = " << m.youngs_modulus
          << " Pa, material.density = " << m.density
          << " kg/m^3, material.viscous_damping = " << m.viscous_damping
          << " Pa s and material.mass_damping = " << m.mass_damping << " 1/s";
    msg << ")";
  }
  if (std::isfinite(steps))
    msg << " gives " << steps << " steps,";
  else
    msg << " gives no finite number of steps,";
  msg << " more than 2^53 = " << kMaxSteps
      << " (the step count must stay exact in a double); shorten time.duration";
  if (c.time.dt) msg << " or raise time.dt";
  throw InputError(msg.str());
}

std::string format_seconds(double s) {
  std::ostringstream o;
  o.precision(4);
  o << s << " s";
  return o.str();
}

}  // namespace

Simulation::Simulation(const Case& c, Mesh mesh)
    : case_(c),
      mesh_(std::move(mesh)),
      elements_(make_element_set(mesh_)),
      element_split_(long(elements_.part_count())),
      node_split_((long(mesh_.node_count()) + kNodeBlock - 1) / kNodeBlock),
      simd_(simd_variant()),
      constants_(elastic_constants(c.material)),
      law_(law_kind(c.material.law)),
      bcs_(c, mesh_),
      contact_(has_contact_surface(mesh_, c.contact) ? std::make_unique<Contact>(mesh_, c.contact)
                                                      : nullptr),
      stable_(stable_time_step(mesh_, constants_, c.material.mass_damping)),
      mass_damping_(c.material.mass_damping),
      gravity_(c.body_force.gravity) {
  mass_ = lumped_masses(mesh_, constants_.density);
  if (contact_) limit_by_contact(stable_, contact_->max_point_stiffness(), c.contact, mass_);
  if (c.time.dt) {
    dt_ = *c.time.dt;
    if (dt_ > stable_.dt && !c.time.allow_unstable) {
      std::ostringstream msg;
      msg.precision(4);
      msg << "time.dt = " << dt_ << " s is above the stable limit " << stable_.dt << " s (";
      if (stable_.dt < stable_.dt_element)
        msg << "contact penalty contact.penalty = " << c.contact.penalty << " Pa";
      else
        msg << "element " << stable_.critical_id << ", altitude " << stable_.min_altitude << " m";
      msg << "); use time.dt <= " << stable_.dt
          << ", time.dt = \"auto\", or time.allow_unstable = true";
      throw InputError(msg.str());
    }
  } else {
    dt_ = c.time.safety * stable_.dt;
  }
  total_steps_ = step_count(c, dt_, stable_);

  const std::size_t dofs = 2 * mesh_.node_count();
  block_kinetic_.assign(std::size_t(node_split_.units()), 0.0);
  for (int32_t d : bcs_.prescribed_dofs()) prescribed_blocks_.push_back(d / 2 / kNodeBlock);
  prescribed_blocks_.erase(std::unique(prescribed_blocks_.begin(), prescribed_blocks_.end()),
                           prescribed_blocks_.end());
  inv_mass_.resize(mesh_.node_count());
  for (std::size_t n = 0; n < mesh_.node_count(); ++n) inv_mass_[n] = 1.0 / mass_[n];
  u_.assign(dofs, 0.0);
  u_next_.assign(dofs, 0.0);
  v_.assign(dofs, 0.0);
  v_prev_.assign(dofs, 0.0);
  f_.assign(elements_.force_size(), 0.0);  // the nodal forces, then the corner slots
  prescribed_force_.assign(bcs_.prescribed_dofs().size(), 0.0);
  loaded_dofs_ = bcs_.loaded_dofs();
  if (contact_)
    for (int32_t n : contact_->surface_nodes())
      loaded_dofs_.insert(loaded_dofs_.end(), {2 * n, 2 * n + 1});
  std::sort(loaded_dofs_.begin(), loaded_dofs_.end());
  loaded_dofs_.erase(std::unique(loaded_dofs_.begin(), loaded_dofs_.end()), loaded_dofs_.end());
  initial_velocities();
}

void Simulation::initial_velocities() {
  std::vector<char> chosen(mesh_.node_count());
  for (std::size_t i = 0; i < case_.initial_velocity.size(); ++i) {
    const auto& iv = case_.initial_velocity[i];
    std::fill(chosen.begin(), chosen.end(), 0);
    if (iv.region == "all") {
      std::fill(chosen.begin(), chosen.end(), 1);
    } else {
      const auto it = mesh_.regions.find(iv.region);
      if (it == mesh_.regions.end()) {
        std::string known = "all";
        for (const auto& [name, elems] : mesh_.regions) known += ", " + name;
        throw InputError("initial_velocity." + std::to_string(i) + ".region: unknown region '" +
                         iv.region + "' (the mesh has: " + known + ")");
      }
      for (int32_t e : it->second)
        for (int32_t n : mesh_.triangles[e]) chosen[n] = 1;
    }
    for (std::size_t n = 0; n < mesh_.node_count(); ++n) {
      if (!chosen[n]) continue;
      if (iv.box) {
        const auto& b = *iv.box;
        if (mesh_.x[n] < b[0] || mesh_.x[n] > b[2] || mesh_.y[n] < b[1] || mesh_.y[n] > b[3])
          continue;
      }
      v_[2 * n] = iv.velocity[0];
      v_[2 * n + 1] = iv.velocity[1];
    }
  }
  // v^{-1/2}: the leapfrog's first half-step velocity.
  bcs_.apply_velocities(-0.5 * dt_, v_.data());
}

void Simulation::set_velocity(const std::vector<double>& v) {
  v_ = v;
  bcs_.apply_velocities(-0.5 * dt_, v_.data());
}

void Simulation::step() {
  auto clock = Clock::now();
  const double t = time();

  // 1-3. Internal forces f^n into the corner slots; contact, external and
  // body forces into the nodal part of f (zero here: the previous step
  // cleared it). The two touch different parts of f and only read u and v,
  // so the nodal forces run alongside the element pass, on its first
  // thread, unless the contact is large enough to use the threads itself.
  ContactPass contact;
  const auto nodal_forces = [&] {
    if (contact_) contact = contact_->add_forces(u_.data(), v_.data(), dt_, f_.data());
    bcs_.add_tractions(t, f_.data());
    if (has_gravity())
      for (std::size_t d = 0; d < u_.size(); ++d) f_[d] += mass_[d / 2] * gravity_[d % 2];
  };
  const bool alongside = !contact_ || contact_->fits_one_thread();
  if (!alongside) nodal_forces();
  const bool with_energy = energy_step();
  const ElementPass pass = element_corner_forces(
      law_, elements_, constants_, u_.data(), v_.data(), f_.data(), with_energy, element_split_,
      [&] {
        if (alongside) nodal_forces();
      });
  if (pass.inverted) report_instability("inverted");
  // The lap so far includes the contact (before or alongside the elements):
  // its own times are taken out, so that the phases add up to the step.
  lap(clock, phases_.elements);
  phases_.elements -= contact.detection_s + contact.forces_s;
  phases_.contact_detection += contact.detection_s;
  phases_.contact_forces += contact.forces_s;

  // 4-5. Kick and drift, then boundary velocities; f^n at the prescribed
  // dofs is kept for their reaction (the nodal forces are cleared after
  // the kick).
  const std::vector<int32_t>& prescribed = bcs_.prescribed_dofs();
  const double* slots = f_.data() + elements_.dofs;
  for (std::size_t k = 0; k < prescribed.size(); ++k) {
    const int32_t d = prescribed[k];
    prescribed_force_[k] = f_[d] + corner_force(elements_, slots, d / 2)[d % 2];
  }
  kick_and_drift();
  clear_nodal_forces();
  bcs_.apply_velocities(t + 0.5 * dt_, v_.data());
  for (int32_t d : prescribed) u_next_[d] = u_[d] + dt_ * v_[d];

  // 6. Energy, probes and output at t^n.
  account_energy(pass, contact);
  lap(clock, phases_.integration);
  for (StepObserver* o : observers_) o->observe(*this);
  lap(clock, phases_.output);

  // 7. u^{n+1} becomes the displacement.
  std::swap(u_, u_next_);
  ++step_;
}

void Simulation::run() {
  while (step_ < total_steps_) step();
}

// Central difference with mass-proportional damping C = alpha M, the damping
// force taken at the mean velocity (v^{n-1/2} + v^{n+1/2})/2:
//   m (v^{n+1/2} - v^{n-1/2}) / dt = f^n - alpha m (v^{n+1/2} + v^{n-1/2})/2
// (Belytschko, Liu & Moran 2000, sec. 6.2.1), then the drift
//   u^{n+1} = u^n + dt v^{n+1/2}
// into u_next_, so that the observers still see u^n. f^n is the nodal part
// of f (contact, tractions, gravity) plus the element forces in the corner
// slots. One sweep over the nodes adds those, kicks and drifts.
// clear_nodal_forces() then zeroes the nodal part of f for the next step.
void Simulation::kick_and_drift() {
  std::swap(v_, v_prev_);  // v_prev_ = v^{n-1/2}
  const double dt = dt_;
  const double a = 0.5 * mass_damping_ * dt;
  const long nodes = long(mesh_.node_count());
  const bool wide = simd_ == "avx512";
  KickDrift k;
  k.keep = (1.0 - a) / (1.0 + a);
  k.scale = dt / (1.0 + a);
  k.dt = dt;
  k.vp = v_prev_.data();
  k.inv_mass = inv_mass_.data();
  k.u = u_.data();
  k.f = f_.data();
  k.v = v_.data();
  k.u_next = u_next_.data();
  const bool with_energy = energy_step();
  const auto kick_blocks = [&](long first, long last) {
    if (!with_energy) {
      kick_and_drift_nodes(elements_, k, first * kNodeBlock, block_end(last - 1), wide);
      return;
    }
    // On energy steps, each block's kinetic energy right after its kick,
    // while its velocities are in cache and on the threads.
    for (long b = first; b < last; ++b) {
      kick_and_drift_nodes(elements_, k, b * kNodeBlock, block_end(b), wide);
      block_kinetic_[std::size_t(b)] = kinetic_energy(b * kNodeBlock, block_end(b));
    }
  };
  if (run_parallel(nodes))
    node_split_.run(kick_blocks);
  else
    kick_blocks(0, node_split_.units());
}

// Sum of m |v_bar|^2 / 2 over nodes [begin, end), v_bar the synchronised
// velocity (v^{n-1/2} + v^{n+1/2})/2: the kinetic energy at t^n, x and y
// in two sums so that two chains of additions run side by side.
double Simulation::kinetic_energy(long begin, long end) const {
  double kx = 0, ky = 0;
  for (long n = begin; n < end; ++n) {
    const double vx = 0.5 * (v_[2 * n] + v_prev_[2 * n]);
    const double vy = 0.5 * (v_[2 * n + 1] + v_prev_[2 * n + 1]);
    kx += 0.5 * mass_[n] * vx * vx;
    ky += 0.5 * mass_[n] * vy * vy;
  }
  return kx + ky;
}

// Only the dofs that contact and tractions load carry a nodal force, so
// they alone are cleared: a store to every node in the kick cost 1-4% of a
// 1-thread step (paired runs: 0.958 and 0.985 without it). With gravity,
// every dof is loaded.
void Simulation::clear_nodal_forces() {
  if (has_gravity()) {
    std::fill(f_.begin(), f_.begin() + long(u_.size()), 0.0);
    return;
  }
  for (int32_t d : loaded_dofs_) f_[d] = 0.0;
}

// Energy increments of step n, by the work identity of the leapfrog:
//   m (v^{n+1/2} - v^{n-1/2}) v_bar = f^n v_bar dt,  v_bar the mean velocity,
// so each force's work over the step is its f^n v_bar dt. For a prescribed
// dof the external work includes the reaction R = m dv/dt + alpha m v_bar - f^n.
// Increments are centred on t^n: the value at step n is the sum through
// step n - 1 plus half of step n's increment.
void Simulation::account_energy(const ElementPass& pass, const ContactPass& contact) {
  const double dt = dt_, t = time();
  double dissipated = pass.damping_power * dt;
  double work = 0;
  const bool mass_damped = mass_damping_ > 0;
  const bool gravity = has_gravity();
  if (mass_damped || gravity) {
    for (std::size_t d = 0; d < v_.size(); ++d) {
      const double vbar = 0.5 * (v_[d] + v_prev_[d]);
      const double m = mass_[d / 2];
      dissipated += mass_damping_ * m * vbar * vbar * dt;
      work += m * gravity_[d % 2] * vbar * dt;
    }
  }
  const std::vector<int32_t>& prescribed = bcs_.prescribed_dofs();
  for (std::size_t k = 0; k < prescribed.size(); ++k) {
    const int32_t d = prescribed[k];
    const double f = prescribed_force_[k];
    const double vbar = 0.5 * (v_[d] + v_prev_[d]);
    const double m = mass_[d / 2];
    // R + f_ext at the dof: f_ext there is gravity only (tractions skip
    // prescribed dofs), already counted above.
    const double reaction =
        m * (v_[d] - v_prev_[d]) / dt + mass_damping_ * m * vbar - (f - m * gravity_[d % 2]);
    work += reaction * vbar * dt;
  }
  work += bcs_.traction_power(t, v_.data(), v_prev_.data()) * dt;

  energy_.damping_dissipated = dissipated_ + 0.5 * dissipated;
  energy_.friction_dissipated = friction_ + 0.5 * contact.friction_dissipated;
  energy_.external_work = work_ + 0.5 * work;
  dissipated_ += dissipated;
  friction_ += contact.friction_dissipated;
  work_ += work;
  if (!energy_step()) return;

  // The kick summed each block before the boundary velocities replaced the
  // prescribed components: those blocks again, with them.
  for (long b : prescribed_blocks_)
    block_kinetic_[std::size_t(b)] = kinetic_energy(b * kNodeBlock, block_end(b));
  double kinetic = 0;  // the kick's blocks in order: the same sum for any thread count
  for (double block : block_kinetic_) kinetic += block;
  energy_.kinetic = kinetic;
  energy_.strain = pass.strain_energy;
  energy_.contact = contact.potential;
  if (step_ == 0)
    energy_.reference = kinetic + pass.strain_energy + contact.potential +
                        energy_.damping_dissipated + energy_.friction_dissipated -
                        energy_.external_work;
  const double held = energy_.kinetic + energy_.strain + energy_.contact;
  const double budget = std::max(energy_.reference + energy_.external_work, 0.0);
  // Physical energy can never exceed what went in; an unstable scheme grows
  // exponentially, so ten times the input is an unambiguous blow-up.
  if (!std::isfinite(held) || (held > 10.0 * budget && held > 1e-300))
    report_instability("runaway energy");
}

void Simulation::report_instability(const char* what) const {
  std::ostringstream msg;
  msg.precision(6);
  msg << "unstable at step " << step_ << " (t = " << time() << " s): ";
  const long k = first_inverted_element(elements_, u_.data());
  if (k >= 0) {
    msg << "element " << (mesh_.triangle_ids.empty() ? k : mesh_.triangle_ids[k])
        << " is inverted or NaN (J <= 0)";
  } else {
    msg << what << " (kinetic + strain energy exceeds 10x the energy put in)";
  }
  msg << "; dt = " << format_seconds(dt_) << ", stable estimate "
      << format_seconds(stable_.dt) << ": use time.dt = \"auto\" or a dt below "
      << format_seconds(case_.time.safety * stable_.dt);
  throw InstabilityError(msg.str());
}

void Simulation::synchronised_velocity(std::vector<double>& out) const {
  out.resize(v_.size());
  for (std::size_t d = 0; d < v_.size(); ++d) out[d] = 0.5 * (v_[d] + v_prev_[d]);
}

void Simulation::stresses(std::vector<double>& out) const {
  element_stresses(law_, elements_, constants_, u_.data(), v_prev_.data(), out);
}

}  // namespace fdem
