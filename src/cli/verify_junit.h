// JUnit XML of `whirl verify --junit FILE`: one test case per verified case, failing (a
// disagreement) or in error (a numerical failure, an interrupted run) with the onsets, the
// growth comparison and the tolerances in its message, for CI systems that read JUnit.
#pragma once

#include <string>
#include <vector>

#include "transient/verify_onsets.h"

namespace whirl::cli {

struct VerifiedCase {
  std::string name;     // the case's [case] name
  std::string file;     // its path
  VerifyResult result;
  std::string summary;  // describe_verify's line
  double wall_time_s = 0.0;
};

// The whole document; throws std::runtime_error naming the file when it cannot be written.
std::string junit_document(const std::vector<VerifiedCase>& cases);
void write_junit(const std::string& path, const std::vector<VerifiedCase>& cases);

}  // namespace whirl::cli
