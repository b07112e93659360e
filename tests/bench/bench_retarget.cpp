// Speed of the retargeting pieces the tuner and the evaluation tools call in loops.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "retarget/model.h"
#include "retarget/study/jod_scaling.h"
#include "retarget/study/power_fit.h"
#include "retarget/study/statistics.h"

namespace rt = jt::retarget;

namespace {

std::vector<double> noisy(std::size_t n, unsigned seed, int levels) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> d(0, levels);
  std::vector<double> v(n);
  for (auto& x : v) x = d(rng);
  return v;
}

void BM_KendallTauB(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto x = noisy(n, 1, 1000), y = noisy(n, 2, 1000);
  for (auto _ : state) benchmark::DoNotOptimize(rt::kendall_tau_b(x, y));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_KendallTauB)->Arg(1000)->Arg(100000);

void BM_Spearman(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto x = noisy(n, 3, 1000), y = noisy(n, 4, 1000);
  for (auto _ : state) benchmark::DoNotOptimize(rt::spearman(x, y));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_Spearman)->Arg(100000);

void BM_PredictJod(benchmark::State& state) {
  const rt::Viewing v = rt::Viewing::from_distance(4.0, 1.0);
  double x = 0.001;
  for (auto _ : state) {
    benchmark::DoNotOptimize(rt::predict_candidate("FMPD", rt::CandidateKind::Both, x, v));
    x = x < 0.2 ? x * 1.01 : 0.001;
  }
}
BENCHMARK(BM_PredictJod);

void BM_FitPowerLaw(benchmark::State& state) {
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0, 0.5);
  std::vector<double> x(800), y(800);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = 0.001 * static_cast<double>(i + 1);
    y[i] = -7 * std::pow(x[i], 1.3) + noise(rng);
  }
  for (auto _ : state) benchmark::DoNotOptimize(rt::fit_power_law(x, y));
}
BENCHMARK(BM_FitPowerLaw);

void BM_ScaleComparisons(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<rt::Comparison> comps;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double p = rt::normal_cdf(0.3 * (j - i));
      comps.push_back(
          {"c" + std::to_string(i), "c" + std::to_string(j), std::round(30 * p), std::round(30 * (1 - p))});
    }
  for (auto _ : state) benchmark::DoNotOptimize(rt::scale_comparisons(comps));
}
BENCHMARK(BM_ScaleComparisons)->Arg(10)->Arg(40);

}  // namespace

BENCHMARK_MAIN();
