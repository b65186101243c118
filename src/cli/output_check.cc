// Writability of the --out directory and of each artifact in it, checked by trying.
#include "output_check.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "io/input_error.h"

namespace whirl::cli {
namespace {

namespace fs = std::filesystem;

void add_plot(std::vector<std::string>& files, const std::string& name) {
  for (const char* ext : {".gp", ".png", ".svg"}) files.push_back(name + ext);
}

std::vector<std::string> campbell_files() {
  std::vector<std::string> f{"campbell.csv", "campbell_modes.dat"};
  add_plot(f, "campbell");
  add_plot(f, "damping");
  return f;
}

// Run-up artifacts besides runup.json; orbit_N.dat for the default two orbit speeds and a
// ring's second curve.
std::vector<std::string> runup_files() {
  std::vector<std::string> f{"runup.csv", "spectrogram.dat", "ring_speeds.dat", "histories.dat",
                             "orbit_0.dat", "orbit_1.dat", "orbit_2.dat", "orbit_3.dat"};
  for (const char* plot : {"spectrogram", "orbits", "histories"}) add_plot(f, plot);
  return f;
}

std::string reason(int error) { return std::strerror(error); }

// "" when a file can be created in dir, else why not.
std::string probe_directory(const fs::path& dir) {
  const fs::path probe = dir / fmt::format(".whirl-write-check-{}", ::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) return reason(errno);
  ::close(fd);
  ::unlink(probe.c_str());
  return "";
}

}  // namespace

std::vector<std::string> output_files(const std::string& command) {
  std::vector<std::string> f{command + ".json"};
  const auto append = [&f](const std::vector<std::string>& more) { f.insert(f.end(), more.begin(), more.end()); };
  if (command == "bearing") {
    append({"bearing.csv", "pressure_field.dat", "pressure_cavitated.dat"});
    add_plot(f, "bearing_coefficients");
    add_plot(f, "pressure_field");
  } else if (command == "campbell") {
    append(campbell_files());
  } else if (command == "runup") {
    append(runup_files());
  } else if (command == "verify") {
    append(campbell_files());
    append(runup_files());
    append({"growth_rates.csv", "growth_rates.dat"});
    add_plot(f, "verify");
  } else if (command == "cycles") {
    append({"cycles.csv", "hopf_branches.csv", "bifurcation_stable.dat", "bifurcation_unstable.dat",
            "bifurcation_equilibrium.dat", "runup_envelope.dat"});
    add_plot(f, "bifurcation");
  } else if (command == "screen") {
    append({"screen.csv", "screen_designs.jsonl", "screen.lock", "screen_map.dat", "screen_damping.dat"});
    add_plot(f, "screen_map");
    add_plot(f, "screen_damping");
  }
  return f;
}

void check_output_file(const std::string& option, const std::string& path) {
  const auto problem = [&](const std::string& what) {
    return InputError(fmt::format("{} = '{}'; expected a file whirl can write: {}", option, path, what));
  };
  const fs::path file(path);
  const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw problem(fmt::format("its directory {} does not exist", dir.string()));
  const fs::file_status status = fs::status(file, ec);
  if (fs::is_directory(status)) throw problem("it is a directory");
  if (fs::exists(status) && !fs::is_regular_file(status)) throw problem("it is not a regular file");
  if (fs::exists(status) && ::access(file.c_str(), W_OK) != 0)
    throw problem(fmt::format("it cannot be overwritten ({})", reason(errno)));
  if (!fs::exists(status))
    if (const std::string why = probe_directory(dir); !why.empty())
      throw problem(fmt::format("cannot create files in {} ({})", dir.string(), why));
}

void check_output_directory(const std::string& out_dir, const std::vector<std::string>& files) {
  if (out_dir.empty()) return;
  const auto problem = [&](const std::string& what) {
    return fmt::format("--out = '{}'; expected a directory whirl can write: {}", out_dir, what);
  };
  const fs::path dir(out_dir);
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(problem("it is a file, not a directory"));
  fs::create_directories(dir, ec);
  if (ec) throw InputError(problem(fmt::format("cannot create it ({})", ec.message())));
  if (const std::string why = probe_directory(dir); !why.empty())
    throw InputError(problem(fmt::format("cannot create files in it ({})", why)));
  std::vector<std::string> problems;
  for (const std::string& name : files) {
    const fs::path path = dir / name;
    const fs::file_status status = fs::status(path, ec);
    if (!fs::exists(status)) continue;
    if (fs::is_directory(status))
      problems.push_back(problem(fmt::format("{} is a directory, where whirl writes a file", path.string())));
    else if (!fs::is_regular_file(status))
      problems.push_back(problem(fmt::format("{} is not a regular file", path.string())));
    else if (::access(path.c_str(), W_OK) != 0)
      problems.push_back(problem(fmt::format("{} cannot be overwritten ({})", path.string(), reason(errno))));
  }
  if (!problems.empty()) throw InputError(problems);
}

}  // namespace whirl::cli
