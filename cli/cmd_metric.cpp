// jodtune metric REF TEST [--metric ...] [--direction ...] [--shading flat|phong] [--map OUT.ply]
// [--json]: MSDM2, FMPD and/or the appearance metric between two mesh files, optionally writing the
// distortion map on TEST.
#include <chrono>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "cli/command_registry.h"
#include "core/mesh_io.h"
#include "core/mesh_writers.h"
#include "metric/appearance.h"
#include "metric/distortion_colormap.h"
#include "metric/fmpd.h"
#include "metric/msdm2.h"

namespace {

struct MetricOptions {
  std::string reference, test, metrics = "msdm2", direction = "symmetric", map_path, shading = "phong";
  int lebedev_points = 50;
  bool json = false;
};

struct Selection {
  bool msdm2 = false, fmpd = false, appearance = false;
};

Selection parse_metrics(const std::string& list) {
  Selection s;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item == "msdm2")
      s.msdm2 = true;
    else if (item == "fmpd")
      s.fmpd = true;
    else if (item == "appearance")
      s.appearance = true;
    else if (item == "all")
      s.msdm2 = s.fmpd = true;
    else
      throw std::invalid_argument("--metric: unknown metric '" + item + "' (msdm2, fmpd, appearance, all)");
  }
  if (!s.msdm2 && !s.fmpd && !s.appearance) throw std::invalid_argument("--metric: no metric given");
  return s;
}

int run(const MetricOptions& o) {
  const Selection selected = parse_metrics(o.metrics);
  const auto start = std::chrono::steady_clock::now();
  const jt::Mesh reference = jt::load_mesh(o.reference).mesh;
  const jt::Mesh test = jt::load_mesh(o.test).mesh;
  const bool want_map = !o.map_path.empty();

  nlohmann::json metrics = nlohmann::json::object();
  std::vector<jt::PlyVertexProperty> map_properties;
  double msdm2_value = 0.0;
  if (selected.msdm2) {
    const auto r = jt::metric::msdm2(reference, test, want_map);
    metrics["msdm2"] = {
        {"symmetric", r.symmetric}, {"test_to_ref", r.test_to_ref}, {"ref_to_test", r.ref_to_test}};
    msdm2_value = o.direction == "test-to-ref"   ? r.test_to_ref
                  : o.direction == "ref-to-test" ? r.ref_to_test
                                                 : r.symmetric;
    if (want_map) map_properties.push_back({"msdm2", r.test_map});
  }
  if (selected.fmpd) {
    const auto r = jt::metric::fmpd(reference, test, want_map);
    metrics["fmpd"] = {{"value", r.value}};
    if (want_map) map_properties.push_back({"fmpd", r.test_map});
  }
  if (selected.appearance) {
    jt::metric::AppearanceOptions ao;
    ao.shading = jt::metric::parse_shading(o.shading);
    ao.lebedev_points = o.lebedev_points;
    const auto r = jt::metric::appearance_error(reference.geometry_only(), test.geometry_only(), ao);
    metrics["appearance"] = {{"shading", o.shading},         {"lebedev_points", o.lebedev_points},
                             {"symmetric", r.symmetric},     {"test_to_ref", r.test_to_ref},
                             {"ref_to_test", r.ref_to_test}};
  }
  if (want_map && !map_properties.empty()) {
    jt::Mesh out = test;
    // MSDM2's map colours the mesh when it was computed (it is the one the issue asks for), else FMPD's.
    out.colors = jt::metric::distortion_colors(map_properties.front().values);
    jt::save_ply(out, o.map_path, map_properties);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (o.json) {
    nlohmann::json j{
        {"reference", o.reference}, {"test", o.test}, {"metrics", metrics}, {"seconds", seconds}};
    if (want_map && !map_properties.empty()) j["map"] = o.map_path;
    std::cout << j.dump() << "\n";
    return 0;
  }
  if (selected.msdm2) {
    const auto& m = metrics["msdm2"];
    std::cout << "msdm2 (" << o.direction << "): " << msdm2_value << "\n"
              << "  test_to_ref: " << m["test_to_ref"].get<double>() << "\n"
              << "  ref_to_test: " << m["ref_to_test"].get<double>() << "\n"
              << "  symmetric:   " << m["symmetric"].get<double>() << "\n";
  }
  if (selected.fmpd) std::cout << "fmpd: " << metrics["fmpd"]["value"].get<double>() << "\n";
  if (selected.appearance) {
    const auto& m = metrics["appearance"];
    std::cout << "appearance (" << o.shading << " shading, mean squared RGB difference):\n"
              << "  test_to_ref: " << m["test_to_ref"].get<double>() << "\n"
              << "  ref_to_test: " << m["ref_to_test"].get<double>() << "\n"
              << "  symmetric:   " << m["symmetric"].get<double>() << "\n";
  }
  if (want_map && !map_properties.empty()) std::cout << "map written to " << o.map_path << "\n";
  std::cout << "seconds: " << seconds << "\n";
  return 0;
}

jt::cli::RegisterCommand reg{
    "metric", "Perceptual distance between a reference and a test mesh (MSDM2, FMPD, appearance)", [](CLI::App& app) {
      auto o = std::make_shared<MetricOptions>();
      app.add_option("REF", o->reference, "Reference mesh file")->required();
      app.add_option("TEST", o->test, "Test (distorted) mesh file")->required();
      app.add_option("--metric", o->metrics, "Comma-separated: msdm2, fmpd, appearance; all = msdm2,fmpd")
          ->capture_default_str();
      app.add_option("--shading", o->shading, "Appearance metric: flat or phong shading")
          ->check(CLI::IsMember({"flat", "phong"}))
          ->capture_default_str();
      app.add_option("--lebedev", o->lebedev_points, "Appearance metric: directions of the Lebedev rule")
          ->capture_default_str();
      app.add_option("--direction", o->direction, "MSDM2 value to print first")
          ->check(CLI::IsMember({"symmetric", "test-to-ref", "ref-to-test"}))
          ->capture_default_str();
      app.add_option("--map", o->map_path,
                     "Write TEST with its per-vertex distortion as colours (binary PLY)");
      app.add_flag("--json", o->json, "Print one JSON object");
      return [o]() { return run(*o); };
    }};

}  // namespace
