// Case reader: TOML text -> --set overrides applied to the tree -> validated CaseSpec.
// Every problem is collected with its location (file:line:col or the --set argument) and
// thrown together as one InputError. The schema is documented in docs/case-format.md.
#include "io/case_reader.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <unordered_map>
#include <utility>

#include "units/quantity.h"

namespace whirl {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;
constexpr double kSameX = 1e-9;  // m: stations closer than this are the same node
constexpr std::string_view kSetPrefix = "--set ";
constexpr int kMaxElements = 10000;  // per shaft run

// ---------------------------------------------------------------- message helpers

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1] ? 1 : 0)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// The option closest to word if it is close enough to be a typo, else "".
std::string closest(std::string_view word, const std::vector<std::string>& options) {
  const std::size_t limit = word.size() >= 5 ? 2 : 1;
  std::string best;
  std::size_t best_distance = limit + 1;
  for (const auto& option : options) {
    const std::size_t d = edit_distance(word, option);
    if (d < best_distance) {
      best = option;
      best_distance = d;
    }
  }
  return best;
}

std::string joined(const std::vector<std::string>& items, std::string_view quote = "") {
  std::string text;
  for (const auto& item : items) {
    if (!text.empty()) text += ", ";
    text += fmt::format("{}{}{}", quote, item, quote);
  }
  return text;
}

// Ten significant digits: enough to tell values apart, without conversion noise
// (32.22 um is 3.222e-05 m, not 3.2219999999999997e-05 m).
std::string format_number(double v) { return fmt::format("{:.10g}", v); }

// A value as written, compactly, for messages.
std::string show(const toml::node& n) {
  if (const auto* s = n.as_string()) return fmt::format("\"{}\"", s->get());
  if (const auto* i = n.as_integer()) return fmt::format("{}", i->get());
  if (const auto* f = n.as_floating_point()) return format_number(f->get());
  if (const auto* b = n.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* a = n.as_array()) {
    std::vector<std::string> items;
    for (const auto& e : *a) items.push_back(show(e));
    return "[" + joined(items) + "]";
  }
  if (const auto* t = n.as_table()) {
    std::vector<std::string> items;
    for (const auto& [k, v] : *t) items.push_back(fmt::format("{} = {}", k.str(), show(v)));
    return "{" + joined(items) + "}";
  }
  std::ostringstream os;
  n.visit([&](const auto& v) { os << v; });
  return os.str();
}

// A closed/open interval check on a value in SI.
struct Check {
  double lo = -kInf;
  double hi = kInf;
  bool lo_open = false;
  bool hi_open = false;

  bool bounded() const { return std::isfinite(lo) || std::isfinite(hi); }
  bool ok(double v) const {
    return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string text(QuantityKind kind) const {
    const std::string unit = si_unit(kind);
    const auto bound = [&](double b) {
      return b == 0.0 || unit.empty() ? format_number(b)
                                      : fmt::format("{} {}", format_number(b), unit);
    };
    if (std::isfinite(lo) && std::isfinite(hi)) {
      return fmt::format("in {}{}, {}{}", lo_open ? '(' : '[', format_number(lo), format_number(hi),
                         hi_open ? ')' : ']') +
             (unit.empty() ? "" : " " + unit);
    }
    if (std::isfinite(lo)) return fmt::format("{} {}", lo_open ? ">" : ">=", bound(lo));
    if (std::isfinite(hi)) return fmt::format("{} {}", hi_open ? "<" : "<=", bound(hi));
    return "a finite number";
  }
};

constexpr Check kAnyValue{};
constexpr Check kPositive{0.0, kInf, true, false};
constexpr Check kNonNegative{0.0, kInf, false, false};
Check above(double lo) { return {lo, kInf, true, false}; }
Check at_least(double lo) { return {lo, kInf, false, false}; }

std::string type_expectation(QuantityKind kind) {
  const std::string unit = si_unit(kind);
  if (unit.empty()) return "a number";
  return fmt::format("{} (a number in {} or a string such as \"1.5 {}\")", quantity_name(kind),
                     unit, unit);
}

// ---------------------------------------------------------------- context and sections

class Context {
 public:
  explicit Context(std::string file) : file_(std::move(file)) {}

  std::string where(const toml::node& n) const {
    if (const auto it = origins_.find(&n); it != origins_.end()) return it->second;
    const auto& src = n.source();
    if (src.path && src.path->starts_with(kSetPrefix)) return *src.path;
    if (src.begin.line == 0) return file_;
    return fmt::format("{}:{}:{}", file_, src.begin.line, src.begin.column);
  }
  void add(const toml::node& at, const std::string& text) {
    problems_.push_back(where(at) + ": " + text);
  }
  void add(const std::string& problem) { problems_.push_back(problem); }
  void set_origin(const toml::node& n, const std::string& origin) { origins_[&n] = origin; }
  const std::vector<std::string>& problems() const { return problems_; }

  // A quantity from a number (SI, or degrees if degrees) or a "value unit" string.
  std::optional<double> quantity(const toml::node& n, const std::string& name, QuantityKind kind,
                                 const Check& check, bool degrees = false) {
    double v = 0.0;
    bool plain = true;
    if (const auto* i = n.as_integer()) {
      v = static_cast<double>(i->get());
    } else if (const auto* f = n.as_floating_point()) {
      v = f->get();
    } else if (const auto* s = n.as_string()) {
      try {
        const QuantityText q = split_quantity(s->get(), kind);
        v = to_si(q.value, q.unit, kind);
        plain = q.unit.empty();
      } catch (const UnitError& e) {
        add(n, fmt::format("{} = {}; {}", name, show(n), e.what()));
        return std::nullopt;
      }
    } else {
      add(n, fmt::format("{} = {}; expected {}", name, show(n),
                         degrees ? "an angle (a number in degrees or a string such as \"60 deg\")"
                                 : type_expectation(kind)));
      return std::nullopt;
    }
    if (degrees && plain) v *= kPi / 180.0;
    if (!check.ok(v)) {
      const std::string unit = si_unit(kind);
      std::string value =
          unit.empty() ? format_number(v) : fmt::format("{} {}", format_number(v), unit);
      if (n.is_string()) value += fmt::format(" ({})", show(n));
      add(n, fmt::format("{} = {}; expected {}", name, value, check.text(kind)));
      return std::nullopt;
    }
    return v;
  }

  std::optional<int> integer(const toml::node& n, const std::string& name, int min,
                             int max = 1000000) {
    const auto* i = n.as_integer();
    if (i == nullptr || i->get() < min) {
      add(n, fmt::format("{} = {}; expected an integer >= {}", name, show(n), min));
      return std::nullopt;
    }
    if (i->get() > max) {
      add(n, fmt::format("{} = {}; expected an integer <= {}", name, show(n), max));
      return std::nullopt;
    }
    return static_cast<int>(i->get());
  }

  // An array of exactly count elements (count 0: any non-empty array), or nullptr.
  const toml::array* array(const toml::node& n, const std::string& name, std::size_t count,
                           const std::string& what) {
    const auto* a = n.as_array();
    if (a == nullptr || (count > 0 && a->size() != count) || (count == 0 && a->empty())) {
      add(n, fmt::format("{} = {}; expected {}", name, show(n), what));
      return nullptr;
    }
    return a;
  }

 private:
  std::string file_;
  std::vector<std::string> problems_;
  std::unordered_map<const toml::node*, std::string> origins_;  // tables created by --set
};

// A TOML table being read: remembers which keys were used, so that the rest can be
// reported as unknown keys by finish().
class Section {
 public:
  Section(Context& ctx, const toml::table& table, std::string path)
      : ctx_(ctx), table_(table), path_(std::move(path)) {}

  const toml::table& table() const { return table_; }
  const std::string& path() const { return path_; }
  std::string key_path(std::string_view key) const {
    return path_.empty() ? std::string(key) : fmt::format("{}.{}", path_, key);
  }

  const toml::node* get(std::string_view key) {
    used_.insert(std::string(key));
    return table_.get(key);
  }
  bool has(std::string_view key) const { return table_.contains(key); }

  void missing(std::string_view key, std::string_view expected) {
    ctx_.add(table_, fmt::format("{}: missing key '{}'; expected {}",
                                 path_.empty() ? "top level" : path_, key, expected));
  }
  void bad(const toml::node& n, std::string_view key, std::string_view expected) {
    ctx_.add(n, fmt::format("{} = {}; expected {}", key_path(key), show(n), expected));
  }

  std::optional<double> quantity(std::string_view key, QuantityKind kind, const Check& check,
                                 bool required) {
    const auto* n = get(key);
    if (n == nullptr) {
      if (required) {
        missing(key, check.bounded() ? fmt::format("{} {}", quantity_name(kind), check.text(kind))
                                     : quantity_name(kind));
      }
      return std::nullopt;
    }
    return ctx_.quantity(*n, key_path(key), kind, check);
  }
  double quantity_or(std::string_view key, QuantityKind kind, double fallback, const Check& check) {
    return quantity(key, kind, check, false).value_or(fallback);
  }
  // An angle in a *_deg key: plain numbers are degrees, strings may carry any angle unit.
  double angle_deg_or(std::string_view key, double fallback_rad) {
    const auto* n = get(key);
    if (n == nullptr) return fallback_rad;
    return ctx_.quantity(*n, key_path(key), QuantityKind::kAngle, kAnyValue, true)
        .value_or(fallback_rad);
  }
  std::optional<int> integer(std::string_view key, int min, bool required, int max = 1000000) {
    const auto* n = get(key);
    if (n == nullptr) {
      if (required) missing(key, fmt::format("an integer >= {}", min));
      return std::nullopt;
    }
    return ctx_.integer(*n, key_path(key), min, max);
  }
  std::optional<std::string> string(std::string_view key, bool required) {
    const auto* n = get(key);
    if (n == nullptr) {
      if (required) missing(key, "a string");
      return std::nullopt;
    }
    if (const auto* s = n->as_string()) return s->get();
    bad(*n, key, "a string");
    return std::nullopt;
  }
  std::optional<bool> boolean(std::string_view key) {
    const auto* n = get(key);
    if (n == nullptr) return std::nullopt;
    if (const auto* b = n->as_boolean()) return b->get();
    bad(*n, key, "true or false");
    return std::nullopt;
  }
  // The named option; fallback if the key is absent, nullopt (reported) if it is invalid.
  template <class Enum>
  std::optional<Enum> choice(std::string_view key,
                             const std::vector<std::pair<std::string, Enum>>& options,
                             Enum fallback) {
    const auto* n = get(key);
    if (n == nullptr) return fallback;
    std::vector<std::string> names;
    for (const auto& [name, value] : options) {
      if (n->is_string() && n->as_string()->get() == name) return value;
      names.push_back(name);
    }
    std::string expected = "one of " + joined(names, "\"");
    if (const auto* s = n->as_string()) {
      if (const auto guess = closest(s->get(), names); !guess.empty()) {
        expected += fmt::format(" (did you mean \"{}\"?)", guess);
      }
    }
    bad(*n, key, expected);
    return std::nullopt;
  }
  const toml::table* subtable(std::string_view key) {
    const auto* n = get(key);
    if (n == nullptr) return nullptr;
    if (const auto* t = n->as_table()) return t;
    bad(*n, key, "a table");
    return nullptr;
  }
  // [[key]] array of tables (or an array of inline tables); the tables and their paths.
  std::vector<std::pair<const toml::table*, std::string>> tables(std::string_view key) {
    std::vector<std::pair<const toml::table*, std::string>> result;
    const auto* n = get(key);
    if (n == nullptr) return result;
    const auto* a = n->as_array();
    if (a == nullptr) {
      bad(*n, key, fmt::format("an array of tables ([[{}]])", key_path(key)));
      return result;
    }
    for (std::size_t i = 0; i < a->size(); ++i) {
      const auto name = fmt::format("{}[{}]", key_path(key), i);
      if (const auto* t = (*a)[i].as_table()) {
        result.emplace_back(t, name);
      } else {
        ctx_.add((*a)[i], fmt::format("{} = {}; expected a table", name, show((*a)[i])));
      }
    }
    return result;
  }

  // Reports keys never asked for. hints: keys that exist elsewhere in the schema, with
  // the reason they do not apply here.
  void finish(const std::map<std::string, std::string>& hints = {}) {
    std::vector<std::string> known(used_.begin(), used_.end());
    for (const auto& [k, v] : table_) {
      const std::string key(k.str());
      if (used_.contains(key)) continue;
      const std::string head = v.is_table()
                                   ? fmt::format("{}: unknown table", key_path(key))
                                   : fmt::format("{} = {}; unknown key", key_path(key), show(v));
      if (const auto hint = hints.find(key); hint != hints.end()) {
        ctx_.add(v, fmt::format("{} here ({})", head, hint->second));
      } else if (const auto guess = closest(key, known); !guess.empty()) {
        ctx_.add(v, fmt::format("{} (did you mean '{}'?)", head, guess));
      } else {
        ctx_.add(v, fmt::format("{} (valid keys: {})", head, joined(known)));
      }
    }
  }

 private:
  Context& ctx_;
  const toml::table& table_;
  std::string path_;
  std::set<std::string> used_;
};

// ---------------------------------------------------------------- --set overrides

std::optional<std::size_t> as_index(std::string_view segment) {
  std::size_t index = 0;
  const auto [end, ec] = std::from_chars(segment.data(), segment.data() + segment.size(), index);
  if (segment.empty() || ec != std::errc() || end != segment.data() + segment.size()) {
    return std::nullopt;
  }
  return index;
}

// Applies one "KEY=VALUE" to the tree; problems name the argument.
void apply_override(toml::table& root, const std::string& argument, Context& ctx) {
  const std::string origin = std::string(kSetPrefix) + argument;
  const auto fail = [&](const std::string& text) { ctx.add(origin + ": " + text); };
  const auto eq = argument.find('=');
  if (eq == std::string::npos || eq == 0) {
    fail("expected KEY=VALUE, e.g. --set bearings.0.film.grid=[48,12]");
    return;
  }
  std::vector<std::string> segments;
  for (std::size_t start = 0;;) {
    const auto dot = argument.find('.', start);
    const auto end = std::min(dot, eq);
    segments.push_back(argument.substr(start, end - start));
    if (dot >= eq) break;
    start = dot + 1;
  }
  for (const auto& s : segments) {
    if (s.empty()) {
      fail(fmt::format("key '{}' has an empty part", argument.substr(0, eq)));
      return;
    }
  }
  std::string value_text = argument.substr(eq + 1);
  const auto first = value_text.find_first_not_of(" \t");
  value_text = first == std::string::npos ? "" : value_text.substr(first);

  // VALUE as TOML; anything that is not TOML and does not look like an attempt at an
  // array, table or quoted string is a bare string ("reynolds", "7.5 mm").
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value_text, origin);
  } catch (const toml::parse_error& e) {
    if (value_text.empty() ||
        std::string_view("[{\"'").find(value_text.front()) != std::string_view::npos) {
      fail(fmt::format("VALUE is not a TOML value: {}", e.description()));
      return;
    }
    parsed = toml::table{};
    parsed.insert("v", value_text);
  }
  toml::node& value = *parsed.get("v");

  toml::node* current = &root;
  std::string walked;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const auto& seg = segments[i];
    const bool last = i + 1 == segments.size();
    const std::string here = walked.empty() ? seg : walked + "." + seg;
    if (auto* table = current->as_table()) {
      if (last) {
        const auto [it, inserted] = table->insert_or_assign(seg, std::move(value));
        (void)inserted;
        if (it->second.source().begin.line == 0) ctx.set_origin(it->second, origin);
        return;
      }
      toml::node* child = table->get(seg);
      if (child == nullptr) {
        // A new table (e.g. a profile on a film that had none).
        auto [it, inserted] = table->insert(seg, toml::table{});
        (void)inserted;
        child = &it->second;
        ctx.set_origin(*child, origin);
      }
      current = child;
    } else if (auto* array = current->as_array()) {
      const auto index = as_index(seg);
      if (!index || *index >= array->size()) {
        fail(
            fmt::format("'{}' is an array of {} element(s); expected an index 0..{} in place "
                        "of '{}'",
                        walked, array->size(), array->size() == 0 ? 0 : array->size() - 1, seg));
        return;
      }
      if (last) {
        auto it =
            array->replace(array->cbegin() + static_cast<std::ptrdiff_t>(*index), std::move(value));
        if (it->source().begin.line == 0) ctx.set_origin(*it, origin);
        return;
      }
      current = array->get(*index);
    } else {
      fail(fmt::format("'{}' is a value ({}), not a table or array; cannot set '{}'", walked,
                       show(*current), here));
      return;
    }
    walked = here;
  }
}

// ---------------------------------------------------------------- the case

std::string case_stem(const std::string& name) {
  auto base = name.substr(name.find_last_of('/') + 1);
  if (const auto dot = base.rfind('.'); dot != std::string::npos && dot > 0) base.resize(dot);
  return base;
}

class CaseReader {
 public:
  CaseReader(Context& ctx, const toml::table& root, const std::string& file)
      : ctx_(ctx), root_(ctx, root, "") {
    spec_.file = file;
    spec_.name = case_stem(file);
  }

  CaseSpec read() {
    if (const auto* t = root_.subtable("case")) read_case_info(Section(ctx_, *t, "case"));
    if (const auto* t = root_.subtable("materials")) read_materials(Section(ctx_, *t, "materials"));
    if (const auto* t = root_.subtable("rotor")) {
      read_rotor(Section(ctx_, *t, "rotor"));
    } else if (!root_.has("rotor")) {
      root_.missing("rotor", "a [rotor] table with [[rotor.shaft]] runs or [[rotor.nodes]]");
    }
    for (auto [t, path] : root_.tables("bearings")) read_bearing(Section(ctx_, *t, path));
    if (const auto* t = root_.subtable("campbell")) read_campbell(Section(ctx_, *t, "campbell"));
    if (const auto* t = root_.subtable("runup")) read_runup(Section(ctx_, *t, "runup"));
    if (const auto* t = root_.subtable("spectrogram")) {
      read_spectrogram(Section(ctx_, *t, "spectrogram"));
    }
    if (const auto* t = root_.subtable("verify")) read_verify(Section(ctx_, *t, "verify"));
    root_.finish();
    return std::move(spec_);
  }

 private:
  void read_case_info(Section s) {
    if (auto name = s.string("name", false)) spec_.name = *name;
    if (auto d = s.string("description", false)) spec_.description = *d;
    s.finish();
  }

  void read_materials(Section s) {
    for (const auto& [k, v] : s.table()) {
      const std::string name(k.str());
      if (const auto* t = s.get(name)->as_table()) {
        Section m(ctx_, *t, s.key_path(name));
        MaterialSpec mat;
        mat.name = name;
        mat.youngs_modulus =
            m.quantity("youngs_modulus", QuantityKind::kPressure, kPositive, true).value_or(1.0);
        mat.poisson_ratio = m.quantity_or("poisson_ratio", QuantityKind::kDimensionless, 0.3,
                                          Check{-1.0, 0.5, true, true});
        mat.density = m.quantity("density", QuantityKind::kDensity, kPositive, true).value_or(1.0);
        m.finish();
        materials_[name] = mat;
      } else {
        s.bad(v, name, "a table [materials." + name + "] with youngs_modulus, density");
      }
    }
  }

  // ------------------------------------------------------------ rotor

  struct RunSource {
    std::size_t index;  // into spec_.rotor.shaft
    const toml::node* from;
    std::string path;
  };

  void read_rotor(Section s) {
    auto& rotor = spec_.rotor;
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
    build_nodes(runs, node_tables);
    for (auto [t, path] : s.tables("springs")) read_spring(Section(ctx_, *t, path));
    for (auto [t, path] : s.tables("disks")) read_disk(Section(ctx_, *t, path));
    for (auto [t, path] : s.tables("unbalance")) read_unbalance(Section(ctx_, *t, path));
    for (auto [t, path] : s.tables("supports")) read_support(Section(ctx_, *t, path));
    s.finish();
  }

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

  // Shaft stations plus lumped nodes, merged and sorted by x (see case_spec.h).
  void build_nodes(const std::vector<RunSource>& runs,
                   const std::vector<std::pair<const toml::table*, std::string>>& node_tables) {
    auto& rotor = spec_.rotor;
    // Shaft runs must not overlap: element connectivity would be ambiguous.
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

  std::string describe_node(int n) const {
    return fmt::format("{} (x = {} m)", node_label(spec_.rotor, n),
                       format_number(spec_.rotor.nodes[static_cast<std::size_t>(n)].x));
  }

  // Up to three nodes nearest to x, or by name.
  std::string nearest_nodes(std::optional<double> x, const std::string& name) const {
    const auto& nodes = spec_.rotor.nodes;
    if (nodes.empty()) return "the rotor has no nodes";
    std::vector<int> order(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) order[i] = static_cast<int>(i);
    const auto score = [&](int i) {
      const auto& node = nodes[static_cast<std::size_t>(i)];
      return x ? std::abs(node.x - *x)
               : static_cast<double>(edit_distance(name, node_label(spec_.rotor, i)));
    };
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return score(a) < score(b); });
    order.resize(std::min<std::size_t>(order.size(), 3));
    std::vector<std::string> items;
    for (int i : order) items.push_back(describe_node(i));
    return "nearest nodes: " + joined(items);
  }

  // A node by name, "node N" label, or x position (number or length string).
  std::optional<int> resolve_node(const toml::node& n, const std::string& key, bool allow_ground) {
    const auto& nodes = spec_.rotor.nodes;
    const std::string expected =
        allow_ground ? "a node name, an x position or \"ground\"" : "a node name or an x position";
    std::optional<double> x;
    std::string name;
    if (const auto* s = n.as_string(); s != nullptr && !looks_like_quantity(s->get())) {
      name = s->get();
      if (name == "ground") {
        if (allow_ground) return kGround;
        ctx_.add(n, fmt::format("{} = {}; expected {} (not ground)", key, show(n), expected));
        return std::nullopt;
      }
      for (std::size_t i = 0; i < nodes.size(); ++i) {
        if (node_label(spec_.rotor, static_cast<int>(i)) == name) return static_cast<int>(i);
      }
      ctx_.add(n, fmt::format("{} = {}; expected {}: no node is named '{}' ({})", key, show(n),
                              expected, name, nearest_nodes(std::nullopt, name)));
      return std::nullopt;
    }
    if (n.is_number() || n.is_string()) {
      x = ctx_.quantity(n, key, QuantityKind::kLength, kAnyValue);
      if (!x) return std::nullopt;
    } else {
      ctx_.add(n, fmt::format("{} = {}; expected {}", key, show(n), expected));
      return std::nullopt;
    }
    std::vector<int> hits;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (std::abs(nodes[i].x - *x) < kSameX) hits.push_back(static_cast<int>(i));
    }
    if (hits.size() == 1) return hits.front();
    if (hits.empty()) {
      ctx_.add(n, fmt::format("{} = {}; expected the position of a node: no node at x = {} m ({})",
                              key, show(n), format_number(*x), nearest_nodes(x, "")));
    } else {
      std::vector<std::string> items;
      for (int i : hits) items.push_back(node_label(spec_.rotor, i));
      ctx_.add(n, fmt::format("{} = {}; x = {} m is ambiguous: nodes {} are all there; expected "
                              "the node's name",
                              key, show(n), format_number(*x), joined(items, "'")));
    }
    return std::nullopt;
  }

  std::optional<int> node_at(Section& s, std::string_view key, bool allow_ground) {
    const auto* n = s.get(key);
    if (n == nullptr) {
      s.missing(key, "a node name or an x position");
      return std::nullopt;
    }
    return resolve_node(*n, s.key_path(key), allow_ground);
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
    spring.damping = s.quantity_or("damping", QuantityKind::kDamping, 0.0, kNonNegative);
    s.finish();
    if (ok && k) {
      spring.stiffness = *k;
      spec_.rotor.springs.push_back(spring);
    }
  }

  void read_disk(Section s) {
    DiskSpec disk;
    const auto node = node_at(s, "at", false);
    const auto mass = s.quantity("mass", QuantityKind::kMass, kPositive, true);
    disk.polar_inertia = s.quantity_or("polar_inertia", QuantityKind::kInertia, 0.0, kNonNegative);
    disk.diametral_inertia =
        s.quantity_or("diametral_inertia", QuantityKind::kInertia, 0.0, kNonNegative);
    disk.damping = s.quantity_or("damping", QuantityKind::kDamping, 0.0, kNonNegative);
    if (node && !spec_.rotor.nodes[static_cast<std::size_t>(*node)].on_shaft) {
      for (const char* key : {"polar_inertia", "diametral_inertia"}) {
        const auto* n = s.get(key);
        const double value = key[0] == 'p' ? disk.polar_inertia : disk.diametral_inertia;
        if (n != nullptr && value > 0.0) {
          ctx_.add(*n, fmt::format("{} = {} kg m^2; expected 0 at {}, a lumped node off the "
                                   "shaft without rotation DOFs (the inertia would be lost)",
                                   s.key_path(key), format_number(value), describe_node(*node)));
        }
      }
    }
    s.finish();
    if (node && mass) {
      disk.node = *node;
      disk.mass = *mass;
      spec_.rotor.disks.push_back(disk);
    }
  }

  void read_unbalance(Section s) {
    UnbalanceSpec u;
    const auto node = node_at(s, "at", false);
    const auto mass = s.quantity("mass", QuantityKind::kMass, kNonNegative, true);
    const auto radius = s.quantity("radius", QuantityKind::kLength, kAnyValue, true);
    u.phase = s.angle_deg_or("phase_deg", 0.0);
    s.finish();
    if (node && mass && radius) {
      u.node = *node;
      u.mass = *mass;
      u.radius = *radius;
      spec_.rotor.unbalance.push_back(u);
    }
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
      spec_.rotor.supports.push_back(support);
    }
  }

  // ------------------------------------------------------------ bearings

  std::optional<FilmSpec> read_film(Section s) {
    FilmSpec film;
    const auto radius = s.quantity("radius", QuantityKind::kLength, kPositive, true);
    const auto length = s.quantity("length", QuantityKind::kLength, kPositive, true);
    std::optional<double> clearance;
    if (s.has("clearance") && s.has("relative_clearance")) {
      s.bad(*s.get("relative_clearance"), "relative_clearance",
            "either clearance or relative_clearance, not both");
      s.get("clearance");
    } else if (s.has("relative_clearance")) {
      const auto rel =
          s.quantity("relative_clearance", QuantityKind::kDimensionless, kPositive, true);
      if (rel && radius) clearance = *rel * *radius;
    } else if (s.has("clearance")) {
      clearance = s.quantity("clearance", QuantityKind::kLength, kPositive, true);
    } else {
      s.missing("clearance", "a length > 0 (or relative_clearance = c/R)");
    }
    const auto viscosity = s.quantity("viscosity", QuantityKind::kViscosity, kPositive, true);
    film.model = s.choice<FilmModelKind>("model",
                                         {{"short", FilmModelKind::kShort},
                                          {"long", FilmModelKind::kLong},
                                          {"reynolds", FilmModelKind::kReynolds}},
                                         film.model)
                     .value_or(film.model);
    film.cavitation = s.choice<CavitationKind>("cavitation",
                                               {{"gumbel", CavitationKind::kGumbel},
                                                {"reynolds", CavitationKind::kReynolds},
                                                {"smooth", CavitationKind::kSmooth}},
                                               film.cavitation)
                          .value_or(film.cavitation);
    if (const auto* g = s.get("grid")) {
      if (const auto* a = ctx_.array(*g, s.key_path("grid"), 2, "[n_phi, n_x] >= [8, 4]")) {
        film.n_phi = ctx_.integer((*a)[0], s.key_path("grid") + "[0]", 8).value_or(film.n_phi);
        film.n_x = ctx_.integer((*a)[1], s.key_path("grid") + "[1]", 4).value_or(film.n_x);
      }
    }
    film.phi_grid = s.choice<PhiGridKind>("phi_grid",
                                          {{"uniform", PhiGridKind::kUniform},
                                           {"gap", PhiGridKind::kGap}},
                                          film.phi_grid)
                        .value_or(film.phi_grid);
    film.cavitation_pressure = s.quantity_or("cavitation_pressure", QuantityKind::kPressure,
                                             film.cavitation_pressure, kNonNegative);
    film.ambient_pressure =
        s.quantity_or("ambient_pressure", QuantityKind::kPressure, film.ambient_pressure,
                      at_least(film.cavitation_pressure));
    if (const auto* t = s.subtable("profile")) {
      Section p(ctx_, *t, s.key_path("profile"));
      ProfileSpec profile;
      profile.lobes = p.integer("lobes", 1, true).value_or(1);
      profile.amplitude =
          p.quantity("amplitude", QuantityKind::kDimensionless, Check{0.0, 1.0, false, true}, true)
              .value_or(0.0);
      profile.phase = p.angle_deg_or("phase_deg", 0.0);
      profile.surface =
          p.choice<ProfileSurface>(
               "surface", {{"bore", ProfileSurface::kBore}, {"journal", ProfileSurface::kJournal}},
               profile.surface)
              .value_or(profile.surface);
      p.finish();
      film.profile = profile;
    }
    for (auto [t, path] : s.tables("supply")) {
      if (auto zone = read_supply(Section(ctx_, *t, path), length.value_or(kInf),
                                  film.cavitation_pressure)) {
        film.supply.push_back(*zone);
      }
    }
    if (film.phi_grid == PhiGridKind::kGap && !film.supply.empty()) {
      // The gap grid's nodes move with the journal; supply-zone cut cells would change per state.
      s.bad(*s.get("phi_grid"), "phi_grid",
            fmt::format("\"uniform\" for a film with supply zones ({} has {})",
                        s.key_path("supply"), film.supply.size()));
    }
    s.finish();
    if (!radius || !length || !clearance || !viscosity) return std::nullopt;
    film.radius = *radius;
    film.length = *length;
    film.clearance = *clearance;
    film.viscosity = *viscosity;
    return film;
  }

  // Reads a two-element range [a, b] with a < b; nullopt after reporting a problem.
  std::optional<std::pair<double, double>> range(const toml::node& n, const std::string& key,
                                                 QuantityKind kind, bool degrees,
                                                 const Check& check) {
    const auto* a = ctx_.array(n, key, 2, "[from, to]");
    if (a == nullptr) return std::nullopt;
    const auto lo = ctx_.quantity((*a)[0], key + "[0]", kind, check, degrees);
    const auto hi = ctx_.quantity((*a)[1], key + "[1]", kind, check, degrees);
    if (!lo || !hi) return std::nullopt;
    if (!(*hi > *lo)) {
      ctx_.add(n, fmt::format("{} = {}; expected an increasing range (from < to)", key, show(n)));
      return std::nullopt;
    }
    return std::pair{*lo, *hi};
  }

  std::optional<SupplyZoneSpec> read_supply(Section s, double length, double cavitation) {
    SupplyZoneSpec zone;
    bool ok = true;
    std::optional<std::pair<double, double>> phi;
    if (s.has("phi_deg") && s.has("phi")) {
      s.bad(*s.get("phi"), "phi", "either phi_deg or phi, not both");
      s.get("phi_deg");
      ok = false;
    } else if (const auto* n = s.get("phi_deg")) {
      phi = range(*n, s.key_path("phi_deg"), QuantityKind::kAngle, true, kAnyValue);
      ok = phi.has_value();
    } else if (const auto* n2 = s.get("phi")) {
      phi = range(*n2, s.key_path("phi"), QuantityKind::kAngle, false, kAnyValue);
      ok = phi.has_value();
    } else {
      s.missing("phi_deg", "[from, to] in degrees (or phi = [from, to] in rad)");
      ok = false;
    }
    if (phi && !(phi->second - phi->first < 2.0 * kPi)) {
      const auto* n = s.has("phi_deg") ? s.get("phi_deg") : s.get("phi");
      ctx_.add(*n, fmt::format("{} = {}; expected a zone narrower than 360 deg",
                               s.key_path(s.has("phi_deg") ? "phi_deg" : "phi"), show(*n)));
      ok = false;
    }
    if (phi) {
      zone.phi_from = phi->first;
      zone.phi_to = phi->second;
    }
    zone.x_from = -0.5 * length;
    zone.x_to = 0.5 * length;
    if (const auto* n = s.get("x")) {
      const Check inside = std::isfinite(length) ? Check{-0.5 * length, 0.5 * length} : kAnyValue;
      const auto x = range(*n, s.key_path("x"), QuantityKind::kLength, false, inside);
      if (x) {
        zone.x_from = x->first;
        zone.x_to = x->second;
      } else {
        ok = false;
      }
    } else if (!std::isfinite(length)) {
      ok = false;
    }
    const auto p = s.quantity("pressure", QuantityKind::kPressure, at_least(cavitation), true);
    s.finish();
    if (!ok || !p) return std::nullopt;
    zone.pressure = *p;
    return zone;
  }

  std::optional<Eigen::Matrix2d> matrix(const toml::node& n, const std::string& key,
                                        QuantityKind kind) {
    const std::string what =
        fmt::format("a 2x2 matrix [[yy, yz], [zy, zz]], each {}", quantity_name(kind));
    const auto* rows = ctx_.array(n, key, 2, what);
    if (rows == nullptr) return std::nullopt;
    Eigen::Matrix2d m;
    bool ok = true;
    for (std::size_t i = 0; i < 2; ++i) {
      const auto* row = ctx_.array((*rows)[i], fmt::format("{}[{}]", key, i), 2, what);
      if (row == nullptr) {
        ok = false;
        continue;
      }
      for (std::size_t j = 0; j < 2; ++j) {
        const auto v =
            ctx_.quantity((*row)[j], fmt::format("{}[{}][{}]", key, i, j), kind, kAnyValue);
        ok = ok && v.has_value();
        m(static_cast<int>(i), static_cast<int>(j)) = v.value_or(0.0);
      }
    }
    if (!ok) return std::nullopt;
    return m;
  }

  std::optional<Eigen::Matrix2d> matrix_key(Section& s, std::string_view key, QuantityKind kind) {
    const auto* n = s.get(key);
    if (n == nullptr) return std::nullopt;
    return matrix(*n, s.key_path(key), kind);
  }

  void read_linear(Section& s, LinearBearingSpec& lin) {
    const auto* table = s.subtable("table");
    if (table != nullptr) {
      for (const char* key : {"stiffness", "damping"}) {
        if (s.has(key)) {
          s.bad(*s.get(key), key, fmt::format("either {} or [{}.table], not both", key, s.path()));
        }
      }
      Section t(ctx_, *table, s.key_path("table"));
      std::size_t count = 0;
      if (const auto* n = t.get("speeds")) {
        if (const auto* a = ctx_.array(*n, t.key_path("speeds"), 0, "a list of speeds")) {
          count = a->size();
          for (std::size_t i = 0; i < a->size(); ++i) {
            const double prev = lin.table_speeds_hz.empty() ? 0.0 : lin.table_speeds_hz.back();
            const Check increasing = lin.table_speeds_hz.empty() ? kNonNegative : above(prev);
            if (auto v = ctx_.quantity((*a)[i], fmt::format("{}[{}]", t.key_path("speeds"), i),
                                       QuantityKind::kSpeed, increasing)) {
              lin.table_speeds_hz.push_back(*v);
            }
          }
        }
      } else {
        t.missing("speeds", "a list of increasing speeds");
      }
      const auto read_list = [&](std::string_view key, QuantityKind kind,
                                 std::vector<Eigen::Matrix2d>& out, bool required) {
        const auto* n = t.get(key);
        if (n == nullptr) {
          if (required) t.missing(key, "a list of 2x2 matrices, one per speed");
          return;
        }
        const auto* a =
            ctx_.array(*n, t.key_path(key), count,
                       fmt::format("a list of {} 2x2 matrices, one per entry of speeds", count));
        if (a == nullptr) return;
        for (std::size_t i = 0; i < a->size(); ++i) {
          out.push_back(matrix((*a)[i], fmt::format("{}[{}]", t.key_path(key), i), kind)
                            .value_or(Eigen::Matrix2d::Zero()));
        }
      };
      read_list("stiffness", QuantityKind::kStiffness, lin.table_stiffness, true);
      read_list("damping", QuantityKind::kDamping, lin.table_damping, false);
      if (lin.table_damping.empty()) {
        lin.table_damping.assign(count, Eigen::Matrix2d::Zero());
      }
      t.finish();
    } else {
      if (!s.has("stiffness")) s.missing("stiffness", "a 2x2 matrix (or a [table] over speed)");
      lin.stiffness =
          matrix_key(s, "stiffness", QuantityKind::kStiffness).value_or(Eigen::Matrix2d::Zero());
      lin.damping =
          matrix_key(s, "damping", QuantityKind::kDamping).value_or(Eigen::Matrix2d::Zero());
    }
    lin.speed_stiffness = matrix_key(s, "speed_stiffness", QuantityKind::kSpeedStiffness)
                              .value_or(Eigen::Matrix2d::Zero());
    lin.speed_damping = matrix_key(s, "speed_damping", QuantityKind::kSpeedDamping)
                            .value_or(Eigen::Matrix2d::Zero());
  }

  std::optional<FilmSpec> film_table(Section& s, std::string_view key) {
    const auto* t = s.subtable(key);
    if (t == nullptr) {
      if (!s.has(key)) {
        s.missing(key, fmt::format("a [{}] table (radius, length, clearance, viscosity, ...)",
                                   s.key_path(key)));
      }
      return std::nullopt;
    }
    return read_film(Section(ctx_, *t, s.key_path(key)));
  }

  void read_bearing(Section s) {
    BearingSpec b;
    const std::size_t index = spec_.bearings.size() + skipped_bearings_;
    b.name = fmt::format("bearing {}", index + 1);
    if (auto name = s.string("name", false)) {
      if (const auto it = bearing_names_.find(*name); it != bearing_names_.end()) {
        s.bad(*s.get("name"), "name",
              fmt::format("a unique name ('{}' is also {})", *name, it->second));
      }
      b.name = *name;
    }
    bearing_names_.emplace(b.name, s.path());
    const auto node = node_at(s, "at", false);
    const auto kind = s.choice<BearingKind>("type",
                                            {{"journal", BearingKind::kJournal},
                                             {"floating_ring", BearingKind::kFloatingRing},
                                             {"linear", BearingKind::kLinear}},
                                            BearingKind::kJournal);
    if (!kind) {
      // The keys of the type cannot be checked without knowing it.
      for (const char* k : {"film", "ring_mass", "ring_polar_inertia", "inner", "outer",
                            "stiffness", "damping", "speed_stiffness", "speed_damping", "table"}) {
        s.get(k);
      }
      s.finish();
      ++skipped_bearings_;
      return;
    }
    b.kind = *kind;
    bool ok = node.has_value();
    std::map<std::string, std::string> hints;
    const auto only = [&](std::initializer_list<const char*> keys, const char* type) {
      for (const char* k : keys) hints[k] = fmt::format("only for type = \"{}\"", type);
    };
    switch (b.kind) {
      case BearingKind::kJournal: {
        auto film = film_table(s, "film");
        ok = ok && film.has_value();
        if (film) b.film = std::move(*film);
        only({"ring_mass", "ring_polar_inertia", "inner", "outer"}, "floating_ring");
        only({"stiffness", "damping", "speed_stiffness", "speed_damping", "table"}, "linear");
        break;
      }
      case BearingKind::kFloatingRing: {
        const auto mass = s.quantity("ring_mass", QuantityKind::kMass, kPositive, true);
        b.ring_polar_inertia =
            s.quantity_or("ring_polar_inertia", QuantityKind::kInertia, 0.0, kNonNegative);
        auto inner = film_table(s, "inner");
        auto outer = film_table(s, "outer");
        if (inner && outer && !(outer->radius > inner->radius + inner->clearance)) {
          const auto* n = s.get("outer")->as_table()->get("radius");
          ctx_.add(*n, fmt::format("{}.outer.radius = {} m; expected > inner.radius + "
                                   "inner.clearance = {} m (the ring's outer radius)",
                                   s.path(), format_number(outer->radius),
                                   format_number(inner->radius + inner->clearance)));
          ok = false;
        }
        ok = ok && mass && inner && outer;
        if (ok) {
          b.ring_mass = *mass;
          b.inner = std::move(*inner);
          b.outer = std::move(*outer);
        }
        only({"film"}, "journal");
        only({"stiffness", "damping", "speed_stiffness", "speed_damping", "table"}, "linear");
        break;
      }
      case BearingKind::kLinear:
        read_linear(s, b.linear);
        only({"film"}, "journal");
        only({"ring_mass", "ring_polar_inertia", "inner", "outer"}, "floating_ring");
        break;
    }
    s.finish(hints);
    if (ok) {
      b.node = *node;
      spec_.bearings.push_back(std::move(b));
    } else {
      ++skipped_bearings_;
    }
  }

  // ------------------------------------------------------------ analyses

  void read_campbell(Section s) {
    auto& c = spec_.campbell;
    if (const auto* n = s.get("speeds")) {
      if (const auto* t = n->as_table()) {
        Section r(ctx_, *t, s.key_path("speeds"));
        const auto from = r.quantity("from", QuantityKind::kSpeed, kPositive, true);
        const auto to = r.quantity("to", QuantityKind::kSpeed, kPositive, true);
        const auto count = r.integer("count", 1, true);
        if (from && to && !(*to > *from)) {
          ctx_.add(*r.get("to"),
                   fmt::format("{} = {} Hz; expected > from ({} Hz)", r.key_path("to"),
                               format_number(*to), format_number(*from)));
        } else if (from && to && count) {
          for (int i = 0; i < *count; ++i) {
            c.speeds_hz.push_back(*count == 1 ? *from : *from + (*to - *from) * i / (*count - 1));
          }
        }
        r.finish();
      } else if (const auto* a = ctx_.array(*n, s.key_path("speeds"), 0,
                                            "{from, to, count} or a list of speeds")) {
        for (std::size_t i = 0; i < a->size(); ++i) {
          const Check increasing = c.speeds_hz.empty() ? kPositive : above(c.speeds_hz.back());
          if (auto v = ctx_.quantity((*a)[i], fmt::format("{}[{}]", s.key_path("speeds"), i),
                                     QuantityKind::kSpeed, increasing)) {
            c.speeds_hz.push_back(*v);
          }
        }
      }
    }
    c.linearize_about = s.choice<OperatingPoint>("linearize_about",
                                                 {{"equilibrium", OperatingPoint::kEquilibrium},
                                                  {"transient", OperatingPoint::kTransient}},
                                                 c.linearize_about)
                            .value_or(c.linearize_about);
    c.settle_time = s.quantity_or("settle_time", QuantityKind::kTime, c.settle_time, kPositive);
    c.modes = s.integer("modes", 1, false).value_or(c.modes);
    c.penalty_stiffness = s.quantity_or("penalty_stiffness", QuantityKind::kStiffness,
                                        c.penalty_stiffness, kPositive);
    s.finish();
  }

  void read_runup(Section s) {
    auto& r = spec_.runup;
    r.profile = s.choice<SpeedProfileKind>("profile",
                                           {{"constant", SpeedProfileKind::kConstant},
                                            {"linear", SpeedProfileKind::kLinear},
                                            {"cosine", SpeedProfileKind::kCosine},
                                            {"table", SpeedProfileKind::kTable}},
                                           r.profile)
                    .value_or(r.profile);
    const bool table = r.profile == SpeedProfileKind::kTable;
    std::map<std::string, std::string> hints;
    if (table) {
      const auto* times = s.get("times");
      const auto* speeds = s.get("speeds");
      if (times == nullptr) s.missing("times", "a list of increasing times (profile = \"table\")");
      if (speeds == nullptr) s.missing("speeds", "a list of speeds, one per time");
      if (times != nullptr && speeds != nullptr) {
        const auto* ta = ctx_.array(*times, s.key_path("times"), 0, "a list of >= 2 times");
        const auto* sa = ctx_.array(*speeds, s.key_path("speeds"), ta ? ta->size() : 0,
                                    "a list of speeds, one per entry of times");
        if (ta != nullptr && ta->size() < 2) {
          s.bad(*times, "times", "a list of >= 2 increasing times");
        }
        if (ta != nullptr && sa != nullptr) {
          for (std::size_t i = 0; i < ta->size(); ++i) {
            const Check increasing =
                r.table_times.empty() ? kNonNegative : above(r.table_times.back());
            if (auto t = ctx_.quantity((*ta)[i], fmt::format("{}[{}]", s.key_path("times"), i),
                                       QuantityKind::kTime, increasing)) {
              r.table_times.push_back(*t);
            }
            if (auto v = ctx_.quantity((*sa)[i], fmt::format("{}[{}]", s.key_path("speeds"), i),
                                       QuantityKind::kSpeed, kPositive)) {
              r.table_speeds_hz.push_back(*v);
            }
          }
        }
      }
      for (const char* k : {"speed_start", "speed_end", "hold", "ramp_end"}) {
        hints[k] = "not used with profile = \"table\"";
      }
    } else {
      r.speed_start_hz =
          s.quantity("speed_start", QuantityKind::kSpeed, kPositive, true).value_or(0.0);
      if (r.profile == SpeedProfileKind::kConstant) {
        hints["speed_end"] = "not used with profile = \"constant\"";
        r.speed_end_hz = r.speed_start_hz;
      } else {
        r.speed_end_hz =
            s.quantity("speed_end", QuantityKind::kSpeed, kPositive, true).value_or(0.0);
      }
      hints["times"] = hints["speeds"] = "only for profile = \"table\"";
    }
    const auto duration = s.quantity("duration", QuantityKind::kTime, kPositive, !table);
    r.duration = duration.value_or(table && !r.table_times.empty() ? r.table_times.back() : 0.0);
    if (!table && r.profile != SpeedProfileKind::kConstant) {
      r.hold = s.quantity_or("hold", QuantityKind::kTime, 0.0, kNonNegative);
      const auto ramp_end =
          s.quantity("ramp_end", QuantityKind::kTime, Check{r.hold, kInf, false, false}, false);
      r.ramp_end = ramp_end.value_or(r.duration);
      // ramp_end > duration is allowed: the run stops part-way up its ramp (e.g. a CI check
      // that only needs the onset region of a long run-up).
      if (!ramp_end && duration && r.hold > *duration) {
        ctx_.add(*s.get("hold"),
                 fmt::format("{} = {} s; expected <= duration ({} s)", s.key_path("hold"),
                             format_number(r.hold), format_number(*duration)));
      }
    } else if (r.profile == SpeedProfileKind::kConstant) {
      hints["hold"] = hints["ramp_end"] = "not used with profile = \"constant\"";
      r.ramp_end = r.duration;
    }
    r.sample_rate =
        s.quantity_or("sample_rate", QuantityKind::kFrequency, r.sample_rate, kPositive);
    r.rtol = s.quantity_or("rtol", QuantityKind::kDimensionless, r.rtol, kPositive);
    r.atol = s.quantity_or("atol", QuantityKind::kLength, r.atol, kPositive);
    if (const auto* n = s.get("record")) {
      const auto* a = n->as_array();
      const bool strings =
          a != nullptr &&
          std::all_of(a->begin(), a->end(), [](const toml::node& e) { return e.is_string(); });
      if (!strings) {
        s.bad(*n, "record", "a list of channel names (strings)");
      } else {
        for (const auto& e : *a) r.record.push_back(e.as_string()->get());
      }
    }
    s.finish(hints);
  }

  void read_spectrogram(Section s) {
    auto& g = spec_.spectrogram;
    g.window = s.quantity_or("window", QuantityKind::kTime, g.window, kPositive);
    g.shift = s.quantity_or("shift", QuantityKind::kTime, 0.6 * g.window, kPositive);
    if (auto channel = s.string("channel", false)) g.channel = *channel;
    g.threshold = s.quantity_or("threshold", QuantityKind::kDimensionless, g.threshold, kPositive);
    s.finish();
  }

  void read_verify(Section s) {
    spec_.verify.tolerance =
        s.quantity_or("tolerance", QuantityKind::kDimensionless, spec_.verify.tolerance, kPositive);
    s.finish();
  }

  Context& ctx_;
  Section root_;
  CaseSpec spec_;
  std::map<std::string, MaterialSpec> materials_;
  std::map<std::string, std::string> bearing_names_;  // name -> path
  std::size_t skipped_bearings_ = 0;
};

}  // namespace

CaseSpec read_case_string(const std::string& text, const std::string& name,
                          const std::vector<std::string>& overrides) {
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}:{}: {}", name, e.source().begin.line,
                                 e.source().begin.column, e.description()));
  }
  Context ctx(name);
  for (const auto& o : overrides) apply_override(root, o, ctx);
  CaseReader reader(ctx, root, name);
  CaseSpec spec = reader.read();
  if (!ctx.problems().empty()) throw InputError(ctx.problems());
  return spec;
}

CaseSpec read_case(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open the case file", path));
  std::ostringstream text;
  text << in.rdbuf();
  return read_case_string(text.str(), path, overrides);
}

}  // namespace whirl
