#pragma once
/// \file VTU snapshots of the fields and the fields.pvd series (SPEC 3.3,
/// docs/vtu-fields.md).
#include <string>
#include <vector>

#include "fdem/io/vtu_writer.hpp"
#include "fdem/mesh/mesh_tags.hpp"
#include "fdem/probe/snapshot_schedule.hpp"
#include "fdem/probe/step_observer.hpp"

namespace fdem {

/// At the steps of its SnapshotSchedule writes `fields/fields_<step>.vtu`
/// on the reference mesh, with the time t^n as field data TimeValue, point
/// fields displacement [m] (ParaView's Warp By Vector moves the points by
/// it), velocity [m/s] and, with contact, contact_force [N/m] and
/// in_contact (0/1), cell fields stress (a symmetric tensor XX, YY, ZZ, XY,
/// YZ, XZ [Pa]) and von_mises [Pa], and the mesh's tags (MeshTags);
/// `fields.pvd` lists them at their times t^n.
class FieldWriter : public StepObserver {
 public:
  /// Writes `mesh` (the run's) into `output_dir`/fields once open() has
  /// created it, at the steps of `schedule`. The out-of-plane normal stress is written as
  /// szz = `out_of_plane` (sxx + syy): 0 in plane stress, nu in plane
  /// strain (Hooke's law with eps_zz = 0).
  FieldWriter(const std::string& output_dir, const Mesh& mesh, SnapshotSchedule schedule,
              double out_of_plane);
  /// Creates the `fields` folder (refusing a symbolic link there, with
  /// OutputError), and after load() rewrites fields.pvd with the loaded
  /// entries.
  void open();
  /// After load(): throws InputError naming the first snapshot that the
  /// series lists and that is missing or not a regular file. Changes
  /// nothing.
  void check_resumable() const;
  void observe(const StateView& sim) override;
  /// None between snapshots; every node at a snapshot (wants_every_node).
  void watched_nodes(std::vector<int32_t>&, bool&) const override {}
  bool wants_every_node(std::size_t step, double dt) const override {
    return schedule_.due(step, dt, count_);
  }
  /// Number of snapshots written.
  std::size_t count() const { return count_; }
  /// Writes the snapshot count and the series (checkpoints).
  void save(BinaryWriter& out) const;
  /// Reads what save() wrote (open() then rewrites fields.pvd); the
  /// snapshots after it are written again.
  void load(BinaryReader& in);

 private:
  std::string dir_;
  SnapshotSchedule schedule_;
  double out_of_plane_;
  PvdSeries series_;
  std::size_t count_ = 0;
  MeshTags tags_;
  std::vector<double> velocity_, stress_, tensor_, von_mises_;
};

}  // namespace fdem
