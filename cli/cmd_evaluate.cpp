// jodtune evaluate SCORES.csv [--metric NAME,...|all] [--per-object] [--samples N] [--json]:
// computes the chosen metrics of the catalog on every (reference, test) row of a subjective-score
// CSV and reports how well each predicts the scores (retarget/study/subjective_study.h), overall and
// per reference object. The metric values are computed here and only numbers go to retarget, so
// retarget does not depend on metric.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/command_registry.h"
#include "cli/flag_value.h"
#include "metric/catalog.h"
#include "retarget/study/subjective_study.h"

namespace {

using jt::metric::MetricInfo;
using jt::retarget::Correlations;

struct EvaluateOptions {
  std::string csv, metrics = "msdm2,fmpd";
  std::size_t samples = 0;
  bool json = false, per_object = false;
};

std::string cell(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%9.3f", v);
  return buf;
}

void print_row(const std::string& metric, const std::string& object, const Correlations& c) {
  char head[96];
  std::snprintf(head, sizeof head, "%-10s %-20s %5zu", metric.c_str(), object.c_str(), c.n);
  std::cout << head << cell(c.pearson) << cell(c.spearman) << cell(c.kendall) << "\n";
}

int run(const EvaluateOptions& o) {
  const std::vector<const MetricInfo*> chosen =
      jt::cli::parse_flag_value("--metric", [&] { return jt::metric::parse_metric_list(o.metrics); });
  const jt::retarget::Study study = jt::retarget::load_study(o.csv);

  jt::metric::MetricRequest request;
  request.surface_samples = o.samples;
  // Each row's shared work (the sampling Hausdorff and MRMS both read) outlives the metric loop.
  std::vector<jt::metric::SharedPairWork> shared(study.pairs.size());
  std::vector<jt::retarget::MetricOutcome> outcomes;
  for (const MetricInfo* info : chosen)
    outcomes.push_back(jt::retarget::evaluate_on_study(
        study, [&](const jt::retarget::StudyPair& p, std::size_t i) -> jt::retarget::PairScore {
          jt::metric::MetricRequest r = request;
          r.shared = &shared[i];
          try {
            return {info->compute(study.meshes[p.reference], study.meshes[p.test], r).value, {}};
          } catch (const jt::metric::NotApplicable& e) {
            return {0.0, e.what()};
          } catch (const std::exception& e) {
            throw std::runtime_error(std::string(info->name) + ": " + e.what());
          }
        }));
  jt::retarget::require_some_scored(study, outcomes);

  if (o.json) {
    nlohmann::json metrics = nlohmann::json::object();
    for (std::size_t k = 0; k < chosen.size(); ++k)
      metrics[chosen[k]->name] = jt::retarget::to_json(outcomes[k]);
    std::cout << nlohmann::json{{"csv", o.csv}, {"rows", study.rows}, {"metrics", metrics}}.dump() << "\n";
    return 0;
  }
  std::cout << study.rows << " rows, " << study.meshes.size()
            << " meshes; Pearson after the psychometric fit,"
            << " Spearman and Kendall (signed) against the scores\n";
  char head[96];
  std::snprintf(head, sizeof head, "%-10s %-20s %5s%9s%9s%9s", "metric", "object", "n", "pearson", "spearman",
                "kendall");
  std::cout << head << "\n";
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    const std::string& name = chosen[k]->name;
    const jt::retarget::MetricOutcome& m = outcomes[k];
    print_row(name, "(all)", m.evaluation.overall);
    if (o.per_object)
      for (const auto& [object, c] : m.evaluation.per_object) print_row(name, object, c);
    for (const auto& [reason, count] : m.reasons)
      std::cout << "  " << name << ": skipped " << count << " row" << (count == 1 ? "" : "s") << ": "
                << reason << "\n";
  }
  return 0;
}

jt::cli::RegisterCommand reg{
    "evaluate", "Correlate metrics with subjective scores from a CSV of (reference, test, score) rows",
    [](CLI::App& app) {
      auto o = std::make_shared<EvaluateOptions>();
      app.add_option("SCORES", o->csv,
                     "CSV with a header and (reference, test, score) rows; paths relative to its folder")
          ->required();
      app.add_option("--metric", o->metrics, "Comma-separated metric names, or all (see `metric --list`)")
          ->capture_default_str();
      app.add_flag("--per-object", o->per_object,
                   "Also print one row per reference object (JSON always has them)");
      app.add_option("--samples", o->samples,
                     "Hausdorff/MRMS: sample points per surface (0 = tied to the surface area)")
          ->capture_default_str();
      app.add_flag("--json", o->json, "Print one JSON object");
      return [o]() { return run(*o); };
    }};

}  // namespace
