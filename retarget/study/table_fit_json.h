// The JSON `jodtune fit --json` prints for each fitted group: a, b, c, n, RMSE, correlations,
// cross-validated and far-condition RMSE, the fitted range and whether the fit converged.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "retarget/study/table_fit.h"

namespace jt::retarget {

// One object per fit, keys in a fixed order; NaN (JSON null) for c without far rows and for the
// far-condition RMSEs without far rows.
nlohmann::ordered_json fits_json(const std::vector<GroupFit>& fits);

}  // namespace jt::retarget
