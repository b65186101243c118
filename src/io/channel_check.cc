// Channel names in a case: runup.record and spectrogram.channel must name channels the
// run-up can record, so that a typo is refused before the run, not after it; and the
// recording they make must fit the memory bound (kMaxRecordingBytes). The names
// follow transient/recorder.cc (ModelChannels): every node's LABEL.y and LABEL.z, and per
// bearing NAME.fy, NAME.fz, NAME.eps (one film) or NAME.inner.eps and NAME.outer.eps, and
// for a floating ring NAME.ring.y|z, NAME.relative.y|z and NAME.ring.speed.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "io/case_parts.h"

namespace whirl::case_io {

namespace {

struct Channels {
  std::vector<std::string> all;       // every channel the run-up can record
  std::vector<std::string> defaults;  // recorded when runup.record is absent
};

// As ModelChannels: by default every bearing channel and the displacements of the nodes
// that carry something (a name, a bearing, a disk or an unbalance).
Channels case_channels(const CaseSpec& spec) {
  Channels c{{"time", "speed"}, {"time", "speed"}};
  const RotorSpec& rotor = spec.rotor;
  const std::set<int> marked = recorded_nodes(spec);
  for (std::size_t i = 0; i < rotor.nodes.size(); ++i) {
    const std::string label = node_label(rotor, static_cast<int>(i));
    for (const char* axis : {".y", ".z"}) {
      c.all.push_back(label + axis);
      if (marked.contains(static_cast<int>(i))) c.defaults.push_back(label + axis);
    }
  }
  for (const auto& b : spec.bearings) {
    std::vector<std::string> suffixes;
    if (b.kind == BearingKind::kFloatingRing) {
      suffixes = {"ring.y", "ring.z", "relative.y", "relative.z", "ring.speed",
                  "inner.eps", "outer.eps"};
    } else if (b.kind == BearingKind::kJournal) {
      suffixes = {"eps"};
    }
    suffixes.insert(suffixes.end(), {"fy", "fz"});
    for (const auto& suffix : suffixes) {
      c.all.push_back(b.name + "." + suffix);
      c.defaults.push_back(b.name + "." + suffix);
    }
  }
  return c;
}

// The run-up keeps its recording in memory (samples x channels doubles, transient/
// recorder.h) and writes it as CSV (about three times the bytes): 1 GiB is a slow 60 s
// turbocharger run-up at 20 kHz with 80 channels, and sample_rate x duration = 1e9 Hz x
// 0.5 s is refused before it fills the memory (docs/numerics.md, "Recording bound").
constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;
constexpr double kMaxRecordingBytes = 1.0 * kGiB;

void check_recording_size(Context& ctx, const toml::table& root, const RunupSpec& runup,
                          std::size_t channels) {
  const double samples = std::floor(runup.sample_rate * runup.duration) + 1.0;
  const double bytes = samples * static_cast<double>(channels) * sizeof(double);
  if (!(runup.duration > 0) || bytes <= kMaxRecordingBytes) return;
  const auto* rate = root.at_path("runup.sample_rate").node();
  const auto* duration = root.at_path("runup.duration").node();
  const toml::node* at = rate != nullptr ? rate : duration != nullptr ? duration : root.get("runup");
  ctx.add(*at, fmt::format("runup.sample_rate = {} Hz x runup.duration = {} s records {:.4g} samples "
                           "of {} channels ({:.3g} GiB); expected at most {:.3g} GiB of recording "
                           "(samples x channels x 8 bytes): lower sample_rate or duration, or "
                           "list fewer channels in runup.record",
                           format_number(runup.sample_rate), format_number(runup.duration), samples,
                           channels, bytes / kGiB, kMaxRecordingBytes / kGiB));
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// Reports n (a string naming a channel at key) if the case has no such channel.
bool check_known(Context& ctx, const toml::node& n, const std::string& key,
                 const std::vector<std::string>& all) {
  const std::string& name = n.as_string()->get();
  if (contains(all, name)) return true;
  const auto guess = closest(name, all);
  ctx.add(n, guess.empty()
                 ? fmt::format("{} = {}; expected one of the channels of this case: {}", key,
                               show(n), joined(all))
                 : fmt::format("{} = {}; expected a channel of this case (did you mean \"{}\"?)",
                               key, show(n), guess));
  return false;
}

}  // namespace

void check_channels(Context& ctx, const toml::table& root, const CaseSpec& spec) {
  const Channels channels = case_channels(spec);
  const auto* record = root.at_path("runup.record").as_array();
  const bool listed = record != nullptr && !spec.runup.record.empty();
  bool record_known = true;
  if (listed) {
    for (std::size_t i = 0; i < record->size(); ++i) {
      record_known = check_known(ctx, (*record)[i], fmt::format("runup.record[{}]", i),
                                 channels.all) &&
                     record_known;
    }
  }
  // time and speed, then the listed channels (those that are not time or speed) or the defaults.
  const std::size_t recorded_count =
      listed ? 2 + std::count_if(spec.runup.record.begin(), spec.runup.record.end(),
                                 [](const std::string& c) { return c != "time" && c != "speed"; })
             : channels.defaults.size();
  check_recording_size(ctx, root, spec.runup, recorded_count);
  const auto* channel = root.at_path("spectrogram.channel").as_string();
  if (channel == nullptr || !check_known(ctx, *channel, "spectrogram.channel", channels.all) ||
      !record_known) {
    return;
  }
  // The spectrogram is computed from the recording: its channel must be in it.
  const std::vector<std::string>& recorded = listed ? spec.runup.record : channels.defaults;
  if (!contains(recorded, channel->get()) && channel->get() != "time" &&
      channel->get() != "speed") {
    ctx.add(*channel,
            fmt::format("spectrogram.channel = {}; expected a recorded channel: {} ({})",
                        show(*channel),
                        listed ? "add it to runup.record" : "list it in runup.record",
                        listed ? "runup.record lists " + joined(spec.runup.record, "\"")
                               : "by default only the nodes with a name, bearing, disk or "
                                 "unbalance are recorded"));
  }
}

}  // namespace whirl::case_io
