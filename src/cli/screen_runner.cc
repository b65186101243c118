// Threads, MPI ranks and the journal of a screen.
#include "screen_runner.h"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <exception>
#include <optional>
#include <stdexcept>
#include <thread>

#include "command_context.h"
#include "io/input_error.h"
#include "parallel/worker_threads.h"
#include "screen_json.h"
#include "stop_signal.h"

#ifdef WHIRL_WITH_MPI
#include <mpi.h>
#endif

namespace whirl::cli {
namespace {

// The number of ranks mpirun (Open MPI) or mpiexec (MPICH) started, 1 without them.
int launched_ranks() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(name)) return std::max(1, std::atoi(v));
  return 1;
}

// Hands out the pending designs one at a time, from the local threads and (on rank 0) the
// MPI dispatcher alike; none after a stop request or a failure.
class Dispenser {
 public:
  explicit Dispenser(const std::vector<std::size_t>& pending) : pending_(pending) {}
  std::optional<std::size_t> take() {
    if (stop_requested().load() || failed_.load()) return std::nullopt;
    const std::size_t i = next_++;
    if (i >= pending_.size()) return std::nullopt;
    return pending_[i];
  }
  void fail() { failed_.store(true); }

 private:
  const std::vector<std::size_t>& pending_;
  std::atomic<std::size_t> next_{0};
  std::atomic<bool> failed_{false};
};

// Serializes the sink, counts the deliveries and keeps the first error of any thread.
class Delivery {
 public:
  Delivery(const DesignSink& sink, Dispenser& dispenser) : sink_(sink), dispenser_(dispenser) {}
  void deliver(std::size_t design, ScreenDesignResult result) {
    const std::lock_guard lock(mutex_);
    sink_(design, std::move(result));
    ++count_;
  }
  // Runs f, turning an exception into a stop of the whole screen (rethrown by finish()).
  template <class F>
  void guarded(F&& f) {
    try {
      f();
    } catch (...) {
      const std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
      dispenser_.fail();
    }
  }
  std::size_t finish() const {
    if (error_) std::rethrow_exception(error_);
    return count_;
  }

 private:
  const DesignSink& sink_;
  Dispenser& dispenser_;
  std::mutex mutex_;
  std::size_t count_ = 0;
  std::exception_ptr error_;
};

// One worker: takes designs until none is left.
void take_designs(Dispenser& dispenser, Delivery& delivery, const DesignTask& task) {
  delivery.guarded([&] {
    while (const auto d = dispenser.take()) delivery.deliver(*d, task(*d));
  });
}

#ifdef WHIRL_WITH_MPI
constexpr int kResultTag = 1;  // worker -> rank 0: the last result (empty the first time)
constexpr int kAssignTag = 2;  // rank 0 -> worker: a design index, or -1 for stop

// Rank 0's main thread: answers every request with the next design (or stop) until each
// worker has been told to stop. Polls, so that the waiting costs no core.
void dispatch(int workers, Dispenser& dispenser, Delivery& delivery) {
  std::string buffer;
  while (workers > 0) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kResultTag, MPI_COMM_WORLD, &flag, &status);
    if (!flag) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    int length = 0;
    MPI_Get_count(&status, MPI_CHAR, &length);
    buffer.assign(static_cast<std::size_t>(length), '\0');
    MPI_Recv(buffer.data(), length, MPI_CHAR, status.MPI_SOURCE, kResultTag, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    if (length > 0)
      delivery.guarded([&] {
        nlohmann::json message = nlohmann::json::parse(buffer);
        delivery.deliver(message.at("design").get<std::size_t>(), design_result_from_json(message.at("result")));
      });
    const auto next = dispenser.take();
    const long long reply = next ? static_cast<long long>(*next) : -1;
    if (reply < 0) --workers;
    MPI_Send(&reply, 1, MPI_LONG_LONG, status.MPI_SOURCE, kAssignTag, MPI_COMM_WORLD);
  }
}

// A worker rank: asks for a design, evaluates it, sends the result with the next request.
void serve(const DesignTask& task) {
  std::string message;
  for (;;) {
    MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kResultTag, MPI_COMM_WORLD);
    long long design = -1;
    MPI_Recv(&design, 1, MPI_LONG_LONG, 0, kAssignTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (design < 0) return;
    ScreenDesignResult result;
    try {
      result = task(static_cast<std::size_t>(design));
    } catch (const std::exception& e) {
      result.status = DesignStatus::kFailed;
      result.message = e.what();
    }
    message = nlohmann::json{{"design", design}, {"result", design_result_json(result)}}.dump();
  }
}
#endif

}  // namespace

ScreenProcesses::ScreenProcesses() {
  const int launched = launched_ranks();
  if (launched <= 1) return;
#ifdef WHIRL_WITH_MPI
  // Only the main thread calls MPI; rank 0's other threads compute designs.
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  mpi_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
#else
  throw InputError(fmt::format(
      "whirl screen: started by mpirun with {} ranks, but this whirl was built without MPI "
      "(configure with -DWHIRL_WITH_MPI=ON); expected one process (use --threads N)",
      launched));
#endif
}

ScreenProcesses::~ScreenProcesses() {
#ifdef WHIRL_WITH_MPI
  // Left before run() while the other ranks wait for this one: end them all rather than hang.
  if (mpi_ && !ended_) MPI_Abort(MPI_COMM_WORLD, kNumericalFailure);
#endif
}

bool ScreenProcesses::run(const std::vector<std::size_t>& pending, int threads, const DesignTask& task,
                          const DesignSink& sink) {
  Dispenser dispenser(pending);
  Delivery delivery(sink, dispenser);
#ifdef WHIRL_WITH_MPI
  if (mpi_) {
    // Rank 0: `threads` workers and the dispatcher on the main thread; the others serve.
    if (rank_ == 0)
      run_workers(threads + 1, [&](int w) {
        if (w == 0)
          dispatch(size_ - 1, dispenser, delivery);
        else
          take_designs(dispenser, delivery, task);
      });
    else
      serve(task);
    MPI_Finalize();
    ended_ = true;
    return delivery.finish() == pending.size();
  }
#endif
  run_workers(threads, [&](int) { take_designs(dispenser, delivery, task); });
  return delivery.finish() == pending.size();
}

ScreenJournal::ScreenJournal(std::filesystem::path path) : path_(std::move(path)) {}

std::map<std::string, ScreenDesign> ScreenJournal::load(int& unreadable) const {
  std::map<std::string, ScreenDesign> lines;
  unreadable = 0;
  if (path_.empty()) return lines;
  std::ifstream in(path_);
  std::string text;
  while (std::getline(in, text)) {
    if (text.empty()) continue;
    nlohmann::json line = nlohmann::json::parse(text, nullptr, false);
    if (line.is_discarded() || !line.is_object() || !line.contains("overrides") ||
        !line["overrides"].is_array() || !line.contains("status")) {
      ++unreadable;
      continue;
    }
    ScreenDesign design;
    for (const auto& o : line["overrides"])
      design.overrides.push_back(o.is_string() ? o.get<std::string>() : o.dump());
    try {
      design.result = design_result_from_json(line);
    } catch (const nlohmann::json::exception&) {  // a key of the wrong type
      ++unreadable;
      continue;
    }
    lines[design_key(design.overrides)] = std::move(design);
  }
  return lines;
}

void ScreenJournal::append(const nlohmann::json& line) {
  if (path_.empty()) return;
  const std::lock_guard lock(mutex_);
  if (!file_.is_open()) {
    // A line cut by an interruption must not swallow the next one.
    bool cut = false;
    if (std::ifstream in(path_, std::ios::binary); in && in.seekg(0, std::ios::end) && in.tellg() > 0) {
      in.seekg(-1, std::ios::end);
      cut = in.get() != '\n';
    }
    file_.open(path_, std::ios::app);
    if (cut) file_ << '\n';
  }
  file_ << line.dump() << '\n';
  file_.flush();
  if (!file_) throw std::runtime_error(fmt::format("cannot write {}", path_.string()));
}

std::string design_key(const std::vector<std::string>& overrides) {
  std::string key;
  for (const std::string& o : overrides) key += o + '\n';
  return key;
}

}  // namespace whirl::cli
