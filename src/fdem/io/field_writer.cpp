#include "fdem/io/field_writer.hpp"

#include <cstdio>
#include <filesystem>

#include "fdem/core/error.hpp"

namespace fdem {

FieldWriter::FieldWriter(const std::string& output_dir, const OutputSpec& spec)
    : dir_(output_dir), every_(std::size_t(spec.fields_every)), window_(spec.fields_window),
      series_(output_dir + "/fields.pvd") {
  std::error_code ec;
  std::filesystem::create_directories(dir_ + "/fields", ec);
  if (ec) throw OutputError("cannot create '" + dir_ + "/fields': " + ec.message());
}

void FieldWriter::observe(const Simulation& sim) {
  if (sim.step_index() % every_ != 0 || sim.time() < window_[0] || sim.time() >= window_[1])
    return;
  char name[64];
  std::snprintf(name, sizeof name, "fields/fields_%09zu.vtu", sim.step_index());
  sim.synchronised_velocity(velocity_);
  sim.stresses(stress_);
  std::vector<VtuField> points{{"displacement", 2, &sim.displacement()},
                               {"velocity", 2, &velocity_}};
  if (const Contact* c = sim.contact()) {
    in_contact_.assign(c->node_in_contact().begin(), c->node_in_contact().end());
    points.push_back({"contact_force", 2, &c->node_force()});
    points.push_back({"in_contact", 1, &in_contact_});
  }
  write_vtu(dir_ + "/" + name, sim.mesh(), &sim.displacement(), points, {{"stress", 3, &stress_}});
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
