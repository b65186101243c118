// Reader of [rotor]: shaft runs and lumped nodes merged into the node list, then the
// springs, disks, unbalance and supports that refer to those nodes.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "io/case_parts.h"

namespace whirl::case_io {

namespace {

constexpr int kMaxElements = 10000;  // per shaft run

struct RunSource {
  std::size_t index;  // into RotorSpec::shaft
  const toml::node* from;
  std::string path;
};

using Tables = std::vector<std::pair<const toml::table*, std::string>>;

class RotorReader {
 public:
  RotorReader(Context& ctx, const Materials& materials, RotorSpec& rotor)
      : ctx_(ctx), materials_(materials), rotor_(rotor) {}

  void read(Section s) {
    auto& rotor = rotor_;
    if (const auto* g = s.get("gravity")) {
      if (const auto* a = ctx_.array(*g, s.key_path("gravity"), 2, "[g_y, g_z] (m/s^2)")) {
        for (int i = 0; i < 2; ++i) {
          if (auto v = ctx_.quantity((*a)[static_cast<std::size_t>(i)],
                                     fmt::format("rotor.gravity[{}]", i),
                                     QuantityKind::kAcceleration, kAnyValue)) {
            rotor.gravity[i] = *v;
          }
        }
      }
    }
    std::vector<RunSource> runs;
    for (auto [t, path] : s.tables("shaft")) {
      if (auto run = read_shaft_run(Section(ctx_, *t, path))) {
        runs.push_back({rotor.shaft.size(), t->get("from"), path});
        rotor.shaft.push_back(std::move(*run));
      }
    }
    const auto node_tables = s.tables("nodes");
    if (runs.empty() && node_tables.empty() && !s.has("shaft") && !s.has("nodes")) {
      ctx_.add(s.table(),
               "rotor: empty rotor; expected at least one [[rotor.shaft]] run or "
               "[[rotor.nodes]] node");
    }
    check_overlaps(runs);
    build_nodes(node_tables);
    assign_stations();
    for (auto [t, path] : s.tables("springs")) read_spring(Section(ctx_, *t, path));
    for (auto [t, path] : s.tables("disks")) read_disk(Section(ctx_, *t, path));
    for (auto [t, path] : s.tables("unbalance")) read_unbalance(Section(ctx_, *t, path));
    for (auto [t, path] : s.tables("supports")) read_support(Section(ctx_, *t, path));
    s.finish();
  }

 private:
  std::optional<ShaftRunSpec> read_shaft_run(Section s) {
    ShaftRunSpec run;
    const auto from = s.quantity("from", QuantityKind::kLength, kAnyValue, true);
    const auto to = s.quantity("to", QuantityKind::kLength, kAnyValue, true);
    if (from && to && !(*to > *from)) {
      ctx_.add(*s.get("to"), fmt::format("{} = {} m; expected > from ({} m)", s.key_path("to"),
                                         format_number(*to), format_number(*from)));
    }
    // The cap keeps a typo from allocating millions of nodes.
    run.elements = s.integer("elements", 1, false, kMaxElements).value_or(1);
    const auto od = s.quantity("outer_diameter", QuantityKind::kLength, kPositive, true);
    const auto id = s.quantity("inner_diameter", QuantityKind::kLength, kNonNegative, false);
    if (od && id && !(*id < *od)) {
      ctx_.add(*s.get("inner_diameter"),
               fmt::format("{} = {} m; expected < outer_diameter ({} m)",
                           s.key_path("inner_diameter"), format_number(*id), format_number(*od)));
    }
    if (auto material = s.string("material", true)) {
      if (const auto it = materials_.find(*material); it != materials_.end()) {
        run.material = it->second;
      } else {
        std::vector<std::string> names;
        for (const auto& [name, m] : materials_) names.push_back(name);
        const auto guess = closest(*material, names);
        s.bad(
            *s.get("material"), "material",
            names.empty()
                ? std::string("the name of a [materials.NAME] table (none defined)")
                : fmt::format("one of the materials: {}{}", joined(names, "\""),
                              guess.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", guess)));
      }
    }
    if (const auto* r = s.get("rayleigh")) {
      if (const auto* a = ctx_.array(*r, s.key_path("rayleigh"), 2,
                                     "[a, b] with D = a M + b K (a in 1/s, b in s)")) {
        run.rayleigh_mass = ctx_.quantity((*a)[0], s.key_path("rayleigh") + "[0]",
                                          QuantityKind::kFrequency, kNonNegative)
                                .value_or(0.0);
        run.rayleigh_stiffness = ctx_.quantity((*a)[1], s.key_path("rayleigh") + "[1]",
                                               QuantityKind::kTime, kNonNegative)
                                     .value_or(0.0);
      }
    }
    run.shear = s.boolean("shear").value_or(true);
    s.finish();
    if (!from || !to || !(*to > *from)) return std::nullopt;
    run.from = *from;
    run.to = *to;
    run.outer_diameter = od.value_or(0.0);
    run.inner_diameter = id.value_or(0.0);
    return run;
  }

  // Shaft runs must not overlap: element connectivity would be ambiguous.
  void check_overlaps(const std::vector<RunSource>& runs) {
    const auto& rotor = rotor_;
    std::vector<RunSource> sorted = runs;
    std::sort(sorted.begin(), sorted.end(), [&](const RunSource& a, const RunSource& b) {
      return rotor.shaft[a.index].from < rotor.shaft[b.index].from;
    });
    for (std::size_t k = 1; k < sorted.size(); ++k) {
      const auto& prev = rotor.shaft[sorted[k - 1].index];
      const auto& next = rotor.shaft[sorted[k].index];
      if (next.from < prev.to - kSameX) {
        ctx_.add(*sorted[k].from,
                 fmt::format("{}.from = {} m; expected >= {} m, the end of {} (shaft runs must "
                             "not overlap)",
                             sorted[k].path, format_number(next.from), format_number(prev.to),
                             sorted[k - 1].path));
      }
    }
  }

  // Shaft stations plus lumped nodes, merged and sorted by x (see case_spec.h).
  void build_nodes(const Tables& node_tables) {
    auto& rotor = rotor_;
    struct Entry {
      NodeSpec node;
      const toml::node* merged_from = nullptr;  // lumped node merged into this station
      std::string merged_path;
    };
    std::vector<Entry> entries;
    for (const auto& run : rotor.shaft) {
      for (int i = 0; i <= run.elements; ++i) {
        const double x = run.from + (run.to - run.from) * i / run.elements;
        const bool known = std::any_of(entries.begin(), entries.end(), [&](const Entry& e) {
          return std::abs(e.node.x - x) < kSameX;
        });
        if (!known) entries.push_back({NodeSpec{"", x, 0.0, true}, nullptr, ""});
      }
    }
    const std::size_t stations = entries.size();
    std::map<std::string, std::string> names;  // name -> path of its definition
    for (const auto& [t, path] : node_tables) {
      Section s(ctx_, *t, path);
      NodeSpec node;
      if (auto name = s.string("name", false)) {
        const auto* n = s.get("name");
        if (*name == "ground" || looks_like_quantity(*name)) {
          s.bad(*n, "name", "a name that is neither \"ground\" nor a number");
        } else if (const auto it = names.find(*name); it != names.end()) {
          s.bad(*n, "name", fmt::format("a unique name ('{}' is also {})", *name, it->second));
        } else {
          names[*name] = path;
          node.name = *name;
        }
      }
      const auto x = s.quantity("x", QuantityKind::kLength, kAnyValue, true);
      node.mass = s.quantity_or("mass", QuantityKind::kMass, 0.0, kNonNegative);
      s.finish();
      if (!x) continue;
      node.x = *x;
      auto station = std::find_if(entries.begin(), entries.begin() + stations,
                                  [&](const Entry& e) { return std::abs(e.node.x - *x) < kSameX; });
      if (station == entries.begin() + stations) {
        entries.push_back({node, nullptr, ""});
      } else if (station->merged_from != nullptr) {
        ctx_.add(*s.get("x"),
                 fmt::format("{}.x = {} m; expected a position not taken by {}, which already "
                             "sits on this shaft station (lumped nodes never merge with each "
                             "other)",
                             path, format_number(*x), station->merged_path));
      } else {
        station->node.name = node.name;
        station->node.mass += node.mass;
        station->merged_from = s.get("x");
        station->merged_path = path;
      }
    }
    std::stable_sort(entries.begin(), entries.end(),
                     [](const Entry& a, const Entry& b) { return a.node.x < b.node.x; });
    for (auto& e : entries) rotor.nodes.push_back(std::move(e.node));
  }

  // The node index of each element end of each shaft run.
  void assign_stations() {
    auto& rotor = rotor_;
    for (auto& run : rotor.shaft) {
      for (int i = 0; i <= run.elements; ++i) {
        const double x = run.from + (run.to - run.from) * i / run.elements;
        for (std::size_t n = 0; n < rotor.nodes.size(); ++n) {
          if (rotor.nodes[n].on_shaft && std::abs(rotor.nodes[n].x - x) < kSameX) {
            run.stations.push_back(static_cast<int>(n));
            break;
          }
        }
      }
    }
  }

  void read_spring(Section s) {
    SpringSpec spring;
    bool ok = true;
    if (const auto* b = s.get("between")) {
      if (const auto* a = ctx_.array(*b, s.key_path("between"), 2,
                                     "[A, B], two node names, x positions or \"ground\"")) {
        const auto na = resolve_node((*a)[0], s.key_path("between") + "[0]", true);
        const auto nb = resolve_node((*a)[1], s.key_path("between") + "[1]", true);
        if (na && nb && *na == *nb) {
          s.bad(*b, "between", "two different nodes (or a node and \"ground\")");
        }
        ok = na && nb && *na != *nb;
        if (ok) {
          spring.node_a = *na;
          spring.node_b = *nb;
        }
      } else {
        ok = false;
      }
    } else {
      s.missing("between", "[A, B], two node names, x positions or \"ground\"");
      ok = false;
    }
    const auto k = s.quantity("stiffness", QuantityKind::kStiffness, kNonNegative, true);
    spring.stiffness = k.value_or(0.0);
    spring.damping = s.quantity_or("damping", QuantityKind::kDamping, 0.0, kNonNegative);
    s.finish();
    if (ok && k) rotor_.springs.push_back(spring);
  }

  void read_disk(Section s) {
    const auto node = node_at(s, "at", false);
    const auto mass = s.quantity("mass", QuantityKind::kMass, kPositive, true);
    DiskSpec disk{.node = node.value_or(0), .mass = mass.value_or(0.0)};
    disk.polar_inertia = s.quantity_or("polar_inertia", QuantityKind::kInertia, 0.0, kNonNegative);
    disk.diametral_inertia =
        s.quantity_or("diametral_inertia", QuantityKind::kInertia, 0.0, kNonNegative);
    disk.damping = s.quantity_or("damping", QuantityKind::kDamping, 0.0, kNonNegative);
    if (node && !rotor_.nodes[static_cast<std::size_t>(*node)].on_shaft) {
      for (const char* key : {"polar_inertia", "diametral_inertia"}) {
        const auto* n = s.get(key);
        const double value = key[0] == 'p' ? disk.polar_inertia : disk.diametral_inertia;
        if (n != nullptr && value > 0.0) {
          ctx_.add(*n, fmt::format("{} = {} kg m^2; expected 0 at {}, a lumped node off the "
                                   "shaft without rotation DOFs (the inertia would be lost)",
                                   s.key_path(key), format_number(value), describe_node(rotor_, *node)));
        }
      }
    }
    s.finish();
    if (node && mass) rotor_.disks.push_back(disk);
  }

  void read_unbalance(Section s) {
    const auto node = node_at(s, "at", false);
    const auto mass = s.quantity("mass", QuantityKind::kMass, kNonNegative, true);
    const auto radius = s.quantity("radius", QuantityKind::kLength, kAnyValue, true);
    const UnbalanceSpec u{.node = node.value_or(0),
                          .mass = mass.value_or(0.0),
                          .radius = radius.value_or(0.0),
                          .phase = s.angle_deg_or("phase_deg", 0.0)};
    s.finish();
    if (node && mass && radius) rotor_.unbalance.push_back(u);
  }

  void read_support(Section s) {
    SupportSpec support;
    const auto node = node_at(s, "at", false);
    if (const auto* f = s.get("fix")) {
      const auto* a = ctx_.array(*f, s.key_path("fix"), 0, "a non-empty list of \"y\", \"z\"");
      if (a != nullptr) {
        support.fix_y = support.fix_z = false;
        for (const auto& e : *a) {
          const auto* str = e.as_string();
          bool& flag = str != nullptr && str->get() == "z" ? support.fix_z : support.fix_y;
          if (str == nullptr || (str->get() != "y" && str->get() != "z") || flag) {
            s.bad(*f, "fix", "a list of distinct directions \"y\", \"z\"");
            break;
          }
          flag = true;
        }
      }
    }
    s.finish();
    if (node) {
      support.node = *node;
      rotor_.supports.push_back(support);
    }
  }

  std::optional<int> node_at(Section& s, std::string_view key, bool allow_ground) {
    return case_io::node_at(s, rotor_, key, allow_ground);
  }
  std::optional<int> resolve_node(const toml::node& n, const std::string& key, bool allow_ground) {
    return case_io::resolve_node(ctx_, rotor_, n, key, allow_ground);
  }

  Context& ctx_;
  const Materials& materials_;
  RotorSpec& rotor_;
};

}  // namespace

void read_rotor(Section s, const Materials& materials, RotorSpec& rotor) {
  RotorReader(s.context(), materials, rotor).read(s);
}

}  // namespace whirl::case_io
