// whirl check CASE: validate a case and print the model summary.
#include <fmt/format.h>

#include "command_context.h"
#include "commands.h"
#include "model/model.h"

namespace whirl::cli {
namespace {

const char* kind_name(BearingKind kind) {
  switch (kind) {
    case BearingKind::kLinear: return "linear";
    case BearingKind::kJournal: return "journal";
    case BearingKind::kFloatingRing: return "floating_ring";
  }
  return "?";
}

int run_check(const CommonOptions& options) {
  const CommandContext context(options);
  const CaseSpec spec = context.read_case();
  const Model model = build_model(spec);

  // Rotor mass as the kinetic energy of a rigid unit translation in y: e_y' M e_y.
  Eigen::VectorXd unit_y = Eigen::VectorXd::Zero(model.rotor.num_dofs);
  for (const RotorNode& node : model.rotor.nodes) unit_y[node.first_dof] = 1.0;
  const double rotor_mass = unit_y.dot(model.rotor.mass * unit_y);
  nlohmann::json summary = {{"case", spec.name},
                            {"file", spec.file},
                            {"nodes", model.rotor.nodes.size()},
                            {"dofs", model.num_positions},
                            {"rings", model.num_rings},
                            {"rotor_mass_kg", rotor_mass},
                            {"bearings", nlohmann::json::array()}};
  for (const BearingSpec& b : spec.bearings)
    summary["bearings"].push_back(
        {{"name", b.name}, {"type", kind_name(b.kind)}, {"node", node_label(spec.rotor, b.node)}});

  if (!options.json) {
    fmt::print("{}: {} ({})\n", spec.file, spec.name, spec.description);
    fmt::print("  {} nodes, {} DOFs ({} floating rings), rotor mass {:.6g} kg\n",
               model.rotor.nodes.size(), model.num_positions, model.num_rings, rotor_mass);
    for (const BearingSpec& b : spec.bearings)
      fmt::print("  bearing {:<16} {:<14} at {}\n", b.name, kind_name(b.kind),
                 node_label(spec.rotor, b.node));
    fmt::print("  campbell: {} speeds from {:.6g} to {:.6g} Hz\n", spec.campbell.speeds_hz.size(),
               spec.campbell.speeds_hz.empty() ? 0.0 : spec.campbell.speeds_hz.front(),
               spec.campbell.speeds_hz.empty() ? 0.0 : spec.campbell.speeds_hz.back());
  }
  context.finish("check", summary);
  return kSuccess;
}

}  // namespace

void add_check_command(CLI::App& app, CommandAction& action) {
  auto* command = app.add_subcommand("check", "validate a case and print the model summary");
  auto options = std::make_shared<CommonOptions>();
  add_common_options(*command, *options);
  command->callback([&action, options] { action = [options] { return run_check(*options); }; });
}

}  // namespace whirl::cli
