// The massless DOFs' nested force balance; see massless_balance.h.
#include "transient/massless_balance.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "bearing/bearing.h"
#include "film/film_model.h"
#include "transient/recoverable_step_error.h"

namespace whirl {
namespace {

// Newton iterations at most, the smallest damping factor of a Newton step, the smallest
// difference step (fraction of the first).
constexpr int kMaxIterations = 50;
constexpr double kMinDamping = 1.0 / 1024.0;
constexpr double kMinStep = 1e-6;

// (y, z) turned by angle: y, z := R (y, z).
void turn(double angle, double& y, double& z) {
  const double c = std::cos(angle), s = std::sin(angle), y0 = y;
  y = c * y0 - s * z;
  z = s * y0 + c * z;
}

}  // namespace

struct MasslessBalance::Iteration {
  double t = 0.0;
  double velocity_step = 0.0;  // the first difference step
  double step = 0.0;           // the current one
  Eigen::VectorXd vz0, tolerance, base_load, vz, g;
  std::vector<double> angles;
  double previous_size = 0.0;  // of the last correction since the slope was taken
  bool slope_current = false;  // slope_ is dg/dv_Z at vz (else a chord matrix)

  double weighted(const Eigen::VectorXd& dv) const { return (dv.array() / tolerance.array()).abs().maxCoeff(); }
};

MasslessBalance::MasslessBalance(ReducedDae& dae, const RunupTolerances& tolerances, double accuracy)
    : dae_(dae), tolerances_(tolerances), accuracy_(accuracy) {
  classify_bearings();
  find_coupling_and_colours();
  find_film_journals();
}

void MasslessBalance::classify_bearings() {
  const Model& model = dae_.model();
  const std::vector<int>& z = dae_.massless();
  std::vector<bool> is_z(dae_.num_free(), false);
  for (int k : z) is_z[k] = true;
  std::vector<int> bearings_on(model.num_positions, 0);
  for (const BearingPlacement& p : model.bearings)
    for (int dof : p.dofs) ++bearings_on[dof];
  // (D + Omega G)_ZZ couples the massless velocities: a row with such terms would take
  // them at IDA's interpolated v_Z.
  std::vector<bool> zz_damped(dae_.num_free(), false);
  for (int i : z)
    for (int j : z)
      if (dae_.damping().coeff(i, j) != 0.0 || dae_.gyroscopic().coeff(i, j) != 0.0) zz_damped[i] = true;
  balanced_.assign(model.bearings.size(), false);
  for (std::size_t b = 0; b < model.bearings.size(); ++b) {
    const BearingPlacement& p = model.bearings[b];
    balanced_[b] = dae_.only_massless(b) && std::all_of(p.dofs.begin(), p.dofs.end(), [&](int dof) {
      const int k = dae_.free_index(dof);
      return k >= 0 && is_z[k] && !zz_damped[k] && bearings_on[dof] == 1;
    });
  }
  film_clearance_ = std::numeric_limits<double>::infinity();
  for (std::size_t b = 0; b < model.bearings.size(); ++b)
    if (dae_.on_massless(b))
      for (double c : model.bearings[b].bearing->clearances()) film_clearance_ = std::min(film_clearance_, c);
}

// Which massless rows a massless velocity enters (through a bearing on both DOFs or the
// structure), and a greedy colouring of the columns by disjoint rows.
void MasslessBalance::find_coupling_and_colours() {
  const std::vector<int>& z = dae_.massless();
  const int nz = static_cast<int>(z.size());
  structural_damping_.setZero(nz, nz);
  structural_gyroscopic_.setZero(nz, nz);
  for (int i = 0; i < nz; ++i)
    for (int j = 0; j < nz; ++j) {
      structural_damping_(i, j) = dae_.damping().coeff(z[i], z[j]);
      structural_gyroscopic_(i, j) = dae_.gyroscopic().coeff(z[i], z[j]);
    }
  std::vector<int> z_of(dae_.num_free(), -1);
  for (int a = 0; a < nz; ++a) z_of[z[a]] = a;
  coupling_ = (structural_damping_.array() != 0.0) || (structural_gyroscopic_.array() != 0.0);
  const Model& model = dae_.model();
  for (std::size_t b = 0; b < model.bearings.size(); ++b) {
    if (!dae_.on_massless(b)) continue;
    std::vector<int> touched;
    for (int dof : model.bearings[b].dofs)
      if (dae_.free_index(dof) >= 0 && z_of[dae_.free_index(dof)] >= 0) touched.push_back(z_of[dae_.free_index(dof)]);
    for (int i : touched)
      for (int j : touched) coupling_(i, j) = true;
  }
  colours_.clear();
  for (int j = 0; j < nz; ++j) {
    const auto fits = [&](const std::vector<int>& colour) {
      for (int k : colour)
        if ((coupling_.col(j) && coupling_.col(k)).any()) return false;
      return true;
    };
    const auto it = std::find_if(colours_.begin(), colours_.end(), fits);
    if (it == colours_.end())
      colours_.push_back({j});
    else
      it->push_back(j);
  }
}

void MasslessBalance::find_film_journals() {
  const Model& model = dae_.model();
  const std::vector<int>& z = dae_.massless();
  std::vector<int> z_of(dae_.num_free(), -1);
  for (std::size_t a = 0; a < z.size(); ++a) z_of[z[a]] = static_cast<int>(a);
  film_journals_.clear();
  for (std::size_t b = 0; b < model.bearings.size(); ++b) {
    const BearingPlacement& p = model.bearings[b];
    if (!dae_.on_massless(b) || p.bearing->clearances().empty()) continue;
    const auto z_index = [&](int dof) { return dae_.free_index(dof) >= 0 ? z_of[dae_.free_index(dof)] : -1; };
    FilmJournal j{z_index(p.dofs[0]), z_index(p.dofs[1]), -1, -1};
    const bool known = std::any_of(film_journals_.begin(), film_journals_.end(),
                                   [&](const FilmJournal& f) { return f.y == j.y; });
    if (j.y < 0 || j.z < 0 || known) continue;  // a journal in two films turns once
    if (p.ring >= 0) {
      j.ring_y = dae_.free_index(p.dofs[2]);
      j.ring_z = dae_.free_index(p.dofs[3]);
    }
    film_journals_.push_back(j);
  }
}

Eigen::VectorXd MasslessBalance::structural_load(const double* y) const {
  using Map = Eigen::Map<const Eigen::VectorXd>;
  const int nf = dae_.num_free();
  const Map q(y + dae_.position_index(0), nf), v(y + dae_.velocity_index(0), nf);
  const double omega = dae_.state().shaft_speed;
  const Eigen::VectorXd structural = dae_.damping() * v + omega * (dae_.gyroscopic() * v) + dae_.stiffness() * q;
  const std::vector<int>& z = dae_.massless();
  Eigen::VectorXd out(z.size());
  for (std::size_t a = 0; a < z.size(); ++a) out(a) = structural(z[a]) - dae_.external()(dae_.dof_of(z[a]));
  return out;
}

// The recorder's samples then cost no film solve, and the force does not depend on IDA's
// interpolation of the algebraic v_Z.
KnownBearingForces MasslessBalance::balanced_forces(double t, const double* y) {
  const Model& model = dae_.model();
  KnownBearingForces out(model.bearings.size());
  if (empty()) return out;
  dae_.external_loads(t, dae_.state_at(t, y));
  const Eigen::VectorXd load = structural_load(y);
  const std::vector<int>& z = dae_.massless();
  for (std::size_t b = 0; b < out.size(); ++b) {
    if (!balanced_[b]) continue;
    const BearingPlacement& p = model.bearings[b];
    BearingVector f = BearingVector::Zero();
    for (std::size_t i = 0; i < p.dofs.size(); ++i) {
      const auto a = std::lower_bound(z.begin(), z.end(), dae_.free_index(p.dofs[i])) - z.begin();
      f(i) = load(a);
    }
    out[b] = f;
  }
  return out;
}

std::vector<double> MasslessBalance::journal_angles(const double* y) const {
  const std::vector<int>& z = dae_.massless();
  std::vector<double> out;
  out.reserve(film_journals_.size());
  for (const FilmJournal& j : film_journals_) {
    double ey = y[dae_.position_index(z[j.y])], ez = y[dae_.position_index(z[j.z])];
    if (j.ring_y >= 0) ey -= y[dae_.position_index(j.ring_y)];
    if (j.ring_z >= 0) ez -= y[dae_.position_index(j.ring_z)];
    out.push_back(std::atan2(ez, ey));
  }
  return out;
}

// v with each film journal's (y, z) turned by angle[j] (the other entries as they are).
Eigen::VectorXd MasslessBalance::turned(Eigen::VectorXd v, const std::vector<double>& angle) const {
  for (std::size_t k = 0; k < film_journals_.size(); ++k)
    turn(angle[k], v(film_journals_[k].y), v(film_journals_[k].z));
  return v;
}

// A later iterate at the same time starts from the last solution turned with the
// eccentricity; a new time from the quadratic extrapolation of the last three accepted
// times' solutions in the journals' frames (docs/numerics.md, "Run-up: start of the
// massless balance"). A retry at an earlier time drops the later solutions.
Eigen::VectorXd MasslessBalance::start(double t, const Eigen::VectorXd& vz0, const std::vector<double>& angles) {
  if (last_solution_.v.size() == 0) return vz0;
  std::vector<double> back(angles.size());
  if (t == last_solution_.t) {
    for (std::size_t k = 0; k < angles.size(); ++k) back[k] = angles[k] - last_solution_.angles[k];
    return turned(last_solution_.v, back);
  }
  // (A call that failed left last_solution_ as it was, possibly already pushed.)
  if (last_solution_.t < t && (accepted_.empty() || accepted_.back().t < last_solution_.t)) {
    for (std::size_t k = 0; k < angles.size(); ++k) back[k] = -last_solution_.angles[k];
    accepted_.push_back({last_solution_.t, turned(last_solution_.v, back), {}});
    if (accepted_.size() > 3) accepted_.pop_front();
  }
  while (!accepted_.empty() && accepted_.back().t >= t) accepted_.pop_back();
  if (accepted_.size() < 3) return vz0;
  Eigen::VectorXd frame = Eigen::VectorXd::Zero(vz0.size());
  for (std::size_t i = 0; i < 3; ++i) {
    double weight = 1.0;  // Lagrange basis polynomial i at t
    for (std::size_t j = 0; j < 3; ++j)
      if (j != i) weight *= (t - accepted_[j].t) / (accepted_[i].t - accepted_[j].t);
    frame += weight * accepted_[i].v;
  }
  return frame.allFinite() ? turned(frame, angles) : vz0;
}

// g(v_Z) at dae.state() with its massless velocities set to vz; base_load holds g at the
// velocities vz0 of y without the bearing loads (structural_load()).
Eigen::VectorXd MasslessBalance::balance(const Eigen::VectorXd& vz, const Eigen::VectorXd& vz0,
                                         const Eigen::VectorXd& base_load) {
  ++statistics_.balances;
  dae_.set_massless_velocities(vz);
  bearing_force_.setZero(dae_.model().num_positions);
  bearing_torque_.setZero(dae_.num_rings());
  dae_.add_massless_bearing_loads(dae_.state(), bearing_force_, bearing_torque_);
  const double omega = dae_.state().shaft_speed;
  Eigen::VectorXd g = base_load + (structural_damping_ + omega * structural_gyroscopic_) * (vz - vz0);
  const std::vector<int>& z = dae_.massless();
  for (std::size_t a = 0; a < z.size(); ++a) g(a) -= bearing_force_(dae_.dof_of(z[a]));
  return g;
}

// Without a film (linear bearings, structural terms) the balance is linear in v_Z and the
// difference step is a velocity tolerance; with one, Bearing::coefficients' velocity step.
MasslessBalance::Iteration MasslessBalance::begin(double t, const double* y) {
  const std::vector<int>& z = dae_.massless();
  const int nz = static_cast<int>(z.size());
  Iteration iterate;
  iterate.t = t;
  iterate.velocity_step = std::isfinite(film_clearance_) ? film_velocity_step(film_clearance_, dae_.state().shaft_speed)
                                                    : tolerances_.velocity().maxCoeff();
  iterate.vz0.resize(nz);
  iterate.tolerance.resize(nz);
  for (int a = 0; a < nz; ++a) {
    iterate.vz0(a) = y[dae_.velocity_index(z[a])];
    iterate.tolerance(a) = accuracy_ * (tolerances_.rtol() * std::abs(iterate.vz0(a)) + tolerances_.velocity()(z[a]));
  }
  iterate.base_load = structural_load(y);
  iterate.angles = journal_angles(y);
  iterate.vz = start(t, iterate.vz0, iterate.angles);
  iterate.g = balance(iterate.vz, iterate.vz0, iterate.base_load);
  iterate.step = iterate.velocity_step;
  return iterate;
}

// A fresh slope when none is carried, else the carried one turned with the journals.
bool MasslessBalance::prepare_slope(Iteration& iterate) {
  const bool fresh = slope_.rows() != iterate.vz.size() || slope_angles_.size() != iterate.angles.size();
  if (fresh)
    differentiate(iterate);
  else
    turn_slope(iterate.angles);
  slope_angles_ = iterate.angles;
  return fresh;
}

// Each journal's own block turns with its eccentricity: exact for a circular film, a first
// guess for a lobed one (and the ring blocks, which stay) that the secant updates and the
// contraction test correct (docs/numerics.md, "Run-up: carried slope turned with the
// journals").
void MasslessBalance::turn_slope(const std::vector<double>& angles) {
  for (std::size_t k = 0; k < film_journals_.size(); ++k) {
    // block := R block R^T: its columns turned, then its rows.
    const double angle = angles[k] - slope_angles_[k];
    const int iy = film_journals_[k].y, iz = film_journals_[k].z;
    for (int j : {iy, iz}) turn(angle, slope_(iy, j), slope_(iz, j));
    for (int i : {iy, iz}) turn(angle, slope_(i, iy), slope_(i, iz));
  }
}

// dg/dv_Z at iterate.vz by central differences with step iterate.step; columns of one colour share
// no row, so one pair of balances differentiates them all.
void MasslessBalance::differentiate(Iteration& iterate) {
  const int nz = static_cast<int>(iterate.vz.size());
  ++statistics_.jacobians;
  iterate.previous_size = 0.0;
  slope_.setZero(nz, nz);
  for (const std::vector<int>& colour : colours_) {
    Eigen::VectorXd plus = iterate.vz, minus = iterate.vz;
    for (int j : colour) {
      plus(j) += iterate.step;
      minus(j) -= iterate.step;
    }
    const Eigen::VectorXd slope =
        (balance(plus, iterate.vz0, iterate.base_load) - balance(minus, iterate.vz0, iterate.base_load)) / (2.0 * iterate.step);
    for (int j : colour)
      for (int i = 0; i < nz; ++i)
        if (coupling_(i, j)) slope_(i, j) = slope(i);
  }
}

// Schubert's sparse Broyden update (L. K. Schubert, Math. Comp. 24 (1970) 27-30; Dennis &
// Schnabel 1983, Ch. 11): each row takes the secant condition slope dv = dg on its own
// pattern, so a carried chord matrix follows the film's slope without new differences.
void MasslessBalance::secant_update(const Eigen::VectorXd& dv, const Eigen::VectorXd& dg) {
  const int nz = static_cast<int>(dv.size());
  for (int i = 0; i < nz; ++i) {
    double ss = 0.0;
    for (int j = 0; j < nz; ++j)
      if (coupling_(i, j)) ss += dv(j) * dv(j);
    if (ss == 0.0) continue;
    const double miss = (dg(i) - slope_.row(i).dot(dv)) / ss;
    for (int j = 0; j < nz; ++j)
      if (coupling_(i, j)) slope_(i, j) += miss * dv(j);
  }
}

// A chord step, kept (true) if it halves the correction; the secant update either way.
bool MasslessBalance::chord_step(Iteration& iterate, const Eigen::FullPivLU<Eigen::MatrixXd>& lu,
                                 const Eigen::VectorXd& dv, double size) {
  try {
    const Eigen::VectorXd g_trial = balance(iterate.vz + dv, iterate.vz0, iterate.base_load);
    const double trial_size = iterate.weighted(lu.solve(g_trial));
    secant_update(dv, g_trial - iterate.g);
    if (trial_size <= 0.5 * size) {
      iterate.vz += dv;
      iterate.g = g_trial;
      return true;
    }
  } catch (const FilmClosedError&) {
  }
  return false;
}

// Natural monotonicity test (Deuflhard): accept lambda when the simplified Newton
// correction shrinks, halve it otherwise; a closed film is just too far.
bool MasslessBalance::damped_step(Iteration& iterate, const Eigen::FullPivLU<Eigen::MatrixXd>& lu,
                                  const Eigen::VectorXd& dv, double size) {
  bool accepted = false;
  for (double lambda = 1.0; !accepted && lambda >= kMinDamping; lambda *= 0.5) {
    const Eigen::VectorXd trial = iterate.vz + lambda * dv;
    Eigen::VectorXd g_trial;
    try {
      g_trial = balance(trial, iterate.vz0, iterate.base_load);
    } catch (const FilmClosedError&) {
      continue;
    }
    if (iterate.weighted(lu.solve(g_trial)) < (1.0 - 0.25 * lambda) * size) {
      iterate.vz = trial;
      iterate.g = g_trial;
      accepted = true;
      if (lambda < 1.0) iterate.previous_size = 0.0;  // a damped step shows no contraction rate
    }
  }
  return accepted;
}

void MasslessBalance::fail(const std::string& message) {
  slope_.resize(0, 0);
  throw RecoverableStepError(message);
}

// Newton's method with backtracking from start(); chord steps with the carried slope while
// they contract, a fresh difference slope otherwise, a smaller difference step when no
// damped step helps (near eps -> 1 the step can exceed the whirl's relative velocity).
Eigen::VectorXd MasslessBalance::solve(double t, const double* y) {
  Iteration iterate = begin(t, y);
  iterate.slope_current = prepare_slope(iterate);
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    ++statistics_.iterations;
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(slope_);
    const Eigen::VectorXd dv = -lu.solve(iterate.g);
    const double size = iterate.weighted(dv);
    const bool solvable = lu.isInvertible() && std::isfinite(size);
    // Converged when vz + dv is within the tolerance of the solution: about
    // rho / (1 - rho) |dv| for a contraction at rate rho < 1/2 (as in IDA's own test),
    // else |dv| itself.
    const double rate = iterate.previous_size > 0.0 ? size / iterate.previous_size : 1.0;
    const double distance = rate < 0.5 ? size * rate / (1.0 - rate) : size;
    iterate.previous_size = size;
    if (solvable && distance <= 1.0) {
      iterate.vz += dv;
      dae_.set_massless_velocities(iterate.vz);
      last_solution_ = {t, iterate.vz, iterate.angles};
      return iterate.vz;
    }
    if (!iterate.slope_current) {
      if (!(solvable && chord_step(iterate, lu, dv, size))) {
        differentiate(iterate);
        iterate.slope_current = true;
      }
      continue;
    }
    if (!solvable) fail(fmt::format("singular force balance of the massless DOFs at t = {:.6g} s", t));
    if (damped_step(iterate, lu, dv, size)) {
      iterate.slope_current = false;  // the slope was taken at the previous iterate
      continue;
    }
    if (iterate.step < kMinStep * iterate.velocity_step)
      fail(fmt::format("no solution of the massless DOFs' force balance near the predictor at t = {:.6g} s", t));
    iterate.step *= 0.01;
    differentiate(iterate);
  }
  fail(fmt::format("the massless DOFs' force balance did not converge in {} Newton steps at t = {:.6g} s",
                   kMaxIterations, t));
}

}  // namespace whirl
