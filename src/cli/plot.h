// Plots drawn by gnuplot: a script per figure beside its data, rendered to PNG and SVG.
// Without gnuplot the data and scripts are still written and one line says so.
#pragma once

#include <filesystem>
#include <string>

namespace whirl::cli {

// Writes DIR/NAME.gp (the body plus nothing else, so a user can re-run or edit it) and
// renders DIR/NAME.png and DIR/NAME.svg. The body must not set terminal or output.
// Returns false when the plot was skipped or gnuplot failed (said on stderr).
bool render_plot(const std::filesystem::path& dir, const std::string& name,
                 const std::string& body, int width = 1100, int height = 700);

// Quotes a text (title, label, key entry) for a gnuplot script: '...' with '' for ' and
// the enhanced-text specials escaped. Not for file names.
std::string gnuplot_quote(const std::string& text);

// The palette of every colour map (spectrograms, pressure field, screen map): viridis,
// perceptually uniform, so that levels read true and in grey too. A gnuplot command.
inline constexpr const char* kPalette =
    "set palette defined (0 '#440154', 1 '#482878', 2 '#3e4989', 3 '#31688e', 4 '#26828e', "
    "5 '#1f9e89', 6 '#35b779', 7 '#6ece58', 8 '#b5de2b', 9 '#fde725')";

}  // namespace whirl::cli
