// jodtune evaluate-local REF TEST --probabilities P.txt --attribute NAME[,NAME...] [--difference
// simple,normalized] [--scale 0,1,2] [--threshold 0.25] [--roc-points N] [--json]: how well local
// distortion maps predict where observers saw artifacts (Guo et al. 2015 section 5.1): ROC curve and
// AUC of each map against vertices marked by at least `threshold` of the observers
// (retarget/study/local_evaluation.h). Flag checks and printing here.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "cli/command_registry.h"
#include "core/mesh_io.h"
#include "metric/catalog.h"
#include "metric/local/local_map_named.h"
#include "retarget/study/local_evaluation.h"

namespace {

struct EvaluateLocalOptions {
  std::string reference, test, probabilities, attributes, differences = "simple", scales = "0";
  double threshold = 0.25;
  std::size_t roc_points = 200;
  bool json = false;
};

std::vector<std::string> split_list(const std::string& list, const char* option) {
  std::vector<std::string> items;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) items.push_back(item);
  if (items.empty()) throw std::invalid_argument(std::string(option) + ": nothing given");
  return items;
}

struct Evaluated {
  std::string name, difference;
  int scale;
  jt::retarget::Roc roc;
};

int run(const EvaluateLocalOptions& o) {
  if (o.reference.empty() || o.test.empty()) throw std::invalid_argument("REF and TEST are required");
  if (o.probabilities.empty()) throw std::invalid_argument("--probabilities FILE is required");
  if (o.attributes.empty())
    throw std::invalid_argument("--attribute is required (" + jt::metric::attribute_names() +
                                ", or a metric)");
  if (!(o.threshold > 0.0 && o.threshold <= 1.0))
    throw std::invalid_argument("--threshold must be in (0, 1]");
  if (o.roc_points == 1) throw std::invalid_argument("--roc-points must be 0 (all) or at least 2");
  std::vector<std::string> names = split_list(o.attributes, "--attribute");
  if (names.size() == 1 && names.front() == "all") {
    names.clear();
    for (int i = 0; i < jt::metric::kNumLocalAttributes; ++i)
      names.push_back(jt::metric::attribute_name(static_cast<jt::metric::LocalAttribute>(i)));
  }
  for (const std::string& n : names) jt::metric::check_map_name(n);
  std::vector<jt::metric::AttributeDifference> differences;
  for (const std::string& d : split_list(o.differences, "--difference")) {
    const auto parsed = jt::metric::parse_difference(d);
    if (!parsed) throw std::invalid_argument("--difference: '" + d + "' is not simple or normalized");
    differences.push_back(*parsed);
  }
  std::vector<int> scales;
  for (const std::string& s : split_list(o.scales, "--scale")) {
    if (s != "0" && s != "1" && s != "2")
      throw std::invalid_argument("--scale: '" + s + "' is not 0, 1 or 2");
    scales.push_back(s[0] - '0');
  }

  auto [loaded_reference, loaded_test] = jt::load_mesh_pair(o.reference, o.test);
  const jt::Mesh reference = std::move(loaded_reference.mesh);
  const jt::Mesh test = std::move(loaded_test.mesh);
  const jt::retarget::MarkedVertices marked = jt::retarget::mark_distorted(
      jt::retarget::read_vertex_probabilities(o.probabilities, test.num_vertices()), o.threshold,
      o.probabilities);

  jt::metric::NamedMaps maps(reference, test);
  std::vector<Evaluated> results;
  for (const std::string& name : names) {
    const bool is_metric = !jt::metric::parse_attribute(name);
    for (const auto difference : differences) {
      // A metric's map is already a difference of its own features: only the averaging applies.
      if (is_metric && difference == jt::metric::AttributeDifference::normalized) continue;
      for (const int scale : scales) {
        results.push_back({name, is_metric ? "none" : jt::metric::difference_name(difference), scale,
                           jt::retarget::map_roc(name, maps.map(name, difference, scale), marked)});
      }
    }
  }

  if (o.json) {
    nlohmann::json list = nlohmann::json::array();
    for (const Evaluated& e : results)
      list.push_back({{"name", e.name},
                      {"difference", e.difference},
                      {"scale", e.scale},
                      {"auc", e.roc.auc},
                      {"roc", jt::retarget::roc_points_json(e.roc, o.roc_points)}});
    nlohmann::json j{{"reference", o.reference},
                     {"test", o.test},
                     {"probabilities", o.probabilities},
                     {"threshold", o.threshold},
                     {"vertices", test.num_vertices()},
                     {"positives", marked.count},
                     {"maps", list}};
    std::cout << j.dump() << "\n";
    return 0;
  }
  std::cout << marked.count << " of " << test.num_vertices()
            << " vertices marked (probability >= " << o.threshold << ")\n";
  for (const Evaluated& e : results)
    std::cout << e.name << " (" << e.difference << ", scale " << e.scale << "): AUC " << e.roc.auc << "\n";
  return 0;
}

jt::cli::RegisterCommand reg{
    "evaluate-local",
    "ROC/AUC of local distortion maps against per-vertex subjective probabilities (Guo et al. 2015)",
    [](CLI::App& app) {
      auto o = std::make_shared<EvaluateLocalOptions>();
      app.add_option("REF", o->reference, "Reference mesh file");
      app.add_option("TEST", o->test, "Test (distorted) mesh file");
      app.add_option(
          "--probabilities", o->probabilities,
          "Text file: per test-mesh vertex, one line with the fraction of observers who marked it");
      app.add_option("--attribute", o->attributes,
                     "Comma-separated maps: attributes (" + jt::metric::attribute_names() +
                         "), all (the 12 attributes), or metrics with a per-vertex map");
      app.add_option("--difference", o->differences,
                     "Comma-separated: simple, normalized (metrics' maps take simple only)")
          ->capture_default_str();
      app.add_option("--scale", o->scales, "Comma-separated averaging scales: 0, 1, 2")
          ->capture_default_str();
      app.add_option("--threshold", o->threshold,
                     "A vertex counts as distorted when its probability is >= this")
          ->capture_default_str();
      app.add_option("--roc-points", o->roc_points,
                     "At most this many ROC points per map in --json (0 = all)")
          ->capture_default_str();
      app.add_flag("--json", o->json, "Print one JSON object");
      return [o]() { return run(*o); };
    }};

}  // namespace
