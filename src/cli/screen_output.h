// Writers of a screen: the designs[] of the JSON summary, screen.csv, the terminal table,
// the map of onset speed over two swept quantities (screen_map) and the damping curves of
// the best designs against the circular baseline (screen_damping).
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "screen_designs.h"
#include "stability/screen_design.h"

namespace whirl::cli {

// The circular baseline of the best design: a design of the grid, or computed on its own
// (then without an index and values in the JSON).
struct ScreenBaseline {
  ScreenDesign design;
  bool in_grid = false;
};

struct ScreenTable {
  const ScreenGrid& grid;
  std::vector<ScreenDesign> designs;   // finished designs, by index
  std::vector<std::size_t> ranking;    // positions into designs, best first
  std::optional<ScreenBaseline> baseline;
};

// designs[] of the summary: each line without its damping curve, with its "rank" (1 best).
nlohmann::json screen_designs_json(const ScreenTable& table);

// The summary's baseline: its journal line (index and values only if in the grid) without
// the damping curve; null without a baseline.
nlohmann::json screen_baseline_json(const ScreenTable& table);

// screen.csv: one row per finished design, by index, with the swept values and the margins.
void write_screen_csv(const std::filesystem::path& dir, const ScreenTable& table);

// screen_map.{dat,gp,png,svg}: onset speed over lobes x amplitude (or the first two swept
// quantities with more than one value); each cell shows the best design over the other swept
// quantities; stable designs at the top of the speed range, marked S; failed cells marked x.
void write_screen_map(const std::filesystem::path& dir, const ScreenTable& table,
                      const std::string& case_name);

// screen_damping.{dat,gp,png,svg}: per speed the least damping ratio over the modes, of the
// `count` best designs and of the circular baseline (dashed).
void write_screen_damping(const std::filesystem::path& dir, const ScreenTable& table,
                          const std::string& case_name, int count);

// The `rows` best designs as a table for the terminal.
std::string describe_screen(const ScreenTable& table, int rows);

// "lobes=3 amplitude=0.1" (in the order of the grid's dimensions) for legends and messages.
std::string describe_values(const ScreenGrid& grid, const nlohmann::json& values);

}  // namespace whirl::cli
