// make_film_model: each FilmModelKind gives its model, and the model's own checks apply.
#include <gtest/gtest.h>

#include "film/film_model.h"
#include "film/long_film.h"
#include "film/short_film.h"
#include "support/film_spec.h"

namespace whirl {
namespace {

FilmSpec spec(FilmModelKind kind) { return test::plain_film(0.01, 0.01, 30e-6, 5e-3, kind); }

TEST(FilmFactory, DispatchesOnTheModelKind) {
  const auto short_film = make_film_model(spec(FilmModelKind::kShort));
  EXPECT_NE(dynamic_cast<const ShortFilm*>(short_film.get()), nullptr);
  const auto long_film = make_film_model(spec(FilmModelKind::kLong));
  EXPECT_NE(dynamic_cast<const LongFilm*>(long_film.get()), nullptr);
  const auto reynolds = make_film_model(spec(FilmModelKind::kReynolds));
  ASSERT_NE(reynolds, nullptr);
  EXPECT_EQ(reynolds->spec().model, FilmModelKind::kReynolds);
  EXPECT_EQ(dynamic_cast<const ShortFilm*>(reynolds.get()), nullptr);
}

TEST(FilmFactory, PassesOnTheModelsChecks) {
  FilmSpec s = spec(FilmModelKind::kLong);
  s.profile = ProfileSpec{3, 0.2, 0.0, ProfileSurface::kBore};
  EXPECT_THROW(make_film_model(s), std::invalid_argument);
  s.model = FilmModelKind::kShort;
  EXPECT_NO_THROW(make_film_model(s));
  s.clearance = 0.0;
  EXPECT_THROW(make_film_model(s), std::invalid_argument);
}

}  // namespace
}  // namespace whirl
