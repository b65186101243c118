// Reading a run-up's eccentricity envelope from its runup.csv; see runup_envelope.h.
#include "runup_envelope.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>

#include "whirl/errors.h"

namespace whirl::cli {
namespace {

constexpr const char* kExpectedColumns =
    "expected the header of `whirl runup --out`: a 'speed [Hz]' column and at least one 'NAME.eps [1]' column";

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1)
    fields.push_back(line.substr(start, comma - start));
  fields.push_back(line.substr(start));
  return fields;
}

// The columns read: the speed's and each film's eps (film name without ".eps").
struct Columns {
  int speed = -1;
  std::vector<int> eps;
  std::vector<std::string> films;
};

Columns header_columns(const std::string& header, const std::filesystem::path& csv) {
  Columns c;
  const std::vector<std::string> names = split(header);
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& n = names[i];
    constexpr std::string_view kEps = ".eps [1]";
    if (n == "speed [Hz]") c.speed = static_cast<int>(i);
    if (n.size() > kEps.size() && n.ends_with(kEps)) {
      c.eps.push_back(static_cast<int>(i));
      c.films.push_back(n.substr(0, n.size() - kEps.size()));
    }
  }
  if (c.speed < 0 || c.eps.empty())
    throw InputError(fmt::format("{}:1:1: header = '{}'; {}", csv.string(), header, kExpectedColumns));
  return c;
}

// One row's values in the columns read; throws naming line and column of a bad value.
std::vector<double> row_values(const std::string& line, int line_number, const Columns& c, const std::filesystem::path& csv) {
  const std::vector<std::string> fields = split(line);
  std::vector<int> wanted{c.speed};
  wanted.insert(wanted.end(), c.eps.begin(), c.eps.end());
  std::vector<double> values;
  for (int i : wanted) {
    std::size_t column = 1;
    for (int k = 0; k < i && k < static_cast<int>(fields.size()); ++k) column += fields[k].size() + 1;
    const std::string field = i < static_cast<int>(fields.size()) ? fields[i] : "";
    double x = 0.0;
    const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), x);
    if (error != std::errc() || end != field.data() + field.size() || !std::isfinite(x))
      throw InputError(fmt::format("{}:{}:{}: value = '{}'; expected a finite number (column {} of {})", csv.string(),
                                   line_number, column, field, i + 1, fields.size()));
    values.push_back(x);
  }
  return values;
}

// The samples (speed, eps per film) into kEnvelopeBins bins of equal width over the speeds.
void bin_samples(RunupEnvelope& e, const std::vector<std::vector<double>>& rows) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& r : rows) lo = std::min(lo, r[0]), hi = std::max(hi, r[0]);
  const double width = hi > lo ? (hi - lo) / kEnvelopeBins : 1.0;
  std::vector<double> speed_sum(kEnvelopeBins, 0.0);
  std::vector<int> count(kEnvelopeBins, 0);
  std::vector<std::vector<double>> max_eps(kEnvelopeBins, std::vector<double>(e.films.size(), 0.0));
  for (const auto& r : rows) {
    const int b = std::min(kEnvelopeBins - 1, static_cast<int>((r[0] - lo) / width));
    speed_sum[b] += r[0];
    ++count[b];
    for (std::size_t f = 0; f < e.films.size(); ++f) max_eps[b][f] = std::max(max_eps[b][f], r[f + 1]);
  }
  for (int b = 0; b < kEnvelopeBins; ++b)
    if (count[b] > 0) {
      e.speeds_hz.push_back(speed_sum[b] / count[b]);
      e.max_eps.push_back(max_eps[b]);
    }
}

}  // namespace

RunupEnvelope read_runup_envelope(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir))
    throw InputError(fmt::format("--runup = '{}'; expected the --out directory of a `whirl runup` (not a directory)", dir.string()));
  RunupEnvelope e;
  e.csv = dir / "runup.csv";
  std::ifstream in(e.csv);
  if (!in)
    throw InputError(fmt::format("--runup = '{}': {} cannot be read; expected the run-up series that `whirl runup --out` writes",
                                 dir.string(), e.csv.string()));
  std::string line;
  if (!std::getline(in, line)) throw InputError(fmt::format("{}:1:1: the file is empty; {}", e.csv.string(), kExpectedColumns));
  const Columns columns = header_columns(line, e.csv);
  e.films = columns.films;
  std::vector<std::vector<double>> rows;
  for (int number = 2; std::getline(in, line); ++number)
    if (!line.empty()) rows.push_back(row_values(line, number, columns, e.csv));
  if (rows.empty()) throw InputError(fmt::format("{}:2:1: no samples; expected at least one row after the header", e.csv.string()));
  bin_samples(e, rows);
  return e;
}

void write_runup_envelope(const std::filesystem::path& dir, const RunupEnvelope& envelope) {
  std::ofstream dat(dir / "runup_envelope.dat");
  dat << "# run-up envelope from " << envelope.csv.string() << ": shaft speed [Hz], largest eps per "
      << kEnvelopeBins << "th of its speed range:";
  for (const std::string& f : envelope.films) dat << ' ' << f;
  dat << '\n';
  for (std::size_t b = 0; b < envelope.speeds_hz.size(); ++b) {
    dat << envelope.speeds_hz[b];
    for (double x : envelope.max_eps[b]) dat << ' ' << x;
    dat << '\n';
  }
}

}  // namespace whirl::cli
