// Node references in a case: a node by name, "node N" label or x position, with the
// nearest nodes named when there is none.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "io/case_parts.h"

namespace whirl::case_io {

namespace {

// Up to three nodes nearest to x, or by name.
std::string nearest_nodes(const RotorSpec& rotor, std::optional<double> x, const std::string& name) {
  const auto& nodes = rotor.nodes;
  if (nodes.empty()) return "the rotor has no nodes";
  std::vector<int> order(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) order[i] = static_cast<int>(i);
  const auto score = [&](int i) {
    const auto& node = nodes[static_cast<std::size_t>(i)];
    return x ? std::abs(node.x - *x)
             : static_cast<double>(edit_distance(name, node_label(rotor, i)));
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return score(a) < score(b); });
  order.resize(std::min<std::size_t>(order.size(), 3));
  std::vector<std::string> items;
  for (int i : order) items.push_back(describe_node(rotor, i));
  return "nearest nodes: " + joined(items);
}

}  // namespace

std::string describe_node(const RotorSpec& rotor, int n) {
  return fmt::format("{} (x = {} m)", node_label(rotor, n),
                     format_number(rotor.nodes[static_cast<std::size_t>(n)].x));
}

// A node by name, "node N" label, or x position (number or length string).
std::optional<int> resolve_node(Context& ctx, const RotorSpec& rotor, const toml::node& n,
                                const std::string& key, bool allow_ground) {
  const auto& nodes = rotor.nodes;
  const std::string expected =
      allow_ground ? "a node name, an x position or \"ground\"" : "a node name or an x position";
  std::optional<double> x;
  std::string name;
  if (const auto* s = n.as_string(); s != nullptr && !looks_like_quantity(s->get())) {
    name = s->get();
    if (name == "ground") {
      if (allow_ground) return kGround;
      ctx.add(n, fmt::format("{} = {}; expected {} (not ground)", key, show(n), expected));
      return std::nullopt;
    }
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (node_label(rotor, static_cast<int>(i)) == name) return static_cast<int>(i);
    }
    ctx.add(n, fmt::format("{} = {}; expected {}: no node is named '{}' ({})", key, show(n),
                            expected, name, nearest_nodes(rotor, std::nullopt, name)));
    return std::nullopt;
  }
  if (n.is_number() || n.is_string()) {
    x = ctx.quantity(n, key, QuantityKind::kLength, kAnyValue);
    if (!x) return std::nullopt;
  } else {
    ctx.add(n, fmt::format("{} = {}; expected {}", key, show(n), expected));
    return std::nullopt;
  }
  std::vector<int> hits;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (std::abs(nodes[i].x - *x) < kSameX) hits.push_back(static_cast<int>(i));
  }
  if (hits.size() == 1) return hits.front();
  if (hits.empty()) {
    ctx.add(n, fmt::format("{} = {}; expected the position of a node: no node at x = {} m ({})",
                            key, show(n), format_number(*x), nearest_nodes(rotor, x, "")));
  } else {
    std::vector<std::string> items;
    for (int i : hits) items.push_back(node_label(rotor, i));
    ctx.add(n, fmt::format("{} = {}; x = {} m is ambiguous: nodes {} are all there; expected "
                            "the node's name",
                            key, show(n), format_number(*x), joined(items, "'")));
  }
  return std::nullopt;
}

std::optional<int> node_at(Section& s, const RotorSpec& rotor, std::string_view key,
                           bool allow_ground) {
  const auto* n = s.get(key);
  if (n == nullptr) {
    s.missing(key, "a node name or an x position");
    return std::nullopt;
  }
  return resolve_node(s.context(), rotor, *n, s.key_path(key), allow_ground);
}

}  // namespace whirl::case_io
