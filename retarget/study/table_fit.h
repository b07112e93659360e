// The retargeting fit applied to a CSV table: filter rows, split them into groups, fit a, b on the
// reference-angle rows and c on the rows seen from farther away, cross-validate by groups.
// `jodtune fit --data` is this; `jodtune fit --geometric` is fit_geometric(), the shipped procedure.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "retarget/model.h"
#include "retarget/study/csv_table.h"

namespace jt::retarget {

struct FitOptions {
  std::string x, y;              // metric column, JOD column
  std::vector<RowFilter> where;  // applied to every row first
  std::vector<std::string> by;   // one model per distinct combination
  std::string cv_by;             // hold out whole groups of this column (empty: single rows)
  int folds = 10;
  std::vector<RowFilter> far;  // rows matching these are the far condition (empty: no c fit)
  double ref_angle_deg = kReferenceAngleDeg;
  double far_angle_deg = kFarAngleDeg;
};

struct GroupFit {
  std::vector<std::pair<std::string, std::string>> key;
  ModelParams params;  // metric = the x column, type = the --by values joined with '/'
  bool converged = false;
  double pearson = 0, spearman = 0, kendall = 0;  // of the fitted values against y
  double cv_rmse = 0;
  std::size_t n_far = 0;
  bool has_c = false;  // false: no far rows, c stays 1
  double far_rmse_paper = 0, far_rmse_fitted = 0;
};

// Throws std::runtime_error naming the file for a missing column or a non-numeric cell in the
// selected rows. Groups without two usable rows are skipped.
std::vector<GroupFit> fit_table(const CsvTable& table, const FitOptions& options);

// The metrics and the procedure the shipped table comes from.
extern const std::vector<std::string> kGeometricMetrics;
// Fits every (metric, distortion type) pair of DIR/JODPerMesh.csv as the shipped table does:
// close rows (normal and flipped pooled, reference rows and metric = -1 excluded) for a and b,
// far rows for c, 10-fold cross-validation over base meshes.
std::vector<GroupFit> fit_geometric(const std::filesystem::path& dir);

// The C++ source of retarget/fitted_params.cpp for these fits, with its provenance comment.
std::string fitted_params_source(const std::vector<GroupFit>& fits, const std::string& command);

}  // namespace jt::retarget
