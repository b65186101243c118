// Running the design points of a screen: a pool of threads on one machine and, when whirl
// is built with MPI and launched by mpirun, over all ranks (rank 0 hands out design indices
// on request and receives each result as a JSON string); and the journal that makes a
// screen resumable (one JSON line per finished design, flushed as it comes).
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "stability/screen_design.h"

namespace whirl::cli {

// Evaluates one design; must not throw for the design's own failures (they are results).
using DesignTask = std::function<ScreenDesignResult(std::size_t design)>;
// Receives each result on rank 0; calls are serialized.
using DesignSink = std::function<void(std::size_t design, ScreenDesignResult result)>;

// The processes of a screen. Without mpirun (or with one rank) a single process; under
// mpirun with more ranks an MPI session (MPI_Init_thread .. MPI_Finalize) in an MPI build,
// and an InputError in a build without MPI, which would otherwise run N identical screens.
class ScreenProcesses {
 public:
  ScreenProcesses();
  ~ScreenProcesses();
  ScreenProcesses(const ScreenProcesses&) = delete;
  ScreenProcesses& operator=(const ScreenProcesses&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }

  // On rank 0: evaluates `pending` on `threads` local threads and, with more ranks, on the
  // other ranks as they ask for work; delivers every result to sink. On the other ranks:
  // evaluates what rank 0 sends until it says stop (pending and sink unused). After SIGINT
  // or SIGTERM no new design is started; the designs in flight finish and are delivered.
  // Returns false when stopped before every pending design was done. Called once: it ends
  // the MPI session (every rank calls it, rank 0 with an empty `pending` to release the
  // others when it cannot go on).
  bool run(const std::vector<std::size_t>& pending, int threads, const DesignTask& task,
           const DesignSink& sink);

 private:
  int rank_ = 0;
  int size_ = 1;
  bool mpi_ = false;
  bool ended_ = false;
};

// OUT/screen_designs.jsonl: every finished design as one line {"index", "values",
// "overrides", ...result}; matched on a rerun by its overrides.
class ScreenJournal {
 public:
  explicit ScreenJournal(std::filesystem::path path);
  // The designs of an earlier run by design_key(overrides), their index not set; unreadable
  // lines (a line cut by an interruption) are left out and counted in `unreadable`.
  std::map<std::string, ScreenDesign> load(int& unreadable) const;
  // Appends and flushes one line (opening the file on first use).
  void append(const nlohmann::json& line);
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::ofstream file_;
  std::mutex mutex_;
};

// The identity of a design for resuming: all its --set overrides, in order.
std::string design_key(const std::vector<std::string>& overrides);

}  // namespace whirl::cli
