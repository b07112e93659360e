// Correlations of two columns of a CSV table per group, as `jodtune stats` reports them.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "retarget/study/csv_table.h"
#include "retarget/study/statistics.h"

namespace jt::retarget {

struct StatsOptions {
  std::string x, y;
  std::vector<RowFilter> where;
  std::vector<std::string> by;
  std::optional<SigmoidKind> fit;  // also report Pearson after fitting this sigmoid from x to y
};

struct GroupStats {
  std::vector<std::pair<std::string, std::string>> key;
  std::size_t n = 0;
  double pearson = 0, spearman = 0, kendall = 0;  // NaN when undefined (e.g. a constant column)
  std::optional<SigmoidFit> fit;
  double pearson_fitted = 0;  // Pearson of the fitted sigmoid's values against y
};

std::vector<GroupStats> table_stats(const CsvTable& table, const StatsOptions& options);

}  // namespace jt::retarget
