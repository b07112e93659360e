// A local distortion map chosen by name: one of the 12 attributes (local_attributes.h), or any
// metric of the catalog that produces a per-vertex map, as `jodtune map` and `jodtune
// evaluate-local` take them.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/mesh.h"
#include "metric/local/local_map.h"

namespace jt::metric {

// Throws std::invalid_argument naming the valid choices when `name` is neither an attribute nor a
// catalog metric.
void check_map_name(std::string_view name);

// Keeps references to both meshes, which must outlive it.
class NamedMaps {
 public:
  NamedMaps(const jt::Mesh& reference, const jt::Mesh& test, LocalMapOptions options = {});
  ~NamedMaps();

  // The map per test vertex. Catalog metrics take their own map (MetricRequest::want_map) and only
  // the averaging: `normalized` is refused for them (their maps are already differences of their
  // own features) with std::invalid_argument, as is a metric without a map; NotApplicable passes
  // through when the metric cannot score the pair.
  std::vector<double> map(std::string_view name, AttributeDifference difference, int scale);

 private:
  const jt::Mesh& reference_;
  const jt::Mesh& test_;
  LocalMapOptions options_;
  std::unique_ptr<LocalMapper> mapper_;  // built on first use: the projection and attribute caches
  // Catalog metrics' raw maps, so asking for several scales computes the metric once.
  std::vector<std::pair<std::string, std::vector<double>>> metric_maps_;
};

}  // namespace jt::metric
