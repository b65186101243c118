// CaseSpec: a validated case file as plain structs, SI units, defaults in-class.
// The case reader (case_reader.h) is the only producer; builders are the consumers.
// Node references are resolved by the reader to indices into RotorSpec::nodes.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace whirl {

struct MaterialSpec {
  std::string name;
  double youngs_modulus = 0.0;  // Pa
  double poisson_ratio = 0.3;
  double density = 0.0;  // kg/m^3
  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
};

// A run of equal Timoshenko beam elements between two axial stations.
struct ShaftRunSpec {
  double from = 0.0;  // m
  double to = 0.0;    // m
  int elements = 1;
  double outer_diameter = 0.0;  // m
  double inner_diameter = 0.0;  // m
  MaterialSpec material;        // resolved from [materials.NAME]
  bool shear = true;            // false: Euler-Bernoulli (zero-shear limit)
  double rayleigh_mass = 0.0;       // a in D = a M + b K, 1/s
  double rayleigh_stiffness = 0.0;  // b, s
  std::vector<int> stations;  // node index of each element end (elements + 1), by the reader
};

// Every node of the rotor, sorted by x: the stations of the shaft runs (on_shaft, 4 DOFs:
// y, z, rotation about y, rotation about z) and lumped nodes off the shaft (2 DOFs: y, z).
// A lumped node placed at a shaft station is merged into it and gives it its name.
struct NodeSpec {
  std::string name;  // "" for unnamed shaft stations; shown as "node N" (1-based)
  double x = 0.0;    // m
  double mass = 0.0;  // lateral point mass, kg (0 allowed: massless journal)
  bool on_shaft = false;
};

inline constexpr int kGround = -1;  // node index meaning "the fixed frame"

// Isotropic lateral spring (and optional dashpot) between two nodes or a node and ground.
struct SpringSpec {
  int node_a = kGround;
  int node_b = kGround;
  double stiffness = 0.0;  // N/m
  double damping = 0.0;    // N s/m
};

struct DiskSpec {
  int node = 0;
  double mass = 0.0;               // kg
  double polar_inertia = 0.0;      // kg m^2
  double diametral_inertia = 0.0;  // kg m^2
  double damping = 0.0;            // lateral viscous damping to ground, N s/m
};

struct UnbalanceSpec {
  int node = 0;
  double mass = 0.0;    // kg
  double radius = 0.0;  // m (sign allowed: a negative radius is the opposite phase)
  double phase = 0.0;   // rad
};

// Rigid support: the listed lateral DOFs of a node are fixed (kinematic constraint).
// Run-ups eliminate them; the eigenanalysis replaces them by penalty springs.
struct SupportSpec {
  int node = 0;
  bool fix_y = true;
  bool fix_z = true;
};

struct RotorSpec {
  Eigen::Vector2d gravity{0.0, -9.81};  // (y, z), m/s^2
  std::vector<ShaftRunSpec> shaft;
  std::vector<NodeSpec> nodes;
  std::vector<SpringSpec> springs;
  std::vector<DiskSpec> disks;
  std::vector<UnbalanceSpec> unbalance;
  std::vector<SupportSpec> supports;
};

enum class FilmModelKind { kShort, kLong, kReynolds };
enum class CavitationKind { kGumbel, kReynolds, kSmooth };
enum class ProfileSurface { kBore, kJournal };  // outer / inner surface of the film
// Reynolds film nodes in phi: uniform, or clustered at the thinnest film by a map that
// follows the journal (reynolds_grid.h).
enum class PhiGridKind { kUniform, kGap };

// c(phi) = c_nom (1 + amplitude cos(lobes (phi - phase))) on the given surface.
struct ProfileSpec {
  int lobes = 0;
  double amplitude = 0.0;  // delta c / c_nom, in [0, 1)
  double phase = 0.0;      // rad
  ProfileSurface surface = ProfileSurface::kBore;
};

// Rectangle in phi x x with a prescribed absolute pressure (oil inlet).
struct SupplyZoneSpec {
  double phi_from = 0.0, phi_to = 0.0;  // rad
  double x_from = 0.0, x_to = 0.0;      // m, from the bearing centre
  double pressure = 0.0;                // Pa, absolute
};

struct FilmSpec {
  double radius = 0.0;     // journal (inner surface) radius R_i, m
  double length = 0.0;     // m
  double clearance = 0.0;  // nominal radial clearance, m
  double viscosity = 0.0;  // Pa s
  FilmModelKind model = FilmModelKind::kShort;
  CavitationKind cavitation = CavitationKind::kGumbel;
  int n_phi = 48;
  int n_x = 12;
  PhiGridKind phi_grid = PhiGridKind::kUniform;  // kGap: no supply zones
  double ambient_pressure = 0.0;     // Pa, absolute, at both axial ends
  double cavitation_pressure = 0.0;  // Pa, absolute
  std::optional<ProfileSpec> profile;
  std::vector<SupplyZoneSpec> supply;
};

enum class BearingKind { kLinear, kJournal, kFloatingRing };

// Linear bearing: force on the journal F = -K(omega) q - C(omega) q_dot with
// K(omega) = K_table(speed) + omega * K_speed (omega in rad/s), likewise C.
struct LinearBearingSpec {
  Eigen::Matrix2d stiffness = Eigen::Matrix2d::Zero();        // N/m
  Eigen::Matrix2d damping = Eigen::Matrix2d::Zero();          // N s/m
  Eigen::Matrix2d speed_stiffness = Eigen::Matrix2d::Zero();  // N s/m (per rad/s)
  Eigen::Matrix2d speed_damping = Eigen::Matrix2d::Zero();    // N s^2/m
  // Optional table over speed, linear interpolation, constant beyond the ends.
  std::vector<double> table_speeds_hz;
  std::vector<Eigen::Matrix2d> table_stiffness;
  std::vector<Eigen::Matrix2d> table_damping;
};

struct BearingSpec {
  std::string name;
  int node = 0;
  BearingKind kind = BearingKind::kLinear;
  LinearBearingSpec linear;  // kLinear
  FilmSpec film;             // kJournal
  FilmSpec inner, outer;     // kFloatingRing; outer.radius is the ring's outer radius
  double ring_mass = 0.0;            // kg
  double ring_polar_inertia = 0.0;   // kg m^2 (0: ring speed is algebraic)
};

enum class OperatingPoint { kEquilibrium, kTransient };

struct CampbellSpec {
  std::vector<double> speeds_hz;  // from {from, to, count} or a list
  OperatingPoint linearize_about = OperatingPoint::kEquilibrium;
  double settle_time = 0.5;  // s
  int modes = 8;             // modes reported per speed (lowest frequency first)
  double penalty_stiffness = 1e12;  // N/m, for constraints replaced by penalties
};

enum class SpeedProfileKind { kConstant, kLinear, kCosine, kTable };

// [runup.perturbation]: a persistent band-limited pseudo-random force that seeds the
// subsynchronous response at a known level (docs/case-format.md). Per node and direction a
// sum of cosines at band_low_hz + (k + 1/2) line_spacing_hz below band_high_hz, each of
// amplitude sqrt(2 level^2 line_spacing_hz) (one-sided spectral level `level`), with
// phases drawn from `seed`: smooth in time, so IDA's steps see a smooth right-hand side.
struct PerturbationSpec {
  bool given = false;    // the case has the section (else: off in runup, on in verify)
  bool enabled = false;  // the force acts in the run-up
  // N/sqrt(Hz), one-sided, when level_given; else with_level (transient/runup_perturbation.h)
  // sets 3e-6 /sqrt(Hz) of the static load per perturbed node.
  double level = 0.0;
  bool level_given = false;
  double band_low_hz = 5.0, band_high_hz = 1000.0;
  double line_spacing_hz = 1.0;
  std::uint64_t seed = 1;
  std::vector<int> nodes;  // node indices; empty: every bearing's node
};

struct RunupSpec {
  SpeedProfileKind profile = SpeedProfileKind::kCosine;
  double speed_start_hz = 0.0;
  double speed_end_hz = 0.0;
  double hold = 0.0;      // t_B, s
  double ramp_end = 0.0;  // t_C, s
  double duration = 0.0;  // s
  std::vector<double> table_times, table_speeds_hz;  // kTable
  double sample_rate = 20000.0;  // Hz
  double rtol = 1e-6;
  double atol = 1e-9;  // m (scaled per DOF kind by the integrator)
  std::vector<std::string> record;  // channel names; empty: the defaults
  PerturbationSpec perturbation;
};

struct SpectrogramSpec {
  double window = 0.11;  // s
  double shift = 0.066;  // s
  std::string channel;   // "" : the first bearing's journal y
  double threshold = 0.01;  // onset threshold, fraction of the clearance
};

// Which run-up onset verify compares with the linear one: the lag-free one where the measured
// growth rate crosses zero (with the growth rates against Re lambda), or the threshold
// crossing (the comparison before issue 17; see the Laval cases for why they keep it).
enum class VerifyOnset { kGrowth, kThreshold };

struct VerifySpec {
  VerifyOnset onset = VerifyOnset::kGrowth;
  // Largest |growth onset - linear onset| / linear onset that agrees, and the largest
  // RMS difference of the measured and linear growth rates relative to their RMS.
  double tolerance = 0.05;
  double growth_tolerance = 0.25;
  // Whether verify's run-up keeps the rotor's unbalance. Off by default: the linear analysis
  // describes the autonomous system about the static equilibrium (as `whirl cycles`).
  bool unbalance = false;
};

struct CaseSpec {
  std::string file;  // path it was read from
  std::string name;
  std::string description;
  RotorSpec rotor;
  std::vector<BearingSpec> bearings;
  CampbellSpec campbell;
  RunupSpec runup;
  SpectrogramSpec spectrogram;
  VerifySpec verify;
  // Remarks for the user that are not problems, located like them (e.g. keys of another
  // speed profile ignored because --set switched the profile); the CLI prints them.
  std::vector<std::string> notes;
};

// Name of node i for messages: its name, or "node N" (1-based).
std::string node_label(const RotorSpec& rotor, int node);

// Nodes whose displacements a run-up records by default (transient/recorder.h): the named
// ones and those that carry a bearing, a disk or an unbalance.
std::set<int> recorded_nodes(const CaseSpec& spec);

}  // namespace whirl
