// Tests of io/case_reader.h: two valid example cases read into the expected SI values,
// every kind of bad input reported with file:line:col (or the --set argument) and the key,
// and --set overrides. Expected SI values follow from the SI definitions of the units
// (1 bar = 1e5 Pa, 1 rpm = 1/60 Hz, 1 deg = pi/180 rad).
#include "io/case_reader.h"
#include "support/small_case_text.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

namespace whirl {
namespace {

constexpr double kPi = std::numbers::pi;
// Unit conversions multiply decimals by powers of ten: a few ulps.
constexpr double kRel = 1e-12;

#define EXPECT_SI(actual, expected) EXPECT_NEAR(actual, expected, kRel* std::abs(expected))

// Example 1: a Laval (Jeffcott) rotor on two identical short journal bearings, lumped
// nodes and springs, units written out; every analysis table present.
const std::string kLaval = R"([case]
name = "laval-example"
description = "Jeffcott rotor on two plain short bearings"

[rotor]
gravity = [0.0, "-9.81 m/s^2"]

[[rotor.nodes]]
name = "journal_left"
x = 0.0
mass = "50 g"
[[rotor.nodes]]
name = "disk"
x = "100 mm"
mass = 2.5
[[rotor.nodes]]
name = "journal_right"
x = 0.2
mass = 0.05

[[rotor.springs]]
between = ["journal_left", "disk"]
stiffness = "3e6 N/m"
damping = "5 N s/m"
[[rotor.springs]]
between = ["disk", 0.2]
stiffness = 3e6

[[rotor.disks]]
at = "disk"
mass = "1e-3 kg"
damping = 2.0

[[rotor.unbalance]]
at = "100 mm"
mass = "1 g"
radius = "75 um"
phase_deg = 30

[[bearings]]
name = "left"
at = "journal_left"
type = "journal"
[bearings.film]
radius = "9 mm"
length = "10 mm"
clearance = "32.22 um"
viscosity = "6.4 mPa s"
model = "reynolds"
cavitation = "gumbel"
ambient_pressure = "1 bar"
[bearings.film.profile]
lobes = 3
amplitude = 0.1
phase_deg = "0.5 rad"
surface = "journal"
[[bearings.film.supply]]
phi_deg = [-60.0, 60.0]
x = ["-0.5 mm", "0.5 mm"]
pressure = "4 bar"

[[bearings]]
at = "journal_right"
[bearings.film]
radius = 0.009
length = 0.01
relative_clearance = 3.58e-3
viscosity = 6.4e-3
model = "reynolds"
cavitation = "smooth"
grid = [36, 8]
[[bearings.film.supply]]
phi = ["-1.047 rad", "1.047 rad"]
pressure = 2e5

[campbell]
speeds = { from = 50, to = "120000 rpm", count = 5 }
linearize_about = "transient"
settle_time = "500 ms"
modes = 4
penalty_stiffness = "1e10 N/m"

[runup]
profile = "cosine"
speed_start = 100
speed_end = "126000 rpm"
hold = 2.0
ramp_end = 10
duration = 12
sample_rate = "20 kHz"
rtol = 1e-7
atol = "1 nm"
record = ["disk.y", "disk.z"]

[spectrogram]
window = "110 ms"
channel = "disk.y"
threshold = 0.02

[verify]
tolerance = 0.1
unbalance = true
)";

// Example 2: a Timoshenko shaft in two runs with a lumped node merged into a station, a
// disk with inertia, a floating ring bearing, a linear bearing with a speed table.
const std::string kShaft = R"([materials.steel]
youngs_modulus = "210 GPa"
density = "7850 kg/m^3"

[[rotor.shaft]]
from = 0.0
to = "20 mm"
elements = 2
outer_diameter = "7.5 mm"
material = "steel"
rayleigh = [0.0, 1e-5]
[[rotor.shaft]]
from = "20 mm"
to = "60 mm"
elements = 4
outer_diameter = "10 mm"
inner_diameter = "4 mm"
material = "steel"
shear = false

[[rotor.nodes]]
name = "wheel"
x = "60 mm"
mass = 0.1
[[rotor.nodes]]
name = "housing"
x = 0.03

[[rotor.springs]]
between = ["housing", "ground"]
stiffness = 1e7

[[rotor.disks]]
at = "wheel"
mass = 0.05
polar_inertia = "1e-9 kg m^2"
diametral_inertia = 3e-6

[[rotor.supports]]
at = "housing"
fix = ["z"]

[[bearings]]
name = "ring"
at = 0.0
type = "floating_ring"
ring_mass = "5 g"
ring_polar_inertia = 2e-7
[bearings.inner]
radius = "3.75 mm"
length = "5 mm"
clearance = "15 um"
viscosity = "5 mPa s"
[bearings.inner.profile]
lobes = 2
amplitude = 0.2
[bearings.outer]
radius = "6 mm"
length = "6 mm"
clearance = "40 um"
viscosity = "5 mPa s"

[[bearings]]
name = "end"
at = "40 mm"
type = "linear"
speed_stiffness = [[0.0, "2 N s/m"], [-2.0, 0.0]]
[bearings.table]
speeds = ["60 rpm", 10]
stiffness = [ [[1e6, 0], [0, 1e6]], [[2e6, 0], [0, 2e6]] ]

[campbell]
speeds = [10, 20, "3000 rpm"]
)";

using test::kSmallCase;
using test::problems_of;

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

// The case has exactly one problem and it starts with prefix and contains part.
void expect_one_problem(const std::vector<std::string>& problems, const std::string& prefix,
                        const std::string& part = "") {
  ASSERT_EQ(problems.size(), 1u) << ::testing::PrintToString(problems);
  EXPECT_EQ(problems[0].rfind(prefix, 0), 0u) << problems[0];
  EXPECT_NE(problems[0].find(part), std::string::npos) << problems[0];
}

TEST(CaseReader, LavalExampleInSI) {
  const CaseSpec c = read_case_string(kLaval, "laval.toml");
  EXPECT_EQ(c.file, "laval.toml");
  EXPECT_EQ(c.name, "laval-example");
  EXPECT_EQ(c.description, "Jeffcott rotor on two plain short bearings");
  EXPECT_EQ(c.rotor.gravity, Eigen::Vector2d(0.0, -9.81));

  ASSERT_EQ(c.rotor.nodes.size(), 3u);
  EXPECT_EQ(c.rotor.nodes[1].name, "disk");
  EXPECT_SI(c.rotor.nodes[1].x, 0.1);
  EXPECT_SI(c.rotor.nodes[0].mass, 0.05);
  EXPECT_FALSE(c.rotor.nodes[0].on_shaft);

  ASSERT_EQ(c.rotor.springs.size(), 2u);
  EXPECT_EQ(c.rotor.springs[0].node_a, 0);
  EXPECT_EQ(c.rotor.springs[0].node_b, 1);
  EXPECT_SI(c.rotor.springs[0].stiffness, 3e6);
  EXPECT_SI(c.rotor.springs[0].damping, 5.0);
  EXPECT_EQ(c.rotor.springs[1].node_b, 2);  // by x = 0.2
  EXPECT_EQ(c.rotor.springs[1].damping, 0.0);

  ASSERT_EQ(c.rotor.disks.size(), 1u);
  EXPECT_EQ(c.rotor.disks[0].node, 1);
  EXPECT_SI(c.rotor.disks[0].mass, 1e-3);
  EXPECT_EQ(c.rotor.disks[0].damping, 2.0);

  ASSERT_EQ(c.rotor.unbalance.size(), 1u);
  EXPECT_EQ(c.rotor.unbalance[0].node, 1);
  EXPECT_SI(c.rotor.unbalance[0].mass, 1e-3);
  EXPECT_SI(c.rotor.unbalance[0].radius, 75e-6);
  EXPECT_SI(c.rotor.unbalance[0].phase, kPi / 6.0);

  ASSERT_EQ(c.bearings.size(), 2u);
  const BearingSpec& left = c.bearings[0];
  EXPECT_EQ(left.name, "left");
  EXPECT_EQ(left.node, 0);
  EXPECT_EQ(left.kind, BearingKind::kJournal);
  EXPECT_SI(left.film.radius, 9e-3);
  EXPECT_SI(left.film.length, 10e-3);
  EXPECT_SI(left.film.clearance, 32.22e-6);
  EXPECT_SI(left.film.viscosity, 6.4e-3);
  EXPECT_EQ(left.film.model, FilmModelKind::kReynolds);
  EXPECT_EQ(left.film.cavitation, CavitationKind::kGumbel);
  EXPECT_SI(left.film.ambient_pressure, 1e5);
  EXPECT_EQ(left.film.cavitation_pressure, 0.0);
  ASSERT_TRUE(left.film.profile.has_value());
  EXPECT_EQ(left.film.profile->lobes, 3);
  EXPECT_EQ(left.film.profile->amplitude, 0.1);
  EXPECT_EQ(left.film.profile->phase, 0.5);
  EXPECT_EQ(left.film.profile->surface, ProfileSurface::kJournal);
  ASSERT_EQ(left.film.supply.size(), 1u);
  EXPECT_SI(left.film.supply[0].phi_from, -kPi / 3.0);
  EXPECT_SI(left.film.supply[0].phi_to, kPi / 3.0);
  EXPECT_SI(left.film.supply[0].x_from, -0.5e-3);
  EXPECT_SI(left.film.supply[0].x_to, 0.5e-3);
  EXPECT_SI(left.film.supply[0].pressure, 4e5);

  const BearingSpec& right = c.bearings[1];
  EXPECT_EQ(right.name, "bearing 2");
  EXPECT_EQ(right.node, 2);
  EXPECT_EQ(right.kind, BearingKind::kJournal);
  EXPECT_SI(right.film.clearance, 3.58e-3 * 0.009);
  EXPECT_EQ(right.film.model, FilmModelKind::kReynolds);
  EXPECT_EQ(right.film.cavitation, CavitationKind::kSmooth);
  EXPECT_EQ(right.film.n_phi, 36);
  EXPECT_EQ(right.film.n_x, 8);
  EXPECT_FALSE(right.film.profile.has_value());
  ASSERT_EQ(right.film.supply.size(), 1u);
  EXPECT_EQ(right.film.supply[0].phi_from, -1.047);
  EXPECT_SI(right.film.supply[0].x_from, -0.005);  // default: the whole length
  EXPECT_SI(right.film.supply[0].x_to, 0.005);

  ASSERT_EQ(c.campbell.speeds_hz.size(), 5u);
  EXPECT_EQ(c.campbell.speeds_hz.front(), 50.0);
  EXPECT_SI(c.campbell.speeds_hz[1], 50.0 + (2000.0 - 50.0) / 4.0);
  EXPECT_SI(c.campbell.speeds_hz.back(), 2000.0);
  EXPECT_EQ(c.campbell.linearize_about, OperatingPoint::kTransient);
  EXPECT_SI(c.campbell.settle_time, 0.5);
  EXPECT_EQ(c.campbell.modes, 4);
  EXPECT_SI(c.campbell.penalty_stiffness, 1e10);

  EXPECT_EQ(c.runup.profile, SpeedProfileKind::kCosine);
  EXPECT_EQ(c.runup.speed_start_hz, 100.0);
  EXPECT_SI(c.runup.speed_end_hz, 2100.0);
  EXPECT_EQ(c.runup.hold, 2.0);
  EXPECT_EQ(c.runup.ramp_end, 10.0);
  EXPECT_EQ(c.runup.duration, 12.0);
  EXPECT_SI(c.runup.sample_rate, 20000.0);
  EXPECT_EQ(c.runup.rtol, 1e-7);
  EXPECT_SI(c.runup.atol, 1e-9);
  EXPECT_EQ(c.runup.record, (std::vector<std::string>{"disk.y", "disk.z"}));

  EXPECT_SI(c.spectrogram.window, 0.11);
  EXPECT_SI(c.spectrogram.shift, 0.6 * 0.11);  // default 0.6 window
  EXPECT_EQ(c.spectrogram.channel, "disk.y");
  EXPECT_EQ(c.spectrogram.threshold, 0.02);
  EXPECT_EQ(c.verify.tolerance, 0.1);
  EXPECT_TRUE(c.verify.unbalance);  // default false
}

TEST(CaseReader, ShaftExampleNodesAndBearings) {
  const CaseSpec c = read_case_string(kShaft, "cases/shaft.toml");
  EXPECT_EQ(c.name, "shaft");  // default: the file name without extension
  const auto& r = c.rotor;
  ASSERT_EQ(r.shaft.size(), 2u);
  EXPECT_SI(r.shaft[0].material.youngs_modulus, 210e9);
  EXPECT_EQ(r.shaft[0].material.poisson_ratio, 0.3);
  EXPECT_SI(r.shaft[0].material.density, 7850.0);
  EXPECT_SI(r.shaft[0].outer_diameter, 7.5e-3);
  EXPECT_EQ(r.shaft[0].rayleigh_stiffness, 1e-5);
  EXPECT_TRUE(r.shaft[0].shear);
  EXPECT_FALSE(r.shaft[1].shear);
  EXPECT_SI(r.shaft[1].inner_diameter, 4e-3);

  // Stations 0, 10, 20 | 20, 30, 40, 50, 60 mm: 7 stations; "wheel" merges into 60 mm,
  // "housing" at 30 mm merges into that station too.
  ASSERT_EQ(r.nodes.size(), 7u);
  for (const auto& n : r.nodes) EXPECT_TRUE(n.on_shaft);
  EXPECT_SI(r.nodes[3].x, 0.03);
  EXPECT_EQ(r.nodes[3].name, "housing");
  EXPECT_EQ(r.nodes[6].name, "wheel");
  EXPECT_EQ(r.nodes[6].mass, 0.1);
  EXPECT_EQ(node_label(r, 1), "node 2");
  EXPECT_EQ(node_label(r, 6), "wheel");
  EXPECT_EQ(node_label(r, kGround), "ground");
  EXPECT_EQ(r.shaft[0].stations, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(r.shaft[1].stations, (std::vector<int>{2, 3, 4, 5, 6}));

  ASSERT_EQ(r.springs.size(), 1u);
  EXPECT_EQ(r.springs[0].node_a, 3);
  EXPECT_EQ(r.springs[0].node_b, kGround);
  ASSERT_EQ(r.disks.size(), 1u);
  EXPECT_EQ(r.disks[0].node, 6);
  EXPECT_SI(r.disks[0].polar_inertia, 1e-9);
  ASSERT_EQ(r.supports.size(), 1u);
  EXPECT_FALSE(r.supports[0].fix_y);
  EXPECT_TRUE(r.supports[0].fix_z);

  ASSERT_EQ(c.bearings.size(), 2u);
  const BearingSpec& ring = c.bearings[0];
  EXPECT_EQ(ring.kind, BearingKind::kFloatingRing);
  EXPECT_EQ(ring.node, 0);
  EXPECT_SI(ring.ring_mass, 5e-3);
  EXPECT_EQ(ring.ring_polar_inertia, 2e-7);
  EXPECT_SI(ring.inner.radius, 3.75e-3);
  EXPECT_SI(ring.inner.clearance, 15e-6);
  ASSERT_TRUE(ring.inner.profile.has_value());
  EXPECT_EQ(ring.inner.profile->lobes, 2);
  EXPECT_EQ(ring.inner.profile->surface, ProfileSurface::kBore);
  EXPECT_SI(ring.outer.radius, 6e-3);
  EXPECT_SI(ring.outer.clearance, 40e-6);

  const BearingSpec& end = c.bearings[1];
  EXPECT_EQ(end.kind, BearingKind::kLinear);
  EXPECT_EQ(end.node, 4);
  EXPECT_EQ(end.linear.speed_stiffness(0, 1), 2.0);
  EXPECT_EQ(end.linear.speed_stiffness(1, 0), -2.0);
  ASSERT_EQ(end.linear.table_speeds_hz.size(), 2u);
  EXPECT_SI(end.linear.table_speeds_hz[0], 1.0);
  EXPECT_EQ(end.linear.table_speeds_hz[1], 10.0);
  ASSERT_EQ(end.linear.table_stiffness.size(), 2u);
  EXPECT_EQ(end.linear.table_stiffness[1](1, 1), 2e6);
  ASSERT_EQ(end.linear.table_damping.size(), 2u);  // absent: zero
  EXPECT_TRUE(end.linear.table_damping[0].isZero());

  EXPECT_EQ(c.campbell.speeds_hz, (std::vector<double>{10.0, 20.0, 50.0}));
  EXPECT_EQ(c.spectrogram.shift, 0.066);  // defaults of case_spec.h without [spectrogram]
}

TEST(CaseReader, SmallCaseIsValid) {
  const CaseSpec c = read_case_string(kSmallCase, "case.toml");
  EXPECT_EQ(c.bearings.size(), 1u);
  EXPECT_EQ(c.bearings[0].film.model, FilmModelKind::kShort);  // default
}

TEST(CaseReader, SyntaxErrorHasLineAndColumn) {
  expect_one_problem(problems_of(replaced(kSmallCase, "radius = \"9 mm\"", "radius = = 3")),
                     "case.toml:18:10: Error while parsing value");
}

TEST(CaseReader, WrongType) {
  expect_one_problem(problems_of(replaced(kSmallCase, "length = \"10 mm\"", "length = true")),
                     "case.toml:19:10: bearings[0].film.length = true; expected a length");
}

TEST(CaseReader, NegativeLengthMessageOfTheDesign) {
  expect_one_problem(problems_of(replaced(kSmallCase, "clearance = \"32 um\"", "clearance = -3.2e-05")),
                     "case.toml:20:13: bearings[0].film.clearance = -3.2e-05 m; expected > 0");
  expect_one_problem(
      problems_of(replaced(kSmallCase, "clearance = \"32 um\"", "clearance = \"-32 um\"")),
      "case.toml:20:13: bearings[0].film.clearance = -3.2e-05 m (\"-32 um\"); "
      "expected > 0");
}

TEST(CaseReader, ZeroLength) {
  expect_one_problem(problems_of(replaced(kSmallCase, "radius = \"9 mm\"", "radius = 0")),
                     "case.toml:18:10: bearings[0].film.radius = 0 m; expected > 0");
}

TEST(CaseReader, UnknownKeyWithSuggestion) {
  const auto p = problems_of(replaced(kSmallCase, "viscosity =", "viscocity ="));
  ASSERT_EQ(p.size(), 2u) << ::testing::PrintToString(p);
  EXPECT_EQ(p[0],
            "case.toml:17:1: bearings[0].film: missing key 'viscosity'; expected a "
            "viscosity > 0");
  EXPECT_EQ(p[1],
            "case.toml:21:13: bearings[0].film.viscocity = \"6.4 mPa s\"; unknown key "
            "(did you mean 'viscosity'?)");
  // Far from every key: the valid keys are listed.
  const auto q = problems_of(kSmallCase + "colour = 3\n");
  ASSERT_EQ(q.size(), 1u);
  EXPECT_EQ(
      q[0].rfind("case.toml:22:10: bearings[0].film.colour = 3; unknown key (valid keys: ", 0), 0u)
      << q[0];
  // A key of another bearing type.
  expect_one_problem(problems_of(replaced(kSmallCase, "type = \"journal\"",
                                          "type = \"journal\"\n"
                                          "ring_mass = 1")),
                     "case.toml:17:13: bearings[0].ring_mass = 1; unknown key here (only for "
                     "type = \"floating_ring\")");
  expect_one_problem(problems_of("[rotr]\n" + kSmallCase),
                     "case.toml:1:1: rotr: unknown table (did you mean 'rotor'?)");
}

TEST(CaseReader, UnknownUnit) {
  expect_one_problem(problems_of(replaced(kSmallCase, "\"6.4 mPa s\"", "\"6.4 mPa x\"")),
                     "case.toml:21:13: bearings[0].film.viscosity = \"6.4 mPa x\"; unknown unit "
                     "'x' in 'mPa x'");
}

TEST(CaseReader, UnitOfWrongDimension) {
  expect_one_problem(problems_of(replaced(kSmallCase, "\"6.4 mPa s\"", "\"6.4 mm\"")),
                     "case.toml:21:13: bearings[0].film.viscosity = \"6.4 mm\"; unit 'mm' is a "
                     "length; expected a viscosity");
}

TEST(CaseReader, UnknownEnumListsTheValidNames) {
  expect_one_problem(problems_of(kSmallCase + "model = \"reynold\"\n"),
                     "case.toml:22:9: bearings[0].film.model = \"reynold\"; expected one of "
                     "\"short\", \"long\", \"reynolds\" (did you mean \"reynolds\"?)");
}

// The gap-following phi grid (docs/case-format.md): uniform by default, from the file or
// --set, a misspelt name lists the valid ones, and supply zones refuse it.
TEST(CaseReader, PhiGridKey) {
  const std::string reynolds = kSmallCase + "model = \"reynolds\"\n";
  // Unstated: gap, or uniform where supply zones fix the cells.
  EXPECT_EQ(read_case_string(reynolds, "case.toml", {}).bearings[0].film.phi_grid, PhiGridKind::kGap);
  EXPECT_EQ(read_case_string(reynolds + "[[bearings.film.supply]]\nphi_deg = [-20, 20]\npressure = \"2 bar\"\n",
                             "case.toml", {})
                .bearings[0].film.phi_grid,
            PhiGridKind::kUniform);
  EXPECT_EQ(read_case_string(reynolds, "case.toml", {"bearings.0.film.phi_grid=\"uniform\""})
                .bearings[0].film.phi_grid,
            PhiGridKind::kUniform);
  EXPECT_EQ(read_case_string(reynolds + "phi_grid = \"gap\"\n", "case.toml", {})
                .bearings[0].film.phi_grid,
            PhiGridKind::kGap);
  EXPECT_EQ(read_case_string(reynolds, "case.toml", {"bearings.0.film.phi_grid=\"gap\""})
                .bearings[0].film.phi_grid,
            PhiGridKind::kGap);
  expect_one_problem(problems_of(reynolds + "phi_grid = \"gapp\"\n"),
                     "case.toml:23:12: bearings[0].film.phi_grid = \"gapp\"; expected one of "
                     "\"uniform\", \"gap\" (did you mean \"gap\"?)");
  expect_one_problem(problems_of(reynolds +
                                 "phi_grid = \"gap\"\n[[bearings.film.supply]]\n"
                                 "phi_deg = [-20, 20]\npressure = \"2 bar\"\n"),
                     "case.toml:23:12: bearings[0].film.phi_grid = \"gap\"; expected \"uniform\" "
                     "for a film with supply zones (bearings[0].film.supply has 1)");
}

TEST(CaseReader, NodeThatDoesNotExistListsNearestNodes) {
  expect_one_problem(problems_of(replaced(kSmallCase, "at = \"journal\"", "at = \"jornal\"")),
                     "case.toml:15:6: bearings[0].at = \"jornal\"; expected a node name or an x "
                     "position: no node is named 'jornal' (nearest nodes: journal (x = 0 m), "
                     "disk (x = 0.1 m))");
  expect_one_problem(problems_of(replaced(kSmallCase, "at = \"journal\"", "at = \"90 mm\"")),
                     "case.toml:15:6: bearings[0].at = \"90 mm\"; expected the position of a "
                     "node: no node at x = 0.09 m (nearest nodes: disk (x = 0.1 m), journal "
                     "(x = 0 m))");
  expect_one_problem(
      problems_of(replaced(kSmallCase, "between = [\"journal\", \"disk\"]", "between = [0, \"dsc\"]")),
      "case.toml:11:15: rotor.springs[0].between[1] = \"dsc\"; expected a node name, an x "
      "position or \"ground\": no node is named 'dsc'");
}

TEST(CaseReader, PositionOfTwoNodesAsksForTheName) {
  const auto text = replaced(replaced(kSmallCase, "x = 0.1", "x = 0.0"), "at = \"journal\"", "at = 0");
  expect_one_problem(problems_of(text),
                     "case.toml:15:6: bearings[0].at = 0; x = 0 m is "
                     "ambiguous: nodes 'journal', 'disk' are all there; "
                     "expected the node's name");
}

TEST(CaseReader, EmptyRotor) {
  expect_one_problem(problems_of("[rotor]\ngravity = [0, -9.81]\n"),
                     "case.toml:1:1: rotor: empty rotor; expected at least one [[rotor.shaft]]");
  expect_one_problem(problems_of("[case]\nname = \"x\"\n"), "case.toml",
                     "top level: missing key 'rotor'");
}

TEST(CaseReader, TwoProblemsBothReported) {
  const auto text = replaced(replaced(kSmallCase, "clearance = \"32 um\"", "clearance = 0"),
                             "mass = 2.5", "mass = -2.5");
  try {
    read_case_string(text, "case.toml");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 2u);
    EXPECT_EQ(e.problems()[0], "case.toml:9:8: rotor.nodes[1].mass = -2.5 kg; expected >= 0");
    EXPECT_EQ(e.problems()[1], "case.toml:20:13: bearings[0].film.clearance = 0 m; expected > 0");
    EXPECT_EQ(std::string(e.what()), e.problems()[0] + "\n" + e.problems()[1]);
  }
}

TEST(CaseReader, MissingFileNamesThePath) {
  try {
    read_case("/nonexistent/dir/case.toml");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/dir/case.toml: cannot open the case file");
  }
}

TEST(CaseReader, ReadsAFile) {
  const std::string path = ::testing::TempDir() + "whirl_case_reader_test.toml";
  std::ofstream(path) << replaced(kSmallCase, "clearance = \"32 um\"", "clearance = -1");
  const auto p = [&] {
    try {
      read_case(path);
    } catch (const InputError& e) {
      return e.problems();
    }
    return std::vector<std::string>{};
  }();
  std::remove(path.c_str());
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], path + ":20:13: bearings[0].film.clearance = -1 m; expected > 0");
}

TEST(CaseReader, ConstraintsOfFilmsAndRotor) {
  // grid >= 8 x 4
  expect_one_problem(problems_of(kSmallCase + "model = \"reynolds\"\ngrid = [48, 3]\n"),
                     "case.toml:23:13: bearings[0].film.grid[1] = 3; expected an integer >= 4");
  // lobe amplitude in [0, 1)
  expect_one_problem(problems_of(kSmallCase + "[bearings.film.profile]\nlobes = 3\namplitude = 1.0\n"),
                     "case.toml:24:13: bearings[0].film.profile.amplitude = 1; expected in [0, 1)");
  // supply zone inside the bearing, pressure >= cavitation pressure
  const auto supply = problems_of(kSmallCase +
                                  "[[bearings.film.supply]]\nphi_deg = [60, -60]\n"
                                  "x = [\"-6 mm\", 0]\npressure = -1\n");
  ASSERT_EQ(supply.size(), 3u) << ::testing::PrintToString(supply);
  EXPECT_EQ(supply[0],
            "case.toml:23:11: bearings[0].film.supply[0].phi_deg = [60, -60]; "
            "expected an increasing range (from < to)");
  EXPECT_EQ(supply[1],
            "case.toml:24:6: bearings[0].film.supply[0].x[0] = -0.006 m (\"-6 mm\"); "
            "expected in [-0.005, 0.005] m");
  EXPECT_EQ(supply[2],
            "case.toml:25:12: bearings[0].film.supply[0].pressure = -1 Pa; "
            "expected >= 0");
  // A disk with inertia on a lumped node off the shaft would lose it.
  expect_one_problem(problems_of(kSmallCase + "[[rotor.disks]]\nat = \"disk\"\nmass = 1\n"
                                          "polar_inertia = 1e-6\n"),
                     "case.toml:25:17: rotor.disks[0].polar_inertia = 1e-06 kg m^2; expected 0 "
                     "at disk (x = 0.1 m), a lumped node off the shaft");
  // Bearing names are unique.
  expect_one_problem(problems_of(kSmallCase + "[[bearings]]\nname = \"left\"\nat = \"disk\"\n"
                                          "type = \"linear\"\nstiffness = [[1, 0], [0, 1]]\n"),
                     "case.toml:23:8: bearings[1].name = \"left\"; expected a unique name "
                     "('left' is also bearings[0])");
  // Shaft: inner < outer diameter, from < to.
  const auto shaft = problems_of(
      "[materials.steel]\nyoungs_modulus = 2e11\ndensity = 7850\n[[rotor.shaft]]\nfrom = 0.1\n"
      "to = 0.1\nouter_diameter = 0.01\ninner_diameter = 0.01\nmaterial = \"stel\"\n");
  ASSERT_EQ(shaft.size(), 3u) << ::testing::PrintToString(shaft);
  EXPECT_EQ(shaft[0], "case.toml:6:6: rotor.shaft[0].to = 0.1 m; expected > from (0.1 m)");
  EXPECT_EQ(shaft[1],
            "case.toml:8:18: rotor.shaft[0].inner_diameter = 0.01 m; expected < "
            "outer_diameter (0.01 m)");
  EXPECT_EQ(shaft[2],
            "case.toml:9:12: rotor.shaft[0].material = \"stel\"; expected one of the "
            "materials: \"steel\" (did you mean \"steel\"?)");
  // elements >= 1 and capped.
  const std::string runs =
      "[materials.steel]\nyoungs_modulus = 2e11\ndensity = 7850\n[[rotor.shaft]]\nfrom = 0\n"
      "to = 1\nouter_diameter = 0.01\nmaterial = \"steel\"\nelements = ";
  expect_one_problem(problems_of(runs + "0\n"),
                     "case.toml:9:12: rotor.shaft[0].elements = 0; expected an integer >= 1");
  expect_one_problem(problems_of(runs + "100000000\n"),
                     "case.toml:9:12: rotor.shaft[0].elements = 100000000; expected an integer "
                     "<= 10000");
}

TEST(CaseReader, BearingTypesRingAndPressures) {
  // An unknown type is reported once; the keys of the type are not checked.
  expect_one_problem(problems_of(replaced(kSmallCase, "type = \"journal\"", "type = \"jurnal\"")),
                     "case.toml:16:8: bearings[0].type = \"jurnal\"; expected one of \"journal\", "
                     "\"floating_ring\", \"linear\" (did you mean \"journal\"?)");
  // Pressures are absolute: the ambient pressure cannot be below the cavitation pressure.
  expect_one_problem(problems_of(kSmallCase + "cavitation_pressure = \"0.5 bar\"\n"
                                          "ambient_pressure = \"0.2 bar\"\n"),
                     "case.toml:23:20: bearings[0].film.ambient_pressure = 20000 Pa (\"0.2 bar\"); "
                     "expected >= 50000 Pa");
  // The ring's outer radius must exceed the inner film's journal radius + clearance.
  const std::string ring = replaced(kShaft, "radius = \"6 mm\"", "radius = \"3.76 mm\"");
  expect_one_problem(problems_of(ring),
                     "case.toml:58:10: bearings[0].outer.radius = 0.00376 m; "
                     "expected > inner.radius + inner.clearance = 0.003765 m");
  // A linear bearing needs a stiffness or a table; matrices are 2x2.
  const auto lin = problems_of(kSmallCase +
                               "[[bearings]]\nat = \"disk\"\ntype = \"linear\"\n"
                               "damping = [[1, 2], [3]]\n");
  ASSERT_EQ(lin.size(), 2u) << ::testing::PrintToString(lin);
  EXPECT_EQ(lin[0],
            "case.toml:22:1: bearings[1]: missing key 'stiffness'; expected a 2x2 matrix "
            "(or a [table] over speed)");
  EXPECT_EQ(lin[1].rfind("case.toml:25:20: bearings[1].damping[1] = [3]; expected a 2x2 matrix "
                         "[[yy, yz], [zy, zz]], each a damping coefficient",
                         0),
            0u)
      << lin[1];
}

TEST(CaseReader, ConstraintsOfAnalyses) {
  const auto p = problems_of(kSmallCase +
                             "[campbell]\nspeeds = {from = 100, to = 50, count = 0}\n"
                             "[runup]\nspeed_start = 10\nspeed_end = 100\nhold = 3\n"
                             "ramp_end = 2\nduration = 5\nsample_rate = \"100 rpm\"\n"
                             "[spectrogram]\nwindow = 0\n[verify]\ntolerance = -0.1\n");
  ASSERT_EQ(p.size(), 6u) << ::testing::PrintToString(p);
  EXPECT_EQ(p[0], "case.toml:23:40: campbell.speeds.count = 0; expected an integer >= 1");
  EXPECT_EQ(p[1], "case.toml:23:28: campbell.speeds.to = 50 Hz; expected > from (100 Hz)");
  EXPECT_EQ(p[2], "case.toml:28:12: runup.ramp_end = 2 s; expected >= 3 s");
  EXPECT_EQ(p[3],
            "case.toml:30:15: runup.sample_rate = \"100 rpm\"; unit 'rpm' is a "
            "rotational speed; expected a frequency");
  EXPECT_EQ(p[4], "case.toml:32:10: spectrogram.window = 0 s; expected > 0");
  EXPECT_EQ(p[5], "case.toml:34:13: verify.tolerance = -0.1; expected > 0");
}

TEST(CaseReaderSet, NumberStringArrayAndInlineTable) {
  const CaseSpec c =
      read_case_string(kSmallCase, "case.toml",
                       {"bearings.0.film.clearance=40e-6", "bearings.0.film.viscosity=5 mPa s",
                        "bearings.0.film.model=\"reynolds\"", "bearings.0.film.grid=[48,12]",
                        "campbell.speeds={from=10,to=100,count=5}", "rotor.nodes.1.mass=3"});
  const FilmSpec& f = c.bearings[0].film;
  EXPECT_EQ(f.clearance, 40e-6);
  EXPECT_SI(f.viscosity, 5e-3);
  EXPECT_EQ(f.model, FilmModelKind::kReynolds);
  EXPECT_EQ(f.n_phi, 48);
  EXPECT_EQ(f.n_x, 12);
  EXPECT_EQ(c.campbell.speeds_hz, (std::vector<double>{10.0, 32.5, 55.0, 77.5, 100.0}));
  EXPECT_EQ(c.rotor.nodes[1].mass, 3.0);
}

TEST(CaseReaderSet, CreatesNewTables) {
  const CaseSpec c = read_case_string(
      kLaval, "laval.toml",
      {"bearings.1.film.profile.lobes=4", "bearings.1.film.profile.amplitude=0.2"});
  ASSERT_TRUE(c.bearings[1].film.profile.has_value());
  EXPECT_EQ(c.bearings[1].film.profile->lobes, 4);
  EXPECT_EQ(c.bearings[1].film.profile->amplitude, 0.2);
  // A missing key in a table made by --set names the argument that made it.
  expect_one_problem(problems_of(kSmallCase, {"bearings.0.film.profile.amplitude=0.1"}),
                     "--set bearings.0.film.profile.amplitude=0.1: bearings[0].film.profile: "
                     "missing key 'lobes'; expected an integer >= 1");
}

TEST(CaseReaderSet, BadPathAndBadValueNameTheArgument) {
  expect_one_problem(problems_of(kSmallCase, {"bearings.3.at=0"}),
                     "--set bearings.3.at=0: 'bearings' is an array of 1 element(s); expected "
                     "an index 0..0 in place of '3'");
  expect_one_problem(problems_of(kSmallCase, {"bearings.0.name.x=1"}),
                     "--set bearings.0.name.x=1: 'bearings.0.name' is a value (\"left\"), not a "
                     "table or array");
  expect_one_problem(problems_of(kSmallCase, {"bearings.0.film.clearance=-1"}),
                     "--set bearings.0.film.clearance=-1: bearings[0].film.clearance = -1 m; "
                     "expected > 0");
  expect_one_problem(problems_of(kSmallCase, {"bearings.0.film.clearance=3 mm/s"}),
                     "--set bearings.0.film.clearance=3 mm/s: bearings[0].film.clearance = "
                     "\"3 mm/s\"; unit 'mm/s' is a velocity; expected a length");
  expect_one_problem(problems_of(kSmallCase, {"bearings.0.film.grid=[48,"}),
                     "--set bearings.0.film.grid=[48,: VALUE is not a TOML value");
  expect_one_problem(problems_of(kSmallCase, {"bearings.0.film.clearence=1e-5"}),
                     "--set bearings.0.film.clearence=1e-5: bearings[0].film.clearence = 1e-05; "
                     "unknown key (did you mean 'clearance'?)");
  expect_one_problem(problems_of(kSmallCase, {"verify.tolerance"}),
                     "--set verify.tolerance: expected KEY=VALUE");
  expect_one_problem(problems_of(kSmallCase, {"verify..tolerance=1"}),
                     "--set verify..tolerance=1: key 'verify..tolerance' has an empty part");
}

// The Reynolds solvers order the periodic phi grid red-black: an odd n_phi is refused at
// its place in the file, or at the --set argument that wrote it.
TEST(CaseReader, OddPhiGridIsRefusedWithItsLocation) {
  const std::string text = kSmallCase + "grid = [47, 12]\n";
  expect_one_problem(problems_of(text),
                     "case.toml:22:9: bearings[0].film.grid[0] = 47; expected an even n_phi",
                     "red-black");
  expect_one_problem(problems_of(kSmallCase, {"bearings.0.film.grid=[47,12]"}),
                     "--set bearings.0.film.grid=[47,12]: bearings[0].film.grid[0] = 47; "
                     "expected an even n_phi");
  EXPECT_EQ(read_case_string(kSmallCase + "grid = [46, 12]\n", "case.toml").bearings[0].film.n_phi, 46);
}

// n_phi * n_x overflowed int at 65536 x 65536 (a crash); the grid is bounded by memory.
TEST(CaseReader, FilmGridIsBoundedByMemory) {
  expect_one_problem(problems_of(kSmallCase + "grid = [65536, 65536]\n"),
                     "case.toml:22:8: bearings[0].film.grid = [65536, 65536]; expected at most "
                     "1048576 nodes n_phi * n_x (4294967296 here)",
                     "bytes per node and thread");
  expect_one_problem(problems_of(kSmallCase, {"bearings.0.film.grid=[2048,514]"}),
                     "--set bearings.0.film.grid=[2048,514]: bearings[0].film.grid = [2048, 514]; "
                     "expected at most 1048576 nodes");
  const CaseSpec c = read_case_string(kSmallCase + "grid = [2048, 512]\n", "case.toml");  // the bound
  EXPECT_EQ(c.bearings[0].film.n_phi * c.bearings[0].film.n_x, 1 << 20);
}

// F4: clearance = 1e-200 m made the film's matrices singular (exit 3 deep in a solve). Every
// film's clearance is bounded by its radius R, 1e-5 R < c < R, with the reason, at its place.
TEST(CaseReader, FilmClearanceIsBoundedByTheRadius) {
  const std::string reason =
      "a radial clearance between 1e-5 R and R (R = 0.009 m), the range of thin films (journal "
      "bearings have c/R near 1e-3)";
  expect_one_problem(problems_of(replaced(kSmallCase, "clearance = \"32 um\"", "clearance = 1e-200")),
                     "case.toml:20:13: bearings[0].film.clearance = 1e-200 m; expected in (9e-08, "
                     "0.009) m: " + reason);
  expect_one_problem(problems_of(kSmallCase, {"bearings.0.film.clearance=9 mm"}),
                     "--set bearings.0.film.clearance=9 mm: bearings[0].film.clearance = 0.009 m "
                     "(\"9 mm\"); expected in (9e-08, 0.009) m: " + reason);
  expect_one_problem(problems_of(kSmallCase, {"bearings.0.film.clearance=89 nm"}),
                     "--set bearings.0.film.clearance=89 nm: bearings[0].film.clearance = 8.9e-08 m");
  // Just inside the bounds.
  EXPECT_SI(read_case_string(kSmallCase, "case.toml", {"bearings.0.film.clearance=91 nm"})
                .bearings[0].film.clearance, 91e-9);
  EXPECT_SI(read_case_string(kSmallCase, "case.toml", {"bearings.0.film.clearance=8.99 mm"})
                .bearings[0].film.clearance, 8.99e-3);
  // relative_clearance = c/R in (1e-5, 1).
  const auto relative = [](const std::string& value) {
    return replaced(kSmallCase, "clearance = \"32 um\"", "relative_clearance = " + value);
  };
  expect_one_problem(problems_of(relative("9e-6")),
                     "case.toml:20:22: bearings[0].film.relative_clearance = 9e-06; expected in "
                     "(1e-05, 1): " + reason);
  expect_one_problem(problems_of(relative("1.0")),
                     "case.toml:20:22: bearings[0].film.relative_clearance = 1; expected in (1e-05, 1)");
  EXPECT_SI(read_case_string(relative("2e-5"), "case.toml").bearings[0].film.clearance, 1.8e-7);
  // Both films of a floating ring, each against its own radius.
  expect_one_problem(problems_of(kShaft, {"bearings.0.inner.clearance=1e-200"}),
                     "--set bearings.0.inner.clearance=1e-200: bearings[0].inner.clearance = "
                     "1e-200 m; expected in (3.75e-08, 0.00375) m: a radial clearance");
  expect_one_problem(problems_of(kShaft, {"bearings.0.outer.clearance=6 mm"}),
                     "--set bearings.0.outer.clearance=6 mm: bearings[0].outer.clearance = 0.006 m "
                     "(\"6 mm\"); expected in (6e-08, 0.006) m: a radial clearance", "(R = 0.006 m)");
}

// The count of a [campbell].speeds range has the command line's bound (--speeds), kMaxListLength.
TEST(CaseReader, CampbellSpeedCountHasTheCommandLineBound) {
  const std::string campbell = kSmallCase + "[campbell]\nspeeds = {from = 10, to = 100, count = ";
  EXPECT_EQ(kMaxListLength, 100000);
  const CaseSpec c = read_case_string(campbell + "100000}\n", "case.toml");
  ASSERT_EQ(c.campbell.speeds_hz.size(), 100000u);
  EXPECT_EQ(c.campbell.speeds_hz.back(), 100.0);
  expect_one_problem(problems_of(campbell + "100001}\n"),
                     "case.toml:23:40: campbell.speeds.count = 100001; expected an integer <= 100000");
  expect_one_problem(problems_of(kSmallCase, {"campbell.speeds={from=10,to=100,count=1000000}"}),
                     "--set campbell.speeds={from=10,to=100,count=1000000}: campbell.speeds.count = "
                     "1000000; expected an integer <= 100000");
  // A list of speeds, likewise.
  std::string list = kSmallCase + "[campbell]\nspeeds = [1";
  for (int i = 2; i <= 100001; ++i) list.append(",").append(std::to_string(i));
  expect_one_problem(problems_of(list + "]\n"),
                     "case.toml:23:10: campbell.speeds = [100001 speeds]; expected at most 100000 "
                     "speeds");
}

// Channel names are known from the nodes and bearings: a typo is refused before any run.
TEST(CaseReader, UnknownChannelsAreRefused) {
  const std::string runup = kSmallCase + "[runup]\nspeed_start = 1\nspeed_end = 2\nduration = 1\n";
  expect_one_problem(problems_of(runup + "record = [\"disk.y\", \"nowhere.q\"]\n"),
                     "case.toml:26:21: runup.record[1] = \"nowhere.q\"; expected one of the "
                     "channels of this case: time, speed, journal.y, journal.z, disk.y, disk.z, "
                     "left.eps, left.fy, left.fz");
  // One problem: the unknown channel, not also the spectrogram's channel missing from it.
  expect_one_problem(problems_of(runup, {"runup.record=[\"nowhere.q\"]", "spectrogram.channel=disk.y"}),
                     "--set runup.record=[\"nowhere.q\"]: runup.record[0] = \"nowhere.q\"; "
                     "expected one of the channels");
  expect_one_problem(problems_of(kSmallCase, {"spectrogram.channel=dsk.y"}),
                     "--set spectrogram.channel=dsk.y: spectrogram.channel = \"dsk.y\"; expected "
                     "a channel of this case (did you mean \"disk.y\"?)");
  // A channel that exists but is not recorded has no spectrogram.
  expect_one_problem(problems_of(runup, {"runup.record=[\"disk.z\"]", "spectrogram.channel=disk.y"}),
                     "--set spectrogram.channel=disk.y: spectrogram.channel = \"disk.y\"; "
                     "expected a recorded channel: add it to runup.record (runup.record lists "
                     "\"disk.z\")");
  const CaseSpec c = read_case_string(
      runup, "case.toml", {"runup.record=[\"disk.z\", \"left.eps\"]", "spectrogram.channel=disk.z"});
  EXPECT_EQ(c.runup.record, (std::vector<std::string>{"disk.z", "left.eps"}));
}

// Channels are not checked against a rotor or bearings that had problems of their own
// (the names would be wrong, not the channel).
TEST(CaseReader, ChannelsAreNotCheckedAfterRotorProblems) {
  expect_one_problem(problems_of(replaced(kSmallCase, "name = \"left\"", "name = 3"),
                                 {"spectrogram.channel=left.eps"}),
                     "case.toml:14:8: bearings[0].name = 3; expected a string");
}

// --set switching the speed profile ignores the file's keys of the other profile, with a
// note; a file that mixes them, or a --set of such a key, stays an error.
TEST(CaseReaderSet, ProfileSwitchIgnoresTheOtherProfilesKeys) {
  const std::string runup =
      kSmallCase + "[runup]\nspeed_start = 10\nspeed_end = 100\nramp_end = 2\nduration = 3\n";
  const CaseSpec c = read_case_string(runup, "case.toml", {"runup.profile=constant"});
  EXPECT_EQ(c.runup.profile, SpeedProfileKind::kConstant);
  EXPECT_EQ(c.runup.speed_end_hz, 10.0);
  EXPECT_EQ(c.runup.ramp_end, 3.0);
  ASSERT_EQ(c.notes.size(), 2u) << ::testing::PrintToString(c.notes);
  EXPECT_EQ(c.notes[0],
            "case.toml:25:12: runup.ramp_end = 2; ignored (not used with profile = "
            "\"constant\", set by --set runup.profile=constant)");
  EXPECT_EQ(c.notes[1],
            "case.toml:24:13: runup.speed_end = 100; ignored (not used with profile = "
            "\"constant\", set by --set runup.profile=constant)");
  EXPECT_TRUE(read_case_string(runup, "case.toml").notes.empty());
  const auto mixed = problems_of(runup + "profile = \"constant\"\n");
  ASSERT_EQ(mixed.size(), 2u) << ::testing::PrintToString(mixed);
  EXPECT_EQ(mixed[1],
            "case.toml:24:13: runup.speed_end = 100; unknown key here (not used with "
            "profile = \"constant\")");
  expect_one_problem(problems_of(runup, {"runup.profile=constant", "runup.hold=1"}),
                     "--set runup.hold=1: runup.hold = 1; unknown key here (not used with "
                     "profile = \"constant\")");
}

TEST(CaseReader, DirectoryIsNotACaseFile) {
  try {
    read_case(WHIRL_SOURCE_DIR "/cases");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              WHIRL_SOURCE_DIR "/cases: is a directory; expected a case file (TOML)");
  }
}

}  // namespace
}  // namespace whirl
