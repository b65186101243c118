// The stability margin of one design.
#include "screen_evaluation.h"

#include <fmt/format.h>

#include <chrono>
#include <stdexcept>

#include "campbell_output.h"
#include "command_context.h"
#include "film/film_model.h"
#include "io/case_reader.h"

namespace whirl::cli {
namespace {

// The model of a design; a combination the builders reject (std::invalid_argument, e.g. a
// film model without the chosen cavitation model) is bad input like the reader's verdicts.
Model build_design(const std::string& case_file, const std::vector<std::string>& overrides) {
  const CaseSpec spec = read_case(case_file, overrides);
  try {
    return build_model(spec);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

}  // namespace

ScreenDesignResult evaluate_design(const std::string& case_file, const std::vector<std::string>& overrides) {
  const auto start = std::chrono::steady_clock::now();
  ScreenDesignResult r;
  const auto fail = [&r](DesignStatus status, const std::string& message) {
    r.status = status;
    r.message = message;
  };
  try {
    const Model model = build_design(case_file, overrides);
    CommonOptions quiet;  // one thread per design: the designs are the parallel work
    quiet.quiet = true;
    r = design_margins(sweep_campbell(CommandContext(quiet), model));
  } catch (const InputError& e) {
    fail(DesignStatus::kInvalid, e.what());
  } catch (const FilmClosedError& e) {
    fail(DesignStatus::kFailed, fmt::format("film closed: {}", e.what()));
  } catch (const std::exception& e) {
    fail(DesignStatus::kFailed, e.what());
  }
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace whirl::cli
