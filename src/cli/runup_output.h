// Writers of a run-up (its JSON is runup_json, api/internal.h): the spectrogram data, and the plots
// (spectrogram with 1X, 0.5X and ring-speed overlays and onsets; orbits with the clearance
// circle; eccentricity and ring-speed histories). Shared by runup and verify.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "command_context.h"
#include "api/internal.h"

namespace whirl::cli {

// spectrogram.dat and spectrogram.{png,svg}; extra_marks are gnuplot commands drawn on top
// (verify marks the linear onset there).
void write_spectrogram(const CommandContext& context, const RunupResult& result,
                       const RunupAnalysis& analysis, const std::string& title,
                       const std::string& extra_marks = "");

// Two orbit speeds at 1/3 and 2/3 of the speed range the run actually covered.
std::vector<double> default_orbit_speeds(const RunupResult& result);

// orbits.{png,svg} at each speed (journal orbit of the spectrogram's bearing; for a floating
// ring also the ring orbit and the shaft relative to the ring) and histories.{png,svg}.
void write_orbits_and_histories(const CommandContext& context, const Model& model,
                                const RunupResult& result, const std::vector<double>& speeds_hz,
                                int revolutions, const std::string& title);

}  // namespace whirl::cli
