// Helpers on CaseSpec (case_spec.h).
#include "io/case_spec.h"

#include <fmt/format.h>

#include <algorithm>

namespace whirl {

std::string node_label(const RotorSpec& rotor, int node) {
  if (node == kGround) return "ground";
  const auto& name = rotor.nodes.at(static_cast<std::size_t>(node)).name;
  return name.empty() ? fmt::format("node {}", node + 1) : name;
}

std::set<int> recorded_nodes(const CaseSpec& spec) {
  const RotorSpec& rotor = spec.rotor;
  std::set<int> marked;
  for (std::size_t i = 0; i < rotor.nodes.size(); ++i)
    if (!rotor.nodes[i].name.empty()) marked.insert(static_cast<int>(i));
  for (const auto& b : spec.bearings) marked.insert(b.node);
  for (const auto& d : rotor.disks) marked.insert(d.node);
  for (const auto& u : rotor.unbalance) marked.insert(u.node);
  return marked;
}

}  // namespace whirl
