// Scaling pairwise-comparison counts into quality values by maximum likelihood under Thurstone's
// Case V: P(i preferred over j) = Phi((q_i - q_j) / sigma). With sigma = 1 the values are in
// Thurstone units (unit variance of the difference); in JOD units sigma = 1 / Phi^-1(0.75), so a
// difference of 1 JOD means 75% preference. A weak Gaussian prior on each compared pair's
// difference keeps unanimous pairs finite without moving the others measurably.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace jt::retarget {

struct Comparison {
  std::string a, b;
  double a_chosen = 0, b_chosen = 0;
};

// Reads a CSV with the columns condition_a,condition_b,a_chosen,b_chosen (any order, extra
// columns ignored). Throws std::runtime_error naming the file and row for a bad count or a
// condition compared with itself.
std::vector<Comparison> read_comparisons(const std::filesystem::path& path);
// From a preference matrix: wins[i][j] = times names[i] was preferred over names[j].
std::vector<Comparison> comparisons_from_matrix(const std::vector<std::string>& names,
                                                const std::vector<std::vector<double>>& wins);

enum class ScaleUnits { Jod, Thurstone };

struct ScaleOptions {
  std::string reference;  // condition fixed at 0; empty: the first condition seen
  ScaleUnits units = ScaleUnits::Jod;
  int bootstrap = 0;  // replicates; 0: confidence intervals from the Fisher information instead
  std::uint64_t seed = 1;
  double confidence = 0.95;
  // Standard deviation of the prior on each compared pair's difference, in Thurstone units.
  double prior_sd = 20.0;
};

struct ScaledCondition {
  std::string name;
  double value = 0, ci_low = 0, ci_high = 0;
};

struct Scaling {
  ScaleUnits units = ScaleUnits::Jod;
  std::string reference;
  std::vector<ScaledCondition> conditions;  // in order of first appearance
  double log_likelihood = 0;                // of the counts at the solution (without the prior)
  int iterations = 0;
};

// Throws std::invalid_argument when there are no comparisons, the reference is unknown, or the
// conditions do not form one connected set of compared pairs (their relative values would be
// undetermined).
Scaling scale_comparisons(const std::vector<Comparison>& comparisons, const ScaleOptions& options = {});

// Multiplier from Thurstone units to JOD units (1 / Phi^-1(0.75) = 1.4826).
double jod_per_thurstone_unit();

}  // namespace jt::retarget
