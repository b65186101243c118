// The case reader's checking toolkit: messages, interval checks, Context and Section.
#include "io/case_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <numbers>
#include <sstream>

namespace whirl::case_io {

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

std::string joined(const std::vector<std::string>& items, std::string_view quote) {
  std::string text;
  for (const auto& item : items) {
    if (!text.empty()) text += ", ";
    text += fmt::format("{}{}{}", quote, item, quote);
  }
  return text;
}

std::string format_number(double v) { return fmt::format("{:.10g}", v); }

std::string show(const toml::node& n) {
  if (const auto* s = n.as_string()) return fmt::format("\"{}\"", s->get());
  if (const auto* i = n.as_integer()) return fmt::format("{}", i->get());
  if (const auto* f = n.as_floating_point()) return format_number(f->get());
  if (const auto* b = n.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* a = n.as_array()) {
    std::vector<std::string> items;
    for (const auto& e : *a) items.push_back(show(e));
    return fmt::format("[{}]", joined(items));
  }
  if (const auto* t = n.as_table()) {
    std::vector<std::string> items;
    for (const auto& [k, v] : *t) items.push_back(fmt::format("{} = {}", k.str(), show(v)));
    return fmt::format("{{{}}}", joined(items));
  }
  std::ostringstream os;
  n.visit([&](const auto& v) { os << v; });
  return os.str();
}

std::string Check::text(QuantityKind kind) const {
  const std::string unit = si_unit(kind);
  const auto bound = [&](double b) {
    return b == 0.0 || unit.empty() ? format_number(b) : fmt::format("{} {}", format_number(b), unit);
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

namespace {

std::string type_expectation(QuantityKind kind) {
  const std::string unit = si_unit(kind);
  if (unit.empty()) return "a number";
  return fmt::format("{} (a number in {} or a string such as \"1.5 {}\")", quantity_name(kind),
                     unit, unit);
}

}  // namespace

// ---------------------------------------------------------------- Context

std::string Context::where(const toml::node& n) const {
  if (const auto it = origins_.find(&n); it != origins_.end()) return it->second;
  const auto& src = n.source();
  if (src.path && src.path->starts_with(kSetPrefix)) return *src.path;
  if (src.begin.line == 0) return file_;
  return fmt::format("{}:{}:{}", file_, src.begin.line, src.begin.column);
}

std::optional<double> Context::quantity(const toml::node& n, const std::string& name,
                                        QuantityKind kind, const Check& check, bool degrees,
                                        std::string_view why) {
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
  if (degrees && plain) v *= std::numbers::pi / 180.0;
  if (!check.ok(v)) {
    const std::string unit = si_unit(kind);
    std::string value =
        unit.empty() ? format_number(v) : fmt::format("{} {}", format_number(v), unit);
    if (n.is_string()) value += fmt::format(" ({})", show(n));
    // inf and nan fail every interval; "> 0" alone would not say why inf is refused.
    const std::string expected =
        std::isfinite(v) || !check.bounded() ? check.text(kind) : "finite, " + check.text(kind);
    add(n, fmt::format("{} = {}; expected {}{}{}", name, value, expected,
                       why.empty() ? "" : ": ", why));
    return std::nullopt;
  }
  return v;
}

std::optional<int> Context::integer(const toml::node& n, const std::string& name, int min,
                                    int max) {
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

const toml::array* Context::array(const toml::node& n, const std::string& name, std::size_t count,
                                  const std::string& what) {
  const auto* a = n.as_array();
  if (a == nullptr || (count > 0 && a->size() != count) || (count == 0 && a->empty())) {
    add(n, fmt::format("{} = {}; expected {}", name, show(n), what));
    return nullptr;
  }
  return a;
}

// ---------------------------------------------------------------- Section

std::string Section::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : fmt::format("{}.{}", path_, key);
}

void Section::missing(std::string_view key, std::string_view expected) {
  ctx_.add(table_, fmt::format("{}: missing key '{}'; expected {}",
                               path_.empty() ? "top level" : path_, key, expected));
}

void Section::bad(const toml::node& n, std::string_view key, std::string_view expected) {
  ctx_.add(n, fmt::format("{} = {}; expected {}", key_path(key), show(n), expected));
}

std::optional<double> Section::quantity(std::string_view key, QuantityKind kind,
                                        const Check& check, bool required) {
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

double Section::angle_deg_or(std::string_view key, double fallback_rad) {
  const auto* n = get(key);
  if (n == nullptr) return fallback_rad;
  return ctx_.quantity(*n, key_path(key), QuantityKind::kAngle, kAnyValue, true)
      .value_or(fallback_rad);
}

std::optional<int> Section::integer(std::string_view key, int min, bool required, int max) {
  const auto* n = get(key);
  if (n == nullptr) {
    if (required) missing(key, fmt::format("an integer >= {}", min));
    return std::nullopt;
  }
  return ctx_.integer(*n, key_path(key), min, max);
}

std::optional<std::string> Section::string(std::string_view key, bool required) {
  const auto* n = get(key);
  if (n == nullptr) {
    if (required) missing(key, "a string");
    return std::nullopt;
  }
  if (const auto* s = n->as_string()) return s->get();
  bad(*n, key, "a string");
  return std::nullopt;
}

std::optional<bool> Section::boolean(std::string_view key) {
  const auto* n = get(key);
  if (n == nullptr) return std::nullopt;
  if (const auto* b = n->as_boolean()) return b->get();
  bad(*n, key, "true or false");
  return std::nullopt;
}

void Section::bad_choice(const toml::node& n, std::string_view key,
                         const std::vector<std::string>& names) {
  std::string expected = "one of " + joined(names, "\"");
  if (const auto* s = n.as_string()) {
    if (const auto guess = closest(s->get(), names); !guess.empty()) {
      expected += fmt::format(" (did you mean \"{}\"?)", guess);
    }
  }
  bad(n, key, expected);
}

const toml::table* Section::subtable(std::string_view key) {
  const auto* n = get(key);
  if (n == nullptr) return nullptr;
  if (const auto* t = n->as_table()) return t;
  bad(*n, key, "a table");
  return nullptr;
}

std::vector<std::pair<const toml::table*, std::string>> Section::tables(std::string_view key) {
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

void Section::finish(const std::map<std::string, std::string>& hints) {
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

}  // namespace whirl::case_io
