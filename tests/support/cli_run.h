// The CLI tests' runner: the whirl executable (or any command line) run in a fresh directory
// with its exit code, stdout and stderr captured, and case files written to temporary files.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace whirl::test {

struct CliRun {
  int exit_code = -1;
  std::string out, err;
};

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs the shell command line COMMAND in a fresh directory under the test's temp dir.
inline CliRun run_command(const std::string& command) {
  static int counter = 0;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("whirl_cli_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::create_directories(dir);
  const int status =
      std::system(("cd " + dir.string() + " && " + command + " >stdout.txt 2>stderr.txt").c_str());
  CliRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = read_file(dir / "stdout.txt");
  run.err = read_file(dir / "stderr.txt");
  std::filesystem::remove_all(dir);
  return run;
}

// Runs `whirl ARGS` as run_command() does.
inline CliRun run_whirl(const std::string& args) {
  return run_command(std::string(WHIRL_EXE) + " " + args);
}

// Writes TEXT to a uniquely named case file and returns its absolute path.
inline std::string write_case(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("whirl_case_" + std::to_string(::getpid()) + "_" + name + ".toml");
  std::ofstream(path) << text;
  return path.string();
}

inline std::string source_case(const std::string& name) {
  return std::string(WHIRL_SOURCE_DIR) + "/cases/" + name;
}

}  // namespace whirl::test
