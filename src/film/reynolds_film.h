// ReynoldsFilm: the finite-length Reynolds film, paper eq. (4) (eq. (3) for a circular
// film), finite differences on an n_phi x n_x grid (uniform in phi, or clustered at the
// thinnest film), supply zones by the cut-cell formulas (5)-(6), cavitation gumbel /
// reynolds (Swift-Stieber) / smooth, forces by eq. (10) and friction torques by eq. (9).
// docs/design.md §4.3; the discretization is described in reynolds_grid.h, the solvers in
// reynolds_psor_solver.h and reynolds_klu_solver.h.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <stdexcept>
#include <string>

#include "film/film_model.h"
#include "io/case_spec.h"

namespace whirl {

enum class ReynoldsSolverKind {
  kAuto,  // projected SOR, KLU as fallback (docs/numerics.md, "Reynolds solver")
  kPsor,  // red-black projected SOR, warm-started (KLU only when SOR does not converge)
  kKlu,   // sparse LU (KLU), symbolic analysis once per workspace
};

struct ReynoldsOptions {
  ReynoldsSolverKind solver = ReynoldsSolverKind::kAuto;
  // Converged when one full SOR sweep (or one Newton step) changes no pressure by more
  // than tolerance * max|p - p_ambient| (the active-set path: when the set repeats).
  // 1e-8 keeps the solver's error 1e4 below the force change of a finite-difference
  // Jacobian step of 1e-4 c.
  double tolerance = 1e-8;
  int max_sweeps = 4000;      // projected SOR; beyond it the solve falls back to KLU
  double relaxation = 0.0;    // SOR factor in (0, 2); 0: the estimate of reynolds_psor_solver.h
  int max_iterations = 100;   // active-set / Newton steps of the KLU path
  // Smooth cavitation: depth delta of the C^2 cut-off (reynolds_cavitation.h: pressures
  // stay above p_cav - delta) as a fraction of the pressure scale 6 eta (R/c)^2 |Omega_eff|.
  double smooth_width = 1e-4;
};

// Which path produced the last field and how hard it was.
struct ReynoldsSolveStats {
  ReynoldsSolverKind solver = ReynoldsSolverKind::kPsor;  // kPsor or kKlu
  int iterations = 0;  // SOR sweeps or KLU factorizations
  bool fell_back = false;  // SOR did not converge within max_sweeps; KLU solved it
};

// The pressure solve did not converge (names the film state).
class ReynoldsConvergenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::unique_ptr<FilmModel> make_reynolds_film(const FilmSpec& spec);
std::unique_ptr<FilmModel> make_reynolds_film(const FilmSpec& spec,
                                              const ReynoldsOptions& options);

// Grid coordinates: phi_j = j 2 pi / n_phi (j = 0..n_phi-1, periodic; on the gap grid these
// are the computational nodes xi_j, see reynolds_field_phi), x_k = -L/2 + (k+1) L/(n_x+1)
// (k = 0..n_x-1; the ends x = +-L/2 carry the ambient pressure).
Eigen::VectorXd reynolds_phi_nodes(const FilmSpec& spec);
Eigen::VectorXd reynolds_x_nodes(const FilmSpec& spec);

// The last pressure field of a workspace made by a Reynolds film: n_phi x n_x, absolute Pa,
// as integrated for the loads (clipped at p_cav for gumbel). Throws std::invalid_argument
// for a workspace of another film model.
const Eigen::MatrixXd& reynolds_pressure(const FilmWorkspace& ws);
const ReynoldsSolveStats& reynolds_solve_stats(const FilmWorkspace& ws);
// The angles phi_j of that field's columns (rad, increasing from about 0 over one period;
// on the gap grid they depend on the state).
const Eigen::VectorXd& reynolds_field_phi(const FilmWorkspace& ws);

}  // namespace whirl
