#include "fdem/run/run_checkpoint.hpp"

#include <cstdio>
#include <filesystem>

#include "fdem/core/checksum.hpp"
#include "fdem/io/binary_stream.hpp"
#include "fdem/io/drive_table.hpp"
#include "fdem/io/input_file.hpp"
#include "fdem/run/run_case.hpp"

namespace fdem {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

std::vector<std::pair<std::string, uint64_t>> drive_table_digests(const Case& c) {
  std::vector<std::pair<std::string, uint64_t>> digests;
  for (const ExcitationSpec& e : c.excitation) {
    if (!e.table) continue;
    const std::string path = case_relative_path(c.base_dir, *e.table);
    digests.emplace_back(path, fnv1a64(read_input_file(path, "drive table", kMaxDriveTableBytes)));
  }
  return digests;
}

std::string checkpoint_path(const std::string& output_dir) {
  return output_dir + "/checkpoint.bin";
}

// The checkpoint's payload, in order: the case file's folder (for
// read_resume_case), the wall time so far, the element-loop variants so
// far, the mesh sizes, then each part's state as its save() writes it,
// with a pre-stress its record (the relaxation is not redone), the sensor
// lines, and the digests of the drive tables (a case without them keeps
// the layout of earlier versions).
void save_checkpoint(const std::string& dir, const Case& c, RunState& r, double wall_s) {
  const auto start = std::chrono::steady_clock::now();
  BinaryWriter w;
  w.put(std::filesystem::absolute(c.base_dir).string());
  w.put(wall_s);
  w.put(uint64_t(r.simd_variants.size()));
  for (const std::string& v : r.simd_variants) w.put(v);
  w.put(uint64_t(r.sim->mesh().node_count()));
  w.put(uint64_t(r.sim->mesh().element_count()));
  r.sim->save_state(w);
  r.sensors->save(w);
  r.energy->save(w);
  w.put(uint64_t(r.monitors.size()));
  for (auto& m : r.monitors) m->save(w);
  w.put(r.fields != nullptr);
  if (r.fields) r.fields->save(w);
  if (r.prestress) r.prestress->save(w);
  // Only a case with sensor lines has them, so the checkpoint of a case
  // without keeps the layout that earlier versions wrote and read.
  if (!r.lines.empty()) w.put(uint64_t(r.lines.size()));
  for (auto& l : r.lines) l->save(w);
  if (!r.drive_tables.empty()) w.put(uint64_t(r.drive_tables.size()));
  for (const auto& [file, digest] : r.drive_tables) {
    w.put(file);
    w.put(digest);
  }
  r.checkpoints.bytes = write_checkpoint(checkpoint_path(dir), r.fingerprint, w);
  r.checkpoints.writes++;
  r.checkpoints.write_s += seconds_since(start);
}

/// Reads what save_checkpoint() wrote into a run set up from the same case
/// (nothing is written: prepare() runs it before the folder is touched);
/// returns the wall time of the earlier segments. Warns when this process
/// runs another element-loop variant than the checkpoint's.
double load_checkpoint(const std::string& path, const Checkpoint& k, RunState& r) {
  BinaryReader in(k.payload, path);
  in.get_string();  // the case file's folder: read_resume_case uses it
  const double wall_s = in.get<double>();
  r.simd_variants.clear();
  for (uint64_t i = 0, n = in.get<uint64_t>(); i < n; ++i)
    r.simd_variants.push_back(in.get_string());
  if (r.simd_variants.empty()) in.fail("it records no element-loop variant");
  if (r.simd_variants.back() != r.sim->simd()) {
    std::fprintf(stderr,
                 "fdem: warning: the checkpoint was written by the '%s' element loop and this "
                 "process runs '%s' (another CPU, or FDEM_SIMD): the two round differently, so "
                 "from here on the outputs are no longer bit for bit those of an uninterrupted "
                 "run (summary.json lists checkpoint.simd_variants); resume with "
                 "FDEM_SIMD=%s on a CPU that has it to keep them identical\n",
                 r.simd_variants.back().c_str(), r.sim->simd().c_str(),
                 r.simd_variants.back().c_str());
    r.simd_variants.push_back(r.sim->simd());
  }
  in.expect(r.sim->mesh().node_count(), "mesh nodes");
  in.expect(r.sim->mesh().element_count(), "mesh elements");
  r.sim->restore_state(in);
  r.sensors->load(in);
  r.energy->load(in);
  in.expect(r.monitors.size(), "crack monitors");
  for (auto& m : r.monitors) m->load(in);
  if (in.get<bool>() != (r.fields != nullptr)) in.fail("its field output does not fit this case");
  if (r.fields) r.fields->load(in);
  if (r.sim->has_prestress()) r.prestress.emplace().load(in);
  if (!r.lines.empty()) in.expect(r.lines.size(), "sensor lines");
  for (auto& l : r.lines) l->load(in);
  if (!r.drive_tables.empty()) in.expect(r.drive_tables.size(), "drive tables");
  for (const auto& [file, digest] : r.drive_tables) {
    if (in.get_string() != file || in.get<uint64_t>() != digest)
      in.fail("the drive table '" + file + "' is not the one the checkpoint was written with: "
              "resuming would drive the rest of the run with other values");
  }
  in.finish();
  r.checkpoints.resumed_at = r.sim->step_index();
  return wall_s;
}

}  // namespace fdem
