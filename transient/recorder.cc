// Run-up recordings and the channels of a model; see recorder.h.
#include "transient/recorder.h"

#include <algorithm>
#include <fmt/format.h>
#include <set>
#include <stdexcept>

#include "units/rotation.h"

namespace whirl {

Recording::Recording(std::vector<Channel> channels) : channels_(std::move(channels)) {
  if (channels_.empty()) throw std::invalid_argument("Recording: expected at least the time channel");
}

void Recording::stream_to(const std::string& csv_path) {
  csv_.open(csv_path, std::ios::out | std::ios::trunc);
  if (!csv_) throw std::runtime_error(fmt::format("cannot write the run-up series '{}'", csv_path));
  csv_path_ = csv_path;
  std::string header;
  for (std::size_t i = 0; i < channels_.size(); ++i)
    header += fmt::format("{}{} [{}]", i ? "," : "", channels_[i].name, channels_[i].unit);
  csv_ << header << '\n';
  // Rows already recorded (a recording may start streaming late).
  const std::size_t n = channels_.size();
  for (std::size_t r = 0; r < num_rows(); ++r) {
    fmt::memory_buffer line;
    for (std::size_t i = 0; i < n; ++i) fmt::format_to(std::back_inserter(line), "{}{:.10g}", i ? "," : "", data_[r * n + i]);
    line.push_back('\n');
    csv_.write(line.data(), static_cast<std::streamsize>(line.size()));
  }
  flush();
}

void Recording::append(std::span<const double> row) {
  if (row.size() != channels_.size())
    throw std::invalid_argument(fmt::format("Recording::append: {} values; expected {} (one per channel)",
                                            row.size(), channels_.size()));
  data_.insert(data_.end(), row.begin(), row.end());
  if (!csv_.is_open()) return;
  fmt::memory_buffer line;
  for (std::size_t i = 0; i < row.size(); ++i) fmt::format_to(std::back_inserter(line), "{}{:.10g}", i ? "," : "", row[i]);
  line.push_back('\n');
  csv_.write(line.data(), static_cast<std::streamsize>(line.size()));
  if (row[0] - last_flush_time_ >= kFlushInterval) flush();
}

void Recording::flush() {
  if (!csv_.is_open()) return;
  csv_.flush();
  if (!csv_) throw std::runtime_error(fmt::format("writing the run-up series '{}' failed", csv_path_));
  if (num_rows() > 0) last_flush_time_ = data_[(num_rows() - 1) * channels_.size()];
}

void Recording::close() {
  flush();
  csv_.close();
}

int Recording::index(const std::string& name) const {
  for (std::size_t i = 0; i < channels_.size(); ++i)
    if (channels_[i].name == name) return static_cast<int>(i);
  std::string names;
  for (const auto& c : channels_) names += (names.empty() ? "" : ", ") + c.name;
  throw std::invalid_argument(fmt::format("channel '{}' is not recorded; recorded: {}", name, names));
}

bool Recording::has(const std::string& name) const {
  return std::any_of(channels_.begin(), channels_.end(), [&](const Channel& c) { return c.name == name; });
}

std::size_t Recording::num_rows() const { return channels_.empty() ? 0 : data_.size() / channels_.size(); }

std::vector<double> Recording::column(int channel) const {
  if (channel < 0 || channel >= static_cast<int>(channels_.size()))
    throw std::invalid_argument(fmt::format("Recording::column({}); expected 0 <= channel < {}",
                                            channel, channels_.size()));
  std::vector<double> out(num_rows());
  for (std::size_t r = 0; r < out.size(); ++r) out[r] = value(r, channel);
  return out;
}

ModelChannels::ModelChannels(const Model& model, const std::vector<std::string>& selection)
    : model_(&model) {
  // Every channel that can be recorded; by default all but the displacements of nodes
  // that carry nothing (no name, bearing, disk or unbalance).
  std::vector<Channel> all;
  std::vector<Source> all_sources;
  std::vector<bool> by_default;
  auto add = [&](std::string name, std::string unit, Source src, bool dflt = true) {
    all.push_back({std::move(name), std::move(unit)});
    all_sources.push_back(src);
    by_default.push_back(dflt);
  };
  const std::set<int> marked = recorded_nodes(model.spec);
  for (std::size_t i = 0; i < model.rotor.nodes.size(); ++i) {
    const RotorNode& node = model.rotor.nodes[i];
    const bool dflt = marked.count(static_cast<int>(i)) > 0;
    add(node.label + ".y", "m", {Kind::kDof, node.first_dof}, dflt);
    add(node.label + ".z", "m", {Kind::kDof, node.first_dof + 1}, dflt);
  }
  for (std::size_t b = 0; b < model.bearings.size(); ++b) {
    const BearingPlacement& p = model.bearings[b];
    const std::string& name = p.bearing->name();
    const int ib = static_cast<int>(b);
    if (p.bearing->has_ring()) {
      add(name + ".ring.y", "m", {Kind::kDof, p.dofs[2]});
      add(name + ".ring.z", "m", {Kind::kDof, p.dofs[3]});
      add(name + ".relative.y", "m", {Kind::kRelative, p.dofs[0], p.dofs[2]});
      add(name + ".relative.z", "m", {Kind::kRelative, p.dofs[1], p.dofs[3]});
      add(name + ".ring.speed", "Hz", {Kind::kRingSpeed, p.ring});
    }
    const auto films = p.bearing->clearances().size();
    if (films == 1) add(name + ".eps", "1", {Kind::kEccentricity, ib, 0});
    if (films == 2) {
      add(name + ".inner.eps", "1", {Kind::kEccentricity, ib, 0});
      add(name + ".outer.eps", "1", {Kind::kEccentricity, ib, 1});
    }
    add(name + ".fy", "N", {Kind::kForce, ib, 0});
    add(name + ".fz", "N", {Kind::kForce, ib, 1});
  }

  channels_ = {{"time", "s"}, {"speed", "Hz"}};
  sources_ = {{Kind::kTime}, {Kind::kSpeed}};
  if (selection.empty()) {
    for (std::size_t i = 0; i < all.size(); ++i)
      if (by_default[i]) {
        channels_.push_back(all[i]);
        sources_.push_back(all_sources[i]);
      }
  } else {
    for (const auto& want : selection) {
      if (want == "time" || want == "speed") continue;
      const auto it = std::find_if(all.begin(), all.end(), [&](const Channel& c) { return c.name == want; });
      if (it == all.end()) {
        std::string names;
        for (const auto& c : all) names += (names.empty() ? "" : ", ") + c.name;
        throw std::invalid_argument(fmt::format("runup.record: channel '{}' does not exist; expected one of: {}",
                                                want, names));
      }
      channels_.push_back(*it);
      sources_.push_back(all_sources[it - all.begin()]);
    }
  }
  needs_bearings_ = std::any_of(sources_.begin(), sources_.end(), [](const Source& s) {
    return s.kind == Kind::kEccentricity || s.kind == Kind::kForce;
  });
}

void ModelChannels::evaluate(double t, const ModelState& s, ModelWorkspace& ws, std::span<double> row,
                             const KnownBearingForces& known) const {
  std::vector<BearingOutput> out;
  if (needs_bearings_) {
    out.resize(model_->bearings.size());
    for (std::size_t b = 0; b < out.size(); ++b) {
      const BearingPlacement& p = model_->bearings[b];
      const BearingInput in = bearing_input(p, s);
      if (b < known.size() && known[b] && !p.bearing->has_ring() && p.bearing->films_open(in)) {
        const std::vector<double> c = p.bearing->clearances();
        out[b].force = *known[b];
        if (!c.empty()) out[b].eccentricity_ratio[0] = in.position.head<2>().norm() / c[0];
        continue;
      }
      out[b] = p.bearing->evaluate(in, *ws.bearings[b]);
    }
  }
  for (std::size_t i = 0; i < sources_.size(); ++i) {
    const Source& src = sources_[i];
    switch (src.kind) {
      case Kind::kTime: row[i] = t; break;
      case Kind::kSpeed: row[i] = s.shaft_speed * kHzPerRad; break;
      case Kind::kDof: row[i] = s.q[src.a]; break;
      case Kind::kRelative: row[i] = s.q[src.a] - s.q[src.b]; break;
      case Kind::kRingSpeed: row[i] = s.ring_speed[src.a] * kHzPerRad; break;
      case Kind::kEccentricity: row[i] = out[src.a].eccentricity_ratio[src.b]; break;
      case Kind::kForce: row[i] = out[src.a].force[src.b]; break;
    }
  }
}

std::string ModelChannels::default_spectrogram_channel(const Model& model) {
  if (model.spec.bearings.empty()) throw std::invalid_argument("spectrogram.channel: the model has no bearing; name a channel");
  return model.rotor.nodes.at(model.spec.bearings.front().node).label + ".y";
}

}  // namespace whirl
