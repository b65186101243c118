// Tables and plots of a screen.
#include "screen_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

#include "plot.h"
#include "screen_json.h"

namespace whirl::cli {
namespace {

std::string show(const nlohmann::json& v) {
  if (v.is_number()) return fmt::format("{:.6g}", v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

// A CSV field, quoted when it holds a separator or a quote.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// Empty for no value and for a non-finite number (which JSON would write as null).
std::string csv_number(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? fmt::format("{}", *v) : "";
}

bool is_ok(const ScreenDesign& d) { return d.result.status == DesignStatus::kOk; }

// A journal line without the damping curve (for the summary).
nlohmann::json line_without_curve(const ScreenGrid& grid, const ScreenDesign& d) {
  nlohmann::json line = design_line(grid, d);
  line.erase("speeds_hz");
  line.erase("min_damping_curve");
  return line;
}

std::vector<int> ranks(const ScreenTable& table) {
  std::vector<int> rank(table.designs.size());
  for (size_t r = 0; r < table.ranking.size(); ++r) rank[table.ranking[r]] = static_cast<int>(r) + 1;
  return rank;
}

// A number with `decimals` decimals, trailing zeros dropped ("0.250" -> "0.25", "3.0" -> "3").
std::string fixed_trimmed(double x, int decimals) {
  std::string text = fmt::format("{:.{}f}", x, decimals);
  if (text.find('.') != std::string::npos) {
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
  }
  return text == "-0" ? "0" : text;
}

// The tic labels of a dimension: numbers with the fewest decimals (up to 6) that keep every
// label distinct, so a range 0.2:0.4:20 reads 0.2, 0.21, ... and a list reads as it was given.
std::vector<std::string> tic_labels(const ScreenDimension& d) {
  const bool numeric = std::all_of(d.shown.begin(), d.shown.end(),
                                   [](const nlohmann::json& v) { return v.is_number(); });
  std::vector<std::string> labels;
  for (int decimals = 0; numeric && decimals <= 6; ++decimals) {
    labels.clear();
    for (const nlohmann::json& v : d.shown) labels.push_back(fixed_trimmed(v.get<double>(), decimals));
    std::vector<std::string> sorted = labels;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end()) return labels;
  }
  labels.clear();
  for (const nlohmann::json& v : d.shown) labels.push_back(show(v));
  return labels;
}

// gnuplot tics "('2' 0, '3' 1, ...)" of a dimension's values at their indices.
std::string tics(const ScreenDimension& d) {
  std::string t;
  const std::vector<std::string> labels = tic_labels(d);
  for (size_t i = 0; i < labels.size(); ++i)
    t += fmt::format("{}{} {}", t.empty() ? "" : ", ", gnuplot_quote(labels[i]), i);
  return "(" + t + ")";
}

// The dimension for a map axis: `name` if swept, else the first one with several values
// other than `other`; -1 if none.
int map_axis(const ScreenGrid& grid, const std::string& name, int other) {
  const int named = grid.find(name);
  if (named >= 0 && named != other) return named;
  for (size_t k = 0; k < grid.dimensions().size(); ++k)
    if (static_cast<int>(k) != other && grid.dimensions()[k].values.size() > 1) return static_cast<int>(k);
  return -1;
}

}  // namespace

std::string describe_values(const ScreenGrid& grid, const nlohmann::json& values) {
  std::string text;
  for (const ScreenDimension& d : grid.dimensions())
    if (values.contains(d.name)) text += fmt::format("{}{}={}", text.empty() ? "" : " ", d.name, show(values[d.name]));
  return text;
}

nlohmann::json screen_designs_json(const ScreenTable& table) {
  const std::vector<int> rank = ranks(table);
  nlohmann::json designs = nlohmann::json::array();
  for (size_t i = 0; i < table.designs.size(); ++i) {
    nlohmann::json d = line_without_curve(table.grid, table.designs[i]);
    d["rank"] = rank[i];
    designs.push_back(std::move(d));
  }
  return designs;
}

nlohmann::json screen_baseline_json(const ScreenTable& table) {
  if (!table.baseline) return nullptr;
  nlohmann::json line = line_without_curve(table.grid, table.baseline->design);
  if (!table.baseline->in_grid) {
    line.erase("index");
    line.erase("values");
  }
  return line;
}

void write_screen_csv(const std::filesystem::path& dir, const ScreenTable& table) {
  const std::vector<int> rank = ranks(table);
  std::ofstream csv(dir / "screen.csv");
  csv << "design,rank";
  for (const ScreenDimension& d : table.grid.dimensions()) csv << "," << csv_field(d.name);
  csv << ",status,stable,onset speed [Hz],onset frequency [Hz],min damping ratio [-],"
         "min damping speed [Hz],wall time [s],message\n";
  for (size_t i = 0; i < table.designs.size(); ++i) {
    const ScreenDesign& d = table.designs[i];
    const ScreenDesignResult& r = d.result;
    const nlohmann::json values = table.grid.values(d.index);
    csv << d.index << "," << rank[i];
    for (const ScreenDimension& dim : table.grid.dimensions()) csv << "," << csv_field(show(values[dim.name]));
    csv << "," << to_string(r.status) << "," << (r.stable ? "yes" : "no") << "," << csv_number(r.onset_speed_hz)
        << "," << csv_number(r.onset_frequency_hz) << "," << csv_number(r.min_damping_ratio) << ","
        << csv_number(r.min_damping_speed_hz) << "," << csv_number(r.wall_time_s) << ","
        << csv_field(r.message) << "\n";
  }
}

void write_screen_map(const std::filesystem::path& dir, const ScreenTable& table, const std::string& case_name) {
  const ScreenGrid& grid = table.grid;
  int xd = map_axis(grid, "lobes", -1);
  if (xd < 0) xd = 0;
  const int yd = map_axis(grid, "amplitude", xd);
  const int nx = static_cast<int>(grid.dimensions()[xd].values.size());
  const int ny = yd < 0 ? 1 : static_cast<int>(grid.dimensions()[yd].values.size());

  // The best design of each cell, and the speed range for the colours.
  std::vector<long> cell(static_cast<size_t>(nx * ny), -1);
  double low = std::numeric_limits<double>::infinity(), top = -low;
  for (size_t p : table.ranking) {
    const ScreenDesign& d = table.designs[p];
    const std::vector<int> c = grid.coordinates(d.index);
    long& best = cell[static_cast<size_t>(c[xd] * ny + (yd < 0 ? 0 : c[yd]))];
    if (best < 0) best = static_cast<long>(p);
    if (!d.result.speeds_hz.empty()) {
      low = std::min(low, d.result.speeds_hz.front());
      top = std::max(top, d.result.speeds_hz.back());
    }
  }
  std::string marks;
  {
    std::ofstream dat(dir / "screen_map.dat");
    dat << "# " << grid.dimensions()[xd].name << " index, "
        << (yd < 0 ? std::string("0") : grid.dimensions()[yd].name + " index")
        << ", onset speed [Hz] (stable: top of the speed range; NaN: failed or not computed)\n";
    for (int x = 0; x < nx; ++x) {
      for (int y = 0; y < ny; ++y) {
        double value = std::nan("");
        if (const long p = cell[static_cast<size_t>(x * ny + y)]; p >= 0) {
          const ScreenDesign& d = table.designs[static_cast<size_t>(p)];
          if (!is_ok(d)) {
            marks += fmt::format("set label 'x' at {},{} center front\n", x, y);
          } else if (d.result.stable) {
            value = top;
            marks += fmt::format("set label 'S' at {},{} center front font ',14'\n", x, y);
          } else if (d.result.onset_speed_hz) {
            value = *d.result.onset_speed_hz;
          }
        }
        dat << fmt::format("{} {} {}\n", x, y, value);
      }
      dat << "\n";
    }
  }
  const std::string y_axis =
      yd < 0 ? "unset ytics\nset ylabel ''\n"
             : fmt::format("set ytics {}\nset ylabel {}\n", tics(grid.dimensions()[yd]),
                           gnuplot_quote(grid.dimensions()[yd].name));
  // With a stable design the colours span the speed range, its top meaning "stable";
  // without, they span the onsets found.
  const bool any_stable = marks.find("'S'") != std::string::npos;
  const std::string range = any_stable && low < top ? fmt::format("set cbrange [{}:{}]\n", low, top) : "";
  const std::string body = fmt::format(R"(set title {}
set xlabel {}
set xtics {}
{}set xrange [-0.5:{}]
set yrange [-0.5:{}]
set cblabel 'onset speed [Hz]  (S: stable to the top of the range, x: failed)'
{}
{}{}plot 'screen_map.dat' u 1:2:(0.5):(0.5):3 with boxxyerror fs solid 1.0 noborder lc palette notitle
)", gnuplot_quote(case_name + ": onset of instability (best over the other swept values)"),
      gnuplot_quote(grid.dimensions()[xd].name), tics(grid.dimensions()[xd]), y_axis, nx - 0.5, ny - 0.5,
      kPalette, range, marks);
  render_plot(dir, "screen_map", body);
}

void write_screen_damping(const std::filesystem::path& dir, const ScreenTable& table,
                          const std::string& case_name, int count) {
  std::vector<std::pair<std::string, const ScreenDesignResult*>> curves;
  for (size_t p : table.ranking) {
    const ScreenDesign& d = table.designs[p];
    if (static_cast<int>(curves.size()) == count || !is_ok(d)) break;
    curves.emplace_back(fmt::format("#{} {}", d.index, describe_values(table.grid, table.grid.values(d.index))),
                        &d.result);
  }
  const bool baseline = table.baseline && is_ok(table.baseline->design);
  if (baseline) curves.emplace_back("circular baseline", &table.baseline->design.result);
  if (curves.empty()) return;
  std::string plot;
  {
    std::ofstream dat(dir / "screen_damping.dat");
    dat << "# one block per design: speed [Hz], least damping ratio over the modes [-]\n";
    for (size_t i = 0; i < curves.size(); ++i) {
      const ScreenDesignResult& d = *curves[i].second;
      dat << "# " << curves[i].first << "\n";
      for (size_t k = 0; k < d.speeds_hz.size(); ++k)
        if (k < d.min_damping_curve.size() && !std::isnan(d.min_damping_curve[k]))
          dat << fmt::format("{} {}\n", d.speeds_hz[k], d.min_damping_curve[k]);
      dat << "\n\n";
      const bool last = baseline && i + 1 == curves.size();
      plot += fmt::format("{}'screen_damping.dat' index {} u 1:2 w l lw {} {} t {}", i == 0 ? "plot " : ", \\\n  ",
                          i, last ? 3 : 2, last ? "dt 2 lc rgb 'black'" : fmt::format("lc {}", i + 1),
                          gnuplot_quote(curves[i].first));
    }
  }
  const std::string body = fmt::format(R"(set title {}
set xlabel 'running speed [Hz]'
set ylabel 'least damping ratio over the modes [-]'
set grid
set key below
set xzeroaxis lt -1 lw 2
{}
)", gnuplot_quote(case_name + ": damping of the best designs (negative = unstable)"), plot);
  render_plot(dir, "screen_damping", body);
}

std::string describe_screen(const ScreenTable& table, int rows) {
  const size_t shown = std::min(table.ranking.size(), static_cast<size_t>(rows));
  size_t width = 6;
  for (size_t r = 0; r < shown; ++r)
    width = std::max(width,
                     describe_values(table.grid, table.grid.values(table.designs[table.ranking[r]].index)).size());
  std::string text = fmt::format("{:>4} {:>6}  {:<{}} {:>12} {:>10} {:>12}  {}\n", "rank", "design", "values", width,
                                 "onset [Hz]", "min zeta", "at [Hz]", "status");
  for (size_t r = 0; r < shown; ++r) {
    const ScreenDesign& d = table.designs[table.ranking[r]];
    const ScreenDesignResult& result = d.result;
    const auto num = [](const std::optional<double>& v, const char* none) {
      return v ? fmt::format("{:.5g}", *v) : std::string(none);
    };
    text += fmt::format("{:>4} {:>6}  {:<{}} {:>12} {:>10} {:>12}  {}{}\n", r + 1, d.index,
                        describe_values(table.grid, table.grid.values(d.index)), width,
                        num(result.onset_speed_hz, is_ok(d) ? "stable" : "-"), num(result.min_damping_ratio, "-"),
                        num(result.min_damping_speed_hz, "-"), to_string(result.status),
                        result.message.empty() ? "" : ": " + result.message.substr(0, 100));
  }
  return text;
}

}  // namespace whirl::cli
