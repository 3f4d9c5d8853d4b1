#include "fdem/solver/run_case.hpp"

#include <omp.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "fdem/core/error.hpp"
#include "fdem/io/atomic_file.hpp"
#include "fdem/io/field_writer.hpp"
#include "fdem/io/progress.hpp"
#include "fdem/mesh/mesh_builder.hpp"
#include "fdem/probe/crack_monitor.hpp"
#include "fdem/probe/energy_recorder.hpp"
#include "fdem/probe/sensor_recorder.hpp"
#include "fdem/solver/run_analysis.hpp"
#include "fdem/solver/simulation.hpp"

namespace fdem {

namespace {

using Json = nlohmann::ordered_json;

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
  double wall_s = 0;
};

Json summary(const Case& c, const RunState& r, bool complete, const std::string& error) {
  Json j;
  j["version"] = FDEM_VERSION;
  j["case"] = c.name;
  j["complete"] = complete;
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
      {"ns_per_element_step", element_steps > 0 ? 1e9 * p.total() / element_steps : 0.0},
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
  return j;
}

void flush_all(RunState& r) {
  if (r.sensors) r.sensors->flush();
  if (r.energy) r.energy->flush();
  for (auto& m : r.monitors) m->flush();
}

void write_summary(const std::string& dir, const Case& c, const RunState& r, bool complete,
                   const std::string& error) {
  write_file_atomic(dir + "/summary.json", summary(c, r, complete, error).dump(2) + "\n");
}

void simulate(const Case& c, const RunOptions& o, RunState& r) {
  const auto start = std::chrono::steady_clock::now();
  Mesh mesh = build_mesh(c);
  r.mesh = mesh_stats(mesh);
  r.meshed = true;
  r.sim = std::make_unique<Simulation>(c, std::move(mesh));
  Simulation& sim = *r.sim;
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
  write_summary(o.output_dir, c, r, false, "");
  Progress progress(sim.total_steps(), sim.dt(), !o.quiet);
  try {
    while (sim.step_index() < sim.total_steps()) {
      sim.step();
      progress.update(sim.step_index());
    }
  } catch (...) {
    progress.finish();
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    throw;
  }
  progress.finish();
  flush_all(r);
  r.analysis = analyse_run(c.analysis, *r.sensors, r.monitors, o.output_dir + "/spectrum.csv");
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int run_case(const Case& c, const RunOptions& o) {
  if (o.threads > 0) omp_set_num_threads(o.threads);
  RunState r;
  try {
    std::error_code ec;
    std::filesystem::create_directories(o.output_dir, ec);
    if (ec) throw OutputError("cannot create output folder '" + o.output_dir + "': " + ec.message());
    write_file_atomic(o.output_dir + "/case.resolved.toml", o.resolved_toml);
    write_summary(o.output_dir, c, r, false, "");
    simulate(c, o, r);
    write_summary(o.output_dir, c, r, true, "");
    return exit_ok;
  } catch (const std::exception& e) {
    const int status = dynamic_cast<const InputError*>(&e)         ? exit_bad_input
                       : dynamic_cast<const InstabilityError*>(&e) ? exit_unstable
                       : dynamic_cast<const OutputError*>(&e)      ? exit_io
                                                                   : exit_internal;
    const std::string message = status == exit_bad_input ? with_source(c.source, e.what()) : e.what();
    std::fprintf(stderr, "fdem: %s\n", message.c_str());
    // Flush what was recorded so the files end on whole rows, then mark
    // the summary incomplete. Writing may itself fail (full disk): the
    // first error is the one reported.
    try {
      flush_all(r);
      write_summary(o.output_dir, c, r, false, message);
    } catch (const std::exception&) {
    }
    return status;
  }
}

}  // namespace fdem
