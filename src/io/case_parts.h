// The readers of the parts of a case (private to src/io): each reads its TOML table into
// its part of the CaseSpec and reports problems to the section's Context.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/case_check.h"
#include "io/case_spec.h"

namespace whirl::case_io {

inline constexpr double kSameX = 1e-9;  // m: stations closer than this are the same node

using Materials = std::map<std::string, MaterialSpec>;

// rotor_reader.cc: [rotor] with its shaft runs, nodes, springs, disks, unbalance, supports.
void read_rotor(Section s, const Materials& materials, RotorSpec& rotor);

// node_reference.cc: a node of the read rotor by name, "node N" label or x position.
std::string describe_node(const RotorSpec& rotor, int n);
std::optional<int> resolve_node(Context& ctx, const RotorSpec& rotor, const toml::node& n,
                                const std::string& key, bool allow_ground);
// The node at s.key (required).
std::optional<int> node_at(Section& s, const RotorSpec& rotor, std::string_view key,
                           bool allow_ground);

// bearing_reader.cc: the [[bearings]] tables, one at a time, in order.
class BearingsReader {
 public:
  BearingsReader(const RotorSpec& rotor, std::vector<BearingSpec>& bearings)
      : rotor_(rotor), bearings_(bearings) {}
  void read(Section s);

 private:
  const RotorSpec& rotor_;
  std::vector<BearingSpec>& bearings_;
  std::map<std::string, std::string> names_;  // name -> path
  std::size_t skipped_ = 0;                   // bearings not read for their problems
};

// analysis_reader.cc: [campbell], [spectrogram], [verify].
void read_campbell(Section s, CampbellSpec& campbell);
void read_spectrogram(Section s, SpectrogramSpec& spectrogram);
void read_verify(Section s, VerifySpec& verify);

// runup_reader.cc: [runup] with [runup.perturbation] (whose nodes are the rotor's).
void read_runup(Section s, const RotorSpec& rotor, RunupSpec& runup);

// channel_check.cc: runup.record and spectrogram.channel name channels the run-up records
// (transient/recorder.h), known from the rotor and bearings read.
void check_channels(Context& ctx, const toml::table& root, const CaseSpec& spec);

}  // namespace whirl::case_io
