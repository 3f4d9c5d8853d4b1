#pragma once
/// \file Excitations of type "traction": stress drives on a boundary, a
/// force term (a transducer is a force source, not a prescribed velocity).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fdem/bc/waveform.hpp"
#include "fdem/mesh/mesh.hpp"
#include "fdem/solver/force_term.hpp"

namespace fdem {

/// The direction a stress drive pushes.
enum class DriveDirection { x, y, normal, tangential };

/// A stress drive: the traction waveform(t) along `direction` [Pa] on the
/// edges of `boundary` whose two nodes lie in `box` (every edge without
/// one). normal: along the edge's outward normal n (positive pulls);
/// tangential: along t = (-n_y, n_x), n turned a quarter counter-clockwise.
struct TractionDrive {
  std::string boundary;
  std::string key;  ///< the case key that names it, for messages
  DriveDirection direction = DriveDirection::y;
  Waveform waveform;  ///< amplitude: the stress amplitude [Pa]
  std::optional<std::array<double, 4>> box;
};

/// The nodal forces of every stress drive: a uniform traction s on an edge
/// of reference length l is the force s l / 2 on each end node (the
/// consistent load of a linear edge, as TractionForces), so a patch of
/// whole edges carries exactly s times its length. Drives on one node add;
/// a prescribed dof takes no load.
class TractionDrives final : public ForceTerm {
 public:
  /// `prescribed`: the sorted prescribed dofs. Throws InputError naming the
  /// key of an unknown boundary, or the box of a drive that holds no whole
  /// edge of its boundary.
  TractionDrives(const Mesh& mesh, const std::vector<TractionDrive>& drives,
                 const std::vector<int32_t>& prescribed);

  Phase phase() const override { return Phase::loads; }
  void add_forces(const StepContext& step, NodalState& state) override;
  /// The work of the drives at t^n (as the step's add_forces() applied
  /// them) on the mean velocity (v^{n-1/2} + v^{n+1/2}) / 2, times dt.
  void add_energy(const StepContext& step, const NodalState& state,
                  StepEnergy& energy) const override;
  void loaded_dofs(std::vector<int32_t>& dofs, bool&) const override {
    dofs.insert(dofs.end(), dofs_.begin(), dofs_.end());
  }
  /// The loaded nodes (the work reads their v).
  void read_nodes(std::vector<int32_t>& nodes, bool&) const override {
    for (const int32_t d : dofs_) nodes.push_back(d / 2);
  }

 private:
  std::vector<Waveform> waveforms_;   ///< one per drive
  std::vector<double> values_;        ///< each drive at the t^n of the last add_forces() [Pa]
  std::vector<int32_t> first_;        ///< drive d loads entries [first_[d], first_[d + 1])
  std::vector<int32_t> dofs_;         ///< dof of each entry
  std::vector<double> force_;         ///< its force per unit of the waveform [N/m per Pa]
};

}  // namespace fdem
