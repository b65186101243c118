// Recording of run-up channels (docs/design.md §4.8): a table of samples kept in memory and
// streamed to a CSV file as the run goes (header row with units, flushed at least every
// kFlushInterval of simulated time), so an interrupted run keeps what it computed.
// ModelChannels names and evaluates the channels of a Model: time, shaft speed, node and
// ring displacements, shaft relative to ring, film eccentricity ratios, ring speeds and
// bearing forces.
#pragma once

#include <fstream>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "model/model.h"

namespace whirl {

struct Channel {
  std::string name;  // e.g. "disk.y", "left.ring.speed", "left.inner.eps"
  std::string unit;  // e.g. "m", "Hz", "N", "1"
};

class Recording {
 public:
  static constexpr double kFlushInterval = 0.1;  // s of simulated time

  Recording() = default;
  explicit Recording(std::vector<Channel> channels);  // channel 0 is the time
  // Streams every row to this file from now on (writes the header); throws
  // std::runtime_error naming the file when it cannot be written.
  void stream_to(const std::string& csv_path);
  void append(std::span<const double> row);  // one value per channel
  void flush();
  void close();  // flush and stop streaming; the rows stay in memory

  const std::vector<Channel>& channels() const { return channels_; }
  // Index of a channel by name; throws std::invalid_argument listing the channels.
  int index(const std::string& name) const;
  bool has(const std::string& name) const;
  std::size_t num_rows() const;
  double value(std::size_t row, int channel) const { return data_[row * channels_.size() + channel]; }
  std::vector<double> column(int channel) const;
  std::vector<double> column(const std::string& name) const { return column(index(name)); }
  const std::string& csv_path() const { return csv_path_; }

 private:
  std::vector<Channel> channels_;
  std::vector<double> data_;  // row-major
  std::string csv_path_;
  std::ofstream csv_;
  double last_flush_time_ = 0.0;
};


// Per bearing: its forces when they are known without evaluating it (a run-up's massless
// journal: the film carries what the shaft puts on the journal), else empty.
using KnownBearingForces = std::vector<std::optional<BearingVector>>;

class ModelChannels {
 public:
  // selection: channel names to record besides time and speed (any node "LABEL.y|z");
  // empty: the defaults: nodes with a name, bearing, disk or unbalance, and every bearing
  // channel. Throws std::invalid_argument naming an unknown channel and the valid ones.
  ModelChannels(const Model& model, const std::vector<std::string>& selection);
  const std::vector<Channel>& channels() const { return channels_; }
  // One row of values in the order of channels() at time t. A bearing with known forces
  // (a journal bearing: one film, no ring) is not evaluated: its force is the known one and
  // its eccentricity ratio |e| / c, unless its film is closed there (the evaluation then
  // throws FilmClosedError).
  void evaluate(double t, const ModelState& state, ModelWorkspace& ws, std::span<double> row,
                const KnownBearingForces& known = {}) const;
  // Name of the y displacement channel of the first bearing's journal node.
  static std::string default_spectrogram_channel(const Model& model);

 private:
  enum class Kind { kTime, kSpeed, kDof, kRelative, kRingSpeed, kEccentricity, kForce };
  struct Source {
    Kind kind;
    int a = 0;  // DOF, ring, or bearing index
    int b = 0;  // second DOF, film index or force component
  };
  const Model* model_;
  std::vector<Channel> channels_;
  std::vector<Source> sources_;
  bool needs_bearings_ = false;
};

}  // namespace whirl
