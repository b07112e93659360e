// A small Levenberg-Marquardt least-squares solver on Eigen, for the few-parameter models of this
// module (power laws, sigmoids). Marquardt's diagonal scaling keeps it invariant to the very
// different magnitudes of the parameters (a ~ -10, b ~ 0.5).
#pragma once

#include <Eigen/Dense>
#include <functional>

namespace jt::retarget {

// Fills the residuals r (size m) and, when J is not null, the Jacobian dr/dp (m x n) at p.
using ResidualFunction =
    std::function<void(const Eigen::VectorXd& p, Eigen::VectorXd& r, Eigen::MatrixXd* J)>;

struct LmResult {
  Eigen::VectorXd params;
  double cost = 0;  // sum of squared residuals at params
  int iterations = 0;
  bool converged = false;
};

LmResult levenberg_marquardt(const ResidualFunction& f, Eigen::VectorXd p0, int max_iterations = 200);

}  // namespace jt::retarget
