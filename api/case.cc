// load_case, Case and version().
#include "api/internal.h"
#include "io/case_reader.h"

#ifndef WHIRL_VERSION
#error "WHIRL_VERSION is defined by api/CMakeLists.txt"
#endif

namespace whirl {

std::string version() { return WHIRL_VERSION; }

const Model& Case::Data::model() const {
  const std::lock_guard lock(mutex_);
  if (!model_) model_ = std::make_unique<Model>(build_model(spec));
  return *model_;
}

Case::Case(std::shared_ptr<const Data> data) : data_(std::move(data)) {}
const std::string& Case::name() const { return data_->spec.name; }
const std::string& Case::file() const { return data_->spec.file; }
const std::vector<std::string>& Case::notes() const { return data_->spec.notes; }
const std::vector<std::string>& Case::overrides() const { return data_->overrides; }

Case case_of(CaseSpec spec) {
  auto data = std::make_shared<Case::Data>();
  data->spec = std::move(spec);
  return Case(std::move(data));
}

Case load_case(const std::string& path, const std::vector<std::string>& overrides) {
  auto data = std::make_shared<Case::Data>();
  data->spec = read_case(path, overrides);
  data->overrides = overrides;
  return Case(std::move(data));
}

}  // namespace whirl
