// The case reader's checking toolkit (private to src/io): interval checks, the problem
// list with locations (Context), a TOML table being read with its unknown keys reported
// (Section), and the message helpers (values as written, did-you-mean).
#pragma once

#include <toml++/toml.h>

#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "units/quantity.h"

namespace whirl::case_io {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr std::string_view kSetPrefix = "--set ";  // origin of values set by --set

// ---------------------------------------------------------------- message helpers

std::size_t edit_distance(std::string_view a, std::string_view b);
// The option closest to word if it is close enough to be a typo, else "".
std::string closest(std::string_view word, const std::vector<std::string>& options);
std::string joined(const std::vector<std::string>& items, std::string_view quote = "");
// Ten significant digits: enough to tell values apart, without conversion noise
// (32.22 um is 3.222e-05 m, not 3.2219999999999997e-05 m).
std::string format_number(double v);
// A value as written, compactly, for messages.
std::string show(const toml::node& n);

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
  std::string text(QuantityKind kind) const;
};

inline constexpr Check kAnyValue{};
inline constexpr Check kPositive{0.0, kInf, true, false};
inline constexpr Check kNonNegative{0.0, kInf, false, false};
inline Check above(double lo) { return {lo, kInf, true, false}; }
inline Check at_least(double lo) { return {lo, kInf, false, false}; }

// ---------------------------------------------------------------- context and sections

// The problems found so far, each with its location (file:line:col or the --set argument).
class Context {
 public:
  explicit Context(std::string file) : file_(std::move(file)) {}

  std::string where(const toml::node& n) const;
  // True if n was put into the tree by a --set argument.
  bool from_override(const toml::node& n) const { return where(n).starts_with(kSetPrefix); }
  void add(const toml::node& at, const std::string& text) {
    problems_.push_back(where(at) + ": " + text);
  }
  void add(const std::string& problem) { problems_.push_back(problem); }
  void note(const std::string& text) { notes_.push_back(text); }
  void set_origin(const toml::node& n, const std::string& origin) { origins_[&n] = origin; }
  const std::vector<std::string>& problems() const { return problems_; }
  const std::vector<std::string>& notes() const { return notes_; }

  // A quantity from a number (SI, or degrees if degrees) or a "value unit" string. why, if
  // given, follows the interval in the message: what the interval is and why it is the bound.
  std::optional<double> quantity(const toml::node& n, const std::string& name, QuantityKind kind,
                                 const Check& check, bool degrees = false,
                                 std::string_view why = {});
  std::optional<int> integer(const toml::node& n, const std::string& name, int min,
                             int max = 1000000);
  // An array of exactly count elements (count 0: any non-empty array), or nullptr.
  const toml::array* array(const toml::node& n, const std::string& name, std::size_t count,
                           const std::string& what);

 private:
  std::string file_;
  std::vector<std::string> problems_;
  std::vector<std::string> notes_;  // remarks for stderr that are not problems
  std::unordered_map<const toml::node*, std::string> origins_;  // tables created by --set
};

// A TOML table being read: remembers which keys were used, so that the rest can be
// reported as unknown keys by finish().
class Section {
 public:
  Section(Context& ctx, const toml::table& table, std::string path)
      : ctx_(ctx), table_(table), path_(std::move(path)) {}

  Context& context() const { return ctx_; }
  const toml::table& table() const { return table_; }
  const std::string& path() const { return path_; }
  std::string key_path(std::string_view key) const;

  const toml::node* get(std::string_view key) {
    used_.insert(std::string(key));
    return table_.get(key);
  }
  bool has(std::string_view key) const { return table_.contains(key); }

  void missing(std::string_view key, std::string_view expected);
  void bad(const toml::node& n, std::string_view key, std::string_view expected);

  std::optional<double> quantity(std::string_view key, QuantityKind kind, const Check& check,
                                 bool required);
  double quantity_or(std::string_view key, QuantityKind kind, double fallback, const Check& check) {
    return quantity(key, kind, check, false).value_or(fallback);
  }
  // An angle in a *_deg key: plain numbers are degrees, strings may carry any angle unit.
  double angle_deg_or(std::string_view key, double fallback_rad);
  std::optional<int> integer(std::string_view key, int min, bool required, int max = 1000000);
  std::optional<std::string> string(std::string_view key, bool required);
  std::optional<bool> boolean(std::string_view key);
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
    bad_choice(*n, key, names);
    return std::nullopt;
  }
  const toml::table* subtable(std::string_view key);
  // [[key]] array of tables (or an array of inline tables); the tables and their paths.
  std::vector<std::pair<const toml::table*, std::string>> tables(std::string_view key);

  // Reports keys never asked for. hints: keys that exist elsewhere in the schema, with
  // the reason they do not apply here.
  void finish(const std::map<std::string, std::string>& hints = {});

 private:
  void bad_choice(const toml::node& n, std::string_view key, const std::vector<std::string>& names);

  Context& ctx_;
  const toml::table& table_;
  std::string path_;
  std::set<std::string> used_;
};

}  // namespace whirl::case_io
