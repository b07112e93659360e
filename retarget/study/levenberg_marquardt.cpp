#include "retarget/study/levenberg_marquardt.h"

#include <cmath>

namespace jt::retarget {

LmResult levenberg_marquardt(const ResidualFunction& f, Eigen::VectorXd p, int max_iterations) {
  const Eigen::Index n = p.size();
  Eigen::VectorXd r, r_try;
  Eigen::MatrixXd J;
  f(p, r, &J);
  double cost = r.squaredNorm();
  double lambda = 1e-3;
  LmResult result;
  for (int it = 0; it < max_iterations; ++it) {
    result.iterations = it + 1;
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    if (g.lpNorm<Eigen::Infinity>() <= 1e-14 * (1.0 + cost)) {
      result.converged = true;
      break;
    }
    bool improved = false;
    // Raise the damping until a step lowers the cost; a step too small to matter means we are done.
    while (lambda < 1e16) {
      Eigen::MatrixXd A = JtJ;
      for (Eigen::Index i = 0; i < n; ++i) A(i, i) += lambda * std::max(JtJ(i, i), 1e-12);
      const Eigen::VectorXd step = A.ldlt().solve(-g);
      const Eigen::VectorXd p_try = p + step;
      f(p_try, r_try, nullptr);
      const double cost_try = r_try.squaredNorm();
      if (std::isfinite(cost_try) && cost_try < cost) {
        const bool tiny = step.norm() <= 1e-12 * (p.norm() + 1e-12) || cost - cost_try <= 1e-15 * cost;
        p = p_try;
        cost = cost_try;
        f(p, r, &J);
        lambda = std::max(lambda / 10, 1e-12);
        improved = true;
        if (tiny) result.converged = true;
        break;
      }
      lambda *= 10;
    }
    if (!improved) {
      // No damping finds a descent: we sit at a minimum to machine precision.
      result.converged = true;
      break;
    }
    if (result.converged) break;
  }
  result.params = p;
  result.cost = cost;
  return result;
}

}  // namespace jt::retarget
