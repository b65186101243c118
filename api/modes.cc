// modes(): the eigenvalues of the linearized system at one speed, and their JSON.
#include <fmt/format.h>

#include <cmath>

#include "api/internal.h"
#include "stability/modal_solver.h"
#include "transient/steady_state_linearizer.h"

namespace whirl {

ModesAtSpeed modes(const Case& c, double speed_hz) {
  if (!(std::isfinite(speed_hz) && speed_hz > 0))
    throw InputError(fmt::format("speed_hz = {}; expected a running speed > 0 Hz", speed_hz));
  const Model& model = c.data().model();
  const ModalResult result = numerical_errors_named(fmt::format("modes at {} Hz", speed_hz), [&] {
    const LinearSystem system = make_linearizer(model, linearizer_options(model.spec.campbell))()(speed_hz);
    ModalOptions options;
    options.modes = model.spec.campbell.modes;
    return solve_modes(system, options);
  });
  ModesAtSpeed out;
  out.case_name = c.name();
  out.speed_hz = speed_hz;
  for (const Mode& m : result.modes)
    out.modes.push_back({m.frequency_hz, m.real_part, m.damping_ratio, m.log_decrement,
                         to_string(m.whirl), to_string(m.label)});
  out.stable = result.stable();
  out.ok = result.ok();
  out.status = to_string(result.status);
  out.message = result.message;
  out.method = result.method == ModalMethod::kDense ? "dense" : "sparse";
  out.near_contact = result.near_contact;
  return out;
}

std::string ModesAtSpeed::to_json(int indent) const {
  nlohmann::json list = nlohmann::json::array();
  for (const ModeValue& m : modes)
    list.push_back({{"frequency_hz", m.frequency_hz}, {"real_part", m.real_part},
                    {"damping_ratio", m.damping_ratio},
                    {"log_decrement", std::isfinite(m.log_decrement) ? nlohmann::json(m.log_decrement)
                                                                     : nlohmann::json(nullptr)},
                    {"whirl", m.whirl}, {"label", m.label}});
  const nlohmann::json summary = {{"case", case_name}, {"speed_hz", speed_hz}, {"modes", list},
                                  {"stable", stable},  {"status", status},     {"message", message},
                                  {"near_contact", near_contact}};
  return summary.dump(indent);
}

}  // namespace whirl
