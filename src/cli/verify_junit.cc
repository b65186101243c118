// JUnit XML of verify results; see verify_junit.h.
#include "verify_junit.h"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>

namespace whirl::cli {
namespace {

// Text for an XML attribute or element: the five special characters escaped.
std::string xml_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

bool is_error(VerifyStatus s) {
  return s != VerifyStatus::kAgree && s != VerifyStatus::kDisagree && s != VerifyStatus::kInconclusive;
}

}  // namespace

std::string junit_document(const std::vector<VerifiedCase>& cases) {
  int failures = 0, errors = 0;
  double total = 0.0;
  std::string body;
  for (const VerifiedCase& c : cases) {
    total += c.wall_time_s;
    body += fmt::format("    <testcase classname=\"whirl.verify\" name=\"{}\" file=\"{}\" time=\"{:.3f}\"",
                        xml_escape(c.name), xml_escape(c.file), c.wall_time_s);
    if (is_error(c.result.status)) {
      ++errors;
      body += fmt::format(">\n      <error type=\"{}\" message=\"{}\">{}</error>\n    </testcase>\n",
                          to_string(c.result.status), xml_escape(c.result.message), xml_escape(c.summary));
    } else if (!c.result.agree) {
      ++failures;
      body += fmt::format(">\n      <failure type=\"{}\" message=\"{}\">{}</failure>\n    </testcase>\n",
                          to_string(c.result.status), xml_escape(c.summary), xml_escape(c.summary));
    } else {
      body += fmt::format(">\n      <system-out>{}</system-out>\n    </testcase>\n", xml_escape(c.summary));
    }
  }
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites tests=\"{0}\" failures=\"{1}\" errors=\"{2}\" "
      "time=\"{3:.3f}\">\n  <testsuite name=\"whirl verify\" tests=\"{0}\" failures=\"{1}\" errors=\"{2}\" "
      "time=\"{3:.3f}\">\n{4}  </testsuite>\n</testsuites>\n",
      cases.size(), failures, errors, total, body);
}

void write_junit(const std::string& path, const std::vector<VerifiedCase>& cases) {
  std::ofstream out(path);
  out << junit_document(cases);
  if (!out) throw std::runtime_error(fmt::format("--junit {}: cannot write the file", path));
}

}  // namespace whirl::cli
