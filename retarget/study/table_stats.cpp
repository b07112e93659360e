#include "retarget/study/table_stats.h"

namespace jt::retarget {

std::vector<GroupStats> table_stats(const CsvTable& table, const StatsOptions& options) {
  const std::size_t xcol = table.column(options.x), ycol = table.column(options.y);
  std::vector<GroupStats> out;
  for (const RowGroup& group : group_rows(table, select_rows(table, options.where), options.by)) {
    const std::vector<double> x = table.numbers(group.rows, xcol), y = table.numbers(group.rows, ycol);
    GroupStats s;
    s.key = group.key;
    s.n = x.size();
    s.pearson = pearson(x, y);
    s.spearman = spearman(x, y);
    s.kendall = kendall_tau_b(x, y);
    if (options.fit) {
      s.fit = fit_sigmoid(x, y, *options.fit);
      std::vector<double> fitted(x.size());
      for (std::size_t i = 0; i < x.size(); ++i) fitted[i] = (*s.fit)(x[i]);
      s.pearson_fitted = pearson(fitted, y);
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace jt::retarget
