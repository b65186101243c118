// The Laval/Jeffcott rotor of paper App. A.1 as a case for tests and benchmarks: the rotor of
// the shipped cases/laval_circular.toml (disk 2.5 kg between two half-shaft springs of
// 3e6 N/m, massless journals 1.3819 m apart, gravity, unbalance 10e-6 kg m at the disk), in
// the paper's short-bearing films (R = 9 mm, L = 10 mm, c = 3.58e-3 R, eta = 6.4 mPa s) or in
// linear bearings. Read through the case reader, so --set style overrides apply.
#pragma once

#include <fmt/format.h>

#include <Eigen/Core>
#include <fstream>
#include <sstream>
#include <stdexcept>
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
  std::string runup{};    // keys of the [runup] table; empty: no [runup] table
};

// The part of `text` from `from` (inclusive) to `to` (exclusive); a missing marker means the
// shipped case changed shape, which must fail the tests, not silently change the rotor.
inline std::string laval_section(const std::string& text, const std::string& from,
                                 const std::string& to) {
  const auto begin = text.find(from), end = text.find(to);
  if (begin == std::string::npos || end == std::string::npos || end < begin)
    throw std::logic_error("cases/laval_circular.toml: expected '" + from + "' before '" + to + "'");
  return text.substr(begin, end - begin);
}

// Nodes: 0 journal_left, 1 disk, 2 journal_right. overrides as for read_case_string().
// The rotor ([rotor], its nodes, springs and unbalance) is read from the shipped case; the
// bearings, the [runup] table and the name are the LavalCase's.
inline CaseSpec laval_case(const LavalCase& c, const std::vector<std::string>& overrides = {}) {
  std::ifstream in(std::string(WHIRL_SOURCE_DIR) + "/cases/laval_circular.toml");
  std::stringstream shipped;
  shipped << in.rdbuf();
  const std::string text = shipped.str();
  const std::string rotor = laval_section(text, "[rotor]", "[[rotor.unbalance]]");
  const std::string unbalance = laval_section(text, "[[rotor.unbalance]]", "[[bearings]]");
  const std::string case_text = fmt::format(
      "[case]\nname = \"{}\"\n{}{}[[bearings]]\nname = \"left\"\nat = \"journal_left\"\n{}"
      "[[bearings]]\nname = \"right\"\nat = \"journal_right\"\n{}{}",
      c.name, rotor, c.unbalance ? unbalance : "", c.left_bearing, c.right_bearing,
      c.runup.empty() ? "" : "[runup]\n" + c.runup);
  return read_case_string(case_text, c.name + ".toml", overrides);
}

}  // namespace whirl::test
