#include "fdem/probe/field_writer.hpp"

#include <cstdio>
#include <filesystem>

#include "fdem/core/error.hpp"
#include "fdem/material/von_mises.hpp"

namespace fdem {

FieldWriter::FieldWriter(const std::string& output_dir, const Mesh& mesh,
                         SnapshotSchedule schedule, double out_of_plane)
    : dir_(output_dir), schedule_(std::move(schedule)), out_of_plane_(out_of_plane),
      series_(output_dir + "/fields.pvd"), tags_(mesh_tags(mesh)) {}

void FieldWriter::open() {
  const std::filesystem::path folder = dir_ + "/fields";
  std::error_code ec;
  if (std::filesystem::is_symlink(std::filesystem::symlink_status(folder, ec)))
    throw OutputError("'" + folder.string() +
                      "' is a symbolic link: fdem writes its snapshots into a folder of the "
                      "output folder and follows no link there");
  std::filesystem::create_directories(folder, ec);
  if (ec) throw OutputError("cannot create '" + folder.string() + "': " + ec.message());
  if (!series_.files().empty()) series_.write();
}

void FieldWriter::check_resumable() const {
  for (const std::string& file : series_.files()) {
    const std::filesystem::path path = dir_ + "/" + file;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(std::filesystem::symlink_status(path, ec)))
      throw InputError(path.string() +
                       ": missing (or not a regular file); fields.pvd lists it, and resuming "
                       "needs the snapshots the checkpoint was written with");
  }
}

void FieldWriter::observe(const StateView& sim) {
  if (!schedule_.due(sim.step_index(), sim.dt(), count_)) return;
  char name[64];
  std::snprintf(name, sizeof name, "fields/fields_%09zu.vtu", sim.step_index());
  sim.synchronised_velocity(velocity_);
  sim.stresses(stress_);
  const std::size_t ne = stress_.size() / 3;
  tensor_.assign(6 * ne, 0.0);
  von_mises_.resize(ne);
  for (std::size_t e = 0; e < ne; ++e) {
    const double sxx = stress_[3 * e], syy = stress_[3 * e + 1], sxy = stress_[3 * e + 2];
    const double szz = out_of_plane_ * (sxx + syy);
    double* t = &tensor_[6 * e];  // VTK's order: XX, YY, ZZ, XY, YZ, XZ
    t[0] = sxx;
    t[1] = syy;
    t[2] = szz;
    t[3] = sxy;
    von_mises_[e] = von_mises(sxx, syy, sxy, szz);
  }
  VtuContent content;
  content.time = sim.time();
  content.point_fields = {{"displacement", 2, std::span<const double>(sim.displacement())},
                          {"velocity", 2, std::span<const double>(velocity_)}};
  if (const ContactFields* c = sim.contact()) {
    content.point_fields.push_back({"contact_force", 2, std::span<const double>(c->node_force())});
    content.point_fields.push_back(
        {"in_contact", 1, std::span<const uint8_t>(c->node_in_contact())});
  }
  content.cell_fields = {{"stress", 6, std::span<const double>(tensor_)},
                         {"von_mises", 1, std::span<const double>(von_mises_)}};
  content.point_vectors = "displacement";
  content.cell_tensors = "stress";
  content.cell_scalars = "von_mises";
  write_vtu(dir_ + "/" + name, sim.mesh(), tags_, content);
  series_.add(sim.time(), name);
  ++count_;
}

void FieldWriter::save(BinaryWriter& out) const {
  out.put(uint64_t(count_));
  series_.save(out);
}

void FieldWriter::load(BinaryReader& in) {
  count_ = std::size_t(in.get<uint64_t>());
  series_.load(in);
}

}  // namespace fdem
