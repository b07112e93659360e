#include "retarget/study/table_fit_json.h"

#include <limits>

namespace jt::retarget {

nlohmann::ordered_json fits_json(const std::vector<GroupFit>& fits) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& g : fits) {
    const auto& p = g.params;
    nlohmann::ordered_json by = nlohmann::ordered_json::object();
    for (const auto& [col, value] : g.key) by[col] = value;
    const bool far = g.n_far > 0;
    list.push_back({{"metric", p.metric},
                    {"type", p.type},
                    {"by", by},
                    {"a", p.a},
                    {"b", p.b},
                    {"c", g.has_c ? p.c : nan},
                    {"n", p.n},
                    {"rmse", p.rmse},
                    {"pearson", g.pearson},
                    {"spearman", g.spearman},
                    {"kendall", g.kendall},
                    {"cv_rmse", g.cv_rmse},
                    {"n_far", g.n_far},
                    {"far_rmse_paper", far ? g.far_rmse_paper : nan},
                    {"far_rmse_fitted", far ? g.far_rmse_fitted : nan},
                    {"x_min", p.x_min},
                    {"x_max", p.x_max},
                    {"min_jod", p.min_jod},
                    {"converged", g.converged}});
  }
  return list;
}

}  // namespace jt::retarget
