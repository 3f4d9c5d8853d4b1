#pragma once
/// \file The observer interface: probes and writers, called once per step.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fdem/solver/state_view.hpp"

namespace fdem {

/// Something that runs after the state of a step is synchronised: probes
/// and writers. Called once per step for all its work (never per element).
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  /// Called at time t^n (StateView).
  virtual void observe(const StateView& state) = 0;

  /// The nodes whose u and v observe() reads, for a domain decomposition
  /// to bring to rank 0 every step (domain_split.hpp); `every` set when it
  /// reads every node. By default every node: an observer that lists
  /// nothing still sees the serial state.
  virtual void watched_nodes(std::vector<int32_t>& /*nodes*/, bool& every) const {
    every = true;
  }
  /// Whether observe() at step `step` of dt [s] reads every node besides
  /// its watched_nodes() (FieldWriter's snapshots): such a step first
  /// gathers them all. Asked before the step's kick.
  virtual bool wants_every_node(std::size_t /*step*/, double /*dt*/) const { return false; }
};

}  // namespace fdem
