// `jodtune scale`: pairwise-comparison counts -> quality values (JOD or Thurstone units) by
// maximum likelihood under Thurstone Case V, with confidence intervals.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/command_registry.h"
#include "retarget/study/jod_scaling.h"

namespace {

struct ScaleArgs {
  std::string comparisons, reference, units = "jod";
  int bootstrap = 0;
  std::uint64_t seed = 1;
  double confidence = 0.95;
  bool json = false;
};

int run_scale(const ScaleArgs& args) {
  namespace rt = jt::retarget;
  rt::ScaleOptions o;
  o.reference = args.reference;
  o.units = args.units == "thurstone" ? rt::ScaleUnits::Thurstone : rt::ScaleUnits::Jod;
  o.bootstrap = args.bootstrap;
  o.seed = args.seed;
  o.confidence = args.confidence;
  const rt::Scaling s = rt::scale_comparisons(rt::read_comparisons(args.comparisons), o);
  if (args.json) {
    nlohmann::ordered_json values = nlohmann::ordered_json::object();
    for (const auto& c : s.conditions)
      values[c.name] = {{"value", c.value}, {"ci_low", c.ci_low}, {"ci_high", c.ci_high}};
    nlohmann::ordered_json out = {{"units", args.units},
                                  {"reference", s.reference},
                                  {"ci", args.bootstrap > 0 ? "bootstrap" : "fisher"},
                                  {"confidence", args.confidence},
                                  {"jod", values}};
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::printf("%-24s %10s %10s %10s   (%s units, reference %s, %.0f%% %s intervals)\n", "condition", "value",
              "ci_low", "ci_high", args.units.c_str(), s.reference.c_str(), 100 * args.confidence,
              args.bootstrap > 0 ? "bootstrap" : "Fisher-information");
  for (const auto& c : s.conditions)
    std::printf("%-24s %10.4f %10.4f %10.4f\n", c.name.c_str(), c.value, c.ci_low, c.ci_high);
  return 0;
}

jt::cli::RegisterCommand reg{
    "scale", "scale pairwise comparisons into JOD (Thurstone Case V maximum likelihood)", [](CLI::App& app) {
      auto args = std::make_shared<ScaleArgs>();
      app.add_option("--comparisons", args->comparisons, "CSV with condition_a,condition_b,a_chosen,b_chosen")
          ->required();
      app.add_option("--reference", args->reference, "condition placed at 0 (default: the first one seen)");
      app.add_option("--units", args->units,
                     "jod (1 JOD = 75% preference) or thurstone (unit difference variance)")
          ->check(CLI::IsMember({"jod", "thurstone"}));
      app.add_option("--bootstrap", args->bootstrap,
                     "bootstrap replicates for the intervals (0: Fisher information)")
          ->check(CLI::Range(0, 1000000));
      app.add_option("--seed", args->seed, "bootstrap random seed");
      app.add_option("--confidence", args->confidence, "interval coverage")->check(CLI::Range(0.5, 0.9999));
      app.add_flag("--json", args->json, "print one JSON object");
      return [args]() { return run_scale(*args); };
    }};

}  // namespace
