// Journal bearing: one film between the journal (inner surface, spinning with the shaft)
// and the fixed housing bore (outer surface). Local positions: journal y, z.
#pragma once

#include "bearing/bearing.h"
#include "film/film_geometry.h"
#include "film/film_model.h"

namespace whirl {

class JournalBearing final : public Bearing {
 public:
  JournalBearing(std::string name, std::unique_ptr<FilmModel> film);

  int num_positions() const override { return 2; }
  bool has_ring() const override { return false; }
  std::vector<double> clearances() const override { return {film_->spec().clearance}; }
  std::unique_ptr<BearingWorkspace> make_workspace() const override;
  BearingOutput evaluate(const BearingInput& in, BearingWorkspace& ws) const override;
  bool films_open(const BearingInput& in) const override;

 private:
  BearingOutput tolerance_loads(const BearingOutput& loads) const override;
  FilmKinematics kinematics(const BearingInput& in) const;

  std::unique_ptr<FilmModel> film_;
  FilmGeometry geometry_;  // of film_, for films_open()
  std::string where_;  // for FilmClosedError messages
};

}  // namespace whirl
