// Run-up integration with SUNDIALS IDA; see runup.h.
#include "transient/runup.h"

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SparseCore>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fmt/format.h>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "bearing/bearing.h"
#include "film/film_model.h"
#include "transient/speed_profile.h"

namespace whirl {
namespace {

constexpr double kHzPerRad = 0.5 / std::numbers::pi;

using Triplets = std::vector<Eigen::Triplet<double>>;

// A trial state IDA should retreat from with a smaller step (non-finite values, a force
// balance of the massless DOFs without a solution near the predictor).
class RecoverableStepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The residual and Jacobian of the run-up DAE over the free DOFs (runup.h). Holds the
// workspaces that change during the solve; one per run.
class RunupProblem {
 public:
  // atol, rtol: the [runup] tolerances; omega_ref: the highest shaft speed, rad/s.
  RunupProblem(const Model& model, const SpeedProfile& profile, double massless_mass, double atol,
               double rtol, double omega_ref)
      : model_(model), profile_(profile), ws_(model.make_workspace()), state_(model.rest_state()),
        rtol_(rtol) {
    const auto& fixed = model.rotor.fixed_dofs;
    free_of_.assign(model.num_positions, -1);
    for (int i = 0; i < model.num_positions; ++i)
      if (!std::binary_search(fixed.begin(), fixed.end(), i)) {
        free_of_[i] = static_cast<int>(free_.size());
        free_.push_back(i);
      }
    nf_ = static_cast<int>(free_.size());
    nr_ = model.num_rings;
    // Selection P (num_positions x nf): reduced matrices P^T X P.
    SparseMatrix sel(model.num_positions, nf_);
    Triplets t;
    for (int k = 0; k < nf_; ++k) t.emplace_back(free_[k], k, 1.0);
    sel.setFromTriplets(t.begin(), t.end());
    const auto reduce = [&](const SparseMatrix& x) {
      SparseMatrix r = SparseMatrix(sel.transpose()) * x * sel;
      r.makeCompressed();
      return r;
    };
    mass_ = reduce(model.mass);
    damping_ = reduce(model.damping);
    gyroscopic_ = reduce(model.gyroscopic);
    stiffness_ = reduce(model.stiffness);
    force_ = Eigen::VectorXd::Zero(model.num_positions);
    torque_ = Eigen::VectorXd::Zero(nr_);
    // Tolerances from the physical mass: an artificial mass m on the massless DOFs would
    // add modes near sqrt(k / m) and loosen every velocity tolerance like 1 / sqrt(m).
    setup_tolerances(atol, omega_ref);
    if (massless_mass > 0.0) {
      for (int k : massless_rows()) mass_.coeffRef(k, k) += massless_mass;
      mass_.makeCompressed();
    }
    setup_massless();
    build_jacobian_pattern();
  }

  int size() const { return 2 * nf_ + 2 * nr_; }
  int iq(int k) const { return k; }
  int iv(int k) const { return nf_ + k; }
  int iw(int r) const { return 2 * nf_ + r; }
  int ith(int r) const { return 2 * nf_ + nr_ + r; }

  // Free DOFs whose row of M is zero (massless).
  std::vector<int> massless_rows() const {
    Eigen::VectorXd row_mass = Eigen::VectorXd::Zero(nf_);
    for (int c = 0; c < mass_.outerSize(); ++c)
      for (SparseMatrix::InnerIterator it(mass_, c); it; ++it) row_mass(it.row()) += std::abs(it.value());
    std::vector<int> rows;
    for (int k = 0; k < nf_; ++k)
      if (row_mass(k) == 0.0) rows.push_back(k);
    return rows;
  }

  // 1 for differential components, 0 for algebraic ones (massless DOFs' velocities, ring
  // speeds without inertia).
  Eigen::VectorXd differential_id() const {
    Eigen::VectorXd id = Eigen::VectorXd::Ones(size());
    for (int k : massless_rows()) id(iv(k)) = 0.0;
    for (int r = 0; r < nr_; ++r)
      if (ring_speed_algebraic(r)) id(iw(r)) = 0.0;
    return id;
  }
  bool ring_speed_algebraic(int r) const { return !(model_.ring_inertia(r) > 0.0); }

  // Whether IDA's local error test may leave out the algebraic components: when they are
  // all massless velocities. v_Z = q_Z' is then held by the error test on q_Z, while v_Z
  // itself carries the nested solve's noise (up to kMasslessAccuracy of its tolerance),
  // which in the error test's k-th differences had pushed BDF to order 2-3: the 12 s Laval
  // Reynolds run-up took 883k steps with 68k error-test failures, 409k and 1.0k without
  // them, its channels unchanged to 0.1 % (rms orbit, peak eps per window, whirl
  // frequency, against an error-tested run at rtol 1e-5; the balance at 1e-2 of IDA's
  // tolerance). An algebraic ring speed has no such cover (a circular ring's angle enters
  // nothing); leaving it out doubled the turbocharger's steps and convergence failures.
  bool error_test_without_algebraic() const {
    if (z_.empty()) return false;
    for (int r = 0; r < nr_; ++r)
      if (ring_speed_algebraic(r)) return false;
    return true;
  }

  // Absolute tolerances per component (setup_tolerances() for positions and velocities),
  // ring speeds rtol * omega_ref (relative to the shaft speed), ring angles the phase
  // error that rtol allows over one second at omega_ref.
  Eigen::VectorXd absolute_tolerances(double omega_ref) const {
    Eigen::VectorXd a(size());
    a.segment(iq(0), nf_) = position_tolerance_;
    a.segment(iv(0), nf_) = velocity_tolerance_;
    a.segment(iw(0), nr_).setConstant(rtol_ * omega_ref);
    a.segment(ith(0), nr_).setConstant(rtol_ * omega_ref * 1.0);
    return a;
  }

  void pack(const ModelState& s, double* y, double* yp) const {
    for (int k = 0; k < nf_; ++k) {
      y[iq(k)] = s.q(free_[k]);
      y[iv(k)] = s.v(free_[k]);
      yp[iq(k)] = s.v(free_[k]);
      yp[iv(k)] = 0.0;
    }
    for (int r = 0; r < nr_; ++r) {
      y[iw(r)] = s.ring_speed(r);
      y[ith(r)] = s.ring_angle(r);
      yp[iw(r)] = 0.0;
      yp[ith(r)] = s.ring_speed(r);
    }
  }

  // The model state at time t (fixed DOFs zero); valid until the next call.
  const ModelState& state_at(double t, const double* y) {
    for (int k = 0; k < nf_; ++k) {
      state_.q(free_[k]) = y[iq(k)];
      state_.v(free_[k]) = y[iv(k)];
    }
    for (int r = 0; r < nr_; ++r) {
      state_.ring_speed(r) = y[iw(r)];
      state_.ring_angle(r) = y[ith(r)];
    }
    state_.shaft_speed = profile_.speed(t);
    state_.shaft_angle = profile_.angle(t);
    return state_;
  }

  // Massless DOFs (runup.h): their velocity rows are v_Z - v*_Z(q, other velocities),
  // v*_Z solving their force balance; the other rows are the DAE as written in runup.h.
  void residual(double t, const double* y, const double* yp, double* res) {
    const int n = size();
    for (int i = 0; i < n; ++i)
      if (!std::isfinite(y[i]) || !std::isfinite(yp[i]))
        throw RecoverableStepError(fmt::format("non-finite trial state at t = {:.6g} s", t));
    const ModelState& s = state_at(t, y);
    using Map = Eigen::Map<const Eigen::VectorXd>;
    const Map q(y + iq(0), nf_), v(y + iv(0), nf_), qp(yp + iq(0), nf_), vp(yp + iv(0), nf_);
    Eigen::Map<Eigen::VectorXd> rq(res + iq(0), nf_), rv(res + iv(0), nf_);
    external_loads(t, s);
    add_bearing_loads(s, false, force_, torque_);
    rq = qp - v;
    rv = mass_ * vp + damping_ * v + s.shaft_speed * (gyroscopic_ * v) + stiffness_ * q;
    for (int k = 0; k < nf_; ++k) rv(k) -= force_(free_[k]);
    if (!z_.empty()) {
      const Eigen::VectorXd vz = solve_massless_velocities(t, y);
      for (std::size_t a = 0; a < z_.size(); ++a) rv(z_[a]) = v(z_[a]) - vz(a);
    }
    for (int r = 0; r < nr_; ++r) {
      res[iw(r)] = model_.ring_inertia(r) * yp[iw(r)] - torque_(r);
      res[ith(r)] = yp[ith(r)] - y[iw(r)];
    }
  }

  // dF/dy + cj dF/dy' into jacobian_values() (the pattern of jacobian_pattern()).
  // The massless rows: d(v_Z - v*_Z) = A^-1 dg with A = dg/dv_Z, g their force balance
  // (implicit function theorem), i.e. the rows of dg/dy premultiplied by A^-1.
  void jacobian(double t, double cj, const double* y) {
    external_loads(t, state_at(t, y));
    if (!z_.empty()) {
      const Eigen::VectorXd vz = solve_massless_velocities(t, y);
      for (std::size_t a = 0; a < z_.size(); ++a) state_.v(free_[z_[a]]) = vz(a);
    }
    const ModelState& s = state_;
    const double omega = s.shaft_speed;
    for (std::size_t p = 0; p < values_.size(); ++p)
      values_[p] = a0_[p] + cj * a1_[p] + omega * a2_[p];
    for (std::size_t b = 0; b < model_.bearings.size(); ++b) {
      const BearingPlacement& bp = model_.bearings[b];
      const BearingCoefficients c = bp.bearing->coefficients(bearing_input(bp, s), *ws_.bearings[b]);
      const BearingBlock& blk = blocks_[b];
      for (int a = 0; a < blk.outputs; ++a) {
        for (int j = 0; j < blk.inputs; ++j) {
          if (blk.stiffness[a][j] >= 0) values_[blk.stiffness[a][j]] += c.stiffness(a, j);
          if (blk.damping[a][j] >= 0) values_[blk.damping[a][j]] += c.damping(a, j);
        }
        if (blk.ring_speed[a] >= 0) values_[blk.ring_speed[a]] += c.ring_speed(a);
        if (blk.ring_angle[a] >= 0) values_[blk.ring_angle[a]] += c.ring_angle(a);
      }
    }
    if (z_.empty()) return;
    const int nz = static_cast<int>(z_.size()), nc = static_cast<int>(z_columns_.size());
    Eigen::MatrixXd rows(nz, nc), a(nz, nz);
    for (int i = 0; i < nz; ++i)
      for (int c = 0; c < nc; ++c) rows(i, c) = values_[z_entries_[i * nc + c]];
    for (int i = 0; i < nz; ++i)
      for (int j = 0; j < nz; ++j) a(i, j) = rows(i, z_velocity_column_[j]);
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
    if (!lu.isInvertible())
      throw RecoverableStepError(fmt::format("singular force balance of the massless DOFs at t = {:.6g} s", t));
    const Eigen::MatrixXd x = lu.solve(rows);
    for (int i = 0; i < nz; ++i)
      for (int c = 0; c < nc; ++c) values_[z_entries_[i * nc + c]] = x(i, c);
  }

  // The forces of the bearings whose DOFs are all massless, loaded by no other bearing and
  // without structural damping among the massless velocities: the journal's force
  // balance, (D v + Omega G v + K q)_Z minus the external loads, at y (for the recorder:
  // its samples then cost no film solve, 5 % of the film solves of the 12 s Laval run-up
  // with Reynolds films, and the force does not depend on IDA's interpolation of the
  // algebraic v_Z). Empty for the other bearings.
  KnownBearingForces balanced_forces(double t, const double* y) {
    KnownBearingForces out(model_.bearings.size());
    if (z_.empty()) return out;
    external_loads(t, state_at(t, y));
    const Eigen::VectorXd load = massless_structural_load(y);
    for (std::size_t b = 0; b < out.size(); ++b) {
      if (!balanced_[b]) continue;
      const BearingPlacement& p = model_.bearings[b];
      BearingVector f = BearingVector::Zero();
      for (std::size_t i = 0; i < p.dofs.size(); ++i) {
        const auto a = std::lower_bound(z_.begin(), z_.end(), free_of_[p.dofs[i]]) - z_.begin();
        f(i) = load(a);
      }
      out[b] = f;
    }
    return out;
  }

  long massless_iterations() const { return massless_iterations_; }
  long massless_balances() const { return massless_balances_; }
  long massless_jacobians() const { return massless_jacobians_; }

  const SparseMatrix& jacobian_pattern() const { return pattern_; }
  const std::vector<double>& jacobian_values() const { return values_; }
  double velocity_tolerance_frequency() const { return velocity_frequency_; }

  // Which bearing's film is closed at this state (the first that throws), for messages.
  std::string closed_bearing(double t, const double* y) {
    const ModelState& s = state_at(t, y);
    for (std::size_t b = 0; b < model_.bearings.size(); ++b) {
      const BearingPlacement& bp = model_.bearings[b];
      try {
        bp.bearing->evaluate(bearing_input(bp, s), *ws_.bearings[b]);
      } catch (const FilmClosedError&) {
        return bp.bearing->name();
      } catch (const std::exception&) {
        // Another failure of this bearing: not the closure being looked for.
      }
    }
    return "";
  }

 private:
  static constexpr int kMaxOut = kMaxBearingPositions + 1;
  // The massless force balance: Newton iterations at most, the smallest damping factor of
  // a Newton step, the smallest difference step (fraction of the first), and the accuracy
  // of v*_Z as a fraction of IDA's velocity tolerance: a third of IDA's own Newton
  // tolerance (0.33 of its weighted norm). Against 1e-2, the 12 s Laval run-up with
  // Reynolds films took 1.82 M force balances instead of 2.20 M (412k steps either way),
  // its channels the same to 3e-4 (rms orbit per 0.11 s window after the onset's growth,
  // 2e-3 for the film forces) and the same onset; at 0.3, 1.67 M balances but the peak
  // eccentricity 0.9983 against 0.9980 and the forces' rms 3 % off; at 1 the run failed.
  // The three-lobe run-up onset moved 285.7 -> 293.8 Hz, within the band 285.7-293.8 Hz it
  // takes for nested tolerances 0.01-0.2 in no order (the whirl's seed is numerical).
  static constexpr int kMasslessMaxIterations = 50;
  static constexpr double kMasslessMinDamping = 1.0 / 1024.0;
  static constexpr double kMasslessMinStep = 1e-6;
  static constexpr double kMasslessAccuracy = 0.1;

  // The massless rows of (D + Omega G) v + K q minus the external loads (external_loads()
  // first) at y, per massless DOF: what the bearings on them carry at the balance.
  Eigen::VectorXd massless_structural_load(const double* y) const {
    using Map = Eigen::Map<const Eigen::VectorXd>;
    const Map q(y + iq(0), nf_), v(y + iv(0), nf_);
    const Eigen::VectorXd structural = damping_ * v + state_.shaft_speed * (gyroscopic_ * v) + stiffness_ * q;
    Eigen::VectorXd out(z_.size());
    for (std::size_t a = 0; a < z_.size(); ++a) out(a) = structural(z_[a]) - external_(free_[z_[a]]);
    return out;
  }

  // Static and unbalance loads into external_ (and force_, torque_ reset to them).
  void external_loads(double t, const ModelState& s) {
    external_ = model_.static_load;
    model_.add_unbalance_loads(s.shaft_angle, s.shaft_speed, profile_.acceleration(t), external_);
    force_ = external_;
    torque_.setZero();
  }

  // Bearing loads at s added to f and torque: all bearings (massless = false) except those
  // loading massless DOFs only (their rows are replaced), or only the bearings on massless
  // DOFs (massless = true), for their force balance.
  void add_bearing_loads(const ModelState& s, bool massless, Eigen::VectorXd& f, Eigen::VectorXd& torque) {
    for (std::size_t b = 0; b < model_.bearings.size(); ++b) {
      if (massless ? !on_massless_[b] : only_massless_[b]) continue;
      const BearingPlacement& p = model_.bearings[b];
      const BearingOutput out = p.bearing->evaluate(bearing_input(p, s), *ws_.bearings[b]);
      for (std::size_t i = 0; i < p.dofs.size(); ++i) f(p.dofs[i]) += out.force(i);
      if (p.ring >= 0) torque(p.ring) += out.ring_torque;
    }
  }

  // Per free DOF: translations atol; rotations atol / l, l the shortest distance between
  // shaft nodes (a rotation error d theta moves the neighbouring node by l d theta; atol in
  // rad, as before, asked 1/l = 200 times more of the turbocharger's rotations than of its
  // translations). Velocities: the position tolerance times omega_v = max(omega_ref,
  // highest natural frequency of the undamped structure with the massless DOFs condensed).
  // With omega_ref alone, a mode at omega_n had its velocity error held omega_n / omega_ref
  // times tighter than its displacement error; the turbocharger's shaft has modes up to
  // 458 kHz (200 times its top speed), lightly damped and kept ringing by the films, and
  // IDA resolved them with steps of ~7e-8 s (turbocharger at the start speed: 100000
  // steps for 0.057 s, the rotations' velocities limiting; with both scalings 12750 steps
  // for 0.21 s, the ring speeds limiting). The DOFs a film acts on keep omega_ref: the film
  // sees their velocities through its squeeze term, which a velocity error dv perturbs as
  // much as a position error dv / Omega (film_velocity_step(), bearing.h). With the
  // structure's frequency (2.9e6 rad/s on the turbocharger: 3e-3 m/s, a quarter of the
  // film's Omega c / 2) a predictor within half the tolerance left the film's linear range:
  // measured at t = 0.03 s, Newton's method from such a predictor stalled (rate ~1 with an
  // exact Jacobian), the algebraic ring speeds following the velocity error by ~0.1 rad/s,
  // seven times their tolerance; now it converges to 1e-5 of the tolerance in two steps.
  // Over the first 0.2 s: convergence failures 1783 -> 1686, Jacobians 3620 -> 3171, CPU
  // -8 %. (Most failures remain: sudden predictor errors of ~50 ring-speed tolerances.)
  void setup_tolerances(double atol, double omega_ref) {
    std::vector<double> shaft_x;
    for (const RotorNode& node : model_.rotor.nodes)
      if (node.has_rotation) shaft_x.push_back(node.x);
    std::sort(shaft_x.begin(), shaft_x.end());
    double length = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < shaft_x.size(); ++i)
      if (shaft_x[i] > shaft_x[i - 1]) length = std::min(length, shaft_x[i] - shaft_x[i - 1]);
    position_tolerance_.setConstant(nf_, atol);
    for (const RotorNode& node : model_.rotor.nodes)
      if (node.has_rotation && std::isfinite(length))
        for (int d = 2; d < 4; ++d) {
          const int k = free_of_[node.first_dof + d];
          if (k >= 0) position_tolerance_(k) = atol / length;
        }
    velocity_frequency_ = std::max(omega_ref, highest_natural_frequency());
    velocity_tolerance_ = velocity_frequency_ * position_tolerance_;
    for (const BearingPlacement& p : model_.bearings)
      if (!p.bearing->clearances().empty())
        for (int dof : p.dofs)
          if (free_of_[dof] >= 0) velocity_tolerance_(free_of_[dof]) = omega_ref * position_tolerance_(free_of_[dof]);
  }

  // sqrt of the largest eigenvalue of K x = omega^2 M x over the DOFs with mass, the
  // massless ones condensed statically: K_mm - K_mz K_zz^+ K_zm. K_zz is singular when a
  // massless DOF has no structural stiffness of its own (a journal held by its film only);
  // K symmetric positive semidefinite then has K_mz v = 0 for every null vector v of K_zz,
  // so the pseudo-inverse condenses exactly (those DOFs carry no structural mode). Throws
  // when K_mz does not vanish there (K not semidefinite: no static condensation exists).
  double highest_natural_frequency() const {
    const std::vector<int> z = massless_rows();
    std::vector<int> m;
    for (int k = 0; k < nf_; ++k)
      if (!std::binary_search(z.begin(), z.end(), k)) m.push_back(k);
    if (m.empty()) return 0.0;
    const Eigen::MatrixXd kd(stiffness_), md(mass_);
    const auto block = [](const Eigen::MatrixXd& x, const std::vector<int>& r, const std::vector<int>& c) {
      Eigen::MatrixXd b(r.size(), c.size());
      for (std::size_t i = 0; i < r.size(); ++i)
        for (std::size_t j = 0; j < c.size(); ++j) b(i, j) = x(r[i], c[j]);
      return b;
    };
    Eigen::MatrixXd k = block(kd, m, m);
    if (!z.empty()) {
      const Eigen::MatrixXd kzz = block(kd, z, z), kmz = block(kd, m, z);
      const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(kzz);
      if (cod.rank() < kzz.rows()) {
        // Null vectors of K_zz: the last columns of Z^T in the decomposition K P = Q T Z.
        const Eigen::MatrixXd null = cod.matrixZ().transpose().rightCols(kzz.rows() - cod.rank());
        const double coupling = (kmz * null).cwiseAbs().maxCoeff();
        if (coupling > 1e-9 * kd.cwiseAbs().maxCoeff())
          throw std::runtime_error(fmt::format(
              "run-up tolerances: the stiffness block of the {} massless DOFs is singular (rank {}) "
              "and couples to the DOFs with mass there ({:.3g} against max |K| = {:.3g}); no static "
              "condensation exists", z.size(), cod.rank(), coupling, kd.cwiseAbs().maxCoeff()));
      }
      k -= kmz * cod.solve(kmz.transpose());
    }
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(k, block(md, m, m), Eigen::EigenvaluesOnly);
    if (eig.info() != Eigen::Success)
      throw std::runtime_error("run-up tolerances: the undamped structure's eigenvalues failed");
    return std::sqrt(std::max(eig.eigenvalues().maxCoeff(), 0.0));
  }

  // Which free DOFs are massless and which bearings act on them.
  void setup_massless() {
    z_ = massless_rows();
    std::vector<bool> is_z(nf_, false);
    for (int k : z_) is_z[k] = true;
    on_massless_.assign(model_.bearings.size(), false);
    only_massless_.assign(model_.bearings.size(), false);
    for (std::size_t b = 0; b < model_.bearings.size(); ++b) {
      const BearingPlacement& p = model_.bearings[b];
      bool any = false, all = p.ring < 0;
      for (int dof : p.dofs) {
        const bool z = free_of_[dof] >= 0 && is_z[free_of_[dof]];
        any = any || z;
        all = all && (z || free_of_[dof] < 0);
      }
      on_massless_[b] = any;
      only_massless_[b] = any && all;
    }
    std::vector<int> bearings_on(model_.num_positions, 0);
    for (const BearingPlacement& p : model_.bearings)
      for (int dof : p.dofs) ++bearings_on[dof];
    // (D + Omega G)_ZZ couples the massless velocities: a row with such terms would take
    // them at IDA's interpolated v_Z.
    std::vector<bool> zz_damped(nf_, false);
    for (int i : z_)
      for (int j : z_)
        if (damping_.coeff(i, j) != 0.0 || gyroscopic_.coeff(i, j) != 0.0) zz_damped[i] = true;
    balanced_.assign(model_.bearings.size(), false);
    for (std::size_t b = 0; b < model_.bearings.size(); ++b) {
      const BearingPlacement& p = model_.bearings[b];
      balanced_[b] = only_massless_[b] && std::all_of(p.dofs.begin(), p.dofs.end(), [&](int dof) {
        const int k = free_of_[dof];
        return k >= 0 && is_z[k] && !zz_damped[k] && bearings_on[dof] == 1;
      });
    }
    massless_clearance_ = std::numeric_limits<double>::infinity();
    for (std::size_t b = 0; b < model_.bearings.size(); ++b)
      if (on_massless_[b])
        for (double c : model_.bearings[b].bearing->clearances()) massless_clearance_ = std::min(massless_clearance_, c);
    const int nz = static_cast<int>(z_.size());
    structural_zz_damping_.setZero(nz, nz);
    structural_zz_gyroscopic_.setZero(nz, nz);
    for (int i = 0; i < nz; ++i)
      for (int j = 0; j < nz; ++j) {
        structural_zz_damping_(i, j) = damping_.coeff(z_[i], z_[j]);
        structural_zz_gyroscopic_(i, j) = gyroscopic_.coeff(z_[i], z_[j]);
      }
    // Which massless rows a massless velocity enters (through a bearing on both DOFs or
    // the structure), and a greedy colouring of the columns by disjoint rows.
    std::vector<int> z_of(nf_, -1);
    for (int a = 0; a < nz; ++a) z_of[z_[a]] = a;
    massless_pattern_ = (structural_zz_damping_.array() != 0.0) || (structural_zz_gyroscopic_.array() != 0.0);
    for (std::size_t b = 0; b < model_.bearings.size(); ++b) {
      if (!on_massless_[b]) continue;
      std::vector<int> touched;
      for (int dof : model_.bearings[b].dofs)
        if (free_of_[dof] >= 0 && z_of[free_of_[dof]] >= 0) touched.push_back(z_of[free_of_[dof]]);
      for (int i : touched)
        for (int j : touched) massless_pattern_(i, j) = true;
    }
    massless_colours_.clear();
    for (int j = 0; j < nz; ++j) {
      const auto fits = [&](const std::vector<int>& colour) {
        for (int k : colour)
          if ((massless_pattern_.col(j) && massless_pattern_.col(k)).any()) return false;
        return true;
      };
      const auto it = std::find_if(massless_colours_.begin(), massless_colours_.end(), fits);
      if (it == massless_colours_.end())
        massless_colours_.push_back({j});
      else
        it->push_back(j);
    }
    film_journals_.clear();
    for (std::size_t b = 0; b < model_.bearings.size(); ++b) {
      const BearingPlacement& p = model_.bearings[b];
      if (!on_massless_[b] || p.bearing->clearances().empty()) continue;
      const auto z_index = [&](int dof) { return free_of_[dof] >= 0 ? z_of[free_of_[dof]] : -1; };
      FilmJournal j{z_index(p.dofs[0]), z_index(p.dofs[1]), -1, -1};
      const bool known = std::any_of(film_journals_.begin(), film_journals_.end(),
                                     [&](const FilmJournal& f) { return f.y == j.y; });
      if (j.y < 0 || j.z < 0 || known) continue;  // a journal in two films turns once
      if (p.ring >= 0) {
        j.ring_y = free_of_[p.dofs[2]];
        j.ring_z = free_of_[p.dofs[3]];
      }
      film_journals_.push_back(j);
    }
  }

  // The eccentricity angle of every film journal at y.
  std::vector<double> journal_angles(const double* y) const {
    std::vector<double> out;
    out.reserve(film_journals_.size());
    for (const FilmJournal& j : film_journals_) {
      double ey = y[iq(z_[j.y])], ez = y[iq(z_[j.z])];
      if (j.ring_y >= 0) ey -= y[iq(j.ring_y)];
      if (j.ring_z >= 0) ez -= y[iq(j.ring_z)];
      out.push_back(std::atan2(ez, ey));
    }
    return out;
  }

  // (y, z) turned by angle: y, z := R (y, z).
  static void turn(double angle, double& y, double& z) {
    const double c = std::cos(angle), s = std::sin(angle), y0 = y;
    y = c * y0 - s * z;
    z = s * y0 + c * z;
  }

  // v with each film journal's (y, z) turned by angle[j] (the other entries as they are).
  Eigen::VectorXd turned(Eigen::VectorXd v, const std::vector<double>& angle) const {
    for (std::size_t k = 0; k < film_journals_.size(); ++k) turn(angle[k], v(film_journals_[k].y), v(film_journals_[k].z));
    return v;
  }

  // The start of the force balance at (t, y). In a journal's eccentricity frame its film
  // sees the same loads when the whole state turns (a circular film), and in a whirl orbit
  // the velocity's radial and tangential parts change slowly while its y and z turn at the
  // whirl frequency. So a later iterate at the same time starts from the last solution
  // turned with the eccentricity, and a new time (IDA's predictor) from the quadratic
  // extrapolation of the last three times' solutions in the journals' frames. IDA's own
  // predicted v_Z extrapolates its iterates, which leave the balance by up to its Newton
  // tolerance, to order 5: 1 to 100 of IDA's velocity tolerances off in the Laval rotor's
  // oil whip, where the film's slope changes several-fold over 10 of them (a few 1e-4 m/s,
  // the size of w). Measured over 12 s with the slope turned and the balance solved to
  // 1e-2 of IDA's tolerance: 2.7 M balances instead of 3.0 M with Reynolds films, 1.4 M
  // instead of 2.1 M with short films (started from IDA's v_Z, the short-film run failed
  // at 4.83 s once the rate test of solve_massless_velocities() was in). With the balance
  // at 0.1 of IDA's tolerance the start is, in the whip, a median 2 of IDA's velocity
  // tolerances off at a new time and 0.5 at a later iterate (IDA's v_Z: 16 and 2).
  // Extrapolated in y and z (which turn by ~0.1 rad per step) or to higher order (the
  // iterates' noise), the start was worse than IDA's.
  // Only solutions at accepted times enter: a retry at an earlier time drops the later ones.
  Eigen::VectorXd massless_start(double t, const Eigen::VectorXd& vz0, const std::vector<double>& angles) {
    if (last_solution_.v.size() == 0) return vz0;
    std::vector<double> back(angles.size());
    if (t == last_solution_.t) {
      for (std::size_t k = 0; k < angles.size(); ++k) back[k] = angles[k] - last_solution_.angles[k];
      return turned(last_solution_.v, back);
    }
    // (A call that failed left last_solution_ as it was, possibly already pushed.)
    if (last_solution_.t < t && (solutions_.empty() || solutions_.back().t < last_solution_.t)) {
      for (std::size_t k = 0; k < angles.size(); ++k) back[k] = -last_solution_.angles[k];
      solutions_.push_back({last_solution_.t, turned(last_solution_.v, back), {}});
      if (solutions_.size() > 3) solutions_.pop_front();
    }
    while (!solutions_.empty() && solutions_.back().t >= t) solutions_.pop_back();
    if (solutions_.size() < 3) return vz0;
    Eigen::VectorXd frame = Eigen::VectorXd::Zero(vz0.size());
    for (std::size_t i = 0; i < 3; ++i) {
      double weight = 1.0;  // Lagrange basis polynomial i at t
      for (std::size_t j = 0; j < 3; ++j)
        if (j != i) weight *= (t - solutions_[j].t) / (solutions_[i].t - solutions_[j].t);
      frame += weight * solutions_[i].v;
    }
    return frame.allFinite() ? turned(frame, angles) : vz0;
  }

  // g(v_Z): the massless rows of M v' + (D + Omega G) v + K q - F (M_Z = 0) at state_ with
  // its massless velocities set to vz; base_z holds them at the velocities vz0 of y
  // without the bearing loads.
  Eigen::VectorXd massless_balance(const Eigen::VectorXd& vz, const Eigen::VectorXd& vz0,
                                   const Eigen::VectorXd& base_z) {
    ++massless_balances_;
    for (std::size_t a = 0; a < z_.size(); ++a) state_.v(free_[z_[a]]) = vz(a);
    massless_force_.setZero(model_.num_positions);
    massless_torque_.setZero(nr_);
    add_bearing_loads(state_, true, massless_force_, massless_torque_);
    Eigen::VectorXd g = base_z + (structural_zz_damping_ + state_.shaft_speed * structural_zz_gyroscopic_) * (vz - vz0);
    for (std::size_t a = 0; a < z_.size(); ++a) g(a) -= massless_force_(free_[z_[a]]);
    return g;
  }

  // v*_Z: Newton's method with backtracking on the massless force balance, started from
  // massless_start() (else the velocities in y: IDA's predictor or iterate), the Jacobian
  // dg/dv_Z by central differences. Why nested and not left to IDA's Newton iteration
  // (issue #4): the film force on a massless journal depends on its velocity through
  // w = v - (Omega/2) x e; in the oil whip |w| is a small difference (3e-4 m/s against
  // |v| = 0.033 m/s at eps 0.925) and the force varies several-fold when w turns by tens of
  // degrees (the pi-film's active arc sweeps the thin film). IDA accepts a Newton iterate
  // by the size of its correction, so an accepted journal velocity could leave 15-30 N of
  // the ~100 N balance unmet; the next predictor was then ~|w| off, and IDA's modified
  // Newton (Jacobian frozen) diverged:
  // at t = 4.316 s of the Laval run with short films the force's slope doubled within one
  // correction, the residual went -15 N -> +14 N for every step size down to h = 8e-11 s
  // (IDA_CONV_FAIL after 61839 steps, 1093 error-test and 3320 convergence failures). The
  // physics does not close the film: solved here, the 12 s run completes with max eps
  // 0.991 (4.5 s), as with 10 g journals (0.986, same orbits).
  Eigen::VectorXd solve_massless_velocities(double t, const double* y) {
    const int nz = static_cast<int>(z_.size());
    // Without a film (linear bearings, structural terms) the balance is linear in v_Z.
    const double velocity_step = std::isfinite(massless_clearance_)
                                     ? film_velocity_step(massless_clearance_, state_.shaft_speed)
                                     : velocity_tolerance_.maxCoeff();
    Eigen::VectorXd vz0(nz), tol(nz);
    for (int a = 0; a < nz; ++a) {
      vz0(a) = y[iv(z_[a])];
      tol(a) = kMasslessAccuracy * (rtol_ * std::abs(vz0(a)) + velocity_tolerance_(z_[a]));
    }
    const Eigen::VectorXd base_z = massless_structural_load(y);

    const auto weighted = [&](const Eigen::VectorXd& dv) { return (dv.array() / tol.array()).abs().maxCoeff(); };
    const std::vector<double> angles = journal_angles(y);
    Eigen::VectorXd vz = massless_start(t, vz0, angles);
    Eigen::VectorXd g = massless_balance(vz, vz0, base_z);
    // dg/dv_Z by central differences, first with the velocity step of
    // Bearing::coefficients (film_velocity_step(), bearing.h: relative to the film's
    // squeeze scale c Omega, above the film solvers' noise); near eps -> 1 that step can
    // exceed |w| and the slope is then an average over the kink of the force at w = 0:
    // when no step of Newton's direction reduces the correction, the difference step
    // shrinks. The previous call's matrix is
    // kept for chord steps (the state moved by one IDA iterate since): from a good
    // predictor the balance then costs a film evaluation or two, as IDA's own iteration
    // did. Converged when the distance to the solution is below 0.1 of IDA's tolerance
    // (the test in the loop below).
    double step = velocity_step;
    Eigen::MatrixXd& a = massless_jacobian_;
    // Columns of one colour share no row (massless_colours_), so one pair of balances
    // differentiates them all: the Laval rotor's two journals at the cost of one.
    double previous_size = 0.0;  // of the last correction since the slope was taken
    const auto differentiate = [&] {
      ++massless_jacobians_;
      previous_size = 0.0;
      a.setZero(nz, nz);
      for (const std::vector<int>& colour : massless_colours_) {
        Eigen::VectorXd plus = vz, minus = vz;
        for (int j : colour) {
          plus(j) += step;
          minus(j) -= step;
        }
        const Eigen::VectorXd slope =
            (massless_balance(plus, vz0, base_z) - massless_balance(minus, vz0, base_z)) / (2.0 * step);
        for (int j : colour)
          for (int i = 0; i < nz; ++i)
            if (massless_pattern_(i, j)) a(i, j) = slope(i);
      }
    };
    // Schubert's sparse Broyden update (L. K. Schubert, Math. Comp. 24 (1970) 27-30; Dennis
    // & Schnabel, Numerical Methods for Unconstrained Optimization and Nonlinear Equations,
    // 1983, Ch. 11): each row takes the secant condition a dv = dg on its own pattern, so
    // a chord matrix carried from call to call follows the film's slope without new
    // differences.
    const auto secant_update = [&](const Eigen::VectorXd& dv, const Eigen::VectorXd& dg) {
      for (int i = 0; i < nz; ++i) {
        double ss = 0.0;
        for (int j = 0; j < nz; ++j)
          if (massless_pattern_(i, j)) ss += dv(j) * dv(j);
        if (ss == 0.0) continue;
        const double miss = (dg(i) - a.row(i).dot(dv)) / ss;
        for (int j = 0; j < nz; ++j)
          if (massless_pattern_(i, j)) a(i, j) += miss * dv(j);
      }
    };
    // current: a is the slope at vz (else the previous call's or the previous iterate's,
    // used for chord steps while they contract).
    bool current = a.rows() != nz || jacobian_angles_.size() != angles.size();
    if (current) {
      differentiate();
    } else {
      // The carried slope follows its film journals' frames (massless_start()): each
      // journal's own block turns with its eccentricity (for a journal in a circular film
      // the exact map of the slope under a turn of the state; for a lobed film, or the ring
      // blocks of a massless floating ring, which stay as they are, a first guess that the
      // secant updates and the contraction test below correct). In the oil whip the film's
      // damping is strongly anisotropic (full-film short-bearing theory: C_rr / C_tt =
      // (1 + 2 eps^2) / (1 - eps^2), 150 at eps 0.99), so a slope left in the y, z frame of
      // a step ~0.03 rad earlier missed the tangential part several times over, and the
      // chord steps failed: the Laval run with Reynolds films took 44k difference Jacobians
      // over its first 6 s, 19k with the blocks turned (12 s with short films: 300k and
      // 38k; 3.5 M balances and 2.1 M; the balance at 1e-2 of IDA's tolerance).
      for (std::size_t k = 0; k < film_journals_.size(); ++k) {
        // block := R block R^T: its columns turned, then its rows.
        const double angle = angles[k] - jacobian_angles_[k];
        const int iy = film_journals_[k].y, iz = film_journals_[k].z;
        for (int j : {iy, iz}) turn(angle, a(iy, j), a(iz, j));
        for (int i : {iy, iz}) turn(angle, a(i, iy), a(i, iz));
      }
    }
    jacobian_angles_ = angles;
    for (int it = 0; it < kMasslessMaxIterations; ++it) {
      ++massless_iterations_;
      const Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
      const Eigen::VectorXd dv = -lu.solve(g);
      const double size = weighted(dv);
      const bool solvable = lu.isInvertible() && std::isfinite(size);
      // Converged when vz + dv is within the tolerance of the solution: for iterations
      // contracting at rate rho (the last two corrections' ratio, when below 1/2) that
      // distance is about rho / (1 - rho) |dv| (the a-posteriori bound of a contraction, as
      // in IDA's own test), else |dv| itself.
      const double rate = previous_size > 0.0 ? size / previous_size : 1.0;
      const double distance = rate < 0.5 ? size * rate / (1.0 - rate) : size;
      previous_size = size;
      if (solvable && distance <= 1.0) {
        vz += dv;
        for (int b = 0; b < nz; ++b) state_.v(free_[z_[b]]) = vz(b);
        last_solution_ = {t, vz, angles};
        return vz;
      }
      if (!current) {
        // Chord step: kept if it halves the correction, else a fresh slope at vz.
        bool contracted = false;
        if (solvable) {
          try {
            const Eigen::VectorXd g_trial = massless_balance(vz + dv, vz0, base_z);
            const double trial_size = weighted(lu.solve(g_trial));
            secant_update(dv, g_trial - g);
            if (trial_size <= 0.5 * size) {
              vz += dv;
              g = g_trial;
              contracted = true;
            }
          } catch (const FilmClosedError&) {
          }
        }
        if (!contracted) {
          differentiate();
          current = true;
        }
        continue;
      }
      if (!solvable) {
        a.resize(0, 0);
        throw RecoverableStepError(
            fmt::format("singular force balance of the massless DOFs at t = {:.6g} s", t));
      }
      // Natural monotonicity test (Deuflhard): accept lambda when the simplified Newton
      // correction shrinks, halve it otherwise; a closed film is just too far.
      bool accepted = false;
      for (double lambda = 1.0; !accepted && lambda >= kMasslessMinDamping; lambda *= 0.5) {
        const Eigen::VectorXd trial = vz + lambda * dv;
        Eigen::VectorXd g_trial;
        try {
          g_trial = massless_balance(trial, vz0, base_z);
        } catch (const FilmClosedError&) {
          continue;
        }
        if (weighted(lu.solve(g_trial)) < (1.0 - 0.25 * lambda) * size) {
          vz = trial;
          g = g_trial;
          accepted = true;
          if (lambda < 1.0) previous_size = 0.0;  // a damped step shows no contraction rate
        }
      }
      if (accepted) {
        current = false;  // the slope was taken at the previous iterate
        continue;
      }
      if (step < kMasslessMinStep * velocity_step) {
        a.resize(0, 0);
        throw RecoverableStepError(fmt::format(
            "no solution of the massless DOFs' force balance near the predictor at t = {:.6g} s", t));
      }
      step *= 0.01;
      differentiate();
    }
    a.resize(0, 0);
    throw RecoverableStepError(fmt::format(
        "the massless DOFs' force balance did not converge in {} Newton steps at t = {:.6g} s",
        kMasslessMaxIterations, t));
  }

  // Positions in the Jacobian's value array of one bearing's local block (-1: fixed DOF).
  struct BearingBlock {
    int outputs = 0, inputs = 0;
    long stiffness[kMaxOut][kMaxBearingPositions];
    long damping[kMaxOut][kMaxBearingPositions];
    long ring_speed[kMaxOut];
    long ring_angle[kMaxOut];  // -1 also when the loads do not depend on the ring angle
  };

  void build_jacobian_pattern() {
    const int n = size();
    Triplets t0, t1, t2, zero;
    const auto add_matrix = [](Triplets& t, const SparseMatrix& m, int row0, int col0) {
      for (int c = 0; c < m.outerSize(); ++c)
        for (SparseMatrix::InnerIterator it(m, c); it; ++it)
          t.emplace_back(row0 + it.row(), col0 + it.col(), it.value());
    };
    for (int k = 0; k < nf_; ++k) {
      t1.emplace_back(iq(k), iq(k), 1.0);
      t0.emplace_back(iq(k), iv(k), -1.0);
    }
    add_matrix(t0, stiffness_, iv(0), iq(0));
    add_matrix(t0, damping_, iv(0), iv(0));
    add_matrix(t1, mass_, iv(0), iv(0));
    add_matrix(t2, gyroscopic_, iv(0), iv(0));
    for (int r = 0; r < nr_; ++r) {
      t1.emplace_back(iw(r), iw(r), model_.ring_inertia(r));
      t1.emplace_back(ith(r), ith(r), 1.0);
      t0.emplace_back(ith(r), iw(r), -1.0);
    }
    // Bearing blocks: rows of the local outputs, columns of the local inputs.
    const auto out_row = [&](const BearingPlacement& p, int a) {
      if (a < static_cast<int>(p.dofs.size())) {
        const int k = free_of_[p.dofs[a]];
        return k < 0 ? -1 : iv(k);
      }
      return iw(p.ring);
    };
    for (const BearingPlacement& p : model_.bearings) {
      const int outs = static_cast<int>(p.dofs.size()) + (p.ring >= 0 ? 1 : 0);
      for (int a = 0; a < outs; ++a) {
        const int row = out_row(p, a);
        if (row < 0) continue;
        for (int dof : p.dofs) {
          if (free_of_[dof] < 0) continue;
          zero.emplace_back(row, iq(free_of_[dof]), 0.0);
          zero.emplace_back(row, iv(free_of_[dof]), 0.0);
        }
        if (p.ring >= 0) zero.emplace_back(row, iw(p.ring), 0.0);
        if (p.ring >= 0 && p.bearing->loads_depend_on_ring_angle()) zero.emplace_back(row, ith(p.ring), 0.0);
      }
    }
    Triplets all = zero;
    for (const Triplets* t : {&t0, &t1, &t2})
      for (const auto& e : *t) all.emplace_back(e.row(), e.col(), 0.0);
    // Massless rows become A^-1 times their block (jacobian()): each takes the union of
    // their columns, and every massless velocity column.
    std::vector<bool> z_row(n, false), z_column(n, false);
    for (int k : z_) z_row[iv(k)] = z_column[iv(k)] = true;
    for (const auto& e : all)
      if (z_row[e.row()]) z_column[e.col()] = true;
    z_columns_.clear();
    for (int c = 0; c < n; ++c)
      if (z_column[c]) z_columns_.push_back(c);
    z_velocity_column_.clear();
    for (int k : z_)
      z_velocity_column_.push_back(static_cast<int>(
          std::lower_bound(z_columns_.begin(), z_columns_.end(), iv(k)) - z_columns_.begin()));
    for (int k : z_)
      for (int c : z_columns_) all.emplace_back(iv(k), c, 0.0);
    pattern_.resize(n, n);
    pattern_.setFromTriplets(all.begin(), all.end());
    pattern_.makeCompressed();
    // Each part on exactly the pattern (explicit zeros included), so values add up entrywise.
    const auto on_pattern = [&](const Triplets& t) {
      Triplets u = t;
      u.insert(u.end(), all.begin(), all.end());
      SparseMatrix m(n, n);
      m.setFromTriplets(u.begin(), u.end());
      m.makeCompressed();
      if (m.nonZeros() != pattern_.nonZeros())
        throw std::logic_error("run-up Jacobian: a structural part left the common pattern");
      return std::vector<double>(m.valuePtr(), m.valuePtr() + m.nonZeros());
    };
    a0_ = on_pattern(t0);
    a1_ = on_pattern(t1);
    a2_ = on_pattern(t2);
    values_.assign(pattern_.nonZeros(), 0.0);

    const auto position = [&](int row, int col) -> long {
      if (row < 0 || col < 0) return -1;
      const int* inner = pattern_.innerIndexPtr();
      const int* begin = inner + pattern_.outerIndexPtr()[col];
      const int* end = inner + pattern_.outerIndexPtr()[col + 1];
      const int* it = std::lower_bound(begin, end, row);
      if (it == end || *it != row) throw std::logic_error("run-up Jacobian: bearing entry outside the pattern");
      return it - inner;
    };
    for (const BearingPlacement& p : model_.bearings) {
      BearingBlock blk;
      blk.inputs = static_cast<int>(p.dofs.size());
      blk.outputs = blk.inputs + (p.ring >= 0 ? 1 : 0);
      for (int a = 0; a < blk.outputs; ++a) {
        const int row = out_row(p, a);
        for (int j = 0; j < blk.inputs; ++j) {
          const int k = free_of_[p.dofs[j]];
          blk.stiffness[a][j] = k < 0 ? -1 : position(row, iq(k));
          blk.damping[a][j] = k < 0 ? -1 : position(row, iv(k));
        }
        blk.ring_speed[a] = p.ring >= 0 ? position(row, iw(p.ring)) : -1;
        blk.ring_angle[a] = p.ring >= 0 && p.bearing->loads_depend_on_ring_angle() ? position(row, ith(p.ring)) : -1;
      }
      blocks_.push_back(blk);
    }
    z_entries_.clear();
    for (int k : z_)
      for (int c : z_columns_) z_entries_.push_back(position(iv(k), c));
  }

  const Model& model_;
  const SpeedProfile& profile_;
  ModelWorkspace ws_;
  ModelState state_;
  std::vector<int> free_, free_of_;
  int nf_ = 0, nr_ = 0;
  SparseMatrix mass_, damping_, gyroscopic_, stiffness_;
  Eigen::VectorXd external_, force_, torque_, massless_force_, massless_torque_;
  SparseMatrix pattern_;
  std::vector<double> a0_, a1_, a2_, values_;  // J = A0 + cj A1 + Omega A2 + bearings
  std::vector<BearingBlock> blocks_;
  double rtol_ = 0.0;
  Eigen::VectorXd position_tolerance_, velocity_tolerance_;  // absolute, per free DOF
  double velocity_frequency_ = 0.0;  // omega_v of setup_tolerances(), rad/s
  // Massless DOFs (free indices), bearings acting on them and bearings acting on nothing
  // else; (D)_ZZ, (G)_ZZ; the columns of their Jacobian rows, the positions of those
  // entries in values_ (row-major) and of v_Z among the columns.
  std::vector<int> z_;
  std::vector<bool> on_massless_, only_massless_, balanced_;  // balanced_forces()
  Eigen::MatrixXd structural_zz_damping_, structural_zz_gyroscopic_;
  std::vector<int> z_columns_, z_velocity_column_;
  std::vector<long> z_entries_;
  double massless_clearance_ = 0.0;  // smallest film clearance on the massless DOFs, m
  Eigen::MatrixXd massless_jacobian_;  // dg/dv_Z of the last solve (empty: none)
  std::vector<double> jacobian_angles_;  // the film journals' angles it was taken at
  // A massless journal in a film: its y and z among z_, the free indices of the ring's y
  // and z (-1: none; the film's eccentricity is journal minus ring).
  struct FilmJournal {
    int y, z, ring_y, ring_z;
  };
  std::vector<FilmJournal> film_journals_;
  // Solutions of the force balance for massless_start(): the last one (velocities, and
  // the journals' angles at its y), and those of the last accepted times in the journals'
  // frames.
  struct MasslessSolution {
    double t = 0.0;
    Eigen::VectorXd v;
    std::vector<double> angles;
  };
  MasslessSolution last_solution_;
  std::deque<MasslessSolution> solutions_;
  Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> massless_pattern_;  // nonzeros of dg/dv_Z
  std::vector<std::vector<int>> massless_colours_;  // columns differentiated together
  long massless_iterations_ = 0, massless_balances_ = 0, massless_jacobians_ = 0;
};

// What the SUNDIALS callbacks share with the driver.
struct CallbackData {
  RunupProblem* problem = nullptr;
  bool sparse = false;
  std::optional<FilmClosedError> film_closed;  // the last closure seen in a callback
  double film_closed_time = 0.0;
  std::string film_closed_bearing;
  std::string fatal;       // an unexpected exception in a callback
  std::string recoverable; // the last recoverable failure of a callback
  std::string ida_message; // the last message of IDA's error handler
};

// Keeps where a film closed; the state that closed it is y at time t.
void note_film_closed(CallbackData& d, const FilmClosedError& e, double t, const double* y) {
  d.film_closed = e;
  d.film_closed_time = t;
  d.film_closed_bearing = d.problem->closed_bearing(t, y);
}

int residual_callback(double t, N_Vector y, N_Vector yp, N_Vector r, void* user) {
  auto& d = *static_cast<CallbackData*>(user);
  try {
    d.problem->residual(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), N_VGetArrayPointer(r));
    return 0;
  } catch (const FilmClosedError& e) {
    note_film_closed(d, e, t, N_VGetArrayPointer(y));
    return 1;  // recoverable: IDA retries with a smaller step
  } catch (const RecoverableStepError& e) {
    d.recoverable = e.what();
    return 1;
  } catch (const std::exception& e) {
    d.fatal = e.what();
    return -1;
  }
}

int jacobian_callback(double t, double cj, N_Vector y, N_Vector, N_Vector, SUNMatrix jac, void* user,
                      N_Vector, N_Vector, N_Vector) {
  auto& d = *static_cast<CallbackData*>(user);
  try {
    d.problem->jacobian(t, cj, N_VGetArrayPointer(y));
  } catch (const FilmClosedError& e) {
    note_film_closed(d, e, t, N_VGetArrayPointer(y));
    return 1;
  } catch (const RecoverableStepError& e) {
    d.recoverable = e.what();
    return 1;
  } catch (const std::exception& e) {
    d.fatal = e.what();
    return -1;
  }
  const SparseMatrix& p = d.problem->jacobian_pattern();
  const std::vector<double>& v = d.problem->jacobian_values();
  const int n = static_cast<int>(p.rows());
  if (d.sparse) {
    sunindextype* ptr = SUNSparseMatrix_IndexPointers(jac);
    sunindextype* idx = SUNSparseMatrix_IndexValues(jac);
    double* data = SUNSparseMatrix_Data(jac);
    for (int c = 0; c <= n; ++c) ptr[c] = p.outerIndexPtr()[c];
    for (long k = 0; k < p.nonZeros(); ++k) {
      idx[k] = p.innerIndexPtr()[k];
      data[k] = v[k];
    }
  } else {
    double* data = SUNDenseMatrix_Data(jac);
    std::fill(data, data + static_cast<std::size_t>(n) * n, 0.0);
    for (int c = 0; c < n; ++c)
      for (int k = p.outerIndexPtr()[c]; k < p.outerIndexPtr()[c + 1]; ++k)
        data[static_cast<std::size_t>(c) * n + p.innerIndexPtr()[k]] = v[k];
  }
  return 0;
}

void error_callback(int, const char*, const char* function, char* message, void* user) {
  static_cast<CallbackData*>(user)->ida_message = fmt::format("{}: {}", function, message);
}

// Owns the SUNDIALS objects of one run.
struct Sundials {
  SUNContext context = nullptr;
  N_Vector y = nullptr, yp = nullptr, id = nullptr, atol = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  void* ida = nullptr;
  Sundials() {
    if (SUNContext_Create(nullptr, &context) != 0) throw std::runtime_error("SUNContext_Create failed");
  }
  ~Sundials() {
    if (ida) IDAFree(&ida);
    if (solver) SUNLinSolFree(solver);
    if (matrix) SUNMatDestroy(matrix);
    for (N_Vector v : {y, yp, id, atol})
      if (v) N_VDestroy(v);
    SUNContext_Free(&context);
  }
  Sundials(const Sundials&) = delete;
  Sundials& operator=(const Sundials&) = delete;
  N_Vector vector(const Eigen::VectorXd& x) {
    N_Vector v = N_VNew_Serial(x.size(), context);
    if (!v) throw std::runtime_error("N_VNew_Serial failed");
    std::copy(x.data(), x.data() + x.size(), N_VGetArrayPointer(v));
    return v;
  }
};

std::string flag_name(int flag) {
  char* name = IDAGetReturnFlagName(flag);
  std::string s = name ? name : fmt::format("flag {}", flag);
  std::free(name);
  return s;
}

void check(int flag, const char* call) {
  if (flag < 0) throw std::runtime_error(fmt::format("{} failed: {}", call, flag_name(flag)));
}

void validate(const RunupSpec& spec, const RunupOptions& o) {
  const auto require = [](bool ok, const std::string& message) {
    if (!ok) throw std::invalid_argument(message);
  };
  require(spec.duration > 0.0, fmt::format("runup.duration = {} s; expected > 0", spec.duration));
  require(spec.sample_rate > 0.0, fmt::format("runup.sample_rate = {} Hz; expected > 0", spec.sample_rate));
  require(spec.rtol > 0.0 && spec.rtol < 1.0, fmt::format("runup.rtol = {}; expected in (0, 1)", spec.rtol));
  require(spec.atol > 0.0, fmt::format("runup.atol = {} m; expected > 0", spec.atol));
  require(o.massless_mass >= 0.0, fmt::format("run-up massless_mass = {} kg; expected >= 0", o.massless_mass));
  require(o.progress_interval > 0.0,
          fmt::format("run-up progress_interval = {} s; expected > 0", o.progress_interval));
}

void validate_state(const Model& model, const ModelState& s) {
  if (s.q.size() != model.num_positions || s.v.size() != model.num_positions ||
      s.ring_speed.size() != model.num_rings || s.ring_angle.size() != model.num_rings)
    throw std::invalid_argument(fmt::format(
        "run-up initial state: sizes q {}, v {}, ring speeds {}, ring angles {}; expected {} "
        "positions and {} rings", s.q.size(), s.v.size(), s.ring_speed.size(), s.ring_angle.size(),
        model.num_positions, model.num_rings));
}

}  // namespace

const char* to_string(RunupStatus status) {
  switch (status) {
    case RunupStatus::kCompleted: return "completed";
    case RunupStatus::kInterrupted: return "interrupted";
    case RunupStatus::kFilmClosed: return "film_closed";
    case RunupStatus::kSolverFailure: return "solver_failure";
  }
  return "?";
}

RunupResult run_runup(const Model& model, const RunupOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const RunupSpec& spec = options.runup ? *options.runup : model.spec.runup;
  validate(spec, options);
  const SpeedProfile profile(spec);
  const ModelState initial = options.initial_state.value_or(model.rest_state());
  validate_state(model, initial);
  const double settle = options.settle_time >= 0.0 ? options.settle_time
                        : options.initial_state   ? 0.0
                                                  : RunupOptions::kDefaultSettleTime;
  const double t0 = -settle, dt_out = 1.0 / spec.sample_rate;

  RunupResult result;
  std::optional<ModelChannels> channels;
  if (options.record) {
    channels.emplace(model, spec.record);
    result.recording = Recording(channels->channels());
    if (!options.output_dir.empty()) {
      const std::string path = (std::filesystem::path(options.output_dir) / options.csv_name).string();
      result.recording.stream_to(path);
      result.files.push_back(path);
    }
  }

  const double omega_ref = std::max(profile.max_speed(), 2.0 * std::numbers::pi);
  RunupProblem problem(model, profile, options.massless_mass, spec.atol, spec.rtol, omega_ref);
  const int n = problem.size();
  CallbackData data;
  data.problem = &problem;
  data.sparse = options.linear_solver == LinearSolverKind::kKlu ||
                (options.linear_solver == LinearSolverKind::kAuto && n > options.dense_limit);
  result.statistics.unknowns = n;
  result.statistics.sparse = data.sparse;

  Sundials sun;
  sun.y = sun.vector(Eigen::VectorXd::Zero(n));
  sun.yp = sun.vector(Eigen::VectorXd::Zero(n));
  problem.pack(initial, N_VGetArrayPointer(sun.y), N_VGetArrayPointer(sun.yp));
  sun.id = sun.vector(problem.differential_id());
  sun.atol = sun.vector(problem.absolute_tolerances(omega_ref));

  sun.ida = IDACreate(sun.context);
  if (!sun.ida) throw std::runtime_error("IDACreate failed");
  check(IDAInit(sun.ida, residual_callback, t0, sun.y, sun.yp), "IDAInit");
  check(IDASetUserData(sun.ida, &data), "IDASetUserData");
  check(IDASetErrHandlerFn(sun.ida, error_callback, &data), "IDASetErrHandlerFn");
  check(IDASVtolerances(sun.ida, spec.rtol, sun.atol), "IDASVtolerances");
  check(IDASetId(sun.ida, sun.id), "IDASetId");
  if (problem.error_test_without_algebraic()) check(IDASetSuppressAlg(sun.ida, SUNTRUE), "IDASetSuppressAlg");
  // Steps no longer than the sample spacing. IDA's interpolated samples would be accurate
  // without the bound (Laval, 0-4.2 s: 26k steps instead of 45k), but the whirl grows from
  // the integration's own errors (README, Known limits): its seed, and the run-up onset,
  // then depend on how far the steps stretch below the onset (measured with the balance at
  // 1e-2 of IDA's tolerance: the three-lobe onset 281.7 Hz with the bound, 293.8 Hz
  // without; the nested tolerance moves it within 285.7-293.8 Hz as much). Above the onset
  // the error test asks for shorter steps anyway (12 s Laval run-up: 5 % more steps with
  // the bound).
  check(IDASetMaxStep(sun.ida, dt_out), "IDASetMaxStep");
  check(IDASetMaxNumSteps(sun.ida, 100000), "IDASetMaxNumSteps");
  if (data.sparse) {
    const long nnz = problem.jacobian_pattern().nonZeros();
    sun.matrix = SUNSparseMatrix(n, n, nnz, CSC_MAT, sun.context);
    sun.solver = SUNLinSol_KLU(sun.y, sun.matrix, sun.context);
  } else {
    sun.matrix = SUNDenseMatrix(n, n, sun.context);
    sun.solver = SUNLinSol_Dense(sun.y, sun.matrix, sun.context);
  }
  if (!sun.matrix || !sun.solver) throw std::runtime_error("creating the SUNDIALS linear solver failed");
  check(IDASetLinearSolver(sun.ida, sun.solver, sun.matrix), "IDASetLinearSolver");
  check(IDASetJacFn(sun.ida, jacobian_callback), "IDASetJacFn");

  double t = t0;
  // Maps a failed IDA call into the result; returns false when the run must end.
  const auto ok = [&](int flag, const char* what) {
    if (flag >= 0) return true;
    if (data.film_closed) {
      FilmClosure fc;
      fc.time = data.film_closed_time;
      fc.speed_hz = profile.speed(fc.time) * kHzPerRad;
      fc.eccentricity_ratio = data.film_closed->eccentricity_ratio();
      fc.bearing = data.film_closed_bearing;
      result.status = RunupStatus::kFilmClosed;
      result.message = fmt::format("film closed at t = {:.6g} s, {:.6g} Hz{}: eccentricity ratio {:.4g} ({})",
                                   fc.time, fc.speed_hz, fc.bearing.empty() ? "" : ", bearing '" + fc.bearing + "'",
                                   fc.eccentricity_ratio, data.film_closed->what());
      result.film_closed = fc;
    } else {
      result.status = RunupStatus::kSolverFailure;
      result.message = fmt::format("{} failed at t = {:.6g} s ({:.6g} Hz): {}{}{}{}", what, t,
                                   profile.speed(t) * kHzPerRad, flag_name(flag),
                                   data.ida_message.empty() ? "" : "; " + data.ida_message,
                                   data.fatal.empty() ? "" : "; " + data.fatal,
                                   data.recoverable.empty() ? "" : "; last recoverable failure: " + data.recoverable);
    }
    result.solver_flag = flag;
    return false;
  };
  // Consistent algebraic components and derivatives at t (start and after restarts).
  const auto consistent_start = [&](double tout1) {
    data.film_closed.reset();
    if (!ok(IDACalcIC(sun.ida, IDA_YA_YDP_INIT, tout1), "IDACalcIC")) return false;
    check(IDAGetConsistentIC(sun.ida, sun.y, sun.yp), "IDAGetConsistentIC");
    return true;
  };

  // Times where the profile's acceleration jumps: stop there and restart the BDF history.
  std::vector<double> stops;
  for (double b : profile.breakpoints())
    if (b > t0 && b < spec.duration) stops.push_back(b);
  stops.push_back(spec.duration);
  std::size_t next_stop = 0;
  check(IDASetStopTime(sun.ida, stops[next_stop]), "IDASetStopTime");

  long last_steps = 0;
  double next_progress = t0;
  const auto report_progress = [&](double time) {
    if (time < next_progress && time < spec.duration) return;
    next_progress = time + options.progress_interval;
    IDAGetNumSteps(sun.ida, &last_steps);
    last_steps += result.statistics.steps;  // of the segments before the last stop
    RunupProgress p{time, spec.duration, profile.speed(time) * kHzPerRad, last_steps};
    if (options.progress) {
      options.progress(p);
    } else if (!options.quiet) {
      fmt::print(stderr, "runup: t = {:.3f} s of {:.3f} s, {:.1f} Hz, {} steps\n", p.time, p.duration,
                 p.speed_hz, p.steps);
    }
  };

  // IDA's counters added to st: each IDAReInit resets them, so a run's statistics are the
  // sum over the segments between its stops.
  const auto add_ida_counters = [&](RunupStatistics& st) {
    const auto add = [&](int (*get)(void*, long*), long& to) {
      long n = 0;
      get(sun.ida, &n);
      to += n;
    };
    add(IDAGetNumSteps, st.steps);
    add(IDAGetNumResEvals, st.residual_evaluations);
    add(IDAGetNumJacEvals, st.jacobian_evaluations);
    add(IDAGetNumErrTestFails, st.error_test_failures);
    add(IDAGetNumNonlinSolvIters, st.nonlinear_iterations);
    add(IDAGetNumNonlinSolvConvFails, st.nonlinear_convergence_failures);
  };

  // Integrates to tout (returning the interpolated state there), restarting at stops.
  const auto advance = [&](double tout) {
    while (t < tout) {
      data.film_closed.reset();
      data.recoverable.clear();
      const int flag = IDASolve(sun.ida, tout, &t, sun.y, sun.yp, IDA_NORMAL);
      if (!ok(flag, "IDASolve")) return false;
      if (flag == IDA_TSTOP_RETURN) {
        t = stops[next_stop];
        if (next_stop + 1 < stops.size()) {
          ++next_stop;
          add_ida_counters(result.statistics);
          check(IDAReInit(sun.ida, t, sun.y, sun.yp), "IDAReInit");
          check(IDASetStopTime(sun.ida, stops[next_stop]), "IDASetStopTime");
          if (!consistent_start(std::min(t + dt_out, stops[next_stop]))) return false;
        } else {
          return true;  // at the end of the run
        }
      }
    }
    return true;
  };

  const double first_out = settle > 0.0 ? 0.0 : dt_out;
  bool running = consistent_start(first_out);
  if (running && settle > 0.0) {
    report_progress(t);
    running = advance(0.0);
  }
  const long samples = static_cast<long>(std::floor(spec.duration * spec.sample_rate + 1e-9)) + 1;
  std::vector<double> row(options.record ? result.recording.channels().size() : 0);
  ModelWorkspace record_ws = model.make_workspace();
  for (long k = 0; running && k < samples; ++k) {
    const double tout = std::min(k * dt_out, spec.duration);
    if (!advance(tout)) break;
    if (options.record) {
      try {
        const double* y = N_VGetArrayPointer(sun.y);
        const KnownBearingForces known = problem.balanced_forces(tout, y);
        channels->evaluate(tout, problem.state_at(tout, y), record_ws, row, known);
      } catch (const FilmClosedError& e) {
        // The film closed between accepted steps; record what was reached and say where.
        note_film_closed(data, e, tout, N_VGetArrayPointer(sun.y));
        ok(-1, "recording");
        break;
      }
      result.recording.append(row);
    }
    report_progress(tout);
    if (options.stop && options.stop->load()) {
      if (k + 1 < samples) {
        result.status = RunupStatus::kInterrupted;
        result.message = fmt::format("interrupted at t = {:.6g} s ({:.6g} Hz)", tout, profile.speed(tout) * kHzPerRad);
      }
      break;
    }
  }
  if (options.record) result.recording.close();

  result.end_time = t;
  result.final_state = problem.state_at(t, N_VGetArrayPointer(sun.y));
  RunupStatistics& st = result.statistics;
  add_ida_counters(st);
  IDAGetLastOrder(sun.ida, &st.last_order);
  IDAGetLastStep(sun.ida, &st.last_step);
  st.massless_iterations = problem.massless_iterations();
  st.massless_balances = problem.massless_balances();
  st.massless_jacobians = problem.massless_jacobians();
  st.velocity_tolerance_frequency = problem.velocity_tolerance_frequency();
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

RunupResult settle_at_speed(const Model& model, double speed_hz, double settle_time, RunupOptions options) {
  RunupSpec spec = options.runup.value_or(model.spec.runup);
  spec.profile = SpeedProfileKind::kConstant;
  spec.speed_start_hz = spec.speed_end_hz = speed_hz;
  spec.duration = settle_time;
  options.runup = spec;
  options.record = false;
  options.settle_time = 0.0;
  return run_runup(model, options);
}

}  // namespace whirl
