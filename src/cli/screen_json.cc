// A design result to JSON and back.
#include "screen_json.h"

#include <cmath>
#include <limits>

namespace whirl::cli {
namespace {

std::optional<double> optional_number(const nlohmann::json& object, const char* key) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_number()) return std::nullopt;
  return it->get<double>();
}

DesignStatus status_from_string(const std::string& text) {
  if (text == "ok") return DesignStatus::kOk;
  if (text == "invalid") return DesignStatus::kInvalid;
  return DesignStatus::kFailed;  // ranked with the failed ones, as any status but ok and invalid
}

}  // namespace

ScreenDesignResult design_result_from_json(const nlohmann::json& o) {
  ScreenDesignResult r;
  r.status = status_from_string(o.value("status", "invalid"));
  r.message = o.value("message", "");
  r.stable = o.value("stable", false);
  r.onset_speed_hz = optional_number(o, "onset_speed_hz");
  r.min_damping_ratio = optional_number(o, "min_damping_ratio");
  r.min_damping_speed_hz = optional_number(o, "min_damping_speed_hz");
  r.wall_time_s = o.value("wall_time_s", 0.0);
  r.swept = o.contains("speeds_hz") && o["speeds_hz"].is_array();
  if (!r.swept) return r;
  r.onset_frequency_hz = optional_number(o, "onset_frequency_hz");
  if (const auto it = o.find("onset_mode_id"); it != o.end() && it->is_number_integer())
    r.onset_mode_id = it->get<int>();
  r.onset_below_range = o.value("onset_below_range", false);
  for (const nlohmann::json& s : o["speeds_hz"])
    r.speeds_hz.push_back(s.is_number() ? s.get<double>() : std::numeric_limits<double>::quiet_NaN());
  if (const auto it = o.find("min_damping_curve"); it != o.end() && it->is_array())
    for (const nlohmann::json& z : *it)
      r.min_damping_curve.push_back(z.is_number() ? z.get<double>() : std::numeric_limits<double>::quiet_NaN());
  return r;
}

nlohmann::json design_line(const ScreenGrid& grid, const ScreenDesign& design) {
  nlohmann::json line = {{"index", design.index}, {"values", grid.values(design.index)},
                         {"overrides", design.overrides}};
  line.update(design_result_json(design.result));
  return line;
}

}  // namespace whirl::cli
