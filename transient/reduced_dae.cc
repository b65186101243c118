// The run-up DAE over the free DOFs; see reduced_dae.h.
#include "transient/reduced_dae.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "film/film_model.h"
#include "transient/recoverable_step_error.h"

namespace whirl {

std::vector<int> zero_mass_rows(const SparseMatrix& mass) {
  Eigen::VectorXd row_mass = Eigen::VectorXd::Zero(mass.rows());
  for (int c = 0; c < mass.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(mass, c); it; ++it) row_mass(it.row()) += std::abs(it.value());
  std::vector<int> rows;
  for (int k = 0; k < mass.rows(); ++k)
    if (row_mass(k) == 0.0) rows.push_back(k);
  return rows;
}

ReducedDae::ReducedDae(const Model& model, const SpeedProfile& profile, double massless_mass,
                       const PerturbationSpec& perturbation, int threads)
    : model_(model),
      profile_(profile),
      perturbation_(model, perturbation),
      workspace_(model.make_workspace()),
      team_(std::clamp(threads, 1, std::max(static_cast<int>(model.bearings.size()), 1))),
      state_(model.rest_state()) {
  select_free_dofs();
  reduce_matrices(massless_mass);
  classify_bearings();
}

void ReducedDae::select_free_dofs() {
  const auto& fixed = model_.rotor.fixed_dofs;
  free_index_.assign(model_.num_positions, -1);
  for (int i = 0; i < model_.num_positions; ++i)
    if (!std::binary_search(fixed.begin(), fixed.end(), i)) {
      free_index_[i] = static_cast<int>(free_dofs_.size());
      free_dofs_.push_back(i);
    }
  num_free_ = static_cast<int>(free_dofs_.size());
  num_rings_ = model_.num_rings;
}

void ReducedDae::reduce_matrices(double massless_mass) {
  // Selection P (num_positions x num_free): reduced matrices P^T X P.
  SparseMatrix selection(model_.num_positions, num_free_);
  std::vector<Eigen::Triplet<double>> ones;
  for (int k = 0; k < num_free_; ++k) ones.emplace_back(free_dofs_[k], k, 1.0);
  selection.setFromTriplets(ones.begin(), ones.end());
  const auto reduce = [&](const SparseMatrix& x) {
    SparseMatrix r = SparseMatrix(selection.transpose()) * x * selection;
    r.makeCompressed();
    return r;
  };
  mass_ = reduce(model_.mass);
  damping_ = reduce(model_.damping);
  gyroscopic_ = reduce(model_.gyroscopic);
  stiffness_ = reduce(model_.stiffness);
  force_ = Eigen::VectorXd::Zero(model_.num_positions);
  torque_ = Eigen::VectorXd::Zero(num_rings_);
  // The tolerances use the physical mass: an artificial mass m on the massless DOFs would
  // add modes near sqrt(k / m) and loosen every velocity tolerance like 1 / sqrt(m).
  physical_mass_ = mass_;
  if (massless_mass > 0.0) {
    for (int k : zero_mass_rows(mass_)) mass_.coeffRef(k, k) += massless_mass;
    mass_.makeCompressed();
  }
  massless_ = zero_mass_rows(mass_);
}

void ReducedDae::classify_bearings() {
  std::vector<bool> is_massless(num_free_, false);
  for (int k : massless_) is_massless[k] = true;
  on_massless_.assign(model_.bearings.size(), false);
  in_residual_.assign(model_.bearings.size(), true);
  for (std::size_t b = 0; b < model_.bearings.size(); ++b) {
    const BearingPlacement& p = model_.bearings[b];
    bool any = false, all = p.ring < 0;
    for (int dof : p.dofs) {
      const bool z = free_index_[dof] >= 0 && is_massless[free_index_[dof]];
      any = any || z;
      all = all && (z || free_index_[dof] < 0);
    }
    on_massless_[b] = any;
    in_residual_[b] = !(any && all);
  }
}

Eigen::VectorXd ReducedDae::differential_id() const {
  Eigen::VectorXd id = Eigen::VectorXd::Ones(size());
  for (int k : massless_) id(velocity_index(k)) = 0.0;
  for (int r = 0; r < num_rings_; ++r)
    if (ring_speed_algebraic(r)) id(ring_speed_index(r)) = 0.0;
  return id;
}

// An algebraic ring speed has no such cover (a circular ring's angle enters nothing).
bool ReducedDae::error_test_without_algebraic() const {
  if (massless_.empty()) return false;
  for (int r = 0; r < num_rings_; ++r)
    if (ring_speed_algebraic(r)) return false;
  return true;
}

void ReducedDae::pack(const ModelState& s, double* y, double* yp) const {
  for (int k = 0; k < num_free_; ++k) {
    y[position_index(k)] = s.q(free_dofs_[k]);
    y[velocity_index(k)] = s.v(free_dofs_[k]);
    yp[position_index(k)] = s.v(free_dofs_[k]);
    yp[velocity_index(k)] = 0.0;
  }
  for (int r = 0; r < num_rings_; ++r) {
    y[ring_speed_index(r)] = s.ring_speed(r);
    y[ring_angle_index(r)] = s.ring_angle(r);
    yp[ring_speed_index(r)] = 0.0;
    yp[ring_angle_index(r)] = s.ring_speed(r);
  }
}

const ModelState& ReducedDae::state_at(double t, const double* y) {
  for (int k = 0; k < num_free_; ++k) {
    state_.q(free_dofs_[k]) = y[position_index(k)];
    state_.v(free_dofs_[k]) = y[velocity_index(k)];
  }
  for (int r = 0; r < num_rings_; ++r) {
    state_.ring_speed(r) = y[ring_speed_index(r)];
    state_.ring_angle(r) = y[ring_angle_index(r)];
  }
  state_.shaft_speed = profile_.speed(t);
  state_.shaft_angle = profile_.angle(t);
  return state_;
}

void ReducedDae::set_massless_velocities(const Eigen::VectorXd& vz) {
  for (std::size_t a = 0; a < massless_.size(); ++a) state_.v(free_dofs_[massless_[a]]) = vz(a);
}

void ReducedDae::external_loads(double t, const ModelState& s) {
  external_ = model_.static_load;
  model_.add_unbalance_loads(s.shaft_angle, s.shaft_speed, profile_.acceleration(t), external_);
  perturbation_.add(t, external_);
  force_ = external_;
  torque_.setZero();
}

void ReducedDae::add_massless_bearing_loads(const ModelState& s, Eigen::VectorXd& f, Eigen::VectorXd& torque) {
  model_.add_bearing_loads(s, workspace_, f, torque, on_massless_, team_);
}

void ReducedDae::residual(double t, const double* y, const double* yp, double* res) {
  const int n = size();
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(y[i]) || !std::isfinite(yp[i]))
      throw RecoverableStepError(fmt::format("non-finite trial state at t = {:.6g} s", t));
  const ModelState& s = state_at(t, y);
  using Map = Eigen::Map<const Eigen::VectorXd>;
  const Map q(y + position_index(0), num_free_), v(y + velocity_index(0), num_free_);
  const Map qp(yp + position_index(0), num_free_), vp(yp + velocity_index(0), num_free_);
  Eigen::Map<Eigen::VectorXd> rq(res + position_index(0), num_free_), rv(res + velocity_index(0), num_free_);
  external_loads(t, s);
  model_.add_bearing_loads(s, workspace_, force_, torque_, in_residual_, team_);
  rq = qp - v;
  rv = mass_ * vp + damping_ * v + s.shaft_speed * (gyroscopic_ * v) + stiffness_ * q;
  for (int k = 0; k < num_free_; ++k) rv(k) -= force_(free_dofs_[k]);
  for (int r = 0; r < num_rings_; ++r) {
    res[ring_speed_index(r)] = model_.ring_inertia(r) * yp[ring_speed_index(r)] - torque_(r);
    res[ring_angle_index(r)] = yp[ring_angle_index(r)] - y[ring_speed_index(r)];
  }
}

std::string ReducedDae::closed_bearing(double t, const double* y) {
  const ModelState& s = state_at(t, y);
  for (std::size_t b = 0; b < model_.bearings.size(); ++b) {
    const BearingPlacement& bp = model_.bearings[b];
    try {
      bp.bearing->evaluate(bearing_input(bp, s), *workspace_.bearings[b]);
    } catch (const FilmClosedError&) {
      return bp.bearing->name();
    } catch (const std::exception&) {
      // Another failure of this bearing: not the closure being looked for.
    }
  }
  return "";
}

}  // namespace whirl
