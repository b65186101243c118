// A case (docs/case-format.md) read and validated, ready for the analyses of whirl.h.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace whirl {

class Case {
 public:
  struct Data;  // the case spec and its model, built on first use (opaque)
  explicit Case(std::shared_ptr<const Data> data);
  const std::string& name() const;
  const std::string& file() const;
  // What the reader noted without refusing (e.g. keys of another run-up profile ignored).
  const std::vector<std::string>& notes() const;
  // The overrides it was read with (screen() reads each design from the file with them).
  const std::vector<std::string>& overrides() const;
  const Data& data() const { return *data_; }

 private:
  std::shared_ptr<const Data> data_;  // copies share it; the model is built once
};

// Reads the case at path with overrides "KEY=VALUE" read like the CLI's --set (KEY a
// dotted path, VALUE a TOML value or a bare string). Throws InputError with every problem.
Case load_case(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace whirl
