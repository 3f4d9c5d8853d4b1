#include "fdem/solver/run_case.hpp"

#include <omp.h>
#include <sched.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "fdem/core/error.hpp"
#include "fdem/core/interrupt.hpp"
#include "fdem/io/atomic_file.hpp"
#include "fdem/io/checkpoint.hpp"
#include "fdem/io/field_writer.hpp"
#include "fdem/io/folder_lock.hpp"
#include "fdem/io/input_file.hpp"
#include "fdem/io/progress.hpp"
#include "fdem/io/run_folder.hpp"
#include "fdem/mesh/mesh_builder.hpp"
#include "fdem/probe/crack_monitor.hpp"
#include "fdem/probe/energy_recorder.hpp"
#include "fdem/probe/sensor_recorder.hpp"
#include "fdem/solver/resource_limits.hpp"
#include "fdem/solver/run_analysis.hpp"
#include "fdem/solver/simulation.hpp"

namespace fdem {

namespace {

/// The processors this process may run on (its affinity mask, as taskset
/// and cpusets set it), at least 1.
int processors_available() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) != 0) return 1;
  return std::max(CPU_COUNT(&set), 1);
}

using Json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Peak resident set size of the process [MB] (getrusage: KiB on Linux).
double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0;
}

/// Checkpoints written by this process for one run.
struct CheckpointLog {
  std::size_t writes = 0;
  std::size_t bytes = 0;       ///< size of the last one
  double write_s = 0;          ///< time spent writing them [s]
  std::optional<std::size_t> resumed_at;  ///< step the run resumed from
};

/// Everything a run has made, for summary.json; members fill in as the
/// run gets further, so a summary written after an error holds what exists.
struct RunState {
  std::unique_ptr<Simulation> sim;
  std::unique_ptr<SensorRecorder> sensors;
  std::unique_ptr<EnergyRecorder> energy;
  std::unique_ptr<FieldWriter> fields;
  std::vector<std::unique_ptr<CrackMonitor>> monitors;
  std::optional<RunAnalysis> analysis;  ///< complete runs only
  MeshStats mesh;
  bool meshed = false;
  Clock::time_point start = Clock::now();  ///< when this process began the run
  double earlier_s = 0;      ///< wall time of the earlier segments of a resumed run [s]
  double wall_s = 0;         ///< this run's wall time, earlier segments of a resumed run included
  bool outputs_started = false;  ///< the folder is this run's: summary.json may be written
  bool interrupted = false;
  uint64_t fingerprint = 0;  ///< of the resolved case (checkpoint_fingerprint)
  CheckpointLog checkpoints;
  /// The element-loop variants (Simulation::simd) of the run's segments in
  /// order, one entry per change: more than one means the outputs are no
  /// longer bit for bit those of an uninterrupted run.
  std::vector<std::string> simd_variants;
};

Json summary(const Case& c, const RunState& r, bool complete, const std::string& error) {
  Json j;
  j["version"] = FDEM_VERSION;
  j["case"] = c.name;
  j["complete"] = complete;
  if (r.interrupted) j["interrupted"] = true;
  if (!error.empty()) j["error"] = error;
  if (r.meshed) {
    j["mesh"] = {{"nodes", r.mesh.nodes},
                 {"elements", r.mesh.elements},
                 {"contact_elements", r.sim && r.sim->contact() ? r.sim->contact()->element_count() : 0},
                 {"min_altitude", r.mesh.min_altitude},
                 {"min_quality", r.mesh.min_quality}};
  }
  if (!r.sim) return j;
  const Simulation& sim = *r.sim;
  const std::size_t steps = sim.step_index();
  j["time"] = {{"dt", sim.dt()},
               {"dt_stable", sim.stable().dt},
               {"steps", steps},
               {"steps_planned", sim.total_steps()},
               {"duration", double(steps) * sim.dt()}};
  const PhaseTimes& p = sim.phases();
  const double element_steps = double(steps) * double(sim.mesh().element_count());
  j["performance"] = {
      {"wall_s", r.wall_s},
      {"threads", omp_get_max_threads()},
      {"simd", sim.simd()},
      {"ns_per_element_step", element_steps > 0 ? 1e9 * p.total() / element_steps : 0.0},
      {"peak_rss_mb", peak_rss_mb()},
      {"phases_s",
       {{"elements", p.elements},
        {"contact_detection", p.contact_detection},
        {"contact_forces", p.contact_forces},
        {"integration", p.integration},
        {"output", p.output}}}};
  if (r.sensors) {
    Json s = Json::object();
    for (std::size_t i = 0; i < r.sensors->sensors().size(); ++i) {
      Json vy = {{"peak", r.sensors->peak_vy(i)}};
      if (r.analysis) {
        const RunAnalysis::Sensor& a = r.analysis->sensors[i];
        vy["window_peak"] = a.window_peak;
        if (c.analysis.fundamental) {
          vy["harmonics"] = a.harmonics;
          vy["harmonic_ratios"] = a.ratios;
        }
      }
      s[r.sensors->sensors()[i].name] = {{"vy", vy}};
    }
    j["sensors"] = s;
  }
  if (r.energy) {
    const EnergyBalance& e = r.energy->last();
    j["energy"] = {{"balance_error", e.balance_error()},
                   {"balance_error_max", r.energy->max_balance_error()},
                   {"kinetic", e.kinetic},
                   {"strain", e.strain},
                   {"contact", e.contact},
                   {"damping_dissipated", e.damping_dissipated},
                   {"friction_dissipated", e.friction_dissipated},
                   {"external_work", e.external_work}};
  }
  if (!r.monitors.empty()) {
    Json cracks = Json::object();
    for (std::size_t i = 0; i < r.monitors.size(); ++i) {
      const CrackMonitor& m = *r.monitors[i];
      Json crack = {{"FN_max", m.fn_max()},
                    {"FT_max", m.ft_max()},
                    {"FT_over_FN_max", m.ft_over_fn_max()},
                    {"contact_fraction", m.contact_fraction()},
                    {"contact", m.contact_extent()}};
      if (r.analysis && c.analysis.fundamental) {
        crack["aperture_harmonics"] = r.analysis->cracks[i].aperture_harmonics;
        crack["slip_harmonics"] = r.analysis->cracks[i].slip_harmonics;
      }
      cracks[m.name()] = crack;
    }
    j["cracks"] = cracks;
  }
  if (r.analysis) {
    const AnalysisSpec& a = c.analysis;
    j["analysis"] = {{"window", a.window},
                     {"fundamental", a.fundamental ? Json(*a.fundamental) : Json()},
                     {"harmonics", a.harmonics},
                     {"taper", a.taper},
                     {"samples", r.analysis->sensor_samples}};
    if (!r.monitors.empty()) j["analysis"]["monitor_samples"] = r.analysis->monitor_samples;
  }
  if (r.fields) j["output"] = {{"fields_written", r.fields->count()}};
  const CheckpointLog& k = r.checkpoints;
  j["checkpoint"] = {{"file", "checkpoint.bin"},
                     {"writes", k.writes},
                     {"bytes", k.bytes},
                     {"write_s", k.write_s},
                     {"resumed_at_step", k.resumed_at ? Json(*k.resumed_at) : Json()},
                     {"simd_variants", r.simd_variants}};
  return j;
}

void flush_all(RunState& r) {
  if (r.sensors) r.sensors->csv().flush();
  if (r.energy) r.energy->csv().flush();
  for (auto& m : r.monitors) m->csv().flush();
}

void write_summary(const std::string& dir, const Case& c, const RunState& r, bool complete,
                   const std::string& error) {
  write_file_atomic(dir + "/summary.json", summary(c, r, complete, error).dump(2) + "\n");
}

// The checkpoint's payload, in order: the case file's folder (for
// read_resume_case), the wall time so far, the element-loop variants so
// far, the mesh sizes, then each part's state as its save() writes it.
void save_checkpoint(const std::string& dir, const Case& c, RunState& r, double wall_s) {
  const auto start = Clock::now();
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
  r.checkpoints.bytes = write_checkpoint(checkpoint_path(dir), r.fingerprint, w.bytes());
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
  in.finish();
  r.checkpoints.resumed_at = r.sim->step_index();
  return wall_s;
}

/// Sets the run up without writing anything: every check that can refuse
/// the case (mesh, limits, time step, boundaries, sensors, monitors,
/// sampling, output size) and, for a resume, the checkpoint loaded and the
/// files it needs checked. A case refused here leaves its folder as it was.
void prepare(const Case& c, const RunOptions& o, RunState& r) {
  std::optional<Checkpoint> resume;
  if (o.resume) resume = read_checkpoint(checkpoint_path(o.output_dir), r.fingerprint);
  check_planned_mesh(c);
  Mesh mesh = build_mesh(c);
  check_mesh_size(c, mesh);
  r.mesh = mesh_stats(mesh);
  r.meshed = true;
  r.sim = std::make_unique<Simulation>(c, std::move(mesh));
  Simulation& sim = *r.sim;
  check_output_size(sim);
  r.simd_variants = {sim.simd()};
  r.sensors = std::make_unique<SensorRecorder>(sim, o.output_dir + "/sensors.csv");
  r.energy = std::make_unique<EnergyRecorder>(o.output_dir + "/energy.csv");
  sim.add_observer(r.sensors.get());
  sim.add_observer(r.energy.get());
  for (const CrackFaces& crack : sim.mesh().cracks) {
    r.monitors.push_back(std::make_unique<CrackMonitor>(
        sim, crack, c.monitors.crack_pairs, c.monitors.every,
        o.output_dir + "/crack_" + crack.name + ".csv"));
    sim.add_observer(r.monitors.back().get());
  }
  check_analysis(c, sim.dt(), !r.monitors.empty());
  if (c.output.fields_every > 0) {
    r.fields = std::make_unique<FieldWriter>(o.output_dir, c.output);
    sim.add_observer(r.fields.get());
  }
  if (!resume) return;
  r.earlier_s = load_checkpoint(checkpoint_path(o.output_dir), *resume, r);
  r.sensors->csv().check_resumable();
  r.energy->csv().check_resumable();
  for (auto& m : r.monitors) m->csv().check_resumable();
  if (r.fields) r.fields->check_resumable();
}

/// Opens the output files: created for a fresh run, cut back to the
/// checkpoint's rows for a resumed one.
void open_outputs(const RunOptions& o, RunState& r) {
  const CsvOpen how = o.resume ? CsvOpen::resume : CsvOpen::create;
  r.sensors->csv().open(how);
  r.energy->csv().open(how);
  for (auto& m : r.monitors) m->csv().open(how);
  if (r.fields) r.fields->open();
}

/// Steps the prepared run to its end or to an interrupt, with checkpoints,
/// then analyses a complete run.
void simulate(const Case& c, const RunOptions& o, RunState& r) {
  Simulation& sim = *r.sim;
  const auto wall = [&] { return r.earlier_s + seconds_since(r.start); };
  write_summary(o.output_dir, c, r, false, "");
  Progress progress(sim.total_steps(), sim.dt(), !o.quiet, sim.step_index());
  const double every = c.output.checkpoint_every;
  auto last_checkpoint = Clock::now();
  try {
    while (sim.step_index() < sim.total_steps()) {
      sim.step();
      progress.update(sim.step_index());
      if (interrupt_signal() != 0) break;
      if (every > 0 && seconds_since(last_checkpoint) >= every) {
        save_checkpoint(o.output_dir, c, r, wall());
        last_checkpoint = Clock::now();
      }
    }
  } catch (...) {
    progress.finish();
    r.wall_s = wall();
    throw;
  }
  progress.finish();
  save_checkpoint(o.output_dir, c, r, wall());
  r.interrupted = sim.step_index() < sim.total_steps();
  if (!r.interrupted)
    r.analysis = analyse_run(c.analysis, *r.sensors, r.monitors, o.output_dir + "/spectrum.csv");
  r.wall_s = wall();
}

}  // namespace

std::string checkpoint_path(const std::string& output_dir) {
  return output_dir + "/checkpoint.bin";
}

Case read_resume_case(const std::string& output_dir, std::string* resolved) {
  // A run still writing the folder may not have its checkpoint yet: say so.
  check_folder_unlocked(output_dir);
  const std::string toml = output_dir + "/case.resolved.toml";
  *resolved = InputFile(toml, toml + ": cannot read it (--resume needs the output folder of a run): ",
                        kMaxTomlBytes)
                  .read();
  const std::string path = checkpoint_path(output_dir);
  const Checkpoint k = read_checkpoint(path, checkpoint_fingerprint(*resolved));
  BinaryReader in(k.payload, path);
  const std::string base_dir = in.get_string();
  Case c = parse_case(*resolved, toml, {}, nullptr);
  c.base_dir = base_dir;
  return c;
}

int run_case(const Case& c, const RunOptions& o) {
  if (o.threads > 0) omp_set_num_threads(o.threads);
  if (const int processors = processors_available(); o.threads > processors)
    std::fprintf(stderr,
                 "fdem: warning: --threads %d is more than the %d processors this process may "
                 "use; the threads of the step loop wait for each other by spinning, so the "
                 "extra ones slow the run down (4 threads on 2 processors: about twice the time "
                 "of 1)\n",
                 o.threads, processors);
  RunState r;
  r.fingerprint = checkpoint_fingerprint(o.resolved_toml);
  // Held to the end, past the error handling that may write summary.json.
  std::optional<FolderLock> lock;
  try {
    check_folder_unlocked(o.output_dir);  // a second writer is refused at once
    prepare(c, o, r);
    if (const int signal = interrupt_signal(); signal != 0) {
      // Asked to stop before the first step: nothing to save, and the
      // folder (an earlier run, or a checkpoint to resume) stays as it was.
      std::fprintf(stderr, "fdem: interrupted by %s before the run started; '%s' is unchanged\n",
                   signal == SIGINT ? "SIGINT" : "SIGTERM", o.output_dir.c_str());
      return exit_interrupted;
    }
    refuse_unsafe_outputs(o.output_dir);  // a refusal too leaves the folder as it was
    std::error_code ec;
    std::filesystem::create_directories(o.output_dir, ec);
    if (ec) throw OutputError("cannot create output folder '" + o.output_dir + "': " + ec.message());
    lock.emplace(o.output_dir);
    if (!o.resume) {
      remove_earlier_run(o.output_dir);
      write_file_atomic(o.output_dir + "/case.resolved.toml", o.resolved_toml);
    }
    open_outputs(o, r);
    r.outputs_started = true;
    simulate(c, o, r);
    write_summary(o.output_dir, c, r, !r.interrupted, "");
    if (!r.interrupted) return exit_ok;
    std::fprintf(stderr,
                 "fdem: interrupted by %s at step %zu of %zu: state saved in %s; continue "
                 "with: fdem run --resume %s\n",
                 interrupt_signal() == SIGINT ? "SIGINT" : "SIGTERM", r.sim->step_index(),
                 r.sim->total_steps(),
                 checkpoint_path(o.output_dir).c_str(), o.output_dir.c_str());
    return exit_interrupted;
  } catch (const std::exception& e) {
    const int status = dynamic_cast<const InputError*>(&e)         ? exit_bad_input
                       : dynamic_cast<const InstabilityError*>(&e) ? exit_unstable
                       : dynamic_cast<const OutputError*>(&e)      ? exit_io
                                                                   : exit_internal;
    const std::string message = status == exit_bad_input ? with_source(c.source, e.what()) : e.what();
    std::fprintf(stderr, "fdem: %s\n", message.c_str());
    // Flush what was recorded so the files end on whole rows, then mark
    // the summary incomplete (unless the case was refused before the run
    // touched its folder). Writing may itself fail (full disk): the first
    // error is the one reported.
    try {
      flush_all(r);
      if (r.outputs_started) write_summary(o.output_dir, c, r, false, message);
    } catch (const std::exception&) {
    }
    return status;
  }
}

}  // namespace fdem
