/// \file read_case and parse_case (case.hpp): the case-file schema, as the
/// sequence of TomlReader reads, and the checks of its values.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "fdem/core/error.hpp"
#include "fdem/io/case.hpp"
#include "fdem/io/file_name.hpp"
#include "fdem/io/input_file.hpp"
#include "fdem/io/toml_overrides.hpp"
#include "fdem/io/toml_reader.hpp"
#include "fdem/io/toml_writer.hpp"
#include "fdem/io/plate_size.hpp"

namespace fdem {
namespace {

// ---- reading: types and defaults ------------------------------------------

CrackSpec read_crack(TomlReader r) {
  CrackSpec k;
  k.name = r.string("name", k.name);
  k.center = r.numbers("center", k.center);
  k.length = r.number("length", k.length);
  k.angle = r.number("angle", k.angle);
  k.aperture = r.number("aperture", k.aperture);
  k.tip_taper = r.number("tip_taper", k.tip_taper);
  k.enabled = r.boolean("enabled", k.enabled);
  return k;
}

template <typename Spec>
std::vector<Spec> read_each(std::vector<TomlReader> readers, Spec (*read)(TomlReader)) {
  std::vector<Spec> specs;
  for (TomlReader& r : readers) specs.push_back(read(std::move(r)));
  return specs;
}

GeometrySpec read_geometry(TomlReader r) {
  GeometrySpec g;
  g.width = r.number("width", g.width);
  g.height = r.number("height", g.height);
  g.mesh_size = r.number("mesh_size", g.mesh_size);
  g.mesh = r.string("mesh", g.mesh);
  g.cracks = read_each(r.tables("cracks"), read_crack);
  return g;
}

ContactSpec read_contact(TomlReader r) {
  ContactSpec k;
  k.penalty = r.number("penalty", k.penalty);
  k.friction = r.number("friction", k.friction);
  k.points_per_edge = r.integer("points_per_edge", k.points_per_edge);
  k.surfaces = r.string("surfaces", k.surfaces);
  k.skin = r.number("skin", k.skin);
  return k;
}

MaterialSpec read_material(TomlReader r) {
  MaterialSpec m;
  m.law = r.string("law", m.law);
  m.plane = r.string("plane", m.plane);
  m.density = r.number("density", m.density);
  m.youngs_modulus = r.number("youngs_modulus", m.youngs_modulus);
  m.poisson_ratio = r.number("poisson_ratio", m.poisson_ratio);
  m.viscous_damping = r.number("viscous_damping", m.viscous_damping);
  m.mass_damping = r.number("mass_damping", m.mass_damping);
  return m;
}

ExcitationSpec read_excitation(TomlReader r) {
  ExcitationSpec e;
  e.boundary = r.string("boundary", e.boundary);
  e.type = r.string("type", e.type);
  e.component = r.string("component", e.component);
  e.waveform = r.string("waveform", e.waveform);
  e.frequency = r.number("frequency", e.frequency);
  e.strain = r.optional_number("strain");
  e.displacement_amplitude = r.optional_number("displacement_amplitude");
  e.velocity_amplitude = r.optional_number("velocity_amplitude");
  e.cycles = r.integer("cycles", e.cycles);
  e.ramp_time = r.number("ramp_time", e.ramp_time);
  return e;
}

BoundaryConditionSpec read_boundary_condition(TomlReader r) {
  BoundaryConditionSpec b;
  b.boundary = r.required_string("boundary");
  b.type = r.required_string("type");
  b.component = r.string("component", b.component);
  b.traction = r.numbers("traction", b.traction);
  b.ramp_time = r.number("ramp_time", b.ramp_time);
  return b;
}

InitialVelocitySpec read_initial_velocity(TomlReader r) {
  InitialVelocitySpec v;
  v.region = r.string("region", v.region);
  v.box = r.optional_numbers<4>("box");
  v.velocity = r.numbers("velocity", v.velocity);
  return v;
}

TimeSpec read_time(TomlReader r) {
  TimeSpec t;
  t.duration = r.required_number("duration");
  t.dt = r.number_or_word("dt", "auto");
  t.safety = r.number("safety", t.safety);
  t.allow_unstable = r.boolean("allow_unstable", t.allow_unstable);
  return t;
}

SensorSpec read_sensor(TomlReader r) {
  SensorSpec s;
  s.name = r.required_string("name");
  s.position = r.numbers("position", s.position);
  s.every = r.integer("every", s.every);
  return s;
}

/// Reads [output] after [time], whose duration is the fields window's default.
OutputSpec read_output(TomlReader r, const Case& c) {
  OutputSpec o;
  o.fields_every = r.integer("fields_every", o.fields_every);
  o.fields_window = r.numbers("fields_window", std::array<double, 2>{0.0, c.time.duration});
  o.energy_every = r.integer("energy_every", o.energy_every);
  o.checkpoint_every = r.number("checkpoint_every", o.checkpoint_every);
  return o;
}

LimitsSpec read_limits(TomlReader r) {
  LimitsSpec l;
  l.max_elements = r.integer("max_elements", l.max_elements);
  l.max_output_bytes = r.number("max_output_bytes", l.max_output_bytes);
  return l;
}

BodyForceSpec read_body_force(TomlReader r) {
  BodyForceSpec b;
  b.gravity = r.numbers("gravity", b.gravity);
  return b;
}

MonitorSpec read_monitors(TomlReader r) {
  MonitorSpec m;
  m.crack_pairs = r.integer("crack_pairs", m.crack_pairs);
  m.every = r.integer("every", m.every);
  return m;
}

/// Reads [analysis] after [time] and [[excitation]], whose values give its
/// defaults: the window [0, duration], the first excitation's frequency.
AnalysisSpec read_analysis(TomlReader r, const Case& c) {
  AnalysisSpec a;
  a.window = r.numbers("window", std::array<double, 2>{0.0, c.time.duration});
  a.fundamental = c.excitation.empty() ? r.optional_number("fundamental")
                                       : r.number("fundamental", c.excitation[0].frequency);
  a.harmonics = r.integer("harmonics", a.harmonics);
  a.taper = r.string("taper", a.taper);
  return a;
}

Case read_tables(TomlReader& r, const std::string& default_name) {
  Case c;
  c.name = r.string("name", default_name);
  c.geometry = read_geometry(r.table("geometry"));
  c.material = read_material(r.table("material"));
  c.contact = read_contact(r.table("contact"));
  c.excitation = read_each(r.tables("excitation"), read_excitation);
  c.boundary_conditions = read_each(r.tables("boundary_conditions"), read_boundary_condition);
  c.initial_velocity = read_each(r.tables("initial_velocity"), read_initial_velocity);
  c.body_force = read_body_force(r.table("body_force"));
  c.time = read_time(r.table("time"));
  c.sensors = read_each(r.tables("sensors"), read_sensor);
  c.monitors = read_monitors(r.table("monitors"));
  c.output = read_output(r.table("output"), c);
  c.analysis = read_analysis(r.table("analysis"), c);
  c.limits = read_limits(r.table("limits"));
  return c;
}

// ---- checking: values ------------------------------------------------------

/// Throws InputError "SOURCE: KEY: what" for values out of their range.
class Checker {
 public:
  explicit Checker(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(source_ + ": " + key + ": " + what);
  }
  void require(bool ok, const std::string& key, const std::string& what) const {
    if (!ok) fail(key, what);
  }
  void positive(const std::string& key, double value) const {
    require(value > 0, key, "must be > 0, got " + format_toml_number(value));
  }
  void non_negative(const std::string& key, double value) const {
    require(value >= 0, key, "must be >= 0, got " + format_toml_number(value));
  }
  void at_least(const std::string& key, int value, int least) const {
    require(value >= least, key,
            "must be >= " + std::to_string(least) + ", got " + std::to_string(value));
  }
  /// A time window [t0, t1] inside the run.
  void window(const std::string& key, const std::array<double, 2>& w, double duration) const {
    require(0 <= w[0] && w[0] < w[1] && w[1] <= duration, key,
            "must be [t0, t1] with 0 <= t0 < t1 <= time.duration = " +
                format_toml_number(duration) + ", got [" + format_toml_number(w[0]) + ", " +
                format_toml_number(w[1]) + "]");
  }
  /// A name that becomes part of a file name `affix` bytes longer
  /// (name_problem); `use` says what it names.
  void name(const std::string& key, const std::string& value, NameChars chars, std::size_t affix,
            const std::string& use) const {
    const std::string problem = name_problem(value, chars, affix);
    require(problem.empty(), key, problem + " (" + use + ")");
  }
  void one_of(const std::string& key, const std::string& value,
              std::initializer_list<const char*> choices) const {
    if (std::find(choices.begin(), choices.end(), value) != choices.end()) return;
    std::string valid;
    for (const char* choice : choices)
      valid += (valid.empty() ? "\"" : ", \"") + std::string(choice) + "\"";
    fail(key, "unknown value \"" + value + "\" (valid: " + valid + ")");
  }

 private:
  const std::string& source_;
};

/// "array.i.", the prefix of the keys of element i of an array of tables.
std::string index_path(const char* array, std::size_t i) {
  return std::string(array) + "." + std::to_string(i) + ".";
}

void check_excitation(const ExcitationSpec& e, const std::string& p, const Checker& k) {
  k.require(!e.boundary.empty(), p + "boundary", "must not be empty");
  k.one_of(p + "type", e.type, {"velocity"});
  k.one_of(p + "component", e.component, {"x", "y"});
  k.one_of(p + "waveform", e.waveform, {"cosine", "sine", "burst", "ramp"});
  k.positive(p + "frequency", e.frequency);
  const std::pair<const char*, std::optional<double>> amplitudes[] = {
      {"strain", e.strain},
      {"displacement_amplitude", e.displacement_amplitude},
      {"velocity_amplitude", e.velocity_amplitude}};
  std::vector<std::string> given;
  for (const auto& [key, amplitude] : amplitudes) {
    if (!amplitude) continue;
    k.positive(p + key, *amplitude);
    given.push_back(p + key);
  }
  if (given.size() != 1) {
    const std::string one_of = "give exactly one of " + p + "strain, " + p +
                               "displacement_amplitude, " + p + "velocity_amplitude";
    k.require(!given.empty(), p.substr(0, p.size() - 1), "no amplitude: " + one_of);
    k.fail(given[0], "conflicts with " + given[1] + ": " + one_of);
  }
  k.at_least(p + "cycles", e.cycles, 1);
  k.non_negative(p + "ramp_time", e.ramp_time);
}

void check_crack(const CrackSpec& crack, const std::string& p, const Checker& k) {
  k.name(p + "name", crack.name, NameChars::word, kCrackFileAffix,
         "it names crack_<name>.csv, the report's crack_<name>_harmonics.png and the "
         "boundaries crack:<name>:lower and crack:<name>:upper");
  k.positive(p + "length", crack.length);
  // Beyond a turn the angle only loses digits (and past 5.7e307 degrees,
  // angle * pi overflows to a crack of NaN ends).
  k.require(std::abs(crack.angle) <= 360, p + "angle",
            "must be within [-360, 360] degrees, got " + format_toml_number(crack.angle));
  k.non_negative(p + "aperture", crack.aperture);
  k.non_negative(p + "tip_taper", crack.tip_taper);
}

void check(const Case& c, const Checker& k) {
  k.name("name", c.name, NameChars::folder, 0,
         "it names the output folder out/<name>; the default name is the case file's name "
         "without .toml");

  k.positive("geometry.width", c.geometry.width);
  k.positive("geometry.height", c.geometry.height);
  k.positive("geometry.mesh_size", c.geometry.mesh_size);
  k.require(c.geometry.mesh.empty() || c.geometry.cracks.empty(), "geometry.cracks",
            "cannot be combined with geometry.mesh: an imported mesh names its cracks as "
            "physical curves \"crack:<name>\"");
  std::set<std::string> crack_names;
  for (std::size_t i = 0; i < c.geometry.cracks.size(); ++i) {
    const CrackSpec& crack = c.geometry.cracks[i];
    const std::string p = index_path("geometry.cracks", i);
    check_crack(crack, p, k);
    k.require(crack_names.insert(crack.name).second, p + "name",
              "\"" + crack.name + "\" is the name of an earlier crack");
  }

  const MaterialSpec& m = c.material;
  k.one_of("material.law", m.law, {"munjiza", "linear"});
  k.one_of("material.plane", m.plane, {"stress", "strain"});
  k.positive("material.density", m.density);
  k.positive("material.youngs_modulus", m.youngs_modulus);
  k.require(m.poisson_ratio > -1 && m.poisson_ratio < 0.5, "material.poisson_ratio",
            "must be > -1 and < 0.5, got " + format_toml_number(m.poisson_ratio));
  k.non_negative("material.viscous_damping", m.viscous_damping);
  k.non_negative("material.mass_damping", m.mass_damping);

  k.positive("contact.penalty", c.contact.penalty);
  k.non_negative("contact.friction", c.contact.friction);
  k.at_least("contact.points_per_edge", c.contact.points_per_edge, 1);
  k.require(c.contact.points_per_edge <= kMaxPointsPerEdge, "contact.points_per_edge",
            "must be <= " + std::to_string(kMaxPointsPerEdge) + ", got " +
                std::to_string(c.contact.points_per_edge) +
                " (the points sample the penetration along each contact edge; more than a few "
                "dozen resolve nothing more and cost time and memory)");
  k.one_of("contact.surfaces", c.contact.surfaces, {"cracks", "all"});
  k.non_negative("contact.skin", c.contact.skin);

  for (std::size_t i = 0; i < c.excitation.size(); ++i)
    check_excitation(c.excitation[i], index_path("excitation", i), k);

  for (std::size_t i = 0; i < c.boundary_conditions.size(); ++i) {
    const BoundaryConditionSpec& b = c.boundary_conditions[i];
    const std::string p = index_path("boundary_conditions", i);
    k.require(!b.boundary.empty(), p + "boundary", "must not be empty");
    k.one_of(p + "type", b.type, {"fixed", "roller", "traction"});
    k.one_of(p + "component", b.component, {"x", "y"});
    k.non_negative(p + "ramp_time", b.ramp_time);
  }

  for (std::size_t i = 0; i < c.initial_velocity.size(); ++i) {
    const InitialVelocitySpec& v = c.initial_velocity[i];
    const std::string p = index_path("initial_velocity", i);
    k.require(!v.region.empty(), p + "region", "must not be empty");
    if (const auto& box = v.box)
      k.require((*box)[0] < (*box)[2] && (*box)[1] < (*box)[3], p + "box",
                "must be [xmin, ymin, xmax, ymax] with xmin < xmax and ymin < ymax");
  }

  k.positive("time.duration", c.time.duration);
  if (c.time.dt)
    k.require(*c.time.dt > 0, "time.dt",
              "must be > 0 or \"auto\", got " + format_toml_number(*c.time.dt));
  k.require(c.time.safety > 0 && c.time.safety <= 1, "time.safety",
            "must be > 0 and <= 1, got " + format_toml_number(c.time.safety));

  std::set<std::string> sensor_names;
  for (std::size_t i = 0; i < c.sensors.size(); ++i) {
    const SensorSpec& s = c.sensors[i];
    const std::string p = index_path("sensors", i);
    k.name(p + "name", s.name, NameChars::word, 0, "it prefixes CSV columns");
    k.require(sensor_names.insert(s.name).second, p + "name",
              "\"" + s.name + "\" is the name of an earlier sensor");
    k.at_least(p + "every", s.every, 1);
  }

  k.at_least("monitors.crack_pairs", c.monitors.crack_pairs, 1);
  k.at_least("monitors.every", c.monitors.every, 1);

  k.at_least("output.fields_every", c.output.fields_every, 0);
  k.at_least("output.energy_every", c.output.energy_every, 1);
  k.window("output.fields_window", c.output.fields_window, c.time.duration);
  k.non_negative("output.checkpoint_every", c.output.checkpoint_every);
  k.at_least("limits.max_elements", c.limits.max_elements, 1);
  k.positive("limits.max_output_bytes", c.limits.max_output_bytes);

  // The harmonics' bound by the Nyquist frequency needs the time step, so
  // it is checked when the run is set up (check_analysis, run_analysis.hpp).
  const AnalysisSpec& a = c.analysis;
  k.window("analysis.window", a.window, c.time.duration);
  if (a.fundamental) k.positive("analysis.fundamental", *a.fundamental);
  k.at_least("analysis.harmonics", a.harmonics, 1);
  k.one_of("analysis.taper", a.taper, {"rectangular", "hann"});
}

toml::table parse_toml(const std::string& text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& error) {
    const toml::source_position& at = error.source().begin;
    throw InputError(source + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) +
                     ": " + std::string(error.description()));
  }
}

}  // namespace

Case parse_case(const std::string& text, const std::string& source,
                const std::vector<std::string>& overrides, std::string* resolved) {
  toml::table doc = parse_toml(text, source);
  for (const std::string& assignment : overrides) apply_override(doc, assignment);

  const std::filesystem::path file(source);
  const std::string stem = file.stem().string();
  toml::table out;
  TomlReader reader(doc, out, source);
  Case c = read_tables(reader, stem.empty() ? Case{}.name : stem);
  reader.finish();
  check(c, Checker(source));
  if (c.geometry.mesh.empty()) {
    try {
      check_plate_size(c.geometry);  // what Gmsh cannot mesh, refused before a run starts
    } catch (const InputError& e) {
      throw InputError(source + ": " + e.what());
    }
  }

  c.source = source;
  c.base_dir = file.has_parent_path() ? file.parent_path().string() : ".";
  if (resolved)
    *resolved = "# " + source + " as run by fdem: every key, defaults filled\n" + write_toml(out);
  return c;
}

Case read_case(const std::string& path, const std::vector<std::string>& overrides,
               std::string* resolved) {
  return parse_case(read_input_file(path, "case file", kMaxTomlBytes), path, overrides, resolved);
}

}  // namespace fdem
