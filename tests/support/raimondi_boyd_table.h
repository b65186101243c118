// The published finite-bearing table of Raimondi & Boyd (1958), "A solution for the finite
// journal bearing and its application to analysis and design", ASLE Trans. 1, full (360 deg)
// bearing, Swift-Stieber (Reynolds) cavitation condition: Sommerfeld number
// S = (R/c)^2 eta N / P (N in rev/s, P = W / (L D)) and attitude angle (between the load line
// and the line of centres) over the eccentricity ratio. Used by the film's forward test
// (film_reynolds_table_test.cc) and the equilibrium's inverse test
// (stability_bearing_equilibrium_table_test.cc).
//
// Where the values were found: the L/D = 1 Sommerfeld numbers as reproduced in
// https://ww2.mathworks.cn/matlabcentral/answers/707318-design-of-journal-bearing
// (S_1 = [0.0188 0.0446 0.121 0.264 0.631 1.33] for h0/c = [0.1 0.2 0.4 0.6 0.8 0.9]).
// The L/D = 1 attitude angles and the L/D = 1/2 Sommerfeld numbers are those of the same
// R&B table as printed in Shigley's Mechanical Engineering Design (Budynas & Nisbett),
// Ch. 12; they could not be re-checked online here (the L/D = 1/2 Sommerfeld numbers agree
// with this solver within 1.2 %, which corroborates them).
//
// Attitude angle: at eps >= 0.6 the Swift-Stieber solution matches R&B within 1.5 deg; at
// eps = 0.4 and 0.2 it is 2.0 and 3.6 deg above R&B's values although the grid is
// converged (0.01 deg from 96 x 32 to 192 x 64) and S still agrees within 1.3 %. The offset
// is the film-start condition, not grid error: with a p = 0 strip (a 1.9 deg supply zone at
// ambient pressure) along the line of maximum film thickness, i.e. a film that starts there
// with p = 0, the 192 x 64 solution gives 73.5, 62.6 and 50.5 deg at eps = 0.2, 0.4, 0.6
// (R&B 74.0, 63.1, 50.6; free film 77.8, 65.4, 51.9), the same strip on the opposite side
// changes the free film by only +0.4 deg. We read this as R&B starting the full film at
// h_max (a 360 deg bearing with its leading edge there), which we could not confirm in
// their text; the free complementarity film lets positive pressure run across h_max, which
// matters only at small eps.
#pragma once

#include <vector>

namespace whirl::test {

struct RaimondiBoydRow {
  double eps, sommerfeld, attitude_deg;  // attitude_deg < 0: not in the sources above
};

// L/D = 1, eps 0.2-0.8 (S and attitude angle).
inline const std::vector<RaimondiBoydRow> kRaimondiBoydLengthEqualsDiameter = {
    {0.2, 0.631, 74.02}, {0.4, 0.264, 63.10}, {0.6, 0.121, 50.58}, {0.8, 0.0446, 36.24}};
// L/D = 1, eps = 0.9 (h0/c = 0.1): the Sommerfeld number of the first source only.
inline const RaimondiBoydRow kRaimondiBoydLengthEqualsDiameterEps09 = {0.9, 0.0188, -1.0};
// L/D = 1/2, eps 0.4-0.8 (S only).
inline const std::vector<RaimondiBoydRow> kRaimondiBoydLengthHalfDiameter = {
    {0.4, 0.779, -1.0}, {0.6, 0.319, -1.0}, {0.8, 0.0923, -1.0}};

}  // namespace whirl::test
