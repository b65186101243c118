// The Laval/Jeffcott rotor of paper App. A.1 as a case for tests and benchmarks: disk 2.5 kg
// between two half-shaft springs of 3e6 N/m (6e6 N/m at the disk with both journals held),
// massless journals 1.3819 m apart, gravity, unbalance 10e-6 kg m at the disk; in the
// paper's short-bearing films (R = 9 mm, L = 10 mm, c = 3.58e-3 R, eta = 6.4 mPa s) or in
// linear bearings. Read through the case reader, so --set style overrides apply.
#pragma once

#include <fmt/format.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "io/case_reader.h"
#include "io/case_spec.h"

namespace whirl::test {

// Keys of a [[bearings]] table after name and at: the paper's short-bearing film.
inline std::string laval_film_bearing() {
  return R"(type = "journal"
[bearings.film]
radius = "9 mm"
length = "10 mm"
relative_clearance = 3.58e-3
viscosity = "6.4 mPa s"
model = "short"
cavitation = "gumbel"
)";
}

// Keys of a [[bearings]] table after name and at: a linear bearing (N/m, N s/m).
inline std::string laval_linear_bearing(const Eigen::Matrix2d& stiffness,
                                        const Eigen::Matrix2d& damping) {
  // 17 significant digits: the reader gets the doubles back exactly.
  const auto matrix = [](const Eigen::Matrix2d& m) {
    return fmt::format("[[{:.16e}, {:.16e}], [{:.16e}, {:.16e}]]", m(0, 0), m(0, 1), m(1, 0),
                       m(1, 1));
  };
  return fmt::format("type = \"linear\"\nstiffness = {}\ndamping = {}\n", matrix(stiffness),
                     matrix(damping));
}

// What differs between the uses of the rotor.
struct LavalCase {
  std::string name = "laval";
  std::string left_bearing = laval_film_bearing();   // at journal_left
  std::string right_bearing = laval_film_bearing();  // at journal_right
  bool unbalance = true;  // 10e-6 kg m at the disk; false: free vibration only
  std::string runup;      // keys of the [runup] table; empty: no [runup] table
};

// Nodes: 0 journal_left, 1 disk, 2 journal_right. overrides as for read_case_string().
inline CaseSpec laval_case(const LavalCase& c, const std::vector<std::string>& overrides = {}) {
  constexpr const char* kUnbalance =
      "[[rotor.unbalance]]\nat = \"disk\"\nmass = 10e-6\nradius = 1.0\n";
  const std::string text = fmt::format(R"([case]
name = "{}"
[rotor]
gravity = [0.0, -9.81]
[[rotor.nodes]]
name = "journal_left"
x = 0.0
mass = 0.0
[[rotor.nodes]]
name = "disk"
x = 0.69095
mass = 2.5
[[rotor.nodes]]
name = "journal_right"
x = 1.3819
mass = 0.0
[[rotor.springs]]
between = ["journal_left", "disk"]
stiffness = 3e6
[[rotor.springs]]
between = ["disk", "journal_right"]
stiffness = 3e6
{}[[bearings]]
name = "left"
at = "journal_left"
{}[[bearings]]
name = "right"
at = "journal_right"
{}{})",
                                       c.name, c.unbalance ? kUnbalance : "", c.left_bearing,
                                       c.right_bearing, c.runup.empty() ? "" : "[runup]\n" + c.runup);
  return read_case_string(text, c.name + ".toml", overrides);
}

}  // namespace whirl::test
