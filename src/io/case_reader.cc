// Case reader: TOML text -> --set overrides applied to the tree -> validated CaseSpec.
// Every problem is collected with its location (file:line:col or the --set argument) and
// thrown together as one InputError. The schema is documented in docs/case-format.md;
// the readers of the parts are in case_parts.h, the checking toolkit in case_check.h.
#include "io/case_reader.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "io/case_check.h"
#include "io/case_overrides.h"
#include "io/case_parts.h"

namespace whirl {

namespace {

using case_io::Context;
using case_io::Section;

std::string case_stem(const std::string& name) {
  auto base = name.substr(name.find_last_of('/') + 1);
  if (const auto dot = base.rfind('.'); dot != std::string::npos && dot > 0) base.resize(dot);
  return base;
}

class CaseReader {
 public:
  CaseReader(Context& ctx, const toml::table& root, const std::string& file)
      : ctx_(ctx), root_(ctx, root, "") {
    spec_.file = file;
    spec_.name = case_stem(file);
  }

  CaseSpec read() {
    if (const auto* t = root_.subtable("case")) read_case_info(Section(ctx_, *t, "case"));
    const std::size_t problems_before_rotor = ctx_.problems().size();
    if (const auto* t = root_.subtable("materials")) read_materials(Section(ctx_, *t, "materials"));
    if (const auto* t = root_.subtable("rotor")) {
      case_io::read_rotor(Section(ctx_, *t, "rotor"), materials_, spec_.rotor);
    } else if (!root_.has("rotor")) {
      root_.missing("rotor", "a [rotor] table with [[rotor.shaft]] runs or [[rotor.nodes]]");
    }
    case_io::BearingsReader bearings(spec_.rotor, spec_.bearings);
    for (auto [t, path] : root_.tables("bearings")) bearings.read(Section(ctx_, *t, path));
    const bool parts_read = ctx_.problems().size() == problems_before_rotor;
    if (const auto* t = root_.subtable("campbell")) {
      case_io::read_campbell(Section(ctx_, *t, "campbell"), spec_.campbell);
    }
    if (const auto* t = root_.subtable("runup")) {
      case_io::read_runup(Section(ctx_, *t, "runup"), spec_.rotor, spec_.runup);
    }
    if (const auto* t = root_.subtable("spectrogram")) {
      case_io::read_spectrogram(Section(ctx_, *t, "spectrogram"), spec_.spectrogram);
    }
    if (const auto* t = root_.subtable("verify")) {
      case_io::read_verify(Section(ctx_, *t, "verify"), spec_.verify);
    }
    root_.finish();
    // Channel names are known once the nodes and bearings are (not after their problems).
    if (parts_read) case_io::check_channels(ctx_, root_.table(), spec_);
    spec_.notes = ctx_.notes();
    return std::move(spec_);
  }

 private:
  void read_case_info(Section s) {
    if (auto name = s.string("name", false)) spec_.name = *name;
    if (auto d = s.string("description", false)) spec_.description = *d;
    s.finish();
  }

  void read_materials(Section s) {
    for (const auto& [k, v] : s.table()) {
      const std::string name(k.str());
      if (const auto* t = s.get(name)->as_table()) {
        Section m(ctx_, *t, s.key_path(name));
        MaterialSpec mat;
        mat.name = name;
        mat.youngs_modulus = m.quantity("youngs_modulus", QuantityKind::kPressure,
                                        case_io::kPositive, true)
                                 .value_or(1.0);
        mat.poisson_ratio = m.quantity_or("poisson_ratio", QuantityKind::kDimensionless, 0.3,
                                          case_io::Check{-1.0, 0.5, true, true});
        mat.density =
            m.quantity("density", QuantityKind::kDensity, case_io::kPositive, true).value_or(1.0);
        m.finish();
        materials_[name] = mat;
      } else {
        s.bad(v, name, "a table [materials." + name + "] with youngs_modulus, density");
      }
    }
  }

  Context& ctx_;
  Section root_;
  CaseSpec spec_;
  case_io::Materials materials_;
};

}  // namespace

CaseSpec read_case_string(const std::string& text, const std::string& name,
                          const std::vector<std::string>& overrides) {
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}:{}: {}", name, e.source().begin.line,
                                 e.source().begin.column, e.description()));
  }
  Context ctx(name);
  for (const auto& o : overrides) case_io::apply_override(root, o, ctx);
  CaseReader reader(ctx, root, name);
  CaseSpec spec = reader.read();
  if (!ctx.problems().empty()) throw InputError(ctx.problems());
  return spec;
}

CaseSpec read_case(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw InputError(fmt::format("{}: is a directory; expected a case file (TOML)", path));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open the case file", path));
  std::ostringstream text;
  text << in.rdbuf();
  return read_case_string(text.str(), path, overrides);
}

}  // namespace whirl
