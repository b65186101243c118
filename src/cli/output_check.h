// The check of --out before any computation: the directory can be created and written, and
// none of the files the command will write there is a directory or read-only (docs/design.md §5:
// bad input ends with exit 2 before the long work, not with a lost result after it).
#pragma once

#include <string>
#include <vector>

namespace whirl::cli {

// The files `command` writes under --out (its summary JSON, data files and plots).
std::vector<std::string> output_files(const std::string& command);

// Creates out_dir if missing. Throws InputError naming --out and the path that cannot be
// written (all problems at once); does nothing for an empty out_dir.
void check_output_directory(const std::string& out_dir, const std::vector<std::string>& files);

// A single output file given by an option (e.g. --junit FILE): its directory exists and takes
// files, and the file is not a directory or read-only. Throws InputError naming the option.
void check_output_file(const std::string& option, const std::string& path);

}  // namespace whirl::cli
