#include "metric/local/local_map_named.h"

#include <stdexcept>
#include <string>

#include "metric/catalog.h"

namespace jt::metric {

void check_map_name(std::string_view name) {
  if (parse_attribute(name) || find_metric(name)) return;
  throw std::invalid_argument("unknown map '" + std::string(name) + "': an attribute (" + attribute_names() +
                              ") or a metric that has a per-vertex map (hausdorff, msdm, msdm2, fmpd)");
}

NamedMaps::NamedMaps(const Mesh& reference, const Mesh& test, LocalMapOptions options)
    : reference_(reference), test_(test), options_(options) {}

NamedMaps::~NamedMaps() = default;

std::vector<double> NamedMaps::map(std::string_view name, AttributeDifference difference, int scale) {
  check_map_name(name);
  averaging_radius(scale, 1.0);  // a bad scale fails before any work
  if (!mapper_) mapper_ = std::make_unique<LocalMapper>(reference_, test_, options_);
  if (const auto attribute = parse_attribute(name))
    return mapper_->attribute_map(*attribute, difference, scale);

  const MetricInfo* info = find_metric(name);
  if (difference == AttributeDifference::normalized)
    throw std::invalid_argument(std::string(name) + ": the normalized difference applies to attributes only");
  for (const auto& [cached, values] : metric_maps_)
    if (cached == name) return mapper_->average(values, scale);
  MetricRequest request;
  request.want_map = true;
  MetricScore score = info->compute(reference_, test_, request);
  if (score.test_map.empty())
    throw std::invalid_argument(std::string(name) +
                                " has no per-vertex map (choose an attribute or a metric with one)");
  metric_maps_.emplace_back(std::string(name), std::move(score.test_map));
  return mapper_->average(metric_maps_.back().second, scale);
}

}  // namespace jt::metric
