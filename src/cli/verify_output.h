// `whirl verify` on one model, shared by `whirl verify` and `whirl screen --verify-top`: the
// Campbell sweep and the run-up of the model, their comparison (compare_onsets,
// transient/verify_onsets.h), the summary of docs/design.md §5, the figures and the exit code.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "command_context.h"
#include "model/model.h"
#include "transient/verify_onsets.h"

namespace whirl::cli {

struct VerifyReport {
  VerifyResult outcome;
  nlohmann::json summary;  // the verify keys of docs/design.md §5 with the campbell and runup parts
  int exit_code = kSuccess;  // 0 agree, 1 disagree, 3 numerical failure, 130 interrupted
};

// Runs the Campbell sweep and the run-up of the model and compares the onsets; with --out in
// the context also writes the Campbell, run-up and summary figures there.
VerifyReport verify_model(const CommandContext& context, const Model& model);

// One line for the terminal: the onsets, the growth comparison, the tolerances, AGREE/DISAGREE.
std::string describe_verify(const std::string& case_name, const VerifyResult& v);

}  // namespace whirl::cli
