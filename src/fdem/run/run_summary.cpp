#include "fdem/run/run_summary.hpp"

#include <algorithm>

#include <sys/resource.h>

#include <filesystem>

#include "fdem/io/atomic_file.hpp"
#include "fdem/model/model_builder.hpp"
#include "fdem/model/plane_wave_path.hpp"

namespace fdem {

namespace {

using Json = nlohmann::ordered_json;

/// Peak resident set size of the process [MB] (getrusage: KiB on Linux).
double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0;
}

/// `sensor_lines.<L>`: the file, the points' reference positions [m], the
/// component and every; after a complete run with a fundamental, the
/// harmonics per point (docs/case-file.md).
Json sensor_lines_summary(const Case& c, const RunState& r) {
  Json lines = Json::object();
  for (std::size_t i = 0; i < r.lines.size(); ++i) {
    const SensorLineRecorder& l = *r.lines[i];
    Json points = Json::array();
    for (const auto& p : l.positions()) points.push_back({p[0], p[1]});
    Json line = {{"file", std::filesystem::path(l.path()).filename().string()},
                 {"component", c.sensor_lines[i].component},
                 {"every", c.sensor_lines[i].every},
                 {"points", points}};
    if (r.analysis) {
      line["samples"] = r.analysis->lines[i].samples;
      if (c.analysis.fundamental) line["harmonics"] = r.analysis->lines[i].harmonics;
    }
    lines[l.name()] = line;
  }
  return lines;
}

/// The measures of one signal (NonlinearityMeasures), added to `out`.
void add_measures(Json& out, const NonlinearityMeasures& m) {
  out["beta_prime"] = m.beta_prime;
  out["dc"] = m.dc;
  out["subharmonic"] = m.subharmonic;
  out["subharmonic_ratio"] = m.subharmonic_ratio;
  if (m.modulation_index) {
    out["sidebands"] = {{"lower", m.sidebands_lower}, {"upper", m.sidebands_upper}};
    out["modulation_index"] = *m.modulation_index;
  }
}

/// `sensors.<S>.<q>` for component q of sensor i: the peak, and after a
/// complete run the window peak, the harmonics and the measures; beta with
/// its wavenumber and distance where the drive sends a plane P wave along q.
Json component_summary(const Case& c, std::size_t i, char q, double peak,
                       const RunAnalysis::Component* a) {
  Json out = {{"peak", peak}};
  if (!a) return out;
  out["window_peak"] = a->window_peak;
  if (!c.analysis.fundamental) return out;
  out["harmonics"] = a->harmonics;
  out["harmonic_ratios"] = a->ratios;
  add_measures(out, a->measures);
  const std::optional<PlaneWavePath> path = plane_wave_path(c, i);
  if (path && path->component == q && a->harmonics.size() >= 2) {
    out["beta"] = acoustic_beta(a->harmonics[0], a->harmonics[1], *c.analysis.fundamental,
                                path->wavenumber, path->distance);
    out["beta_wavenumber"] = path->wavenumber;
    out["beta_distance"] = path->distance;
  }
  return out;
}

/// The measures of each monitor pair's signal, in pair order.
Json pair_measures(const std::vector<NonlinearityMeasures>& pairs) {
  Json out = Json::array();
  for (const NonlinearityMeasures& m : pairs) {
    Json j = Json::object();
    add_measures(j, m);
    out.push_back(j);
  }
  return out;
}

/// `cracks.<C>` of monitor m (index i): the whole-run force maxima, the
/// pairs' positions and the window measures; after a complete run with a
/// fundamental, the harmonics and measures of aperture and slip.
Json crack_summary(const Case& c, const RunState& r, std::size_t i) {
  const CrackMonitor& m = *r.monitors[i];
  Json pairs = Json::array();
  for (std::size_t k = 0; k < m.pair_count(); ++k) {
    const auto& p = m.pair_positions()[k];
    pairs.push_back({{"s", p[0]}, {"x", p[1]}, {"y", p[2]}});
    if (!m.straight()) {  // a shaped crack: each pair's own frame
      pairs.back()["tangent"] = m.pair_tangents()[k];
      pairs.back()["normal"] = m.pair_normals()[k];
    }
  }
  Json crack = {{"FN_max", m.fn_max()},
                {"FT_max", m.ft_max()},
                {"FT_over_FN_max", m.ft_over_fn_max()},
                {"contact_fraction", m.contact_fraction()},
                {"contact", m.contact_extent()}};
  if (m.straight()) {
    crack["tangent"] = m.tangent();
    crack["normal"] = m.normal();
  } else {
    crack["length"] = m.length();
  }
  crack["pairs"] = pairs;
  if (r.analysis) {
    const CrackMonitor::WindowMeasures w = m.window_measures();
    crack["mean_aperture"] = w.mean_aperture;
    crack["pair_mean_aperture"] = w.pair_mean_aperture;
    crack["contact_duty_cycle"] = w.contact_duty_cycle;
    crack["FT_over_FN_window_max"] = w.ft_over_fn_max;
    crack["FT_over_FN_window_integral"] = w.ft_over_fn_integral;
    crack["FN_window_max"] = w.fn_max;
    crack["FT_window_max"] = w.ft_max;
    crack["FT_max_over_FN_max_window"] =
        w.fn_max > 0 ? Json(w.ft_max / w.fn_max) : Json();
  }
  if (r.analysis && c.analysis.fundamental) {
    const RunAnalysis::Crack& a = r.analysis->cracks[i];
    crack["aperture_harmonics"] = a.aperture_harmonics;
    crack["slip_harmonics"] = a.slip_harmonics;
    crack["aperture_measures"] = pair_measures(a.aperture_measures);
    crack["slip_measures"] = pair_measures(a.slip_measures);
  }
  if (r.prestress) crack["prestress_pressure"] = r.prestress->pressure[i];
  return crack;
}

}  // namespace

Json run_summary(const Case& c, const RunState& r, bool complete, const std::string& error) {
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
  if (const ContactFields* contact = r.sim->contact())
    j["contact"] = {{"list_builds", contact->list_builds()}, {"couples", contact->couple_count()}};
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
      {"threads", sim.threads()},
      {"simd", sim.simd()},
      {"ns_per_element_step", element_steps > 0 ? 1e9 * p.total() / element_steps : 0.0},
      {"peak_rss_mb", peak_rss_mb()},
      {"phases_s",
       {{"elements", p.elements},
        {"contact_detection", p.contact_detection},
        {"contact_forces", p.contact_forces},
        {"loads", p.loads},
        {"integration", p.integration},
        {"output", p.output}}}};
  if (r.prestress) {
    const RelaxationResult& x = r.prestress->relaxation;
    j["performance"]["prestress_s"] = x.wall_s;
    j["prestress"] = {{"iterations", x.iterations},
                      {"residual", x.residual},
                      {"tolerance", x.tolerance},
                      {"load_increments", x.increments},
                      {"kinetic_energy_peaks", x.resets}};
  }
  if (r.sensors) {
    Json s = Json::object();
    for (std::size_t i = 0; i < r.sensors->sensors().size(); ++i) {
      const RunAnalysis::Sensor* a = r.analysis ? &r.analysis->sensors[i] : nullptr;
      s[r.sensors->sensors()[i].name] = {
          {"vy", component_summary(c, i, 'y', r.sensors->peak_vy(i), a ? &a->vy : nullptr)},
          {"vx", component_summary(c, i, 'x', r.sensors->peak_vx(i), a ? &a->vx : nullptr)}};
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
    if (has_absorbing_boundary(c)) j["energy"]["absorbed"] = e.absorbed;
  }
  if (!r.monitors.empty()) {
    Json cracks = Json::object();
    for (std::size_t i = 0; i < r.monitors.size(); ++i)
      cracks[r.monitors[i]->name()] = crack_summary(c, r, i);
    j["cracks"] = cracks;
  }
  if (!r.lines.empty()) j["sensor_lines"] = sensor_lines_summary(c, r);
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
  if (r.ranks > 1) {
    const DomainSplit& d = sim.domain();
    std::size_t computed = 0, received = 0;
    int peers = 0;
    std::vector<std::size_t> owned;
    Json pass_ns = Json::array();  // null for a rank not yet measured
    for (const double c : sim.rank_costs()) pass_ns.push_back(c > 0 ? Json(1e9 * c) : Json());
    for (int q = 0; q < d.ranks; ++q) {
      const RankLoad& load = d.loads[std::size_t(q)];
      owned.push_back(load.owned_elements);
      computed = std::max(computed, load.computed_elements);
      received = std::max(received, received_bytes_per_step(d, sim.rank_values(), q));
      peers = std::max(peers, load.peers);
    }
    const double mean = double(sim.mesh().element_count()) / r.ranks;
    j["parallel"] = {
        {"ranks", r.ranks},
        {"max_over_mean_elements", d.max_over_mean_elements},
        {"halo_nodes", d.halo_nodes},
        {"max_computed_over_mean_elements", double(computed) / mean},
        {"max_received_bytes_per_step", received},
        {"max_peers", peers},
        {"contact_divided", sim.contact() != nullptr && sim.contact()->divided_among_ranks()},
        {"balance", sim.follows_rank_speeds() ? "speed" : "count"},
        {"balance_moves", sim.balance_moves()},
        {"balance_s", sim.balance_seconds()},
        {"owned_elements", owned},
        {"pass_ns_per_element", pass_ns}};
  }
  const CheckpointLog& k = r.checkpoints;
  j["checkpoint"] = {{"file", "checkpoint.bin"},
                     {"writes", k.writes},
                     {"bytes", k.bytes},
                     {"write_s", k.write_s},
                     {"resumed_at_step", k.resumed_at ? Json(*k.resumed_at) : Json()},
                     {"simd_variants", r.simd_variants}};
  return j;
}

void write_summary(const std::string& dir, const Case& c, const RunState& r, bool complete,
                   const std::string& error) {
  write_file_atomic(dir + "/summary.json", run_summary(c, r, complete, error).dump(2) + "\n");
}

}  // namespace fdem
