// FieldHistory: the start field of a warm-started Reynolds solve, fitted through the last
// converged fields of the workspace.
//
// Successive solves of one film mostly sit at states that differ along one direction: the
// two points of a central-difference column (u + h e, then u - h e), the iterates of a
// Newton method on the journal's velocity (the massless force balance of a run-up). The
// field is a smooth function of the state, so the affine fit through the last kFields
// (state, field) pairs, evaluated at the new state, starts the projected SOR O(|du|^2)
// from its solution where the last field alone is O(|du|) away: the second point of a
// central difference starts at 2 p(u) - p(u + h e) (docs/numerics.md, "Start fields of
// warm Reynolds solves").
//
// The state is a point of a dimensionless space in which a unit step changes the field by
// about its own scale (ReynoldsFilm::history_state: eccentricity / c; the squeeze rates,
// the wedge speed and the profile's squeeze against the film's effective speed, and the
// logarithm of that speed, which scales the field; the profile's angle times lobes and
// amplitude). The fit projects the new state's offset
// from the newest state onto the offsets of the older ones (least squares, columns
// scaled to unit length and rank-revealing QR, so that nearly parallel offsets count
// once); a new state outside their span keeps only its projection (the newest field when
// it is orthogonal to them). A fit that extrapolates far (a coefficient beyond
// kMaxCoefficient) is retried with the newer offsets only, and without offsets it is the
// newest field: the plain warm start.
#pragma once

#include <Eigen/Core>
#include <array>

namespace whirl {

class FieldHistory {
 public:
  static constexpr int kFields = 3;  // more fields fit no faster (docs/numerics.md)
  using State = Eigen::Matrix<double, 8, 1>;

  void clear() { count_ = 0; }
  // A converged field p at state u (the oldest is dropped beyond kFields).
  void add(const State& u, const Eigen::VectorXd& p);
  // p = the fit at u (the newest field when no offset fits); false (p untouched) without
  // a history of fields of p's size.
  bool predict(const State& u, Eigen::VectorXd& p) const;

 private:
  // u - h e and u + h e: the central difference's second point is a coefficient 2 away.
  static constexpr double kMaxCoefficient = 4.0;
  static constexpr double kRankThreshold = 1e-6;
  std::array<State, kFields> states_;
  std::array<Eigen::VectorXd, kFields> fields_;
  int count_ = 0;   // entries held
  int newest_ = 0;  // index of the newest entry (a ring buffer)
};

}  // namespace whirl
