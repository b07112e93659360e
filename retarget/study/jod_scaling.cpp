#include "retarget/study/jod_scaling.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <unordered_map>

#include "retarget/study/csv_table.h"
#include "retarget/study/statistics.h"

namespace jt::retarget {

namespace {

struct PairCounts {
  int i, j;
  double wi, wj;  // times i (resp. j) was preferred
};

// log Phi(d) and d/dd log Phi(d) (the inverse Mills ratio), stable far into the lower tail where
// Phi itself underflows.
void log_phi_and_slope(double d, double& log_p, double& slope) {
  if (d > -30) {
    const double p = normal_cdf(d);
    log_p = std::log(p);
    slope = std::exp(-0.5 * d * d) / std::sqrt(2 * M_PI) / p;
  } else {
    log_p = -0.5 * d * d - std::log(-d) - 0.5 * std::log(2 * M_PI);
    slope = -d - 1.0 / d + 2.0 / (d * d * d);
  }
}

struct Problem {
  int n = 0, ref = 0;
  std::vector<PairCounts> pairs;
  double prior_weight = 0;
};

double objective(const Problem& pb, const Eigen::VectorXd& q, double* data_ll = nullptr) {
  double ll = 0, prior = 0;
  for (const auto& p : pb.pairs) {
    const double d = q(p.i) - q(p.j);
    double lp, s;
    if (p.wi > 0) {
      log_phi_and_slope(d, lp, s);
      ll += p.wi * lp;
    }
    if (p.wj > 0) {
      log_phi_and_slope(-d, lp, s);
      ll += p.wj * lp;
    }
    prior += 0.5 * pb.prior_weight * d * d;
  }
  if (data_ll) *data_ll = ll;
  return ll - prior;
}

// Newton's method on the concave log-posterior with q[ref] held at 0; returns the Hessian of the
// free variables at the solution for the Fisher-information intervals.
Eigen::MatrixXd maximise(const Problem& pb, Eigen::VectorXd& q, int& iterations) {
  const int n = pb.n;
  auto free_index = [&](int k) { return k < pb.ref ? k : k - 1; };
  Eigen::VectorXd g(n - 1);
  Eigen::MatrixXd H(n - 1, n - 1);
  for (iterations = 0; iterations < 100; ++iterations) {
    g.setZero();
    H.setZero();
    for (const auto& p : pb.pairs) {
      const double d = q(p.i) - q(p.j);
      double lp, s_pos = 0, s_neg = 0, gd = 0, hd = 0;
      if (p.wi > 0) {
        log_phi_and_slope(d, lp, s_pos);
        gd += p.wi * s_pos;
        hd -= p.wi * s_pos * (d + s_pos);
      }
      if (p.wj > 0) {
        log_phi_and_slope(-d, lp, s_neg);
        gd -= p.wj * s_neg;
        hd -= p.wj * s_neg * (-d + s_neg);
      }
      gd -= pb.prior_weight * d;
      hd -= pb.prior_weight;
      // d = q_i - q_j: spread the derivatives in d onto the two conditions.
      const int ki = p.i == pb.ref ? -1 : free_index(p.i), kj = p.j == pb.ref ? -1 : free_index(p.j);
      if (ki >= 0) {
        g(ki) += gd;
        H(ki, ki) += hd;
      }
      if (kj >= 0) {
        g(kj) -= gd;
        H(kj, kj) += hd;
      }
      if (ki >= 0 && kj >= 0) {
        H(ki, kj) -= hd;
        H(kj, ki) -= hd;
      }
    }
    if (g.lpNorm<Eigen::Infinity>() < 1e-10) break;
    const Eigen::VectorXd step = (-H).ldlt().solve(g);
    const double f0 = objective(pb, q);
    // Close to the optimum the gain a step promises (the Newton decrement) is below the rounding of
    // the objective, so a line search would compare noise: take the full step and stop.
    if (g.dot(step) < 1e-13 * (1.0 + std::fabs(f0))) {
      for (int c = 0; c < n; ++c)
        if (c != pb.ref) q(c) += step(free_index(c));
      break;
    }
    // Backtrack until the posterior rises: Newton steps can overshoot on the flat tails of log Phi.
    double t = 1.0;
    Eigen::VectorXd trial = q;
    for (int k = 0; k < 60; ++k, t *= 0.5) {
      for (int c = 0; c < n; ++c)
        if (c != pb.ref) trial(c) = q(c) + t * step(free_index(c));
      if (objective(pb, trial) >= f0) break;
    }
    q = trial;
  }
  return H;
}

void check_connected(const Problem& pb, const std::vector<std::string>& names) {
  std::vector<int> parent(pb.n);
  for (int i = 0; i < pb.n; ++i) parent[i] = i;
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& p : pb.pairs)
    if (p.wi + p.wj > 0) parent[find(p.i)] = find(p.j);
  for (int i = 0; i < pb.n; ++i)
    if (find(i) != find(pb.ref))
      throw std::invalid_argument("condition '" + names[i] + "' is not linked to '" + names[pb.ref] +
                                  "' by any chain of comparisons: their difference is undetermined");
}

}  // namespace

double jod_per_thurstone_unit() { return 1.0 / normal_quantile(0.75); }

std::vector<Comparison> read_comparisons(const std::filesystem::path& path) {
  const CsvTable t = CsvTable::read(path);
  const std::size_t ca = t.column("condition_a"), cb = t.column("condition_b"), wa = t.column("a_chosen"),
                    wb = t.column("b_chosen");
  std::vector<Comparison> out;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    Comparison c{t.cell(r, ca), t.cell(r, cb), t.number(r, wa), t.number(r, wb)};
    if (c.a == c.b)
      throw std::runtime_error(path.string() + ": data row " + std::to_string(r + 1) + ": condition '" + c.a +
                               "' compared with itself");
    if (!(c.a_chosen >= 0) || !(c.b_chosen >= 0) || !std::isfinite(c.a_chosen) || !std::isfinite(c.b_chosen))
      throw std::runtime_error(path.string() + ": data row " + std::to_string(r + 1) +
                               ": counts must be finite and >= 0");
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<Comparison> comparisons_from_matrix(const std::vector<std::string>& names,
                                                const std::vector<std::vector<double>>& wins) {
  if (wins.size() != names.size()) throw std::invalid_argument("preference matrix: rows != names");
  std::vector<Comparison> out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (wins[i].size() != names.size()) throw std::invalid_argument("preference matrix is not square");
    for (std::size_t j = i + 1; j < names.size(); ++j)
      if (wins[i][j] + wins[j][i] > 0) out.push_back({names[i], names[j], wins[i][j], wins[j][i]});
  }
  return out;
}

Scaling scale_comparisons(const std::vector<Comparison>& comparisons, const ScaleOptions& options) {
  if (comparisons.empty()) throw std::invalid_argument("no comparisons to scale");
  std::vector<std::string> names;
  std::unordered_map<std::string, int> index;
  auto id = [&](const std::string& name) {
    auto [it, fresh] = index.emplace(name, static_cast<int>(names.size()));
    if (fresh) names.push_back(name);
    return it->second;
  };
  // Repeated rows for the same pair (either order) add up.
  std::unordered_map<long long, std::size_t> pair_slot;
  Problem pb;
  for (const auto& c : comparisons) {
    int i = id(c.a), j = id(c.b);
    double wi = c.a_chosen, wj = c.b_chosen;
    if (i == j) throw std::invalid_argument("condition '" + c.a + "' compared with itself");
    if (i > j) {
      std::swap(i, j);
      std::swap(wi, wj);
    }
    const long long key = static_cast<long long>(i) << 32 | static_cast<unsigned>(j);
    auto [it, fresh] = pair_slot.emplace(key, pb.pairs.size());
    if (fresh) pb.pairs.push_back({i, j, 0, 0});
    pb.pairs[it->second].wi += wi;
    pb.pairs[it->second].wj += wj;
  }
  pb.n = static_cast<int>(names.size());
  if (options.reference.empty()) {
    pb.ref = 0;
  } else {
    auto it = index.find(options.reference);
    if (it == index.end())
      throw std::invalid_argument("reference condition '" + options.reference + "' is never compared");
    pb.ref = it->second;
  }
  if (!(options.prior_sd > 0)) throw std::invalid_argument("prior standard deviation must be positive");
  pb.prior_weight = 1.0 / (options.prior_sd * options.prior_sd);
  check_connected(pb, names);

  Scaling out;
  out.units = options.units;
  out.reference = names[pb.ref];
  const double unit = options.units == ScaleUnits::Jod ? jod_per_thurstone_unit() : 1.0;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(pb.n);
  const Eigen::MatrixXd H = maximise(pb, q, out.iterations);
  objective(pb, q, &out.log_likelihood);

  const double alpha = 1.0 - options.confidence;
  std::vector<double> low(pb.n, 0.0), high(pb.n, 0.0);
  if (options.bootstrap > 0) {
    // Resample each pair's votes (binomially at the observed proportion) and refit from the
    // solution; percentile intervals.
    std::mt19937_64 rng(options.seed);
    std::vector<std::vector<double>> samples(pb.n);
    Problem boot = pb;
    for (int b = 0; b < options.bootstrap; ++b) {
      for (std::size_t k = 0; k < pb.pairs.size(); ++k) {
        const double total = pb.pairs[k].wi + pb.pairs[k].wj;
        const auto trials = static_cast<long long>(std::llround(total));
        if (std::fabs(total - static_cast<double>(trials)) > 1e-9)
          throw std::invalid_argument("bootstrap needs whole vote counts ('" + names[pb.pairs[k].i] +
                                      "' vs '" + names[pb.pairs[k].j] + "' has " + std::to_string(total) +
                                      ")");
        std::binomial_distribution<long long> draw(trials, total > 0 ? pb.pairs[k].wi / total : 0.0);
        boot.pairs[k].wi = static_cast<double>(draw(rng));
        boot.pairs[k].wj = total - boot.pairs[k].wi;
      }
      Eigen::VectorXd qb = q;
      int its = 0;
      maximise(boot, qb, its);
      for (int c = 0; c < pb.n; ++c) samples[c].push_back(qb(c));
    }
    for (int c = 0; c < pb.n; ++c) {
      auto& s = samples[c];
      std::sort(s.begin(), s.end());
      auto quantile = [&](double p) {
        const double pos = p * static_cast<double>(s.size() - 1);
        const auto lo = static_cast<std::size_t>(std::floor(pos));
        const std::size_t hi = std::min(lo + 1, s.size() - 1);
        return s[lo] + (pos - static_cast<double>(lo)) * (s[hi] - s[lo]);
      };
      low[c] = quantile(alpha / 2);
      high[c] = quantile(1 - alpha / 2);
    }
  } else {
    // Normal approximation: the inverse of the observed information (-H) is the covariance.
    const Eigen::MatrixXd cov = (-H).ldlt().solve(Eigen::MatrixXd::Identity(pb.n - 1, pb.n - 1));
    const double z = normal_quantile(1 - alpha / 2);
    for (int c = 0, k = 0; c < pb.n; ++c) {
      if (c == pb.ref) continue;
      const double half = z * std::sqrt(std::max(cov(k, k), 0.0));
      low[c] = q(c) - half;
      high[c] = q(c) + half;
      ++k;
    }
  }
  for (int c = 0; c < pb.n; ++c)
    out.conditions.push_back({names[c], unit * q(c), unit * low[c], unit * high[c]});
  return out;
}

}  // namespace jt::retarget
