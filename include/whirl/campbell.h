// The Campbell diagram and damping map of a case over a speed list, with the onset speed
// of instability (docs/design.md §4.7).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "whirl/case.h"

namespace whirl {

struct CampbellRequest {
  std::vector<double> speeds_hz;  // > 0, increasing; empty: the case's [campbell].speeds
  int threads = 1;
  // Called as (speeds done, total) after each speed, serialized, from the worker threads.
  std::function<void(int, int)> progress;
};

// One tracked mode across the sweep; NaN (whirl "none") at speeds where it is absent, a log
// decrement of +-inf where it is overdamped (null in JSON for both).
struct ModeCurve {
  int id = 0;
  std::string label;  // the label it has at most speeds ("conical", ...; "none")
  std::vector<double> frequency_hz, real_part, damping_ratio, log_decrement;
  std::vector<std::string> whirl, labels;  // per speed
};

// A mode's damping crossing zero: "to" is "unstable" or "stable".
struct CrossingPoint {
  double speed_hz = 0.0, frequency_hz = 0.0;
  int mode_id = -1;
  std::string to, label;
  bool refined = true, appeared = false;
  // "mode": bisected on the tracked mode's damping; "spectral_abscissa": on the verdict of
  // all modes, where no mode pairs across the bracket (frequency and label: the most
  // growing mode at the bracket's unstable end).
  std::string refined_on = "mode";
};

class CampbellDiagram {
 public:
  struct Data;
  explicit CampbellDiagram(std::shared_ptr<const Data> data);
  const std::string& case_name() const;
  const std::vector<double>& speeds_hz() const;
  const std::vector<ModeCurve>& modes() const;
  // The first crossing to unstable (at the first speed with onset_below_range()).
  const std::optional<CrossingPoint>& onset() const;
  bool onset_below_range() const;
  const std::vector<CrossingPoint>& crossings() const;
  const std::vector<std::string>& failures() const;  // per failed speed, naming it
  // "speed S Hz: <film>" per film at the contact limit (as ModesAtSpeed::near_contact).
  const std::vector<std::string>& near_contact() const;
  bool ok() const;  // every speed solved, every crossing refined
  // The CLI's `whirl campbell --json` document.
  std::string to_json(int indent = 2) const;
  const Data& data() const { return *data_; }

 private:
  std::shared_ptr<const Data> data_;
};

// Throws InputError for bad speeds or a case without speeds; failed speeds are in failures().
CampbellDiagram campbell(const Case& c, const CampbellRequest& request = {});

}  // namespace whirl
