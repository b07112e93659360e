// jodtune map REF TEST --attribute NAME [--difference simple|normalized] [--scale 0|1|2]
// --out MAP.ply [--json]: one local distortion map (Guo et al. 2015) on TEST's vertices, written as
// a PLY vertex property with a colour ramp.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "cli/command_registry.h"
#include "core/mesh_io.h"
#include "core/mesh_writers.h"
#include "metric/geometry/distortion_colormap.h"
#include "metric/local/local_map_named.h"

namespace {

struct MapOptions {
  std::string reference, test, attribute, difference = "simple", out;
  int scale = 0;
  double curvature_radius = jt::metric::LocalAttributeOptions{}.curvature_radius;
  bool json = false;
};

int run(const MapOptions& o) {
  if (o.reference.empty() || o.test.empty()) throw std::invalid_argument("REF and TEST are required");
  if (o.attribute.empty())
    throw std::invalid_argument("--attribute is required (" + jt::metric::attribute_names() + ")");
  if (o.out.empty()) throw std::invalid_argument("--out MAP.ply is required");
  jt::metric::check_map_name(o.attribute);
  const auto difference = jt::metric::parse_difference(o.difference);
  if (!difference) throw std::invalid_argument("--difference must be simple or normalized");
  jt::metric::averaging_radius(o.scale, 1.0);
  if (!(o.curvature_radius > 0.0) || !std::isfinite(o.curvature_radius))
    throw std::invalid_argument("--curvature-radius must be a positive fraction of R");
  const auto start = std::chrono::steady_clock::now();
  auto [loaded_reference, loaded_test] = jt::load_mesh_pair(o.reference, o.test);
  const jt::Mesh reference = std::move(loaded_reference.mesh);
  const jt::Mesh test = std::move(loaded_test.mesh);

  jt::metric::LocalMapOptions options;
  options.attributes.curvature_radius = o.curvature_radius;
  jt::metric::NamedMaps maps(reference, test, options);
  std::vector<double> values = maps.map(o.attribute, *difference, o.scale);

  double lo = 0.0, hi = 0.0, sum = 0.0;
  std::size_t finite = 0;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    lo = finite ? std::min(lo, v) : v;
    hi = finite ? std::max(hi, v) : v;
    sum += v;
    ++finite;
  }
  const double mean = finite ? sum / static_cast<double>(finite) : 0.0;

  jt::Mesh out = test;
  out.colors = jt::metric::distortion_colors(values);
  jt::save_ply(out, o.out, {{o.attribute, std::move(values)}});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (o.json) {
    nlohmann::json j{{"reference", o.reference},
                     {"test", o.test},
                     {"attribute", o.attribute},
                     {"difference", o.difference},
                     {"scale", o.scale},
                     {"vertices", test.num_vertices()},
                     {"min", lo},
                     {"max", hi},
                     {"mean", mean},
                     {"out", o.out},
                     {"seconds", seconds}};
    std::cout << j.dump() << "\n";
    return 0;
  }
  std::cout << o.attribute << " (" << o.difference << ", scale " << o.scale << ") on " << test.num_vertices()
            << " vertices: min " << lo << ", max " << hi << ", mean " << mean << "\n"
            << "map written to " << o.out << "\n"
            << "seconds: " << seconds << "\n";
  return 0;
}

jt::cli::RegisterCommand reg{
    "map", "Per-vertex distortion map of TEST against REF (an attribute difference or a metric's map)",
    [](CLI::App& app) {
      auto o = std::make_shared<MapOptions>();
      app.add_option("REF", o->reference, "Reference mesh file");
      app.add_option("TEST", o->test, "Test (distorted) mesh file");
      app.add_option("--attribute", o->attribute,
                     "Attribute: " + jt::metric::attribute_names() +
                         "; or a metric with a per-vertex map (see `metric --list`)");
      app.add_option("--difference", o->difference,
                     "Attribute difference: simple (eq. 1) or normalized (eq. 2)")
          ->capture_default_str();
      app.add_option("--scale", o->scale, "Gaussian averaging: 0 none, 1 radius 0.012 R, 2 radius 0.036 R")
          ->capture_default_str();
      app.add_option("--curvature-radius", o->curvature_radius,
                     "Curvature tensor sphere radius as a fraction of R (the reference's largest side)")
          ->capture_default_str();
      app.add_option("--out", o->out, "Output PLY: TEST with the map as a vertex property and colours");
      app.add_flag("--json", o->json, "Print one JSON object");
      return [o]() { return run(*o); };
    }};

}  // namespace
