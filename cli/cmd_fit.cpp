// `jodtune fit`: fits the metric -> JOD retargeting model, either the shipped Geo-metric procedure
// (--geometric, which --emit-cpp turns into retarget/fitted_params.cpp) or on anyone's CSV (--data).
// The fits and their JSON are retarget/study's; flag checks and the text table are here.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "cli/command_registry.h"
#include "core/file_bytes.h"
#include "retarget/study/table_fit.h"
#include "retarget/study/table_fit_json.h"

namespace {

struct FitArgs {
  std::string geometric, data, x, y, cv_by, emit_cpp;
  std::vector<std::string> where, by, far;
  double ref_angle = jt::retarget::kReferenceAngleDeg, far_angle = jt::retarget::kFarAngleDeg;
  int folds = 10;
  bool json = false;
};

int run_fit(const FitArgs& args) {
  namespace rt = jt::retarget;
  if (args.geometric.empty() == args.data.empty())
    throw std::invalid_argument("give exactly one of --geometric DIR or --data CSV");
  std::vector<rt::GroupFit> fits;
  if (!args.geometric.empty()) {
    fits = rt::fit_geometric(args.geometric);
  } else {
    if (args.x.empty() || args.y.empty()) throw std::invalid_argument("--data needs --x COL and --y COL");
    if (!args.emit_cpp.empty())
      throw std::invalid_argument("--emit-cpp regenerates the shipped table: use it with --geometric");
    rt::FitOptions o;
    o.x = args.x;
    o.y = args.y;
    for (const auto& w : args.where) o.where.push_back(rt::RowFilter::parse(w));
    for (const auto& f : args.far) o.far.push_back(rt::RowFilter::parse(f));
    o.by = args.by;
    o.cv_by = args.cv_by;
    o.folds = args.folds;
    o.ref_angle_deg = args.ref_angle;
    o.far_angle_deg = args.far_angle;
    fits = rt::fit_table(rt::CsvTable::read(args.data), o);
  }
  if (fits.empty())
    throw std::runtime_error((args.data.empty() ? args.geometric : args.data) +
                             ": no group has two rows with a metric value > 0 to fit");
  if (!args.emit_cpp.empty())
    jt::write_file_atomically(
        args.emit_cpp,
        rt::fitted_params_source(
            fits, "jodtune fit --geometric <Geo-metric CSV folder> --emit-cpp retarget/fitted_params.cpp"));

  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (args.json) {
    nlohmann::ordered_json out;
    out["fits"] = jt::retarget::fits_json(fits);
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::printf("%-8s %-12s %9s %7s %7s %5s %6s %7s %7s %6s %6s\n", "metric", "type", "a", "b", "c", "n",
              "rmse", "pearson", "cv_rmse", "far_p", "far_c");
  for (const auto& g : fits) {
    const auto& p = g.params;
    std::printf("%-8s %-12s %9.4g %7.4f %7.3f %5zu %6.3f %7.4f %7.3f %6.3f %6.3f%s\n", p.metric.c_str(),
                p.type.c_str(), p.a, p.b, g.has_c ? p.c : nan, p.n, p.rmse, g.pearson, g.cv_rmse,
                g.n_far ? g.far_rmse_paper : nan, g.n_far ? g.far_rmse_fitted : nan,
                g.converged ? "" : "  (not converged)");
  }
  std::printf(
      "c: distance exponent fitted on the far rows; far_p / far_c: far-condition RMSE with c = 1 (paper) / "
      "fitted c\n");
  if (!args.emit_cpp.empty()) std::printf("wrote %s\n", args.emit_cpp.c_str());
  return 0;
}

jt::cli::RegisterCommand reg{
    "fit", "fit the metric -> JOD model (a*X^b, distance exponent c) on Geo-metric or your own CSV",
    [](CLI::App& app) {
      auto args = std::make_shared<FitArgs>();
      app.add_option("--geometric", args->geometric,
                     "folder with the Geo-metric CSVs (JODPerMesh.csv): the shipped fit");
      app.add_option("--emit-cpp", args->emit_cpp,
                     "with --geometric: write the table as C++ (retarget/fitted_params.cpp)");
      app.add_option("--data", args->data, "your own CSV, one row per stimulus");
      app.add_option("--x", args->x, "metric column");
      app.add_option("--y", args->y, "JOD column");
      app.add_option("--where", args->where,
                     "keep rows: COL=V1,V2 (one of) or COL!=V1,V2 (none of); repeat to AND");
      app.add_option("--by", args->by, "fit one model per value of this column (repeatable)");
      app.add_option("--cv-by", args->cv_by, "cross-validate holding out whole groups of this column");
      app.add_option("--folds", args->folds, "cross-validation folds")->check(CLI::Range(2, 1000));
      app.add_option("--far", args->far,
                     "rows of the far viewing condition (COL=V1,V2): fit the distance exponent c on them");
      app.add_option("--ref-angle", args->ref_angle, "visual angle (deg) of the non-far rows")
          ->check(CLI::PositiveNumber);
      app.add_option("--far-angle", args->far_angle, "visual angle (deg) of the --far rows")
          ->check(CLI::PositiveNumber);
      app.add_flag("--json", args->json, "print one JSON object");
      return [args]() { return run_fit(*args); };
    }};

}  // namespace
