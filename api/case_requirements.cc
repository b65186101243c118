// The tables a command needs, named with the file when missing.
#include "api/case_requirements.h"

#include <fmt/format.h>

#include <vector>

#include "io/input_error.h"

namespace whirl {

void require_case_parts(const CaseSpec& spec, const std::string& command, CaseNeeds needs) {
  std::vector<std::string> problems;
  // The reader requires duration > 0 in a [runup] table, so 0 means there is none.
  if (needs.runup && !(spec.runup.duration > 0))
    problems.push_back(fmt::format(
        "{}: missing table [runup]; expected [runup] with speed_start, speed_end and duration "
        "(whirl {} integrates a run-up; docs/case-format.md)", spec.file, command));
  if (needs.campbell_speeds && spec.campbell.speeds_hz.empty())
    problems.push_back(fmt::format(
        "{}: missing key [campbell].speeds; expected {{from, to, count}} or a list of speeds "
        "(whirl {} sweeps them{})", spec.file, command, command == "campbell" ? ", or give --speeds" : ""));
  if (!problems.empty()) throw InputError(problems);
}

}  // namespace whirl
