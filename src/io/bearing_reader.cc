// Reader of the [[bearings]] tables: journal bearings (one film), floating-ring bearings
// (inner and outer films, ring mass) and linear bearings (matrices, or a table over speed).
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "io/case_parts.h"

namespace whirl::case_io {

namespace {

constexpr double kPi = std::numbers::pi;
// Nodes of one Reynolds film at most: its grid and workspace (stencil, solver, fields) take
// about kFilmBytesPerNode per node, so a film at the bound needs ~0.3 GB per workspace (one
// per thread); n_phi * n_x of a typo (65536 x 65536) is refused before it is allocated
// (docs/numerics.md, "Film grid bound").
constexpr long long kMaxFilmNodes = 1LL << 20;
constexpr int kFilmBytesPerNode = 260;
// Radial clearance c of a film: 1e-5 R < c < R. Journal bearings have c/R near 1e-3; a
// thin film needs c < R, and c = 1e-200 m made the film's matrices singular (issue 16 F4).
constexpr double kMinRelativeClearance = 1e-5;
std::string clearance_reason(double radius) {
  return fmt::format("a radial clearance between 1e-5 R and R (R = {} m), the range of thin "
                     "films (journal bearings have c/R near 1e-3)",
                     format_number(radius));
}

// The tables inside a bearing: films with their grids, profiles and supply zones, and
// the linear bearing's matrices.
class BearingParts {
 public:
  explicit BearingParts(Context& ctx) : ctx_(ctx) {}

  // The Reynolds grid: n_phi even (the solvers order the periodic phi grid red-black) and
  // at most kMaxFilmNodes nodes.
  void read_grid(Section& s, FilmSpec& film) {
    const auto* g = s.get("grid");
    if (g == nullptr) return;
    const std::string key = s.key_path("grid");
    const auto* a = ctx_.array(*g, key, 2, "[n_phi, n_x] >= [8, 4]");
    if (a == nullptr) return;
    const auto n_phi = ctx_.integer((*a)[0], key + "[0]", 8);
    const auto n_x = ctx_.integer((*a)[1], key + "[1]", 4);
    if (n_phi && *n_phi % 2 != 0) {
      ctx_.add((*a)[0], fmt::format("{}[0] = {}; expected an even n_phi (the film solvers order "
                                    "the periodic phi grid red-black)",
                                    key, *n_phi));
    } else if (n_phi && n_x && static_cast<long long>(*n_phi) * *n_x > kMaxFilmNodes) {
      ctx_.add(*g, fmt::format("{} = {}; expected at most {} nodes n_phi * n_x ({} here): a "
                               "film takes about {} bytes per node and thread",
                               key, show(*g), kMaxFilmNodes,
                               static_cast<long long>(*n_phi) * *n_x, kFilmBytesPerNode));
    }
    film.n_phi = n_phi.value_or(film.n_phi);
    film.n_x = n_x.value_or(film.n_x);
  }

  void read_profile(Section& s, FilmSpec& film) {
    const auto* t = s.subtable("profile");
    if (t == nullptr) return;
    Section p(ctx_, *t, s.key_path("profile"));
    ProfileSpec profile;
    profile.lobes = p.integer("lobes", 1, true).value_or(1);
    profile.amplitude =
        p.quantity("amplitude", QuantityKind::kDimensionless, Check{0.0, 1.0, false, true}, true)
            .value_or(0.0);
    profile.phase = p.angle_deg_or("phase_deg", 0.0);
    profile.surface =
        p.choice<ProfileSurface>(
             "surface", {{"bore", ProfileSurface::kBore}, {"journal", ProfileSurface::kJournal}},
             profile.surface)
            .value_or(profile.surface);
    p.finish();
    film.profile = profile;
  }

  // The radial clearance c from clearance or relative_clearance (c/R): > 0, then within
  // 1e-5 R < c < R if the radius is known (the second check reports the interval and why).
  std::optional<double> read_clearance(Section& s, std::optional<double> radius) {
    const bool relative = s.has("relative_clearance");
    if (relative && s.has("clearance")) {
      s.bad(*s.get("relative_clearance"), "relative_clearance",
            "either clearance or relative_clearance, not both");
      s.get("clearance");
      return std::nullopt;
    }
    if (!relative && !s.has("clearance")) {
      s.missing("clearance", "a length > 0 (or relative_clearance = c/R)");
      return std::nullopt;
    }
    const std::string key = relative ? "relative_clearance" : "clearance";
    const QuantityKind kind = relative ? QuantityKind::kDimensionless : QuantityKind::kLength;
    const auto value = s.quantity(key, kind, kPositive, true);
    if (!value || !radius) return std::nullopt;
    const double scale = relative ? 1.0 : *radius;
    const Check range{kMinRelativeClearance * scale, scale, true, true};
    if (!range.ok(*value)) {
      return ctx_.quantity(*s.get(key), s.key_path(key), kind, range, false,
                           clearance_reason(*radius));
    }
    return relative ? *value * *radius : *value;
  }

  std::optional<FilmSpec> read_film(Section s) {
    FilmSpec film;
    const auto radius = s.quantity("radius", QuantityKind::kLength, kPositive, true);
    const auto length = s.quantity("length", QuantityKind::kLength, kPositive, true);
    const auto clearance = read_clearance(s, radius);
    const auto viscosity = s.quantity("viscosity", QuantityKind::kViscosity, kPositive, true);
    film.model = s.choice<FilmModelKind>("model",
                                         {{"short", FilmModelKind::kShort},
                                          {"long", FilmModelKind::kLong},
                                          {"reynolds", FilmModelKind::kReynolds}},
                                         film.model)
                     .value_or(film.model);
    film.cavitation = s.choice<CavitationKind>("cavitation",
                                               {{"gumbel", CavitationKind::kGumbel},
                                                {"reynolds", CavitationKind::kReynolds},
                                                {"smooth", CavitationKind::kSmooth}},
                                               film.cavitation)
                          .value_or(film.cavitation);
    read_grid(s, film);
    film.phi_grid = s.choice<PhiGridKind>("phi_grid",
                                          {{"uniform", PhiGridKind::kUniform},
                                           {"gap", PhiGridKind::kGap}},
                                          film.phi_grid)
                        .value_or(film.phi_grid);
    film.cavitation_pressure = s.quantity_or("cavitation_pressure", QuantityKind::kPressure,
                                             film.cavitation_pressure, kNonNegative);
    film.ambient_pressure =
        s.quantity_or("ambient_pressure", QuantityKind::kPressure, film.ambient_pressure,
                      at_least(film.cavitation_pressure));
    read_profile(s, film);
    for (auto [t, path] : s.tables("supply")) {
      if (auto zone = read_supply(Section(ctx_, *t, path), length.value_or(kInf),
                                  film.cavitation_pressure)) {
        film.supply.push_back(*zone);
      }
    }
    // Unstated: the gap grid, whose nodes follow the journal, so that the cavitation boundary
    // does not snap from node to node as the journal moves (docs/case-format.md, phi_grid).
    if (!s.has("phi_grid") && film.supply.empty()) film.phi_grid = PhiGridKind::kGap;
    check_model_limits(s, film);
    if (film.phi_grid == PhiGridKind::kGap && !film.supply.empty()) {
      // The gap grid's nodes move with the journal; supply-zone cut cells would change per state.
      s.bad(*s.get("phi_grid"), "phi_grid",
            fmt::format("\"uniform\" for a film with supply zones ({} has {})",
                        s.key_path("supply"), film.supply.size()));
    }
    s.finish();
    if (!radius || !length || !clearance || !viscosity) return std::nullopt;
    film.radius = *radius;
    film.length = *length;
    film.clearance = *clearance;
    film.viscosity = *viscosity;
    return film;
  }

  // What the closed-form films cannot represent (src/film/pi_film.h): short takes cavitation
  // gumbel or reynolds (the same short-bearing solution), long gumbel only and no profile,
  // neither supply zones. Reported at the key that conflicts, naming where the model is set.
  void check_model_limits(Section& s, const FilmSpec& film) {
    if (film.model == FilmModelKind::kReynolds) return;
    const bool is_long = film.model == FilmModelKind::kLong;
    const toml::node* model_node = s.table().get("model");
    const std::string model =
        fmt::format("model = \"{}\" ({})", is_long ? "long" : "short",
                    model_node != nullptr ? "set at " + ctx_.where(*model_node) : "the default");
    const bool cavitation_ok = film.cavitation == CavitationKind::kGumbel ||
                               (!is_long && film.cavitation == CavitationKind::kReynolds);
    if (const auto* n = s.table().get("cavitation"); n != nullptr && !cavitation_ok) {
      s.bad(*n, "cavitation",
            fmt::format("{} with {}, or model = \"reynolds\"",
                        is_long ? "\"gumbel\"" : "\"gumbel\" or \"reynolds\"", model));
    }
    if (const auto* n = s.table().get("profile"); n != nullptr && is_long) {
      ctx_.add(*n, fmt::format("{}: a clearance profile needs model = \"reynolds\" or \"short\"; "
                               "{} is circular only", s.key_path("profile"), model));
    }
    if (const auto* n = s.table().get("supply"); n != nullptr && !film.supply.empty()) {
      ctx_.add(*n, fmt::format("{}: supply zones need model = \"reynolds\"; {} has none",
                               s.key_path("supply"), model));
    }
    if (const auto* n = s.table().get("ambient_pressure");
        n != nullptr && film.ambient_pressure > film.cavitation_pressure) {
      ctx_.note(fmt::format(
          "{}: {} = {} Pa; with {} the loads do not depend on it: the closed forms cut the "
          "film at the ambient pressure (half-film theory), which only offsets the reported "
          "max_pressure_pa (model = \"reynolds\" resolves the sub-ambient film)",
          ctx_.where(*n), s.key_path("ambient_pressure"),
          format_number(film.ambient_pressure), model));
    }
  }

  // Reads a two-element range [a, b] with a < b; nullopt after reporting a problem.
  std::optional<std::pair<double, double>> range(const toml::node& n, const std::string& key,
                                                 QuantityKind kind, bool degrees,
                                                 const Check& check) {
    const auto* a = ctx_.array(n, key, 2, "[from, to]");
    if (a == nullptr) return std::nullopt;
    const auto lo = ctx_.quantity((*a)[0], key + "[0]", kind, check, degrees);
    const auto hi = ctx_.quantity((*a)[1], key + "[1]", kind, check, degrees);
    if (!lo || !hi) return std::nullopt;
    if (!(*hi > *lo)) {
      ctx_.add(n, fmt::format("{} = {}; expected an increasing range (from < to)", key, show(n)));
      return std::nullopt;
    }
    return std::pair{*lo, *hi};
  }

  std::optional<SupplyZoneSpec> read_supply(Section s, double length, double cavitation) {
    SupplyZoneSpec zone;
    bool ok = true;
    std::optional<std::pair<double, double>> phi;
    if (s.has("phi_deg") && s.has("phi")) {
      s.bad(*s.get("phi"), "phi", "either phi_deg or phi, not both");
      s.get("phi_deg");
      ok = false;
    } else if (const auto* n = s.get("phi_deg")) {
      phi = range(*n, s.key_path("phi_deg"), QuantityKind::kAngle, true, kAnyValue);
      ok = phi.has_value();
    } else if (const auto* n2 = s.get("phi")) {
      phi = range(*n2, s.key_path("phi"), QuantityKind::kAngle, false, kAnyValue);
      ok = phi.has_value();
    } else {
      s.missing("phi_deg", "[from, to] in degrees (or phi = [from, to] in rad)");
      ok = false;
    }
    if (phi && !(phi->second - phi->first < 2.0 * kPi)) {
      const auto* n = s.has("phi_deg") ? s.get("phi_deg") : s.get("phi");
      ctx_.add(*n, fmt::format("{} = {}; expected a zone narrower than 360 deg",
                               s.key_path(s.has("phi_deg") ? "phi_deg" : "phi"), show(*n)));
      ok = false;
    }
    if (phi) {
      zone.phi_from = phi->first;
      zone.phi_to = phi->second;
    }
    zone.x_from = -0.5 * length;
    zone.x_to = 0.5 * length;
    if (const auto* n = s.get("x")) {
      const Check inside = std::isfinite(length) ? Check{-0.5 * length, 0.5 * length} : kAnyValue;
      const auto x = range(*n, s.key_path("x"), QuantityKind::kLength, false, inside);
      if (x) {
        zone.x_from = x->first;
        zone.x_to = x->second;
      } else {
        ok = false;
      }
    } else if (!std::isfinite(length)) {
      ok = false;
    }
    const auto p = s.quantity("pressure", QuantityKind::kPressure, at_least(cavitation), true);
    s.finish();
    if (!ok || !p) return std::nullopt;
    zone.pressure = *p;
    return zone;
  }

  std::optional<Eigen::Matrix2d> matrix(const toml::node& n, const std::string& key,
                                        QuantityKind kind) {
    const std::string what =
        fmt::format("a 2x2 matrix [[yy, yz], [zy, zz]], each {}", quantity_name(kind));
    const auto* rows = ctx_.array(n, key, 2, what);
    if (rows == nullptr) return std::nullopt;
    Eigen::Matrix2d m;
    bool ok = true;
    for (std::size_t i = 0; i < 2; ++i) {
      const auto* row = ctx_.array((*rows)[i], fmt::format("{}[{}]", key, i), 2, what);
      if (row == nullptr) {
        ok = false;
        continue;
      }
      for (std::size_t j = 0; j < 2; ++j) {
        const auto v =
            ctx_.quantity((*row)[j], fmt::format("{}[{}][{}]", key, i, j), kind, kAnyValue);
        ok = ok && v.has_value();
        m(static_cast<int>(i), static_cast<int>(j)) = v.value_or(0.0);
      }
    }
    if (!ok) return std::nullopt;
    return m;
  }

  std::optional<Eigen::Matrix2d> matrix_key(Section& s, std::string_view key, QuantityKind kind) {
    const auto* n = s.get(key);
    if (n == nullptr) return std::nullopt;
    return matrix(*n, s.key_path(key), kind);
  }

  void read_linear(Section& s, LinearBearingSpec& lin) {
    const auto* table = s.subtable("table");
    if (table != nullptr) {
      for (const char* key : {"stiffness", "damping"}) {
        if (s.has(key)) {
          s.bad(*s.get(key), key, fmt::format("either {} or [{}.table], not both", key, s.path()));
        }
      }
      Section t(ctx_, *table, s.key_path("table"));
      std::size_t count = 0;
      if (const auto* n = t.get("speeds")) {
        if (const auto* a = ctx_.array(*n, t.key_path("speeds"), 0, "a list of speeds")) {
          count = a->size();
          for (std::size_t i = 0; i < a->size(); ++i) {
            const double prev = lin.table_speeds_hz.empty() ? 0.0 : lin.table_speeds_hz.back();
            const Check increasing = lin.table_speeds_hz.empty() ? kNonNegative : above(prev);
            if (auto v = ctx_.quantity((*a)[i], fmt::format("{}[{}]", t.key_path("speeds"), i),
                                       QuantityKind::kSpeed, increasing)) {
              lin.table_speeds_hz.push_back(*v);
            }
          }
        }
      } else {
        t.missing("speeds", "a list of increasing speeds");
      }
      const auto read_list = [&](std::string_view key, QuantityKind kind,
                                 std::vector<Eigen::Matrix2d>& out, bool required) {
        const auto* n = t.get(key);
        if (n == nullptr) {
          if (required) t.missing(key, "a list of 2x2 matrices, one per speed");
          return;
        }
        const auto* a =
            ctx_.array(*n, t.key_path(key), count,
                       fmt::format("a list of {} 2x2 matrices, one per entry of speeds", count));
        if (a == nullptr) return;
        for (std::size_t i = 0; i < a->size(); ++i) {
          out.push_back(matrix((*a)[i], fmt::format("{}[{}]", t.key_path(key), i), kind)
                            .value_or(Eigen::Matrix2d::Zero()));
        }
      };
      read_list("stiffness", QuantityKind::kStiffness, lin.table_stiffness, true);
      read_list("damping", QuantityKind::kDamping, lin.table_damping, false);
      if (lin.table_damping.empty()) {
        lin.table_damping.assign(count, Eigen::Matrix2d::Zero());
      }
      t.finish();
    } else {
      if (!s.has("stiffness")) s.missing("stiffness", "a 2x2 matrix (or a [table] over speed)");
      lin.stiffness =
          matrix_key(s, "stiffness", QuantityKind::kStiffness).value_or(Eigen::Matrix2d::Zero());
      lin.damping =
          matrix_key(s, "damping", QuantityKind::kDamping).value_or(Eigen::Matrix2d::Zero());
    }
    lin.speed_stiffness = matrix_key(s, "speed_stiffness", QuantityKind::kSpeedStiffness)
                              .value_or(Eigen::Matrix2d::Zero());
    lin.speed_damping = matrix_key(s, "speed_damping", QuantityKind::kSpeedDamping)
                            .value_or(Eigen::Matrix2d::Zero());
  }

  std::optional<FilmSpec> film_table(Section& s, std::string_view key) {
    const auto* t = s.subtable(key);
    if (t == nullptr) {
      if (!s.has(key)) {
        s.missing(key, fmt::format("a [{}] table (radius, length, clearance, viscosity, ...)",
                                   s.key_path(key)));
      }
      return std::nullopt;
    }
    return read_film(Section(ctx_, *t, s.key_path(key)));
  }

  // The floating ring's mass, inertia and films; false if a part is missing or invalid.
  bool read_ring(Section& s, BearingSpec& b) {
    const auto mass = s.quantity("ring_mass", QuantityKind::kMass, kPositive, true);
    b.ring_polar_inertia =
        s.quantity_or("ring_polar_inertia", QuantityKind::kInertia, 0.0, kNonNegative);
    auto inner = film_table(s, "inner");
    auto outer = film_table(s, "outer");
    bool ok = true;
    if (inner && outer && !(outer->radius > inner->radius + inner->clearance)) {
      const auto* n = s.get("outer")->as_table()->get("radius");
      ctx_.add(*n, fmt::format("{}.outer.radius = {} m; expected > inner.radius + "
                               "inner.clearance = {} m (the ring's outer radius)",
                               s.path(), format_number(outer->radius),
                               format_number(inner->radius + inner->clearance)));
      ok = false;
    }
    if (!ok || !mass || !inner || !outer) return false;
    b.ring_mass = *mass;
    b.inner = std::move(*inner);
    b.outer = std::move(*outer);
    return true;
  }

 private:
  Context& ctx_;
};

using Hints = std::map<std::string, std::string>;

// Keys of the other bearing types, reported as such if present.
void only(Hints& hints, std::initializer_list<const char*> keys, const char* type) {
  for (const char* k : keys) hints[k] = fmt::format("only for type = \"{}\"", type);
}

}  // namespace

void BearingsReader::read(Section s) {
  BearingSpec b;
  const std::size_t index = bearings_.size() + skipped_;
  b.name = fmt::format("bearing {}", index + 1);
  if (auto name = s.string("name", false)) {
    if (const auto it = names_.find(*name); it != names_.end()) {
      s.bad(*s.get("name"), "name", fmt::format("a unique name ('{}' is also {})", *name, it->second));
    }
    b.name = *name;
  }
  names_.emplace(b.name, s.path());
  const auto node = node_at(s, rotor_, "at", false);
  const auto kind = s.choice<BearingKind>("type",
                                          {{"journal", BearingKind::kJournal},
                                           {"floating_ring", BearingKind::kFloatingRing},
                                           {"linear", BearingKind::kLinear}},
                                          BearingKind::kJournal);
  if (!kind) {
    // The keys of the type cannot be checked without knowing it.
    for (const char* k : {"film", "ring_mass", "ring_polar_inertia", "inner", "outer",
                          "stiffness", "damping", "speed_stiffness", "speed_damping", "table"}) {
      s.get(k);
    }
    s.finish();
    ++skipped_;
    return;
  }
  b.kind = *kind;
  BearingParts parts(s.context());
  bool ok = node.has_value();
  Hints hints;
  switch (b.kind) {
    case BearingKind::kJournal: {
      auto film = parts.film_table(s, "film");
      ok = ok && film.has_value();
      if (film) b.film = std::move(*film);
      only(hints, {"ring_mass", "ring_polar_inertia", "inner", "outer"}, "floating_ring");
      only(hints, {"stiffness", "damping", "speed_stiffness", "speed_damping", "table"}, "linear");
      break;
    }
    case BearingKind::kFloatingRing:
      ok = parts.read_ring(s, b) && ok;
      only(hints, {"film"}, "journal");
      only(hints, {"stiffness", "damping", "speed_stiffness", "speed_damping", "table"}, "linear");
      break;
    case BearingKind::kLinear:
      parts.read_linear(s, b.linear);
      only(hints, {"film"}, "journal");
      only(hints, {"ring_mass", "ring_polar_inertia", "inner", "outer"}, "floating_ring");
      break;
  }
  s.finish(hints);
  if (ok) {
    b.node = *node;
    bearings_.push_back(std::move(b));
  } else {
    ++skipped_;
  }
}

}  // namespace whirl::case_io
