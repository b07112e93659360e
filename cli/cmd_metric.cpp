// jodtune metric REF TEST [--metric NAME,...|all] [--direction ...] [--shading flat|phong]
// [--samples N] [--map OUT.ply] [--json] [--list]: any metric of the catalog between two mesh files,
// optionally writing the per-vertex distortion maps on TEST. Two image files (.png, .jpg) are
// compared with ColorVideoVDP instead: `--metric cvvdp [--display NAME]`. Two meshes or glTF assets
// with `--metric cvvdp [--views N] [--visual-angle A]` are rendered (assets with their materials,
// meshes in grey; both from cameras framed on REF) and compared view by view.
#include <chrono>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "cli/command_registry.h"
#include "core/file_bytes.h"
#include "core/gltf_asset.h"
#include "core/mesh_io.h"
#include "core/mesh_writers.h"
#include "metric/catalog.h"
#include "metric/cvvdp/cvvdp.h"
#include "metric/cvvdp/image_file.h"
#include "metric/distortion_colormap.h"
#include "render/scene.h"
#include "tuner/rendered_scorer.h"

namespace {

struct MetricOptions {
  // metrics: empty means msdm2 for meshes, cvvdp for images.
  std::string reference, test, metrics, direction = "symmetric", map_path, shading = "phong";
  std::string display = "standard_fhd";
  int views = jt::render::kDefaultViews;
  double visual_angle = jt::render::ViewingCondition{}.visual_angle_deg;
  int lebedev_points = 50;
  std::size_t samples = 0;
  bool json = false, list = false;
};

using jt::metric::MetricInfo;

void print_catalog() {
  for (const MetricInfo& info : jt::metric::metric_catalog()) {
    std::cout << info.name << ": " << info.summary;
    if (*info.requirement) std::cout << " [needs " << info.requirement << "]";
    std::cout << "\n";
  }
}

struct Scored {
  const MetricInfo* info;
  jt::metric::MetricScore score;
  double seconds;
};

nlohmann::json to_json(const Scored& s) {
  nlohmann::json j{{"value", s.score.value}};
  for (const auto& [name, value] : s.score.details) j[name] = value;
  for (const auto& [name, value] : s.score.labels) j[name] = value;
  j["seconds"] = s.seconds;
  return j;
}

void print_text(const Scored& s, const std::string& direction) {
  const auto detail = [&s](const std::string& name) {
    for (const auto& [n, v] : s.score.details)
      if (n == name) return v;
    return s.score.value;
  };
  std::cout << s.info->name;
  for (const auto& [name, value] : s.score.labels) std::cout << " (" << name << " " << value << ")";
  // MSDM2 prints the chosen direction first, as `--direction` asks.
  if (std::string(s.info->name) == "msdm2" && direction != "symmetric") {
    std::cout << " (" << direction
              << "): " << detail(direction == "test-to-ref" ? "test_to_ref" : "ref_to_test") << "\n";
  } else {
    std::cout << ": " << s.score.value << "\n";
  }
  for (const auto& [name, value] : s.score.details) std::cout << "  " << name << ": " << value << "\n";
}

// Two images: ColorVideoVDP on the named display, the only image metric.
int run_images(const MetricOptions& o) {
  namespace cv = jt::metric::cvvdp;
  if (!cv::is_image_file(o.reference) || !cv::is_image_file(o.test))
    throw std::invalid_argument((cv::is_image_file(o.reference) ? o.test : o.reference) +
                                ": an image can only be compared with another image (.png, .jpg)");
  if (!o.metrics.empty() && o.metrics != "cvvdp")
    throw std::invalid_argument("--metric " + o.metrics + ": images are compared with --metric cvvdp");
  const auto start = std::chrono::steady_clock::now();
  const cv::DisplayModel display = cv::display_model(o.display);
  const cv::Image reference = cv::load_image(o.reference);
  const cv::Image test = cv::load_image(o.test);
  if (reference.width != test.width || reference.height != test.height)
    throw std::invalid_argument(o.test + ": " + std::to_string(test.width) + "x" +
                                std::to_string(test.height) + ", but " + o.reference + " is " +
                                std::to_string(reference.width) + "x" + std::to_string(reference.height));
  const cv::Result result = cv::cvvdp(reference, test, display);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (o.json) {
    const nlohmann::json j{{"reference", o.reference}, {"test", o.test},    {"metric", "cvvdp"},
                           {"display", o.display},     {"jod", result.jod}, {"seconds", seconds}};
    std::cout << j.dump() << "\n";
    return 0;
  }
  std::cout << "cvvdp: " << result.jod << " JOD (display " << o.display << ", " << display.pixels_per_degree()
            << " pixels per degree)\n";
  std::cout << "seconds: " << seconds << "\n";
  return 0;
}

bool is_asset_file(const std::string& path) {
  const std::string ext = jt::lower_extension(path);
  return ext == "glb" || ext == "gltf";
}

// Two meshes or assets, rendered: the views of REF once, TEST from REF's cameras.
int run_rendered(const MetricOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  jt::tuner::RenderedOptions ro;
  ro.viewing.display = jt::render::display_by_name(o.display);
  ro.viewing.visual_angle_deg = o.visual_angle;
  ro.views = o.views;
  std::unique_ptr<jt::tuner::RenderedScorer> scorer;
  if (is_asset_file(o.reference))
    scorer = std::make_unique<jt::tuner::RenderedScorer>(
        std::make_shared<const jt::GltfAsset>(jt::read_gltf_asset(o.reference)), ro);
  else
    scorer = std::make_unique<jt::tuner::RenderedScorer>(jt::load_mesh(o.reference).mesh, ro);
  const jt::render::Scene test = is_asset_file(o.test)
                                     ? jt::render::build_scene(jt::read_gltf_asset(o.test))
                                     : jt::render::build_scene(jt::load_mesh(o.test).mesh, o.test);
  const jt::tuner::RenderedScore score = scorer->score_scene(test);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto& cams = scorer->cameras();
  if (o.json) {
    nlohmann::json views = nlohmann::json::array();
    for (std::size_t k = 0; k < cams.size(); ++k)
      views.push_back({{"azimuth", cams[k].azimuth_deg},
                       {"elevation", cams[k].elevation_deg},
                       {"cvvdp_jod", score.view_cvvdp[k]}});
    const nlohmann::json j{{"reference", o.reference},
                           {"test", o.test},
                           {"metric", "cvvdp"},
                           {"display", o.display},
                           {"visual_angle_deg", o.visual_angle},
                           {"image_side", ro.viewing.image_side()},
                           {"views", views},
                           {"aggregate", "worst view"},
                           {"cvvdp_jod", score.cvvdp_jod},
                           {"worst_view", score.worst_view},
                           {"rendered_jod", score.jod},
                           {"warnings", test.warnings},
                           {"seconds", seconds}};
    std::cout << j.dump() << "\n";
    return 0;
  }
  for (const std::string& w : test.warnings) std::cerr << "warning: " << w << "\n";
  std::cout << "cvvdp on " << cams.size() << " rendered views (display " << o.display << ", visual angle "
            << o.visual_angle << " deg, " << ro.viewing.image_side() << " px):\n";
  for (std::size_t k = 0; k < cams.size(); ++k)
    std::cout << "  view " << k << " (azimuth " << cams[k].azimuth_deg << ", elevation "
              << cams[k].elevation_deg << "): " << score.view_cvvdp[k] << " JOD\n";
  std::cout << "cvvdp (worst view " << score.worst_view << "): " << score.cvvdp_jod << " JOD\n";
  std::cout << "rendered_jod: " << score.jod << "\n";
  std::cout << "seconds: " << seconds << "\n";
  return 0;
}

int run(const MetricOptions& o) {
  if (o.list) {
    print_catalog();
    return 0;
  }
  if (o.reference.empty() || o.test.empty()) throw std::invalid_argument("metric: REF and TEST are required");
  if (jt::metric::cvvdp::is_image_file(o.reference) || jt::metric::cvvdp::is_image_file(o.test))
    return run_images(o);
  if (o.metrics == "cvvdp") return run_rendered(o);
  const std::vector<const MetricInfo*> chosen =
      jt::metric::parse_metric_list(o.metrics.empty() ? std::string("msdm2") : o.metrics);
  const auto start = std::chrono::steady_clock::now();
  auto [loaded_reference, loaded_test] = jt::load_mesh_pair(o.reference, o.test);
  const jt::Mesh reference = std::move(loaded_reference.mesh);
  const jt::Mesh test = std::move(loaded_test.mesh);

  jt::metric::MetricRequest request;
  request.want_map = !o.map_path.empty();
  request.appearance.shading = jt::metric::parse_shading(o.shading);
  request.appearance.lebedev_points = o.lebedev_points;
  request.surface_samples = o.samples;

  jt::metric::SharedPairWork shared;
  request.shared = &shared;
  std::vector<Scored> scored;
  std::vector<std::pair<std::string, std::string>> refused;
  for (const MetricInfo* info : chosen) {
    const auto t0 = std::chrono::steady_clock::now();
    try {
      jt::metric::MetricScore score = info->compute(reference, test, request);
      scored.push_back({info, std::move(score),
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()});
    } catch (const jt::metric::NotApplicable& e) {
      refused.emplace_back(info->name, e.what());
    }
  }
  if (scored.empty()) {
    // Nothing asked for can score this pair: that is the user's error, not an empty result.
    std::string why;
    for (const auto& [name, reason] : refused) why += (why.empty() ? "" : "; ") + reason;
    throw std::invalid_argument(o.test + ": " + why);
  }

  std::vector<jt::PlyVertexProperty> map_properties;
  for (const Scored& s : scored)
    if (!s.score.test_map.empty()) map_properties.push_back({s.info->name, s.score.test_map});
  const bool map_written = request.want_map && !map_properties.empty();
  if (request.want_map && !map_written)
    throw std::invalid_argument("--map: none of the chosen metrics has a per-vertex map");
  if (map_written) {
    jt::Mesh out = test;
    // The first chosen metric with a map colours the mesh; every map is stored as a property.
    out.colors = jt::metric::distortion_colors(map_properties.front().values);
    jt::save_ply(out, o.map_path, map_properties);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (o.json) {
    nlohmann::json metrics = nlohmann::json::object();
    for (const Scored& s : scored) metrics[s.info->name] = to_json(s);
    nlohmann::json j{
        {"reference", o.reference}, {"test", o.test}, {"metrics", metrics}, {"seconds", seconds}};
    if (!refused.empty()) {
      nlohmann::json na = nlohmann::json::object();
      for (const auto& [name, reason] : refused) na[name] = reason;
      j["not_applicable"] = na;
    }
    if (map_written) j["map"] = o.map_path;
    std::cout << j.dump() << "\n";
    return 0;
  }
  for (const Scored& s : scored) print_text(s, o.direction);
  for (const auto& [name, reason] : refused) std::cout << name << ": not applicable: " << reason << "\n";
  if (map_written) std::cout << "map written to " << o.map_path << "\n";
  std::cout << "seconds: " << seconds << "\n";
  return 0;
}

jt::cli::RegisterCommand reg{
    "metric", "Distance between a reference and a test mesh (any metric of `metric --list`)",
    [](CLI::App& app) {
      auto o = std::make_shared<MetricOptions>();
      app.add_option("REF", o->reference, "Reference mesh file, or image (.png, .jpg)");
      app.add_option("TEST", o->test, "Test (distorted) mesh file, or image");
      app.add_option("--metric", o->metrics,
                     "Comma-separated metric names, or all (see --list); default msdm2 for meshes, cvvdp for "
                     "images");
      app.add_option("--display", o->display,
                     "Images: ColorVideoVDP display model (e.g. standard_fhd, standard_4k)")
          ->capture_default_str();
      app.add_option("--views", o->views,
                     "Meshes/assets with --metric cvvdp: how many of the documented views (1-14)")
          ->capture_default_str();
      app.add_option("--visual-angle", o->visual_angle,
                     "Meshes/assets with --metric cvvdp: degrees of visual angle the reference spans")
          ->capture_default_str();
      app.add_flag("--list", o->list, "List the metrics, what each needs of a pair, and exit");
      app.add_option("--shading", o->shading, "Appearance metric: flat or phong shading")
          ->check(CLI::IsMember({"flat", "phong"}))
          ->capture_default_str();
      app.add_option("--lebedev", o->lebedev_points, "Appearance metric: directions of the Lebedev rule")
          ->capture_default_str();
      app.add_option("--samples", o->samples,
                     "Hausdorff/MRMS: sample points per surface (0 = tied to the surface area)")
          ->capture_default_str();
      app.add_option("--direction", o->direction, "MSDM2 value to print first")
          ->check(CLI::IsMember({"symmetric", "test-to-ref", "ref-to-test"}))
          ->capture_default_str();
      app.add_option("--map", o->map_path,
                     "Write TEST with its per-vertex distortion maps as properties and the first as colours "
                     "(binary PLY)");
      app.add_flag("--json", o->json, "Print one JSON object");
      return [o]() { return run(*o); };
    }};

}  // namespace
