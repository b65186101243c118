// KLU path of the Reynolds film (reynolds_klu_solver.h).
#include "film/reynolds_klu_solver.h"

#include <klu.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace whirl {

struct ReynoldsKluSolver::Klu {
  klu_common common;
  klu_symbolic* symbolic = nullptr;
  klu_numeric* numeric = nullptr;
};

namespace {
constexpr ReynoldsGrid::Arm kArms[4] = {ReynoldsGrid::kEast, ReynoldsGrid::kWest,
                                        ReynoldsGrid::kNorth, ReynoldsGrid::kSouth};
}  // namespace

ReynoldsKluSolver::ReynoldsKluSolver(const ReynoldsGrid& grid)
    : grid_(grid), n_(static_cast<int>(grid.size())), klu_(new Klu) {
  // Compressed columns of the 5-point pattern; it is symmetric, so column j holds j and
  // j's neighbours.
  col_start_.assign(n_ + 1, 0);
  std::vector<std::vector<int>> rows(n_);
  for (int j = 0; j < n_; ++j) {
    rows[j].push_back(j);
    for (auto a : kArms) {
      const int nb = grid.neighbour(a, j);
      if (nb >= 0) rows[j].push_back(nb);
    }
    std::sort(rows[j].begin(), rows[j].end());
    col_start_[j + 1] = col_start_[j] + static_cast<int>(rows[j].size());
  }
  row_index_.reserve(col_start_[n_]);
  for (int j = 0; j < n_; ++j) row_index_.insert(row_index_.end(), rows[j].begin(), rows[j].end());
  values_.assign(row_index_.size(), 0.0);
  auto position = [&](int row, int col) {
    for (int q = col_start_[col]; q < col_start_[col + 1]; ++q) {
      if (row_index_[q] == row) return q;
    }
    return -1;
  };
  diag_pos_.resize(n_);
  for (auto& v : arm_pos_) v.assign(n_, -1);
  for (int i = 0; i < n_; ++i) {
    diag_pos_[i] = position(i, i);
    for (auto a : kArms) {
      const int nb = grid.neighbour(a, i);
      if (nb >= 0) arm_pos_[a][i] = position(i, nb);
    }
  }
  klu_defaults(&klu_->common);
  klu_->symbolic = klu_analyze(n_, col_start_.data(), row_index_.data(), &klu_->common);
  if (!klu_->symbolic) {
    delete klu_;
    throw std::runtime_error("reynolds film: KLU symbolic analysis failed");
  }
}

ReynoldsKluSolver::~ReynoldsKluSolver() {
  if (klu_->numeric) klu_free_numeric(&klu_->numeric, &klu_->common);
  klu_free_symbolic(&klu_->symbolic, &klu_->common);
  delete klu_;
}

void ReynoldsKluSolver::factor_and_solve(const ReynoldsStencil& s,
                                         const std::vector<char>* active,
                                         const Eigen::VectorXd* neighbour_scale,
                                         Eigen::VectorXd& rhs) {
  const std::array<const Eigen::VectorXd*, 4> weights = {&s.a_e, &s.a_w, &s.a_n, &s.a_s};
  for (int i = 0; i < n_; ++i) {
    const bool identity = active && (*active)[i];
    values_[diag_pos_[i]] = identity ? 1.0 : s.a_p[i];
    const double scale = identity ? 0.0 : neighbour_scale ? (*neighbour_scale)[i] : 1.0;
    for (auto a : kArms) {
      if (arm_pos_[a][i] >= 0) values_[arm_pos_[a][i]] = -scale * (*weights[a])[i];
    }
  }
  // Refactor with the pivot order of the first factorization; the matrix is an M-matrix
  // (diagonally dominant), so that order stays stable. A failed refactor factors afresh.
  bool ok = false;
  if (klu_->numeric) {
    ok = klu_refactor(col_start_.data(), row_index_.data(), values_.data(), klu_->symbolic,
                      klu_->numeric, &klu_->common) != 0;
    if (!ok) klu_free_numeric(&klu_->numeric, &klu_->common);
  }
  if (!ok) {
    klu_->numeric = klu_factor(col_start_.data(), row_index_.data(), values_.data(),
                               klu_->symbolic, &klu_->common);
    if (!klu_->numeric) {
      throw std::runtime_error("reynolds film: KLU factorization failed (singular matrix)");
    }
  }
  klu_solve(klu_->symbolic, klu_->numeric, n_, 1, rhs.data(), &klu_->common);
}

Eigen::VectorXd ReynoldsKluSolver::residual(const ReynoldsStencil& s,
                                            const Eigen::VectorXd& p) const {
  Eigen::VectorXd r(n_);
  const std::array<const Eigen::VectorXd*, 4> weights = {&s.a_e, &s.a_w, &s.a_n, &s.a_s};
  for (int i = 0; i < n_; ++i) {
    double v = s.a_p[i] * p[i] - s.b[i];
    for (auto a : kArms) {
      const int nb = grid_.neighbour(a, i);
      if (nb >= 0) v -= (*weights[a])[i] * p[nb];
    }
    r[i] = v;
  }
  return r;
}

namespace {
double field_scale(const Eigen::VectorXd& p, double p_ref) {
  return std::max({p.maxCoeff() - p_ref, p_ref - p.minCoeff(), kPressureScaleFloor});
}
}  // namespace

int ReynoldsKluSolver::solve(const ReynoldsStencil& s, const CavitationLaw& law, double p_ref,
                             double tolerance, int max_iterations, bool warm,
                             Eigen::VectorXd& p) {
  switch (law.kind) {
    case CavitationKind::kGumbel: {
      p = s.b;
      factor_and_solve(s, nullptr, nullptr, p);
      return 1;
    }
    case CavitationKind::kReynolds: {
      std::vector<char> active(n_, 0);
      for (int i = 0; i < n_; ++i) active[i] = warm && !grid_.is_dirichlet(i) && p[i] <= law.p_cav;
      for (int it = 1; it <= max_iterations; ++it) {
        Eigen::VectorXd x = s.b;
        for (int i = 0; i < n_; ++i) {
          if (active[i]) x[i] = law.p_cav;
        }
        factor_and_solve(s, &active, nullptr, x);
        const Eigen::VectorXd w = residual(s, x);
        const double tol_p = tolerance * field_scale(x, p_ref);
        bool changed = false;
        for (int i = 0; i < n_; ++i) {
          if (grid_.is_dirichlet(i)) continue;
          const bool next = active[i] ? w[i] > -tol_p * s.a_p[i] : x[i] < law.p_cav - tol_p;
          if (next != static_cast<bool>(active[i])) {
            active[i] = next;
            changed = true;
          }
        }
        p = x;
        if (!changed) return it;
      }
      return -1;
    }
    case CavitationKind::kSmooth: {
      // Newton on r(p) = a_p (p - G(p*)), p* = p - (A p - b) / a_p: its Jacobian is A with
      // row i's neighbour weights scaled by G'(p*_i).
      Eigen::VectorXd slope(n_);
      for (int it = 1; it <= max_iterations; ++it) {
        Eigen::VectorXd step = residual(s, p);
        for (int i = 0; i < n_; ++i) {
          const double p_free = p[i] - step[i] / s.a_p[i];
          step[i] = -s.a_p[i] * (p[i] - law.smooth_value(p_free));
          slope[i] = law.smooth_slope(p_free);
        }
        factor_and_solve(s, nullptr, &slope, step);
        p += step;
        if (step.cwiseAbs().maxCoeff() <= tolerance * field_scale(p, p_ref)) return it;
      }
      return -1;
    }
  }
  return -1;
}

}  // namespace whirl
