// Unit tests of the case-file reader (io/case_reader.cpp and its helpers).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>
#include <vector>

#include "fdem/core/error.hpp"
#include "fdem/io/case.hpp"
#include "fdem/model/case_input.hpp"
#include "fdem/io/key_suggestion.hpp"
#include "fdem/io/toml_writer.hpp"

namespace fdem {
namespace {

const std::string data_dir = FDEM_TEST_DATA;

/// The smallest valid case: only the required key.
const std::string minimal = "[time]\nduration = 1e-3\n";

/// A case with one excitation and one sensor, for overrides.
const std::string plate = R"(
[[excitation]]
strain = 1e-6
[time]
duration = 2e-6
dt = 4e-9
[[sensors]]
name = "s"
position = [2e-3, 4e-3]
)";

Case parse(const std::string& text, const std::vector<std::string>& overrides = {},
           std::string* resolved = nullptr) {
  return parse_case(text, "case.toml", overrides, resolved);
}

/// The message of the InputError that parsing throws, or "" when none.
std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    parse(text, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Every field of each spec, for whole-case comparisons.
auto fields(const GeometrySpec& g) { return std::tie(g.width, g.height, g.mesh_size, g.mesh); }
auto fields(const MaterialSpec& m) {
  return std::tie(m.law, m.plane, m.density, m.youngs_modulus, m.poisson_ratio, m.viscous_damping,
                  m.mass_damping, m.bulk_viscosity, m.shear_viscosity);
}
auto fields(const ExcitationSpec& e) {
  return std::tie(e.boundary, e.type, e.component, e.waveform, e.frequency, e.strain,
                  e.displacement_amplitude, e.velocity_amplitude, e.cycles, e.ramp_time);
}
auto fields(const BoundaryConditionSpec& b) {
  return std::tie(b.boundary, b.type, b.component, b.traction, b.ramp_time);
}
auto fields(const InitialVelocitySpec& v) { return std::tie(v.region, v.box, v.velocity); }
auto fields(const TimeSpec& t) { return std::tie(t.duration, t.dt, t.safety, t.allow_unstable); }
auto fields(const SensorSpec& s) { return std::tie(s.name, s.position, s.every); }
auto fields(const OutputSpec& o) { return std::tie(o.fields_every, o.energy_every); }
auto fields(const BodyForceSpec& b) { return std::tie(b.gravity); }
auto fields(const CrackSpec& k) {
  return std::tie(k.name, k.center, k.length, k.angle, k.aperture, k.tip_taper, k.enabled);
}
auto fields(const ContactSpec& k) {
  return std::tie(k.penalty, k.friction, k.points_per_edge, k.surfaces, k.skin);
}
auto fields(const MonitorSpec& m) { return std::tie(m.crack_pairs, m.every); }
auto fields(const AnalysisSpec& a) {
  return std::tie(a.window, a.fundamental, a.harmonics, a.taper);
}

template <typename Spec>
void expect_same(const std::vector<Spec>& a, const std::vector<Spec>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(fields(a[i]), fields(b[i])) << i;
}

void expect_same(const Case& a, const Case& b) {
  EXPECT_EQ(std::tie(a.name, a.source, a.base_dir), std::tie(b.name, b.source, b.base_dir));
  EXPECT_EQ(fields(a.geometry), fields(b.geometry));
  expect_same(a.geometry.cracks, b.geometry.cracks);
  EXPECT_EQ(fields(a.material), fields(b.material));
  EXPECT_EQ(fields(a.contact), fields(b.contact));
  expect_same(a.excitation, b.excitation);
  expect_same(a.boundary_conditions, b.boundary_conditions);
  expect_same(a.initial_velocity, b.initial_velocity);
  EXPECT_EQ(fields(a.body_force), fields(b.body_force));
  EXPECT_EQ(fields(a.time), fields(b.time));
  expect_same(a.sensors, b.sensors);
  EXPECT_EQ(fields(a.output), fields(b.output));
  EXPECT_EQ(fields(a.monitors), fields(b.monitors));
  EXPECT_EQ(fields(a.analysis), fields(b.analysis));
}

// ---- defaults and a valid file --------------------------------------------

TEST(CaseReader, FillsDefaults) {
  std::string resolved;
  const Case c = parse(minimal + "[[excitation]]\nstrain = 1e-6\n", {}, &resolved);
  Case expected;
  expected.name = "case";  // the stem of "case.toml"
  expected.source = "case.toml";
  expected.base_dir = ".";
  expected.time.duration = 1e-3;
  expected.excitation.emplace_back().strain = 1e-6;
  expected.analysis.window = {0.5e-3, 1e-3};  // the last 50 whole periods: the second half
  expected.analysis.fundamental = 100e3;   // the excitation's frequency
  expect_same(c, expected);
  EXPECT_FALSE(c.time.dt.has_value());

  EXPECT_NE(resolved.find("dt = \"auto\""), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("density = 2600.0"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("[[excitation]]"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("strain = 1e-06"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("cracks = []"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("[contact]\nfriction = 1.0\npenalty = 5e+11"), std::string::npos)
      << resolved;
  EXPECT_NE(resolved.find("surfaces = \"cracks\""), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("[monitors]\ncrack_pairs = 15\nevery = 50"), std::string::npos)
      << resolved;
  // Only the amplitude given is resolved.
  EXPECT_EQ(resolved.find("displacement_amplitude"), std::string::npos) << resolved;
  EXPECT_EQ(resolved.find("velocity_amplitude"), std::string::npos) << resolved;
}

TEST(CaseReader, AnalysisDefaultsFollowTheRunAndTheDrive) {
  std::string resolved;
  const Case c = parse(minimal + "[[excitation]]\nstrain = 1e-6\nfrequency = 50e3\n",
                       {"time.duration=2e-3"}, &resolved);
  // The window: the second half of the 2 ms run, 50 whole periods of 50 kHz
  // (default_analysis_window); the Hann taper.
  EXPECT_EQ(c.analysis.window, (std::array<double, 2>{1e-3, 2e-3}));
  EXPECT_TRUE(c.analysis.window_default);
  EXPECT_EQ(c.analysis.fundamental, 50e3);
  EXPECT_EQ(c.analysis.harmonics, 5);
  EXPECT_EQ(c.analysis.taper, "hann");
  EXPECT_NE(resolved.find("[analysis]\nfundamental = 50000.0\nharmonics = 5\n"
                          "taper = \"hann\"\nwindow = [0.001, 0.002]"),
            std::string::npos)
      << resolved;
  // No excitation: no fundamental (spectra, no harmonics), and none resolved.
  const Case free = parse(minimal, {}, &resolved);
  EXPECT_FALSE(free.analysis.fundamental.has_value());
  EXPECT_EQ(resolved.find("fundamental"), std::string::npos) << resolved;
  const Case given = parse(minimal + R"(
[analysis]
window = [2e-4, 6e-4]
fundamental = 1e5
harmonics = 3
taper = "hann"
)");
  EXPECT_EQ(fields(given.analysis),
            fields(AnalysisSpec{{2e-4, 6e-4}, false, 1e5, 3, "hann", std::nullopt}));
  EXPECT_FALSE(given.analysis.window_default);
}

TEST(CaseReader, CrackDefaultsAreThePapersHorizontalCrack) {
  const Case c = parse(minimal + "[[geometry.cracks]]\n");
  ASSERT_EQ(c.geometry.cracks.size(), 1u);
  const CrackSpec& k = c.geometry.cracks[0];
  EXPECT_EQ(fields(k), fields(CrackSpec{}));
  // SPEC 2: centred in the 25 x 50 mm plate, length 2W/3, tapers of ~1 mm.
  EXPECT_EQ(k.name, "crack");
  EXPECT_EQ(k.center, (std::array<double, 2>{12.5e-3, 25e-3}));
  EXPECT_EQ(k.length, 16.6667e-3);
  EXPECT_EQ(k.angle, 0.0);
  EXPECT_EQ(k.aperture, 0.0);
  EXPECT_EQ(k.tip_taper, 1e-3);
  EXPECT_TRUE(k.enabled);
  EXPECT_TRUE(parse(minimal).geometry.cracks.empty());
}

TEST(CaseReader, ReadsCracksContactAndMonitors) {
  const Case c = parse(minimal + R"(
[[geometry.cracks]]
name = "inclined-30"
center = [10e-3, 20e-3]
length = 5e-3
angle = 30
aperture = 5e-8
tip_taper = 0.5e-3
enabled = false
[[geometry.cracks]]
name = "second_one"
[contact]
penalty = 1e12
friction = 0
points_per_edge = 1
surfaces = "all"
skin = 1e-5
[monitors]
crack_pairs = 1
every = 7
)");
  ASSERT_EQ(c.geometry.cracks.size(), 2u);
  const CrackSpec& k = c.geometry.cracks[0];
  EXPECT_EQ(fields(k), std::make_tuple("inclined-30", std::array<double, 2>{10e-3, 20e-3}, 5e-3,
                                       30.0, 5e-8, 0.5e-3, false));
  EXPECT_EQ(c.geometry.cracks[1].name, "second_one");
  EXPECT_EQ(c.geometry.cracks[1].length, CrackSpec{}.length);
  EXPECT_EQ(fields(c.contact), std::make_tuple(1e12, 0.0, 1, "all", 1e-5));
  EXPECT_EQ(fields(c.monitors), std::make_tuple(1, 7));
}

TEST(CaseReader, ReadsSmallPlate) {
  const std::string path = data_dir + "/small_plate.toml";
  const Case c = read_case(path, {}, nullptr);
  EXPECT_EQ(c.name, "small_plate");
  EXPECT_EQ(c.source, path);
  EXPECT_EQ(c.base_dir, data_dir);
  EXPECT_EQ(c.geometry.width, 4e-3);
  EXPECT_EQ(c.geometry.height, 8e-3);
  EXPECT_EQ(c.geometry.mesh_size, 1e-3);
  ASSERT_EQ(c.excitation.size(), 1u);
  EXPECT_EQ(c.excitation[0].frequency, 100e3);
  EXPECT_EQ(c.excitation[0].strain, 1e-6);
  EXPECT_EQ(c.time.duration, 2e-6);
  EXPECT_FALSE(c.time.dt.has_value());
  ASSERT_EQ(c.sensors.size(), 1u);
  EXPECT_EQ(c.sensors[0].name, "s");
  EXPECT_EQ(c.sensors[0].position, (std::array<double, 2>{2e-3, 4e-3}));
  EXPECT_EQ(c.sensors[0].every, 10);
}

TEST(CaseReader, NameDefaultsToFileStem) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("fdem_case_reader_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "my_plate.toml").string();
  std::ofstream(path) << minimal;
  const Case c = read_case(path, {}, nullptr);
  EXPECT_EQ(c.name, "my_plate");
  EXPECT_EQ(c.source, path);
  EXPECT_EQ(c.base_dir, dir.string());
  EXPECT_EQ(read_case(path, {"name=\"other\""}, nullptr).name, "other");
  std::filesystem::remove_all(dir);
}

TEST(CaseReader, MissingFileNamesIt) {
  try {
    read_case("/nonexistent/plate.toml", {}, nullptr);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/plate.toml"), std::string::npos);
  }
}

TEST(CaseReader, ParseErrorGivesLineAndColumn) {
  EXPECT_EQ(error_of("[time]\nduration = \n").rfind("case.toml:2:", 0), 0u)
      << error_of("[time]\nduration = \n");
}

TEST(CaseReader, IntegersAreNumbersAndIntegralFloatsAreIntegers) {
  const Case c = parse(minimal + "[material]\ndensity = 2600\n[output]\nenergy_every = 20.0\n");
  EXPECT_EQ(c.material.density, 2600.0);
  EXPECT_EQ(c.output.energy_every, 20);
}

// ---- bad values -------------------------------------------------------------

struct BadSnippet {
  std::string label;
  std::string toml;      ///< appended to `minimal` unless it defines [time] itself
  std::string expected;  ///< must appear in the message (the key path)
};

class BadCase : public ::testing::TestWithParam<BadSnippet> {};

TEST_P(BadCase, NamesTheKey) {
  const BadSnippet& bad = GetParam();
  const bool own_time = bad.toml.find("[time]") != std::string::npos;
  const std::string message = error_of(own_time ? bad.toml : minimal + bad.toml);
  ASSERT_FALSE(message.empty()) << "accepted:\n" << bad.toml;
  EXPECT_NE(message.find(bad.expected), std::string::npos) << message;
  EXPECT_EQ(message.rfind("case.toml", 0), 0u) << message;
}

const std::string excitation = "[[excitation]]\nstrain = 1e-6\n";

INSTANTIATE_TEST_SUITE_P(
    CaseReader, BadCase,
    ::testing::Values(
        BadSnippet{"density_string", "[material]\ndensity = \"heavy\"\n",
                   "material.density: expected a finite number, got string"},
        BadSnippet{"density_negative", "[material]\ndensity = -1.0\n", "material.density"},
        BadSnippet{"density_nan", "[material]\ndensity = nan\n", "material.density"},
        BadSnippet{"youngs_zero", "[material]\nyoungs_modulus = 0\n", "material.youngs_modulus"},
        BadSnippet{"bulk_viscosity_negative", "[material]\nbulk_viscosity = -1.0\n",
                   "material.bulk_viscosity: must be finite and >= 0"},
        BadSnippet{"shear_viscosity_negative", "[material]\nshear_viscosity = -1e-9\n",
                   "material.shear_viscosity: must be finite and >= 0"},
        BadSnippet{"shear_viscosity_inf", "[material]\nshear_viscosity = inf\n",
                   "material.shear_viscosity"},
        BadSnippet{"poisson_half", "[material]\npoisson_ratio = 0.5\n", "material.poisson_ratio"},
        BadSnippet{"poisson_minus_one", "[material]\npoisson_ratio = -1\n",
                   "material.poisson_ratio"},
        BadSnippet{"viscous_negative", "[material]\nviscous_damping = -1e-3\n",
                   "material.viscous_damping"},
        BadSnippet{"mass_negative", "[material]\nmass_damping = -1\n", "material.mass_damping"},
        BadSnippet{"law", "[material]\nlaw = \"hookean\"\n",
                   "material.law: unknown value \"hookean\" (valid: \"munjiza\", \"linear\")"},
        BadSnippet{"plane", "[material]\nplane = \"shell\"\n", "material.plane"},
        BadSnippet{"width", "[geometry]\nwidth = 0\n", "geometry.width"},
        BadSnippet{"height", "[geometry]\nheight = -1e-3\n", "geometry.height"},
        BadSnippet{"mesh_size", "[geometry]\nmesh_size = 0.0\n", "geometry.mesh_size"},
        BadSnippet{"mesh_not_string", "[geometry]\nmesh = 3\n", "geometry.mesh"},
        BadSnippet{"no_duration", "[time]\ndt = 4e-9\n", "time.duration"},
        BadSnippet{"duration_zero", "[time]\nduration = 0\n", "time.duration"},
        BadSnippet{"dt_negative", "[time]\nduration = 1e-3\ndt = -1\n", "time.dt"},
        BadSnippet{"dt_word", "[time]\nduration = 1e-3\ndt = \"fast\"\n",
                   "time.dt: expected a number or \"auto\""},
        BadSnippet{"safety_zero", "[time]\nduration = 1e-3\nsafety = 0\n", "time.safety"},
        BadSnippet{"safety_big", "[time]\nduration = 1e-3\nsafety = 1.5\n", "time.safety"},
        BadSnippet{"allow_unstable", "[time]\nduration = 1e-3\nallow_unstable = 1\n",
                   "time.allow_unstable"},
        BadSnippet{"excitation_type", excitation + "type = \"force\"\n", "excitation.0.type"},
        BadSnippet{"component", excitation + "component = \"z\"\n",
                   "excitation.0.component: unknown value \"z\" (valid: \"x\", \"y\")"},
        BadSnippet{"waveform", excitation + "waveform = \"square\"\n",
                   "excitation.0.waveform: unknown value \"square\" (valid: \"cosine\", "
                   "\"sine\", \"burst\", \"ramp\", \"chirp\", \"table\")"},
        BadSnippet{"traction_amplitude", excitation + "type = \"traction\"\n",
                   "excitation.0.strain: applies to type = \"velocity\""},
        BadSnippet{"stress_on_velocity", excitation + "stress_amplitude = 1e5\n",
                   "excitation.0.stress_amplitude: applies to type = \"traction\""},
        BadSnippet{"traction_component", excitation +
                       "type = \"traction\"\ncomponent = \"z\"\n",
                   "excitation.0.component: unknown value \"z\" (valid: \"x\", \"y\", "
                   "\"normal\", \"tangential\")"},
        BadSnippet{"ramp_cycles_burst", excitation + "waveform = \"burst\"\nramp_cycles = 2\n",
                   "excitation.0.ramp_cycles: applies to waveform = \"cosine\" or \"sine\""},
        BadSnippet{"ramp_cycles_zero", excitation + "ramp_cycles = 0\n",
                   "excitation.0.ramp_cycles: must be >= 1"},
        BadSnippet{"chirp_time_missing",
                   excitation + "waveform = \"chirp\"\nfrequency_end = 2e5\n",
                   "excitation.0.chirp_time: is required by waveform = \"chirp\""},
        BadSnippet{"frequency_end_on_cosine", excitation + "frequency_end = 2e5\n",
                   "excitation.0.frequency_end: applies to waveform = \"chirp\" only"},
        BadSnippet{"table_missing_key", excitation + "waveform = \"table\"\n",
                   "excitation.0.table: is required by waveform = \"table\""},
        BadSnippet{"start_negative", excitation + "start = -1e-6\n",
                   "excitation.0.start: must be >= 0"},
        BadSnippet{"excitation_box", excitation + "box = [1, 0, 0, 1]\n",
                   "excitation.0.box: must be [xmin, ymin, xmax, ymax]"},
        BadSnippet{"absorbing_twice",
                   "[[boundary_conditions]]\nboundary = \"left\"\ntype = \"absorbing\"\n"
                   "[[boundary_conditions]]\nboundary = \"left\"\ntype = \"absorbing\"\n",
                   "boundary_conditions.1.boundary: \"left\" is absorbing already"},
        BadSnippet{"frequency", excitation + "frequency = 0\n", "excitation.0.frequency"},
        BadSnippet{"two_amplitudes", excitation + "velocity_amplitude = 1e-3\n",
                   "excitation.0.strain: conflicts with excitation.0.velocity_amplitude"},
        BadSnippet{"no_amplitude", "[[excitation]]\nfrequency = 1e5\n",
                   "excitation.0: no amplitude: give exactly one of excitation.0.strain, "
                   "excitation.0.displacement_amplitude, excitation.0.velocity_amplitude"},
        BadSnippet{"amplitude_negative", "[[excitation]]\ndisplacement_amplitude = -1e-9\n",
                   "excitation.0.displacement_amplitude"},
        BadSnippet{"second_excitation", excitation + excitation + "waveform = \"saw\"\n",
                   "excitation.1.waveform"},
        BadSnippet{"cycles_zero", excitation + "cycles = 0\n", "excitation.0.cycles"},
        BadSnippet{"cycles_fraction", excitation + "cycles = 2.5\n",
                   "excitation.0.cycles: expected an integer, got float"},
        BadSnippet{"ramp_negative", excitation + "ramp_time = -1e-6\n", "excitation.0.ramp_time"},
        BadSnippet{"excitation_boundary", excitation + "boundary = \"\"\n",
                   "excitation.0.boundary"},
        BadSnippet{"excitation_table", "[excitation]\nstrain = 1e-6\n",
                   "excitation: expected an array of tables"},
        BadSnippet{"bc_type", "[[boundary_conditions]]\nboundary = \"top\"\ntype = \"hinge\"\n",
                   "boundary_conditions.0.type: unknown value \"hinge\" (valid: \"fixed\", "
                   "\"roller\", \"traction\", \"absorbing\")"},
        BadSnippet{"bc_no_boundary", "[[boundary_conditions]]\ntype = \"fixed\"\n",
                   "missing key 'boundary_conditions.0.boundary'"},
        BadSnippet{"bc_empty_boundary",
                   "[[boundary_conditions]]\nboundary = \"\"\ntype = \"fixed\"\n",
                   "boundary_conditions.0.boundary"},
        BadSnippet{
            "bc_component",
            "[[boundary_conditions]]\nboundary = \"top\"\ntype = \"roller\"\ncomponent = \"xy\"\n",
            "boundary_conditions.0.component"},
        BadSnippet{
            "traction_size",
            "[[boundary_conditions]]\nboundary = \"top\"\ntype = \"traction\"\ntraction = [1e6]\n",
            "boundary_conditions.0.traction: expected an array of 2 numbers"},
        BadSnippet{
            "bc_ramp",
            "[[boundary_conditions]]\nboundary = \"top\"\ntype = \"fixed\"\nramp_time = -1\n",
            "boundary_conditions.0.ramp_time"},
        BadSnippet{"box_order", "[[initial_velocity]]\nbox = [1e-3, 0, 0, 1e-3]\n",
                   "initial_velocity.0.box"},
        BadSnippet{"box_size", "[[initial_velocity]]\nbox = [0, 0, 1e-3]\n",
                   "initial_velocity.0.box: expected an array of 4 numbers"},
        BadSnippet{"velocity_strings", "[[initial_velocity]]\nvelocity = [\"1\", \"2\"]\n",
                   "initial_velocity.0.velocity"},
        BadSnippet{"region_empty", "[[initial_velocity]]\nregion = \"\"\n",
                   "initial_velocity.0.region"},
        BadSnippet{"gravity", "[body_force]\ngravity = \"down\"\n", "body_force.gravity"},
        BadSnippet{"sensor_no_name", "[[sensors]]\nposition = [0, 0]\n",
                   "missing key 'sensors.0.name'"},
        BadSnippet{"sensor_dot", "[[sensors]]\nname = \"a.b\"\n", "sensors.0.name"},
        BadSnippet{"sensor_empty", "[[sensors]]\nname = \"\"\n", "sensors.0.name"},
        BadSnippet{"sensor_twice", "[[sensors]]\nname = \"a\"\n[[sensors]]\nname = \"a\"\n",
                   "sensors.1.name"},
        BadSnippet{"sensor_every", "[[sensors]]\nname = \"a\"\nevery = 0\n", "sensors.0.every"},
        BadSnippet{"fields_every", "[output]\nfields_every = -1\n", "output.fields_every"},
        BadSnippet{"fields_times_number", "[output]\nfields_times = 1e-6\n",
                   "output.fields_times: expected an array of numbers"},
        BadSnippet{"fields_times_text", "[output]\nfields_times = [\"a\"]\n",
                   "output.fields_times"},
        BadSnippet{"fields_times_empty", "[output]\nfields_times = []\n",
                   "output.fields_times: must list at least one time"},
        BadSnippet{"fields_times_and_period",
                   "[output]\nfields_times = [0.0]\nfields_period = 1e-6\n",
                   "output.fields_times: give output.fields_times or output.fields_period"},
        BadSnippet{"fields_period_and_every", "[output]\nfields_period = 1e-6\nfields_every = 5\n",
                   "output.fields_period: give output.fields_every"},
        BadSnippet{"energy_every", "[output]\nenergy_every = 0\n", "output.energy_every"},
        BadSnippet{"energy_every_huge", "[output]\nenergy_every = 99999999999\n",
                   "output.energy_every"},
        BadSnippet{"crack_table", "[geometry]\ncracks = 1\n",
                   "geometry.cracks: expected an array of tables ([[geometry.cracks]])"},
        BadSnippet{"crack_length", "[[geometry.cracks]]\nlength = 0\n",
                   "geometry.cracks.0.length: must be > 0, got 0.0"},
        BadSnippet{"crack_aperture", "[[geometry.cracks]]\naperture = -1e-9\n",
                   "geometry.cracks.0.aperture: must be >= 0, got -1e-09"},
        BadSnippet{"crack_taper", "[[geometry.cracks]]\ntip_taper = -1e-3\n",
                   "geometry.cracks.0.tip_taper: must be >= 0"},
        BadSnippet{"crack_center", "[[geometry.cracks]]\ncenter = [1e-3]\n",
                   "geometry.cracks.0.center: expected an array of 2 numbers"},
        BadSnippet{"crack_angle", "[[geometry.cracks]]\nangle = \"flat\"\n",
                   "geometry.cracks.0.angle: expected a finite number"},
        BadSnippet{"crack_angle_huge", "[[geometry.cracks]]\nangle = 1e308\n",
                   "geometry.cracks.0.angle: must be within [-360, 360] degrees, got 1e+308"},
        BadSnippet{"crack_angle_turn", "[[geometry.cracks]]\nangle = -360.5\n",
                   "geometry.cracks.0.angle: must be within [-360, 360] degrees"},
        BadSnippet{"crack_enabled", "[[geometry.cracks]]\nenabled = 0\n",
                   "geometry.cracks.0.enabled: expected a boolean"},
        BadSnippet{"crack_name", "[[geometry.cracks]]\nname = \"a:b\"\n",
                   "geometry.cracks.0.name: \"a:b\" must be letters, digits"},
        BadSnippet{"crack_name_empty", "[[geometry.cracks]]\nname = \"\"\n",
                   "geometry.cracks.0.name"},
        BadSnippet{"crack_twice", "[[geometry.cracks]]\n[[geometry.cracks]]\n",
                   "geometry.cracks.1.name: \"crack\" is the name of an earlier crack"},
        BadSnippet{"crack_and_mesh", "[geometry]\nmesh = \"part.msh\"\n[[geometry.cracks]]\n",
                   "geometry.cracks: cannot be combined with geometry.mesh"},
        BadSnippet{"penalty", "[contact]\npenalty = 0\n", "contact.penalty: must be > 0"},
        BadSnippet{"friction", "[contact]\nfriction = -0.1\n", "contact.friction: must be >= 0"},
        BadSnippet{"points_per_edge", "[contact]\npoints_per_edge = 0\n",
                   "contact.points_per_edge: must be >= 1, got 0"},
        BadSnippet{"points_per_edge_65", "[contact]\npoints_per_edge = 65\n",
                   "contact.points_per_edge: must be <= 64, got 65"},
        BadSnippet{"points_per_edge_huge", "[contact]\npoints_per_edge = 2147483647\n",
                   "contact.points_per_edge: must be <= 64, got 2147483647"},
        BadSnippet{"surfaces", "[contact]\nsurfaces = \"faces\"\n",
                   "contact.surfaces: unknown value \"faces\" (valid: \"cracks\", \"all\")"},
        BadSnippet{"skin", "[contact]\nskin = -1e-6\n", "contact.skin: must be >= 0"},
        BadSnippet{"crack_pairs", "[monitors]\ncrack_pairs = 0\n",
                   "monitors.crack_pairs: must be >= 1, got 0"},
        BadSnippet{"monitors_every", "[monitors]\nevery = 0\n", "monitors.every: must be >= 1"},
        BadSnippet{"window_order", "[analysis]\nwindow = [5e-4, 1e-4]\n",
                   "analysis.window: must be [t0, t1] with 0 <= t0 < t1 <= time.duration = "
                   "0.001, got [5e-04, 1e-04]"},
        BadSnippet{"window_empty", "[analysis]\nwindow = [5e-4, 5e-4]\n", "analysis.window"},
        BadSnippet{"window_after_run", "[analysis]\nwindow = [0, 2e-3]\n", "analysis.window"},
        BadSnippet{"window_negative", "[analysis]\nwindow = [-1e-4, 1e-4]\n", "analysis.window"},
        BadSnippet{"window_size", "[analysis]\nwindow = [0]\n",
                   "analysis.window: expected an array of 2 numbers"},
        BadSnippet{"fundamental", "[analysis]\nfundamental = 0\n",
                   "analysis.fundamental: must be > 0"},
        BadSnippet{"harmonics", "[analysis]\nharmonics = 0\n",
                   "analysis.harmonics: must be >= 1, got 0"},
        BadSnippet{"taper", "[analysis]\ntaper = \"hamming\"\n",
                   "analysis.taper: unknown value \"hamming\" (valid: \"rectangular\", \"hann\")"},
        // A top-level key comes before [time]: the snippet gives its own.
        BadSnippet{"name_path", "name = \"../up\"\n" + minimal,
                   "case.toml: name: \"../up\" must be letters, digits"},
        BadSnippet{"name_space", "name = \"my case\"\n" + minimal, "case.toml: name: \"my case\""},
        BadSnippet{"name_dots", "name = \"..\"\n" + minimal, "case.toml: name: \"..\" must be"},
        BadSnippet{"name_long", "name = \"" + std::string(256, 'c') + "\"\n" + minimal,
                   "case.toml: name: is 256 bytes long, more than 255 (it names the output "
                   "folder"},
        BadSnippet{"crack_name_long",
                   "[[geometry.cracks]]\nname = \"" + std::string(236, 'k') + "\"\n",
                   "geometry.cracks.0.name: is 236 bytes long, more than 235 (it names "
                   "crack_<name>.csv, the report's crack_<name>_harmonics.png"},
        BadSnippet{"sensor_name_long", "[[sensors]]\nname = \"" + std::string(256, 's') + "\"\n",
                   "sensors.0.name: is 256 bytes long, more than 255"}),
    [](const ::testing::TestParamInfo<BadSnippet>& info) { return info.param.label; });

// 64 target points per edge are the most (kMaxPointsPerEdge).
TEST(CaseReader, SixtyFourPointsPerEdgeAreTheMost) {
  EXPECT_EQ(parse(minimal, {"contact.points_per_edge=64"}).contact.points_per_edge, 64);
}

// The longest names whose files can be made: out/<name>, and crack_<name>.csv
// up to the report's crack_<name>_harmonics.png, 255 bytes.
TEST(CaseReader, NamesAsLongAsAFileNameHolds) {
  const Case c = parse("name = \"" + std::string(255, 'c') + "\"\n" + minimal +
                       "[[geometry.cracks]]\nname = \"" + std::string(235, 'k') +
                       "\"\n[[sensors]]\nname = \"" + std::string(255, 's') + "\"\n");
  EXPECT_EQ(c.name.size(), 255u);
  EXPECT_EQ(("crack_" + c.geometry.cracks[0].name + "_harmonics.png").size(), 255u);
  EXPECT_EQ(c.sensors[0].name.size(), 255u);
}

// ---- unknown keys ------------------------------------------------------------

TEST(CaseReader, UnknownKeySuggestsNearest) {
  EXPECT_NE(error_of(minimal + "[material]\ndensty = 2600.0\n")
                .find("unknown key 'material.densty' (did you mean 'material.density'?)"),
            std::string::npos);
  // Reported even though [time], and so the required duration, is missing.
  EXPECT_NE(error_of("[tme]\nduration = 1e-3\n").find("unknown key 'tme' (did you mean 'time'?)"),
            std::string::npos)
      << error_of("[tme]\nduration = 1e-3\n");
  EXPECT_NE(error_of(plate + "[[sensors]]\nname = \"t\"\npositon = [0, 0]\n")
                .find("unknown key 'sensors.1.positon' (did you mean 'sensors.1.position'?)"),
            std::string::npos);
  EXPECT_NE(error_of(minimal + "[[geometry.cracks]]\naperure = 0\n")
                .find("unknown key 'geometry.cracks.0.aperure' (did you mean "
                      "'geometry.cracks.0.aperture'?)"),
            std::string::npos);
  EXPECT_NE(
      error_of(minimal + "[contact]\npenalt = 1e12\n").find("did you mean 'contact.penalty'?"),
      std::string::npos);
  EXPECT_NE(error_of(minimal + "[monitor]\nevery = 5\n").find("did you mean 'monitors'?"),
            std::string::npos);
  // An unknown amplitude is reported as unknown, not as a missing amplitude.
  EXPECT_NE(error_of(minimal + "[[excitation]]\nstrian = 1e-6\n")
                .find("did you mean 'excitation.0.strain'?"),
            std::string::npos);
}

TEST(CaseReader, UnknownKeyFarFromAllListsValidKeys) {
  const std::string message = error_of(minimal + "[solver]\nthreads = 2\n");
  EXPECT_NE(message.find("unknown key 'solver' (valid keys here: name, geometry, material"),
            std::string::npos)
      << message;
  EXPECT_EQ(message.rfind("case.toml:3:", 0), 0u) << message;  // where the key is
}

TEST(KeySuggestion, EditDistance) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("density", "density"), 0u);
  EXPECT_EQ(nearest_key("tme", {"name", "time", "output"}), "time");
  EXPECT_EQ(nearest_key("contact", {"name", "time", "output"}), std::nullopt);
}

// ---- overrides ----------------------------------------------------------------

TEST(CaseReader, OverrideScalar) {
  const Case c = parse(plate, {"material.density=3000", "time.duration = 1e-3"});
  EXPECT_EQ(c.material.density, 3000.0);
  EXPECT_EQ(c.time.duration, 1e-3);
}

TEST(CaseReader, OverridesApplyInOrder) {
  EXPECT_EQ(parse(plate, {"material.density=3000", "material.density=2000"}).material.density,
            2000.0);
}

TEST(CaseReader, OverrideArrayElements) {
  const Case c = parse(plate, {"excitation.0.strain=2e-6", "sensors.0.position=[1e-3,2e-3]"});
  EXPECT_EQ(c.excitation[0].strain, 2e-6);
  EXPECT_EQ(c.sensors[0].position, (std::array<double, 2>{1e-3, 2e-3}));
  EXPECT_EQ(parse(plate, {"sensors.0.position.1=5e-3"}).sensors[0].position[1], 5e-3);
}

TEST(CaseReader, OverrideNewKeysAndTables) {
  const Case c = parse(plate, {"material.viscous_damping=0.5", "body_force.gravity=[0, -9.81]"});
  EXPECT_EQ(c.material.viscous_damping, 0.5);
  EXPECT_EQ(c.body_force.gravity, (std::array<double, 2>{0.0, -9.81}));
  // An index one past the end appends; a missing array is created.
  const Case more = parse(plate, {"sensors.1.name=\"t\"", "boundary_conditions.0.boundary=\"top\"",
                                  "boundary_conditions.0.type=\"fixed\""});
  ASSERT_EQ(more.sensors.size(), 2u);
  EXPECT_EQ(more.sensors[1].name, "t");
  ASSERT_EQ(more.boundary_conditions.size(), 1u);
  EXPECT_EQ(more.boundary_conditions[0].type, "fixed");
}

TEST(CaseReader, OverrideCrackKeys) {
  const std::string cracked =
      plate + "[[geometry.cracks]]\naperture = 5e-8\ncenter = [12.5e-3, 25e-3]\n";
  EXPECT_EQ(parse(cracked).geometry.cracks[0].aperture, 5e-8);
  const Case closed = parse(cracked, {"geometry.cracks.0.aperture=0"});
  EXPECT_EQ(closed.geometry.cracks[0].aperture, 0.0);
  EXPECT_FALSE(parse(cracked, {"geometry.cracks.0.enabled=false"}).geometry.cracks[0].enabled);
  EXPECT_EQ(parse(cracked, {"geometry.cracks.0.center.1=20e-3"}).geometry.cracks[0].center[1],
            20e-3);
  // A crack added to a case without one, with the defaults for its other keys.
  const Case added = parse(plate, {"geometry.cracks.0.angle=30"});
  ASSERT_EQ(added.geometry.cracks.size(), 1u);
  EXPECT_EQ(added.geometry.cracks[0].angle, 30.0);
  EXPECT_EQ(added.geometry.cracks[0].length, CrackSpec{}.length);
  EXPECT_NE(error_of(cracked, {"geometry.cracks.0.aperture=-1e-8"})
                .find("geometry.cracks.0.aperture: must be >= 0"),
            std::string::npos);
}

TEST(CaseReader, OverrideStringValue) {
  EXPECT_EQ(parse(plate).time.dt, 4e-9);
  EXPECT_FALSE(parse(plate, {"time.dt=\"auto\""}).time.dt.has_value());
  // As the shell passes --set time.dt="auto": a bare word is a string.
  EXPECT_FALSE(parse(plate, {"time.dt=auto"}).time.dt.has_value());
  EXPECT_EQ(parse(plate, {"material.law=linear"}).material.law, "linear");
}

TEST(CaseReader, OverrideGivingASecondAmplitudeNamesBoth) {
  const std::string message = error_of(plate, {"excitation.0.velocity_amplitude=1e-3"});
  EXPECT_NE(message.find("excitation.0.strain: conflicts with excitation.0.velocity_amplitude"),
            std::string::npos)
      << message;
}

TEST(CaseReader, OverrideOfWrongTypeNamesTheKey) {
  EXPECT_NE(error_of(plate, {"excitation.0.strain=tiny"})
                .find("case.toml: excitation.0.strain: expected a finite number, got string"),
            std::string::npos);
}

class BadOverride : public ::testing::TestWithParam<std::string> {};

TEST_P(BadOverride, NamesTheOverride) {
  const std::string message = error_of(plate, {GetParam()});
  EXPECT_EQ(message.rfind("--set '" + GetParam() + "': ", 0), 0u) << message;
}

INSTANTIATE_TEST_SUITE_P(CaseReader, BadOverride,
                         ::testing::Values("material.density", "=1", " = 1", "material..density=1",
                                           "material.density.=1",
                                           "material.density=", "material.density=[1,",
                                           "material.density=1e-6x", "material.density=1\nlaw = 2",
                                           "sensors.2.every=1", "sensors.first.every=1",
                                           "sensors.0.name.x=1", "excitation.0.strain.2=1"));

// ---- resolved TOML --------------------------------------------------------------

// The split viscosities are optional: absent, nothing is resolved (so a case
// without them keeps its case.resolved.toml byte for byte); given, they are.
TEST(CaseReader, ViscositySplitIsResolvedOnlyWhenGiven) {
  std::string resolved;
  const Case absent = parse(minimal, {}, &resolved);
  EXPECT_FALSE(absent.material.bulk_viscosity.has_value());
  EXPECT_FALSE(absent.material.shear_viscosity.has_value());
  EXPECT_EQ(resolved.find("viscosity"), std::string::npos) << resolved;
  const Case given =
      parse(minimal, {"material.bulk_viscosity=0", "material.shear_viscosity=3e3"}, &resolved);
  EXPECT_EQ(given.material.bulk_viscosity, 0.0);
  EXPECT_EQ(given.material.shear_viscosity, 3e3);
  EXPECT_NE(resolved.find("bulk_viscosity = 0.0\n"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("shear_viscosity = 3000.0\n"), std::string::npos) << resolved;
}

TEST(CaseReader, ResolvedRoundTripsExactly) {
  // Every key given, with values whose decimal forms are awkward.
  const std::string text = R"(
name = "trip"
[geometry]
mesh = "part.msh"
[material]
law = "linear"
plane = "strain"
density = 2600
poisson_ratio = 0.30000000000000004
viscous_damping = 0.3333333333333333
[[excitation]]
strain = 1e-6
[[excitation]]
boundary = "top"
component = "x"
waveform = "burst"
cycles = 3
displacement_amplitude = 16.6667e-3
[[excitation]]
waveform = "ramp"
velocity_amplitude = 1.2345678901234567e-5
ramp_time = 1e-5
[[boundary_conditions]]
boundary = "left"
type = "traction"
traction = [1e6, -2.5e5]
ramp_time = 1e-6
[[initial_velocity]]
region = "plate"
box = [0, 1e-3, 2e-3, 3e-3]
velocity = [0.1, -0.2]
[body_force]
gravity = [0, -9.81]
[time]
duration = 2e-6
dt = 4e-9
[[sensors]]
name = "s"
position = [2e-3, 4e-3]
[[sensors]]
name = "t-2"
every = 7
[output]
fields_every = 100
energy_every = 10
)";
  std::string first;
  const Case a = parse(text, {"time.allow_unstable=true"}, &first);
  std::string second;
  const Case b = parse(first, {}, &second);
  expect_same(a, b);
  EXPECT_EQ(first, second);
  EXPECT_EQ(b.material.poisson_ratio, 0.30000000000000004);
  EXPECT_EQ(b.material.viscous_damping, 1.0 / 3.0);
  EXPECT_EQ(b.excitation[1].displacement_amplitude, 16.6667e-3);
  EXPECT_TRUE(b.time.allow_unstable);
  EXPECT_NE(first.find("strain = 1e-06\n"), std::string::npos) << first;  // shortest exact form

  // And with dt = "auto" and no arrays of tables.
  std::string auto_first;
  const Case c = parse(minimal, {}, &auto_first);
  expect_same(c, parse(auto_first));
}

TEST(CaseReader, ResolvedRoundTripsCracksContactAndMonitors) {
  const std::string text = minimal + R"(
[[geometry.cracks]]
name = "a"
center = [1e-3, 2e-3]
length = 0.3333333333333333e-3
angle = -30
aperture = 5e-11
tip_taper = 0
enabled = false
[[geometry.cracks]]
name = "b"
[contact]
surfaces = "all"
skin = 1e-6
[monitors]
crack_pairs = 3
)";
  std::string first;
  const Case a = parse(text, {}, &first);
  std::string second;
  const Case b = parse(first, {}, &second);
  expect_same(a, b);
  EXPECT_EQ(first, second);
  EXPECT_EQ(b.geometry.cracks[0].length, 0.3333333333333333e-3);
  EXPECT_FALSE(b.geometry.cracks[0].enabled);
  EXPECT_NE(first.find("[[geometry.cracks]]"), std::string::npos) << first;
}

TEST(TomlWriter, FormatsNumbersShortestAndExact) {
  EXPECT_EQ(format_toml_number(2600.0), "2600.0");
  EXPECT_EQ(format_toml_number(-3.0), "-3.0");
  EXPECT_EQ(format_toml_number(1e-6), "1e-06");
  EXPECT_EQ(format_toml_number(0.48e-3), "0.00048");
  EXPECT_EQ(format_toml_number(10e9), "1e+10");
  for (double v : {0.1, 1.0 / 3.0, 2.0 / 3.0 * 1e-7, 6.02214076e23, std::nextafter(1.0, 2.0)}) {
    const Case c = parse("[material]\ndensity = " + format_toml_number(v) + "\n" + minimal);
    EXPECT_EQ(c.material.density, v) << format_toml_number(v);
  }
}

TEST(CaseReader, DocumentedExampleIsValid) {
  // The first ```toml block of docs/case-file.md: the paper's intact plate.
  std::ifstream doc(data_dir + "/../../docs/case-file.md");
  ASSERT_TRUE(doc);
  std::string line, example;
  while (std::getline(doc, line) && line != "```toml") {
  }
  while (std::getline(doc, line) && line != "```") example += line + "\n";
  const Case c = parse(example);
  EXPECT_EQ(c.name, "intact_plate");
  EXPECT_EQ(c.geometry.height, 50e-3);
  ASSERT_EQ(c.excitation.size(), 1u);
  EXPECT_EQ(c.excitation[0].strain, 1e-6);
  ASSERT_EQ(c.sensors.size(), 1u);
  EXPECT_EQ(c.sensors[0].position, (std::array<double, 2>{12.5e-3, 30e-3}));
  EXPECT_EQ(c.time.dt, 4e-9);
}

TEST(CaseReader, DocumentedCrackExampleIsValid) {
  // The second ```toml block of docs/case-file.md: the paper's open crack.
  std::ifstream doc(data_dir + "/../../docs/case-file.md");
  ASSERT_TRUE(doc);
  std::string line, example;
  for (int block = 0; block < 2; ++block) {
    example.clear();
    while (std::getline(doc, line) && line != "```toml") {
    }
    while (std::getline(doc, line) && line != "```") example += line + "\n";
  }
  const Case c = parse(minimal + example);
  ASSERT_EQ(c.geometry.cracks.size(), 1u);
  CrackSpec expected;
  expected.aperture = 5e-8;
  EXPECT_EQ(fields(c.geometry.cracks[0]), fields(expected));
}

// ---- the bad case files -------------------------------------------------------------

class BadCaseFile : public ::testing::TestWithParam<std::string> {};

TEST_P(BadCaseFile, MessageNamesTheExpectedKey) {
  const std::string path = data_dir + "/bad/" + GetParam() + ".toml";
  std::ifstream file(path);
  std::string first_line;
  ASSERT_TRUE(std::getline(file, first_line)) << path;
  const std::string tag = "# expect: ";
  ASSERT_EQ(first_line.rfind(tag, 0), 0u) << first_line;
  const std::string expected = first_line.substr(tag.size());
  try {
    read_case(path, {}, nullptr);
    FAIL() << path << " was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0u) << e.what();
  }
}

// Only this reader's files: others in bad/ need the mesh or the solver to fail.
INSTANTIATE_TEST_SUITE_P(CaseReader, BadCaseFile,
                         ::testing::Values("wrong_type", "negative_density", "poisson_half",
                                           "two_amplitudes", "unknown_key", "bad_waveform",
                                           "missing_duration", "bad_dt"));

}  // namespace
}  // namespace fdem
