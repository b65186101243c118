// Unit tests of run_campbell (stability/campbell.h): identical results for any thread count,
// each linearizer of a factory called at increasing speeds from one thread, failures at one
// speed reported with the speed without losing the others, progress, a re-stabilising
// crossing, a mode unstable from the first speed, and input errors.
#include "stability/campbell.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <thread>

#include "support/dense_system.h"

namespace whirl {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Two Jeffcott rotors side by side (y0, z0, y1, z1) with cross-coupled stiffness q Omega.
// The second one's q(speed) = 0.02 + q_peak exp(-((speed - 150) / 40)^2) destabilizes and
// re-stabilizes it: its forward mode has Re > 0 where q Omega > c w_n (derivation in
// tests/validation/stability_jeffcott_cross_coupling_test.cc). The small constant parts
// split forward and backward whirl, so every eigenvalue is simple.
LinearSystem pair_of_rotors(double speed_hz, double q_peak) {
  const double omega = kTwoPi * speed_hz;
  Eigen::MatrixXd m = Eigen::MatrixXd::Identity(4, 4), c = 20.0 * Eigen::MatrixXd::Identity(4, 4),
                  k = Eigen::MatrixXd::Zero(4, 4);
  k(0, 0) = k(1, 1) = 4e5;
  k(2, 2) = k(3, 3) = 9e5;
  const double q = 0.02 + q_peak * std::exp(-std::pow((speed_hz - 150.0) / 40.0, 2));
  k(0, 1) = 0.01 * omega;
  k(1, 0) = -0.01 * omega;
  k(2, 3) = q * omega;
  k(3, 2) = -q * omega;
  return test::dense_system(m, c, k, {{0, 1}, {2, 3}}, speed_hz);
}

std::vector<double> grid(double from, double to, int count) {
  std::vector<double> v;
  for (int i = 0; i < count; ++i) v.push_back(from + (to - from) * i / (count - 1));
  return v;
}

TEST(Campbell, ResultsDoNotDependOnThreadCount) {
  CampbellOptions o;
  o.speeds_hz = grid(20, 300, 15);
  o.modal.modes = 4;
  auto lin = [](double s) { return pair_of_rotors(s, 40.0); };
  o.threads = 1;
  const CampbellResult a = run_campbell(lin, o);
  o.threads = 3;
  const CampbellResult b = run_campbell(lin, o);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a.modes.size(), b.modes.size());
  for (size_t i = 0; i < a.modes.size(); ++i) {
    EXPECT_EQ(a.modes[i].frequency_hz, b.modes[i].frequency_hz);
    EXPECT_EQ(a.modes[i].real_part, b.modes[i].real_part);
  }
  ASSERT_EQ(a.crossings.size(), b.crossings.size());
  for (size_t i = 0; i < a.crossings.size(); ++i)
    EXPECT_EQ(a.crossings[i].speed_hz, b.crossings[i].speed_hz);
}

TEST(Campbell, EachLinearizerSweepsItsChunkInSpeedOrderOnOneThread) {
  // What a warm start from the previous speed relies on: one linearizer per worker, called
  // from that worker only, at increasing speeds over a contiguous chunk; each crossing's
  // bisection gets a linearizer of its own.
  struct Calls {
    std::thread::id thread;
    std::vector<double> speeds;
  };
  std::mutex mutex;
  std::vector<std::shared_ptr<Calls>> linearizers;
  const LinearizerFactory factory = [&]() -> Linearizer {
    auto calls = std::make_shared<Calls>();
    calls->thread = std::this_thread::get_id();
    {
      std::lock_guard<std::mutex> lock(mutex);
      linearizers.push_back(calls);
    }
    return [calls](double s) {
      EXPECT_EQ(std::this_thread::get_id(), calls->thread);
      calls->speeds.push_back(s);
      return pair_of_rotors(s, 40.0);
    };
  };
  CampbellOptions o;
  o.speeds_hz = grid(20, 300, 15);
  o.modal.modes = 4;
  o.threads = 3;
  const CampbellResult r = run_campbell(factory, o);
  ASSERT_TRUE(r.ok());
  const size_t crossings = r.crossings.size();
  ASSERT_EQ(crossings, 2u);  // to unstable and back (DestabilizesThenRestabilizes)
  ASSERT_EQ(linearizers.size(), 3u + crossings);
  std::vector<double> swept;
  int sweepers = 0;
  for (const auto& calls : linearizers) {
    const bool sweep = std::all_of(calls->speeds.begin(), calls->speeds.end(), [&](double s) {
      return std::find(o.speeds_hz.begin(), o.speeds_hz.end(), s) != o.speeds_hz.end();
    });
    if (!sweep) continue;
    ++sweepers;
    EXPECT_EQ(calls->speeds.size(), 5u);  // 15 speeds in 3 equal chunks
    EXPECT_TRUE(std::is_sorted(calls->speeds.begin(), calls->speeds.end()));
    swept.insert(swept.end(), calls->speeds.begin(), calls->speeds.end());
  }
  EXPECT_EQ(sweepers, 3);
  std::sort(swept.begin(), swept.end());
  EXPECT_EQ(swept, o.speeds_hz);  // contiguous chunks covering every speed once
}

TEST(Campbell, DestabilizesThenRestabilizes) {
  // Second rotor: w_n = 948.7 rad/s, c = 20: unstable where q Omega > 20 * 948.7 = 18974,
  // i.e. q(s) 2 pi s > 18974 (solved for s below by bisection
  // on that scalar inequality, independent of the eigen-solution).
  const double q_peak = 40.0, threshold = 20.0 * std::sqrt(9e5);
  auto margin = [&](double s) {
    return (0.02 + q_peak * std::exp(-std::pow((s - 150.0) / 40.0, 2))) * kTwoPi * s - threshold;
  };
  auto root = [&](double lo, double hi) {
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      ((margin(mid) < 0) == (margin(lo) < 0) ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  const double up = root(20, 160), down = root(160, 300);
  CampbellOptions o;
  o.speeds_hz = grid(20, 300, 15);
  o.modal.modes = 4;
  const CampbellResult r = run_campbell([&](double s) { return pair_of_rotors(s, q_peak); }, o);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.crossings.size(), 2u);
  EXPECT_EQ(r.crossings[0].to, CrossingDirection::kToUnstable);
  EXPECT_EQ(r.crossings[1].to, CrossingDirection::kToStable);
  EXPECT_NEAR(r.crossings[0].speed_hz, up, 1e-6 * up);
  EXPECT_NEAR(r.crossings[1].speed_hz, down, 1e-6 * down);
  EXPECT_EQ(r.crossings[0].mode_id, r.crossings[1].mode_id);
  ASSERT_TRUE(r.onset);
  EXPECT_EQ(r.onset->speed_hz, r.crossings[0].speed_hz);
}

TEST(Campbell, FailureAtOneSpeedIsReportedAndOthersKept) {
  CampbellOptions o;
  o.speeds_hz = grid(10, 100, 10);  // 10, 20, ..., 100
  o.modal.modes = 4;
  int calls = 0, last_done = 0, last_total = 0;
  o.progress = [&](int done, int total) {
    ++calls;
    last_done = done;
    last_total = total;
  };
  auto lin = [](double s) {
    if (std::abs(s - 40.0) < 1e-9) throw std::runtime_error("film closed in bearing 'left'");
    return pair_of_rotors(s, 0.0);
  };
  const CampbellResult r = run_campbell(lin, o);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(calls, 10);
  EXPECT_EQ(last_done, 10);
  EXPECT_EQ(last_total, 10);
  for (size_t k = 0; k < r.speeds_hz.size(); ++k) {
    if (k == 3) {
      EXPECT_FALSE(r.status[k].ok);
      EXPECT_NE(r.status[k].message.find("speed 40 Hz"), std::string::npos) << r.status[k].message;
      EXPECT_NE(r.status[k].message.find("film closed"), std::string::npos);
    } else {
      EXPECT_TRUE(r.status[k].ok);
      EXPECT_EQ(r.modal[k].modes.size(), 4u);
    }
  }
  // Tracking bridges the gap: four ids, each present at every good speed.
  EXPECT_EQ(r.modes.size(), 4u);
  for (const TrackedMode& t : r.modes) {
    EXPECT_TRUE(std::isnan(t.frequency_hz[3]));
    EXPECT_FALSE(std::isnan(t.frequency_hz[4]));
  }
  EXPECT_FALSE(r.onset.has_value());
}

TEST(Campbell, UnstableAtFirstSpeed) {
  CampbellOptions o;
  o.speeds_hz = grid(140, 160, 3);
  o.modal.modes = 4;
  const CampbellResult r = run_campbell([](double s) { return pair_of_rotors(s, 40.0); }, o);
  ASSERT_TRUE(r.onset);
  EXPECT_TRUE(r.onset_below_range);
  EXPECT_EQ(r.onset->speed_hz, 140.0);
  EXPECT_FALSE(r.onset->refined);
}

// Two uncoupled oscillators, only the lowest mode reported: a stable one at 10 Hz and a
// negatively damped one whose frequency 20 - 0.2 s (Hz, s = speed in Hz) falls below 10 Hz
// above s = 50. The unstable mode enters the reported set already unstable at the first
// speed above 50, without a bracket of its own: the verdict changes there, so the onset is
// bisected on the spectral abscissa down to s = 50, where the reported mode changes.
TEST(Campbell, ModeEnteringTheReportedSetUnstableIsTheOnset) {
  const auto linearize = [](double speed_hz) {
    const double w_a = 2 * std::numbers::pi * 10.0, w_b = 2 * std::numbers::pi * (20.0 - 0.2 * speed_hz);
    LinearSystem s;
    s.speed_hz = speed_hz;
    s.mass.resize(2, 2);
    s.damping.resize(2, 2);
    s.stiffness.resize(2, 2);
    s.mass.insert(0, 0) = 1.0;
    s.mass.insert(1, 1) = 1.0;
    s.damping.insert(0, 0) = 1.0;
    s.damping.insert(1, 1) = -1.0;
    s.stiffness.insert(0, 0) = w_a * w_a;
    s.stiffness.insert(1, 1) = w_b * w_b;
    return s;
  };
  CampbellOptions o;
  for (double s = 5.0; s < 100.0; s += 10.0) o.speeds_hz.push_back(s);
  o.modal.modes = 1;
  const CampbellResult r = run_campbell(linearize, o);
  ASSERT_TRUE(r.onset.has_value());
  EXPECT_NEAR(r.onset->speed_hz, 50.0, 1e-6);
  EXPECT_TRUE(r.onset->refined);
  EXPECT_TRUE(r.onset->on_abscissa);
  EXPECT_FALSE(r.onset->appeared);
  EXPECT_FALSE(r.onset_below_range);
  EXPECT_TRUE(r.ok());
}

// One oscillator, frequency 10 + 0.005 s^2 Hz (s = speed in Hz) and damping 30 - 0.2 s
// (1/s), unstable above s = 150. On the grid 10, 100, 190 Hz the frequency triples between
// speeds, so tracking cannot pair the mode (the coarse-grid probe of laval_circular.toml);
// the onset is still bisected on the spectral abscissa to 150 Hz, not the grid's 190 Hz. The
// growth tolerance moves it by 2e-8 |lambda| / 0.2 (1/s per Hz) ~ 1e-4 Hz.
TEST(Campbell, VerdictChangeWithoutATrackedPairIsRefinedOnTheAbscissa) {
  const auto linearize = [](double speed_hz) {
    const double w = 2 * std::numbers::pi * (10.0 + 0.005 * speed_hz * speed_hz);
    return test::dense_system(Eigen::MatrixXd::Ones(1, 1),
                              Eigen::MatrixXd::Constant(1, 1, 30.0 - 0.2 * speed_hz),
                              Eigen::MatrixXd::Constant(1, 1, w * w), {}, speed_hz);
  };
  CampbellOptions o;
  o.speeds_hz = {10.0, 100.0, 190.0};
  o.modal.modes = 1;
  const CampbellResult r = run_campbell(linearize, o);
  ASSERT_TRUE(r.onset.has_value());
  EXPECT_NEAR(r.onset->speed_hz, 150.0, 1e-3);
  EXPECT_NEAR(r.onset->frequency_hz, 10.0 + 0.005 * 150.0 * 150.0, 1e-3);
  EXPECT_TRUE(r.onset->refined);
  EXPECT_TRUE(r.onset->on_abscissa);
  ASSERT_EQ(r.crossings.size(), 1u);  // the unrefined "appeared" crossing at 190 Hz is replaced
  EXPECT_TRUE(r.ok());
}

TEST(Campbell, BadInputThrows) {
  CampbellOptions o;
  auto lin = [](double s) { return pair_of_rotors(s, 0.0); };
  EXPECT_THROW(run_campbell(lin, o), std::invalid_argument);
  o.speeds_hz = {10, 5};
  EXPECT_THROW(run_campbell(lin, o), std::invalid_argument);
  o.speeds_hz = {5, 10};
  o.threads = 0;
  EXPECT_THROW(run_campbell(lin, o), std::invalid_argument);
}

}  // namespace
}  // namespace whirl
