// Every metric `jodtune metric --metric NAME` and `jodtune evaluate` can compute, looked up by name,
// with what each needs of a pair. A metric that cannot score a pair (say it needs the same
// connectivity and the test mesh was simplified) throws NotApplicable with the reason instead of
// returning a meaningless number.
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/mesh.h"
#include "metric/appearance/appearance.h"
#include "metric/classic/hausdorff.h"

namespace jt::metric {

class NotApplicable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Work that several metrics of one pair have in common, done by the first that needs it: Hausdorff
// and MRMS sample the same surfaces. A caller scoring several metrics on one pair points every
// request at one of these (one per pair; not for concurrent use).
struct SharedPairWork {
  std::optional<SurfaceDistanceResult> surface_distance;
  bool surface_distance_has_max = false;  // refined maximum and test map (as Hausdorff asks) included
};

// Settings some metrics take; each metric ignores the ones that are not its own.
struct MetricRequest {
  bool want_map = false;             // fill MetricScore::test_map when the metric has a per-vertex map
  AppearanceOptions appearance;      // shading model and Lebedev rule of the appearance metric
  std::size_t surface_samples = 0;   // Hausdorff/MRMS samples per surface; 0 = tied to the area
  SharedPairWork* shared = nullptr;  // this pair's shared work, when several metrics score it
};

struct MetricScore {
  double value = 0.0;  // the headline score (the symmetric one where a metric has directions)
  std::vector<std::pair<std::string, double>> details;      // further named numbers
  std::vector<std::pair<std::string, std::string>> labels;  // named settings worth reporting
  std::vector<double> test_map;  // per test vertex, when asked and the metric has a map
};

using MetricFunction = MetricScore (*)(const Mesh& reference, const Mesh& test, const MetricRequest&);

struct MetricInfo {
  const char* name;         // the --metric name and JSON key
  const char* summary;      // one line for --help and `jodtune metric --list`
  const char* requirement;  // what the pair must satisfy, e.g. "same connectivity"; "" if nothing
  MetricFunction compute;
};

// In the order reports list them.
const std::vector<MetricInfo>& metric_catalog();
// nullptr when no metric has that name.
const MetricInfo* find_metric(std::string_view name);
// The names, comma-separated, for error messages and help.
std::string metric_names();
// "msdm2,fmpd" or "all" (every metric, in catalog order) to the metrics, each once; throws
// std::invalid_argument naming an unknown metric, an empty list, or DAME (see catalog.cpp).
std::vector<const MetricInfo*> parse_metric_list(const std::string& list);

// Whether two meshes share vertex count and face list (the vertex-to-vertex metrics' requirement).
bool same_connectivity(const Mesh& reference, const Mesh& test);
// Throws NotApplicable naming `metric` unless same_connectivity() holds.
void require_same_connectivity(const Mesh& reference, const Mesh& test, const char* metric);

}  // namespace jt::metric
