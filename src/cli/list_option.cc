// Parses the number lists of --speeds, --lobes, --amplitudes and friends.
#include "list_option.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "io/input_error.h"

namespace whirl::cli {
namespace {

bool parse_double(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, separator)) parts.push_back(part);
  return parts;
}

InputError list_error(const std::string& option, const std::string& text, const std::string& expected) {
  return InputError(fmt::format("{} = '{}'; expected {}", option, text, expected));
}

bool range_form(const std::string& text) { return split(text, ':').size() == 3; }

}  // namespace

std::vector<double> parse_number_list(const std::string& option, const std::string& text) {
  const auto fail = [&] { return list_error(option, text, "a list like 100,200,400 or a range FROM:TO:COUNT"); };
  const auto finite = [&](double v) {
    if (!std::isfinite(v)) throw list_error(option, text, "finite numbers");
    return v;
  };
  std::vector<double> values;
  const auto range = split(text, ':');
  if (range.size() == 3) {
    double from = 0, to = 0, count = 0;
    if (!parse_double(range[0], from) || !parse_double(range[1], to) || !parse_double(range[2], count))
      throw fail();
    finite(from);
    finite(to);
    if (!(count >= 1 && count <= kMaxListLength) || count != std::floor(count))
      throw list_error(option, text, fmt::format("a COUNT from 1 to {} in FROM:TO:COUNT", kMaxListLength));
    const int n = static_cast<int>(count);
    for (int i = 0; i < n; ++i) values.push_back(n == 1 ? from : from + (to - from) * i / (n - 1));
    return values;
  }
  if (range.size() != 1) throw fail();
  for (const auto& part : split(text, ',')) {
    double value = 0;
    if (!parse_double(part, value)) throw fail();
    values.push_back(finite(value));
    if (values.size() > static_cast<std::size_t>(kMaxListLength))
      throw list_error(option, fmt::format("{}...", text.substr(0, 40)),
                       fmt::format("at most {} values", kMaxListLength));
  }
  if (values.empty()) throw fail();
  return values;
}

std::vector<double> parse_speed_list(const std::string& option, const std::string& text) {
  const std::vector<double> speeds = parse_number_list(option, text);
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    if (!(speeds[i] > 0))
      throw list_error(option, text, fmt::format("speeds > 0 Hz (found {} Hz)", speeds[i]));
    if (i > 0 && !(speeds[i] > speeds[i - 1]))
      throw list_error(option, text,
                       range_form(text) ? "increasing speeds (FROM < TO in FROM:TO:COUNT)"
                                        : fmt::format("increasing speeds (found {} Hz after {} Hz)", speeds[i],
                                                      speeds[i - 1]));
  }
  return speeds;
}

std::vector<double> parse_orbit_speeds(const std::string& text) {
  if (text.empty()) return {};
  const std::vector<double> speeds = parse_number_list("--orbits", text);
  for (double s : speeds)
    if (!(s > 0)) throw list_error("--orbits", text, fmt::format("speeds > 0 Hz (found {} Hz)", s));
  return speeds;
}

void check_speed(const std::string& option, double value_hz) {
  if (!(std::isfinite(value_hz) && value_hz > 0))
    throw InputError(fmt::format("{} = {}; expected a finite speed > 0 Hz", option, value_hz));
}

}  // namespace whirl::cli
