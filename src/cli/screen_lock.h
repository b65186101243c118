// OUT/screen.lock: one screen at a time writes into an --out directory. A second screen into
// the same directory waits for the first and then resumes from its journal, instead of
// computing every design again beside it (docs/screening.md, "Resume").
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace whirl::cli {

class ScreenLock {
 public:
  ScreenLock() = default;
  ScreenLock(const ScreenLock&) = delete;
  ScreenLock& operator=(const ScreenLock&) = delete;
  ~ScreenLock();  // releases the lock (the system releases it too if the process dies)

  // Takes an exclusive flock on dir/screen.lock, waiting while another process holds it
  // (said once through `say`). Returns false when SIGINT/SIGTERM came while waiting.
  // Throws std::runtime_error when the lock file cannot be opened.
  bool acquire(const std::filesystem::path& dir, const std::function<void(const std::string&)>& say);

 private:
  int fd_ = -1;
};

}  // namespace whirl::cli
