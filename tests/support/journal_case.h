// The smallest model with a bearing, for tests of bearings inside the whole chain (equilibrium,
// linearization, eigenvalues): one lumped journal node of a given mass in one bearing, under
// gravity in -z.
#pragma once

#include "io/case_spec.h"

namespace whirl::test {

// Node 0 "journal" at x = 0 with `mass` (kg), carried by `bearing` (placed at node 0); gravity
// (0, -gravity) m/s^2.
inline CaseSpec journal_in_bearing(double mass, BearingSpec bearing, double gravity = 9.81) {
  CaseSpec spec;
  spec.rotor.gravity = {0.0, -gravity};
  NodeSpec journal;
  journal.name = "journal";
  journal.mass = mass;
  spec.rotor.nodes.push_back(journal);
  bearing.node = 0;
  spec.bearings.push_back(bearing);
  return spec;
}

}  // namespace whirl::test
