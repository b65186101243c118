// A nonlinear run-up of a case ([runup]), its spectrogram and the whirl onsets found in it.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "whirl/case.h"

namespace whirl {

struct RunupProgressInfo {
  double time_s = 0.0, duration_s = 0.0, speed_hz = 0.0;
  long steps = 0;
};

struct RunupRequest {
  std::string output_dir;  // "": no CSV; else OUTPUT_DIR/runup.csv, streamed as the run goes
  // Set (e.g. on SIGINT) to end the run early; what was computed is kept (status "interrupted").
  const std::atomic<bool>* stop = nullptr;
  std::function<void(const RunupProgressInfo&)> progress;
  double progress_interval_s = 0.5;  // simulated time between progress calls
  std::function<void(const std::string&)> note;  // e.g. "run-up starts from rest: ..."
  // Threads that evaluate the case's bearings concurrently (1: one thread); the results do
  // not depend on it.
  int threads = 1;
};

struct WhirlEventValue {
  std::string kind;  // "onset", "frequency_change" or "vanish"
  double speed_hz = 0.0, time_s = 0.0, frequency_hz = 0.0, amplitude = 0.0;
  std::string channel;
};

class RunupRecord {
 public:
  struct Data;
  explicit RunupRecord(std::shared_ptr<const Data> data);
  const std::string& case_name() const;
  std::string status() const;  // "completed", "interrupted", "film_closed", "solver_failure"
  const std::string& message() const;
  double end_time_s() const;
  std::vector<std::string> channel_names() const;  // "time", "speed", then e.g. "left.eps"
  std::vector<std::string> channel_units() const;
  // The recorded samples of a channel; throws InputError naming the channels.
  std::vector<double> column(const std::string& channel) const;
  // Whirl events of the spectrogram (none when the recording was too short for one).
  const std::vector<WhirlEventValue>& events() const;
  std::vector<WhirlEventValue> onsets() const;  // the events of kind "onset"
  std::string to_json(int indent = 2) const;  // `whirl runup --json`
  const Data& data() const { return *data_; }

 private:
  std::shared_ptr<const Data> data_;
};

// Starts from the static equilibrium at the start speed (else from rest, with a note).
// Throws InputError for a case without [runup]; numerical trouble is a status.
RunupRecord runup(const Case& c, const RunupRequest& request = {});

}  // namespace whirl
