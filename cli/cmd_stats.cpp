// `jodtune stats`: Pearson, Spearman (average ranks) and Kendall tau-b between two columns of a
// CSV, per group, optionally after the psychometric or logistic fit of Lavoué & Corsini 2010.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "cli/command_registry.h"
#include "retarget/study/table_stats.h"

namespace {

struct StatsArgs {
  std::string data, x, y, fit;
  std::vector<std::string> where, by;
  bool json = false;
};

int run_stats(const StatsArgs& args) {
  namespace rt = jt::retarget;
  rt::StatsOptions o;
  o.x = args.x;
  o.y = args.y;
  o.by = args.by;
  for (const auto& w : args.where) o.where.push_back(rt::RowFilter::parse(w));
  if (args.fit == "psychometric") o.fit = rt::SigmoidKind::Psychometric;
  if (args.fit == "logistic") o.fit = rt::SigmoidKind::Logistic;
  const auto groups = rt::table_stats(rt::CsvTable::read(args.data), o);
  if (args.json) {
    nlohmann::ordered_json out, list = nlohmann::ordered_json::array();
    for (const auto& g : groups) {
      nlohmann::ordered_json by = nlohmann::ordered_json::object();
      for (const auto& [col, value] : g.key) by[col] = value;
      nlohmann::ordered_json row = {
          {"by", by}, {"n", g.n}, {"pearson", g.pearson}, {"spearman", g.spearman}, {"kendall", g.kendall}};
      if (g.fit) {
        row["pearson_fitted"] = g.pearson_fitted;
        row["fit"] = {{"kind", args.fit}, {"a", g.fit->a},   {"b", g.fit->b},
                      {"lo", g.fit->lo},  {"hi", g.fit->hi}, {"rmse", g.fit->rmse}};
      }
      list.push_back(row);
    }
    out["groups"] = list;
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  for (const auto& g : groups) {
    std::string key;
    for (const auto& [col, value] : g.key) key += (key.empty() ? "" : " ") + col + "=" + value;
    std::printf("%-40s n=%-6zu pearson=%9.6f spearman=%9.6f kendall=%9.6f",
                key.empty() ? "(all rows)" : key.c_str(), g.n, g.pearson, g.spearman, g.kendall);
    if (g.fit) std::printf(" pearson_after_%s=%9.6f", args.fit.c_str(), g.pearson_fitted);
    std::printf("\n");
  }
  return 0;
}

jt::cli::RegisterCommand reg{
    "stats", "correlations (Pearson, Spearman, Kendall tau-b) between two CSV columns, per group",
    [](CLI::App& app) {
      auto args = std::make_shared<StatsArgs>();
      app.add_option("--data", args->data, "CSV file")->required();
      app.add_option("--x", args->x, "first column (e.g. a metric)")->required();
      app.add_option("--y", args->y, "second column (e.g. JOD)")->required();
      app.add_option("--where", args->where,
                     "keep rows: COL=V1,V2 (one of) or COL!=V1,V2 (none of); repeat to AND");
      app.add_option("--by", args->by, "one group per value of this column (repeatable)");
      app.add_option("--fit", args->fit, "also report Pearson after a sigmoid fit from x to y")
          ->check(CLI::IsMember({"psychometric", "logistic"}));
      app.add_flag("--json", args->json, "print one JSON object");
      return [args]() { return run_stats(*args); };
    }};

}  // namespace
