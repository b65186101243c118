// Builds the screening grid from --lobes/--amplitudes/--phases/--film/--sweep.
#include "screen_designs.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>

#include "io/input_error.h"
#include "list_option.h"

namespace whirl::cli {
namespace {

// A film whose profile is screened: its key prefix, the surface its profile must sit on (the
// ring for a floating ring, docs/design.md §3) or "" to keep the case's, and its name for --film.
struct FilmTarget {
  std::string path, surface, label;
};

std::vector<FilmTarget> select_films(const CaseSpec& spec, const std::string& film) {
  std::vector<FilmTarget> all;
  for (size_t i = 0; i < spec.bearings.size(); ++i) {
    const BearingSpec& b = spec.bearings[i];
    const std::string path = fmt::format("bearings.{}", i);
    if (b.kind == BearingKind::kJournal) all.push_back({path + ".film", "", b.name});
    if (b.kind == BearingKind::kFloatingRing) {
      all.push_back({path + ".inner", "bore", b.name + ".inner"});
      all.push_back({path + ".outer", "journal", b.name + ".outer"});
    }
  }
  std::vector<FilmTarget> chosen;
  for (const FilmTarget& t : all)
    if (film == "all" || t.label == film || t.label.starts_with(film + ".")) chosen.push_back(t);
  if (chosen.empty()) {
    std::string names;
    for (const FilmTarget& t : all) names += ", " + t.label;
    throw InputError(fmt::format("--film = '{}'; {}: expected all{}", film, spec.file,
                                 all.empty() ? " (but the case has no fluid-film bearing)" : names));
  }
  return chosen;
}

// Splits at commas outside brackets, braces and quotes: "[48,12],[64,16]" is two values.
std::vector<std::string> split_values(const std::string& text) {
  std::vector<std::string> parts(1);
  int depth = 0;
  char quote = 0;
  for (char c : text) {
    if (quote) {
      quote = c == quote ? 0 : quote;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == ',' && depth == 0) {
      parts.emplace_back();
      continue;
    }
    parts.back() += c;
  }
  return parts;
}

// A number list as TOML texts ("3", "0.1") and JSON numbers.
void set_numbers(ScreenDimension& d, const std::vector<double>& numbers) {
  for (double v : numbers) {
    d.values.push_back(fmt::format("{}", v));
    d.shown.emplace_back(v);
  }
}

// --sweep KEY[,KEY...]=LIST: a number list, or else TOML values separated by commas.
ScreenDimension parse_sweep(const std::string& text) {
  const auto eq = text.find('=');
  const auto fail = [&](const std::string& what) {
    return InputError(fmt::format("--sweep = '{}'; {}", text, what));
  };
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw fail("expected KEY=LIST or KEY1,KEY2=LIST, e.g. --sweep bearings.0.film.viscosity=0.004:0.008:5");
  ScreenDimension d;
  d.name = text.substr(0, eq);
  for (const std::string& key : split_values(d.name)) {
    if (key.empty() || key.find_first_of(" \t=") != std::string::npos)
      throw fail(fmt::format("key '{}' is not a dotted case key", key));
    d.keys.push_back(key);
  }
  const std::string list = text.substr(eq + 1);
  try {
    set_numbers(d, parse_number_list("--sweep " + d.name, list));
    return d;
  } catch (const InputError&) {
    // Not numbers: strings with units ("80 um"), choices ("short"), arrays ("[48,12]").
  }
  for (const std::string& value : split_values(list)) {
    if (value.empty()) throw fail("an empty value in the list");
    d.values.push_back(value);
    char* end = nullptr;
    const double number = std::strtod(value.c_str(), &end);
    if (end == value.c_str() + value.size())
      d.shown.emplace_back(number);
    else if (value.size() >= 2 && (value.front() == '"' || value.front() == '\'') && value.back() == value.front())
      d.shown.emplace_back(value.substr(1, value.size() - 2));
    else
      d.shown.emplace_back(value);
  }
  return d;
}

}  // namespace

ScreenGrid::ScreenGrid(const CaseSpec& base, const ScreenGridOptions& options) {
  const bool profiled = !options.lobes.empty() || !options.amplitudes.empty() || !options.phases.empty();
  if (profiled) {
    const std::vector<FilmTarget> films = select_films(base, options.film);
    const auto add = [&](const char* name, const char* option, const char* key, const std::string& list) {
      if (list.empty()) return;
      ScreenDimension d;
      d.name = name;
      for (const FilmTarget& f : films) d.keys.push_back(f.path + ".profile." + key);
      set_numbers(d, parse_number_list(option, list));
      dimensions_.push_back(std::move(d));
    };
    add("lobes", "--lobes", "lobes", options.lobes);
    add("amplitude", "--amplitudes", "amplitude", options.amplitudes);
    add("phase_deg", "--phases", "phase_deg", options.phases);
    for (const FilmTarget& f : films) amplitude_keys_.push_back(f.path + ".profile.amplitude");
    for (const FilmTarget& f : films)
      if (!f.surface.empty()) fixed_.push_back(fmt::format("{}.profile.surface=\"{}\"", f.path, f.surface));
  } else if (options.film != "all") {
    throw InputError(fmt::format("--film = '{}' without --lobes, --amplitudes or --phases; expected "
                                 "a profile to screen on it", options.film));
  }
  for (const std::string& s : options.sweeps) dimensions_.push_back(parse_sweep(s));
  if (dimensions_.empty())
    throw InputError("whirl screen: nothing to screen; expected --lobes, --amplitudes, --phases or --sweep");
  for (const ScreenDimension& d : dimensions_)
    for (const ScreenDimension& e : dimensions_)
      for (const std::string& k : d.keys)
        if (&d != &e && std::find(e.keys.begin(), e.keys.end(), k) != e.keys.end())
          throw InputError(fmt::format("whirl screen: key '{}' is swept by both '{}' and '{}'; "
                                       "expected each key in one sweep", k, d.name, e.name));
}

std::size_t ScreenGrid::size() const {
  std::size_t n = 1;
  for (const ScreenDimension& d : dimensions_) n *= d.values.size();
  return n;
}

std::vector<int> ScreenGrid::coordinates(std::size_t design) const {
  std::vector<int> c(dimensions_.size());
  for (size_t k = dimensions_.size(); k-- > 0;) {
    const std::size_t n = dimensions_[k].values.size();
    c[k] = static_cast<int>(design % n);
    design /= n;
  }
  return c;
}

std::vector<std::string> ScreenGrid::overrides(std::size_t design) const {
  std::vector<std::string> sets = fixed_;
  const std::vector<int> c = coordinates(design);
  for (size_t k = 0; k < dimensions_.size(); ++k)
    for (const std::string& key : dimensions_[k].keys)
      sets.push_back(key + "=" + dimensions_[k].values[c[k]]);
  return sets;
}

std::vector<std::string> ScreenGrid::circular_overrides(std::size_t design) const {
  if (amplitude_keys_.empty()) return {};
  std::vector<std::string> sets;
  for (const std::string& s : overrides(design))
    if (std::find(amplitude_keys_.begin(), amplitude_keys_.end(), s.substr(0, s.find('='))) ==
        amplitude_keys_.end())
      sets.push_back(s);
  // At the place the amplitude dimension puts them, so that a grid design with amplitude 0
  // has exactly these overrides.
  std::vector<std::string> zero;
  for (const std::string& key : amplitude_keys_) zero.push_back(key + "=0");
  const int a = find("amplitude");
  std::size_t at = fixed_.size();
  for (int k = 0; k < a; ++k) at += dimensions_[k].keys.size();
  sets.insert(sets.begin() + static_cast<std::ptrdiff_t>(std::min(at, sets.size())), zero.begin(), zero.end());
  return sets;
}

nlohmann::json ScreenGrid::values(std::size_t design) const {
  nlohmann::json v = nlohmann::json::object();
  const std::vector<int> c = coordinates(design);
  for (size_t k = 0; k < dimensions_.size(); ++k) v[dimensions_[k].name] = dimensions_[k].shown[c[k]];
  return v;
}

int ScreenGrid::find(const std::string& name) const {
  for (size_t k = 0; k < dimensions_.size(); ++k)
    if (dimensions_[k].name == name) return static_cast<int>(k);
  return -1;
}

}  // namespace whirl::cli
