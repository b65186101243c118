// An advisory flock, polled so that Ctrl-C still ends a screen that waits for it.
#include "screen_lock.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "stop_signal.h"

namespace whirl::cli {

ScreenLock::~ScreenLock() {
  if (fd_ >= 0) ::close(fd_);
}

bool ScreenLock::acquire(const std::filesystem::path& dir, const std::function<void(const std::string&)>& say) {
  const std::filesystem::path path = dir / "screen.lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(fmt::format("cannot open {}: {}", path.string(), std::strerror(errno)));
  bool said = false;
  while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    if (errno != EWOULDBLOCK && errno != EINTR)
      throw std::runtime_error(fmt::format("cannot lock {}: {}", path.string(), std::strerror(errno)));
    if (!said) {
      say(fmt::format("whirl screen: another screen is writing into {} (it holds {}); waiting for it, "
                      "then resuming from its results", dir.string(), path.string()));
      said = true;
    }
    if (stop_requested().load()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return true;
}

}  // namespace whirl::cli
