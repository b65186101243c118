// The envelope of a run-up for `whirl cycles --runup DIR`: the largest eccentricity ratio of
// each film against shaft speed, read from the runup.csv that `whirl runup --out DIR` writes
// (its columns "speed [Hz]" and "NAME.eps [1]", "NAME.inner.eps [1]", ...).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace whirl::cli {

struct RunupEnvelope {
  std::filesystem::path csv;       // the file read
  std::vector<std::string> films;  // "NAME", "NAME.inner", ... (the channel without ".eps")
  // Per speed bin with samples: its mean speed and the largest eps of each film there.
  std::vector<double> speeds_hz;
  std::vector<std::vector<double>> max_eps;  // [bin][film]
};

// Speed bins of the envelope over the run's speed range: enough for a smooth curve, and
// wide enough that a run-up sampled and ramped as the shipped cases are holds a few whirl
// periods in each (docs/numerics.md, "Run-up envelope").
inline constexpr int kEnvelopeBins = 100;

// Reads DIR/runup.csv. Throws InputError naming the file (and line and column) and what was
// expected when the directory or file is missing, the header has no speed or eps column, or
// a value is not a finite number.
RunupEnvelope read_runup_envelope(const std::filesystem::path& dir);

// runup_envelope.dat under `dir`: the bin's speed, then one column per film.
void write_runup_envelope(const std::filesystem::path& dir, const RunupEnvelope& envelope);

}  // namespace whirl::cli
