/// \file Simulation::save_state and restore_state (simulation.hpp): the
/// state a checkpoint carries.
#include "fdem/solver/simulation.hpp"

namespace fdem {

void Simulation::save_state(BinaryWriter& out) const {
  out.put(uint64_t(step_));
  out.put(uint64_t(total_steps_));
  out.put(dt_);
  out.put(u_);
  out.put(v_);
  out.put(v_prev_);
  out.put(energy_);
  out.put(dissipated_);
  out.put(friction_);
  out.put(work_);
  out.put(phases_);
  out.put(contact_ != nullptr);
  if (contact_) contact_->save(out);
}

void Simulation::restore_state(BinaryReader& in) {
  const uint64_t step = in.get<uint64_t>();
  in.expect(total_steps_, "planned steps");
  if (in.get<double>() != dt_) in.fail("its time step differs from this case's");
  if (step > total_steps_) in.fail("its step index is past the end of the run");
  step_ = std::size_t(step);
  const std::size_t dofs = u_.size();
  in.get(u_, dofs, "displacement values");
  in.get(v_, dofs, "velocity values");
  in.get(v_prev_, dofs, "previous-velocity values");
  energy_ = in.get<EnergyBalance>();
  dissipated_ = in.get<double>();
  friction_ = in.get<double>();
  work_ = in.get<double>();
  phases_ = in.get<PhaseTimes>();
  if (in.get<bool>() != (contact_ != nullptr)) in.fail("its contact state does not fit this mesh");
  if (contact_) contact_->load(in);
}

}  // namespace fdem
