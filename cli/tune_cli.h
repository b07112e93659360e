// Options shared by `jodtune tune`, `rd`, `lod` and `tune-all`, and their conversion to the tuner's
// option structs. Header-only; the command-line program and the Python module (which parses the
// same flags) include it, and nothing below cli/ knows a flag. Defaults come from the library's
// option structs, so --help shows the values the library uses.
#pragma once

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>

#include "tuner/batch.h"
#include "tuner/candidate_grid.h"
#include "tuner/html_report.h"
#include "tuner/search.h"
#include "tuner/tune.h"
#include "tuner/tune_input.h"

namespace jt::cli {

// The option structs these fill in are the tuner's.
using namespace ::jt::tuner;

// The viewing geometry (tune, tune-all, rd, lod, render and the Python module): where the viewer
// is, on which display. Both judges read it (tuner/viewing_spec.h).
struct ViewingCli {
  std::optional<double> distance, screen_fraction, visual_angle, display_fov;
  double fov = retarget::kDefaultCameraFovDeg;
  std::string display = ViewingSpec{}.display;
  std::string distance_model = "fitted";

  // The geometry alone (render has no retargeting model, so no --distance-model).
  void add_geometry(CLI::App& app) {
    auto* d = app.add_option("--distance", distance,
                             "camera distance from the object's centre, in the mesh's units (with --fov)");
    auto* s = app.add_option("--screen-fraction", screen_fraction,
                             "object half-size (half its bounding box's largest side) over the display's "
                             "half-height");
    auto* a = app.add_option("--visual-angle", visual_angle,
                             "visual angle the bounding box's largest side subtends, degrees (default 18, "
                             "the study's close view)");
    d->excludes(s)->excludes(a);
    s->excludes(a);
    app.add_option("--fov", fov, "camera vertical field of view, degrees (spans the display's height)")
        ->capture_default_str();
    app.add_option("--display", display,
                   "display model (e.g. standard_fhd, standard_4k): pixels, size and viewing distance")
        ->capture_default_str();
    app.add_option("--display-fov", display_fov,
                   "vertical angle the whole display subtends for the viewer, degrees (default: the "
                   "display model's own; given, the viewer sits where the display spans it)");
  }
  void add(CLI::App& app) {
    add_geometry(app);
    app.add_option("--distance-model", distance_model, "fitted (per-type exponent) or paper")
        ->check(CLI::IsMember({"fitted", "paper"}))
        ->capture_default_str();
  }

  ViewingSpec spec() const {
    ViewingSpec v;
    v.fov_deg = fov;
    v.display = display;
    v.display_fov_override = display_fov;
    if (distance) {
      v.kind = ViewingSpec::Kind::Distance;
      v.distance = *distance;
    } else if (screen_fraction) {
      v.kind = ViewingSpec::Kind::ScreenFraction;
      v.screen_fraction = *screen_fraction;
    } else if (visual_angle) {
      v.kind = ViewingSpec::Kind::VisualAngle;
      v.visual_angle_deg = *visual_angle;
    }
    v.display_model();  // an unknown display or a bad display angle fails before any work
    return v;
  }

  retarget::DistanceModel model() const {
    return distance_model == "paper" ? retarget::DistanceModel::Paper : retarget::DistanceModel::Fitted;
  }
};

// "auto" or a number of bits in 1..30.
inline int parse_bits(const std::string& text, const std::string& flag) {
  int bits = 0;
  try {
    bits = parse_integer(text, flag);
  } catch (const std::runtime_error&) {
    bits = 0;
  }
  if (bits < 1 || bits > 30)
    throw std::runtime_error(flag + ": expected auto or bits in 1..30, got '" + text + "'");
  return bits;
}

// --codec (tune, tune-all, rd, lod and the Python module): which codec glTF primitives are written with.
struct CodecCli {
  std::string codec = to_string(codecs::EncodeOptions{}.codec);

  void add(CLI::App& app) {
    app.add_option("--codec", codec,
                   "glTF assets: auto (per primitive the smaller of Draco and EXT_meshopt_compression, or "
                   "its encoding as read; tune writes no file larger than the input), draco or meshopt "
                   "(forced; meshopt falls back to Draco where it cannot take a primitive). Bare meshes: "
                   "Draco")
        ->check(CLI::IsMember({"auto", "draco", "meshopt"}))
        ->capture_default_str();
  }
  codecs::CodecChoice choice() const { return codecs::parse_codec_choice(codec); }
};

// The candidate grid's options: --ratios, --qp, --metric, --container, --qn, --qt, --speed.
struct GridCli {
  std::string ratios = format_ratio_list(GridOptions{}.ratios);
  std::string qp = format_qp_list(GridOptions{}.qps);
  std::string metric;  // empty: kDefaultMetric (TuneRunCli: msdm2,fmpd under --params)
  std::string container = "glb";
  std::string qn = "auto", qt = "auto";
  double normal_error_deg = AttributeRules{}.normal_error_deg;
  int speed = codecs::EncodeOptions{}.speed;
  CodecCli codec;

  void add(CLI::App& app) {
    codec.add(app);
    app.add_option("--ratios", ratios, "QEM levels as fractions of the triangles")->capture_default_str();
    app.add_option(
           "--qp", qp,
           "Draco position bits: FIRST:LAST[:STEP] or a list (glTF assets: bits over the asset's largest "
           "bounding-box side, one grid shared by every primitive)")
        ->capture_default_str();
    app.add_option("--metric", metric,
                   "cvvdp (the rendered JOD: ColorVideoVDP on rendered views, the worst view decides), or "
                   "the geometric metrics with the shipped Geo-metric fits: msdm2, fmpd or msdm2,fmpd (the "
                   "larger |JOD| decides). Default: " +
                       to_string(kDefaultMetric));
    app.add_option("--container", container, "size that counts: glb or drc")
        ->check(CLI::IsMember({"glb", "drc"}))
        ->capture_default_str();
    app.add_option(
           "--qn", qn,
           "Draco normal bits, or auto: for glTF assets the fewest whose worst angular error is within "
           "--normal-error-deg (bare meshes: 10)")
        ->capture_default_str();
    app.add_option(
           "--qt", qt,
           "Draco texture-coordinate bits, or auto: for glTF assets the fewest keeping half a texel of the "
           "largest texture the set feeds (12 where no texture reads it; bare meshes: 12)")
        ->capture_default_str();
    app.add_option("--normal-error-deg", normal_error_deg, "worst normal error --qn auto allows, in degrees")
        ->capture_default_str();
    app.add_option("--speed", speed, "Draco encoder speed 0-10 (10 - compression level)")
        ->capture_default_str();
  }

  GridOptions options(retarget::DistanceModel model) const {
    GridOptions g;
    g.ratios = parse_ratio_list(ratios);
    g.qps = parse_qp_list(qp);
    g.metric = metric.empty() ? kDefaultMetric : parse_metric_choice(metric);
    g.container = parse_container(container);
    g.distance_model = model;
    g.attributes.normal_auto = qn == "auto";
    g.attributes.texcoord_auto = qt == "auto";
    g.attributes.normal_error_deg = normal_error_deg;
    g.attributes.finest_qp = g.qps.back();  // skin weights' bound: half the finest grid step tried
    if (!g.attributes.normal_auto) g.encode.qn = parse_bits(qn, "--qn");
    if (!g.attributes.texcoord_auto) g.encode.qt = parse_bits(qt, "--qt");
    if (!(normal_error_deg > 0.0)) throw std::runtime_error("--normal-error-deg must be > 0");
    g.encode.speed = speed;
    g.encode.codec = codec.choice();
    return g;
  }
};

// --threshold and --search, shared by tune and tune-all.
struct SearchCli {
  double threshold = SearchOptions{}.threshold;
  std::string search = to_string(SearchOptions{}.mode);

  void add(CLI::App& app) {
    app.add_option("--threshold", threshold, "JOD budget: accept JOD >= -threshold")->capture_default_str();
    app.add_option("--search", search, "smart or exhaustive")
        ->check(CLI::IsMember({"smart", "exhaustive"}))
        ->capture_default_str();
  }
  SearchOptions options() const {
    SearchOptions o;
    o.mode = parse_search_mode(search);
    o.threshold = threshold;
    return o;
  }
};

// --shading and --appearance-threshold, shared by tune, tune-all, lod and rd. The checks run when
// the command does (not in CLI11's parser), so a misuse is one stderr line and exit 1.
struct AppearanceCli {
  std::string shading;  // empty: the appearance metric is off
  std::optional<double> threshold;

  void add(CLI::App& app, const std::string& threshold_help) {
    app.add_option("--shading", shading,
                   "flat or phong: also compute the appearance metric (raw, no JOD mapping) under it");
    app.add_option("--appearance-threshold", threshold, threshold_help + " (needs --shading)");
  }
  std::optional<metric::Shading> shading_choice() const {
    if (threshold && shading.empty())
      throw std::runtime_error("--appearance-threshold needs --shading flat|phong");
    std::optional<metric::Shading> s;
    if (!shading.empty()) s = metric::parse_shading(shading);
    check_appearance_threshold(threshold, s);
    return s;
  }
};

// How the rendered JOD draws (tune, tune-all, rd, lod): --views, --render-samples (the display is
// the viewing's, ViewingCli).
struct RenderViewsCli {
  int views = render::kDefaultViews, samples = render::RenderSettings{}.samples_per_side;

  void add(CLI::App& app) {
    app.add_option("--views", views, "rendered JOD: how many of the documented views (1-14)")
        ->capture_default_str();
    app.add_option("--render-samples", samples, "rendered JOD: samples per pixel side")
        ->capture_default_str();
  }
  RenderedOptions options() const {
    const int most = static_cast<int>(render::view_directions().size());
    if (views < 1 || views > most)
      throw std::runtime_error("--views must be in 1.." + std::to_string(most) + ", got " +
                               std::to_string(views));
    RenderedOptions o;
    o.views = views;
    o.settings.samples_per_side = samples;
    return o;
  }
};

// tune's and tune-all's: the views, --check cvvdp, and --params (calibrated retargeting parameters
// from `jodtune calibrate`).
struct RenderedCli {
  RenderViewsCli views;
  std::string check, params;

  void add(CLI::App& app) {
    app.add_option("--check", check,
                   "cvvdp: also give the chosen candidate and the baselines their rendered JOD "
                   "(ColorVideoVDP on rendered views; does not change the choice; for geometric --metric)");
    views.add(app);
    app.add_option("--params", params,
                   "retargeting parameters from `jodtune calibrate` instead of the shipped table "
                   "(geometric --metric)");
  }
  bool check_rendered() const {
    if (!check.empty() && check != "cvvdp")
      throw std::runtime_error("--check " + check + ": the only check is cvvdp");
    return check == "cvvdp";
  }
  RenderedOptions options() const { return views.options(); }
  std::shared_ptr<const CalibratedParams> params_file() const {
    if (params.empty()) return nullptr;
    return std::make_shared<const CalibratedParams>(read_params_file(params));
  }
};

// What tune does to a glTF asset's images (tune, tune-all and the Python module; rd keeps them,
// lod has its own --images): --images, --image-encoders, --texture-fallback.
struct ImagesCli {
  std::string mode = to_string(ImageSearchOptions{}.mode);
  std::string encoders = format_image_encoders(ImageSearchOptions{}.encoders);
  bool fallback = false;

  void add(CLI::App& app) {
    app.add_option("--images", mode,
                   "glTF assets: auto (search smaller and re-encoded images with the geometry, judged by the "
                   "rendered JOD of the whole asset) or keep (every image byte for byte as read)")
        ->check(CLI::IsMember({"auto", "keep"}))
        ->capture_default_str();
    app.add_option("--image-encoders", encoders,
                   "formats --images auto may write: webp (EXT_texture_webp), jpeg, png, png-palette, avif "
                   "(EXT_texture_avif)")
        ->capture_default_str();
    app.add_flag("--texture-fallback", fallback,
                 "keep the original PNG/JPEG beside a WebP/AVIF choice, for viewers without the extension");
  }
  ImageSearchOptions options() const {
    ImageSearchOptions o;
    o.mode = parse_image_mode(mode);
    try {
      o.encoders = parse_image_encoders(encoders);
      if (o.mode == ImageMode::Auto) encoder_choices(o.encoders);  // AVIF unavailable fails here
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(std::string("--image-encoders: ") + e.what());
    }
    o.fallback = fallback;
    return o;
  }
};

// What tune does to a glTF asset's animations: --animations.
struct AnimationsCli {
  std::string mode = to_string(AnimationSearchOptions{}.mode);

  void add(CLI::App& app) {
    app.add_option("--animations", mode,
                   "glTF assets: auto (drop keys and quantize animation samplers along a tolerance ladder, "
                   "judged by the rendered JOD of the whole asset at chosen animation times) or keep (every "
                   "animation byte for byte as read)")
        ->check(CLI::IsMember({"auto", "keep"}))
        ->capture_default_str();
  }
  AnimationSearchOptions options() const {
    AnimationSearchOptions o;
    o.mode = parse_animation_mode(mode);
    return o;
  }
};

// Every option that shapes one tuning run (the grid, the viewing geometry, the search and the
// appearance metric), registered and converted in one place so `tune`, `tune-all` and the Python
// module accept exactly the same flags with the same checks.
struct TuneRunCli {
  SearchCli search;
  GridCli grid;
  ViewingCli viewing;
  AppearanceCli appearance;
  RenderedCli rendered;
  ImagesCli images;
  AnimationsCli animations;

  void add(CLI::App& app) {
    search.add(app);
    grid.add(app);
    viewing.add(app);
    appearance.add(app, "accept only appearance error <= X as well as the JOD budget");
    rendered.add(app);
    images.add(app);
    animations.add(app);
  }
  TuneOptions options() const {
    TuneOptions o;
    o.grid = grid.options(viewing.model());
    o.grid.params = rendered.params_file();
    // Calibrated parameters are the geometric metrics' mapping: asking for them means scoring with them.
    if (o.grid.params) {
      if (grid.metric.empty()) o.grid.metric = MetricChoice::Both;
      if (o.grid.metric == MetricChoice::Cvvdp)
        throw std::runtime_error(
            "--params: calibrated parameters map MSDM2 and FMPD; --metric cvvdp does not use them");
    }
    o.rendered = rendered.options();
    o.check_rendered = rendered.check_rendered();
    o.grid.shading = appearance.shading_choice();
    o.viewing = viewing.spec();
    o.search = search.options();
    o.search.appearance_threshold = appearance.threshold;
    o.images = images.options();
    o.animations = animations.options();
    return o;
  }
};

// --confine-uris, beside the input of every command that reads a glTF asset (tune, tune-all,
// encode, simplify, lod, the Python module and fleet).
struct InputCli {
  bool confine_uris = false;

  void add(CLI::App& app) {
    app.add_flag("--confine-uris", confine_uris,
                 "refuse a .gltf whose buffer or image URIs leave its folder (for files from elsewhere)");
  }
  UriPolicy uris() const { return UriPolicy{confine_uris}; }
  // The input's warnings (tuner/tune_input.h) on stderr, where they do not disturb --json.
  static void print_warnings(const TuneInput& input) {
    for (const std::string& w : input_warnings(input)) std::fprintf(stderr, "warning: %s\n", w.c_str());
  }
};

// What `tune-all` does to each mesh: TuneRunCli plus --best-effort, --reports-only and
// --confine-uris. The Python fleet parses its options with this too, so one of its tasks is one
// mesh of `tune-all`.
struct BatchCli {
  TuneRunCli run;
  InputCli input;
  bool reports_only = false, best_effort = false;

  void add(CLI::App& app) {
    input.add(app);
    app.add_flag("--reports-only", reports_only, "write the reports and summary.csv, not the tuned files");
    app.add_flag("--best-effort", best_effort,
                 "when nothing is within budget, write the best JOD's candidate anyway");
    run.add(app);
  }
  BatchOptions options(const std::string& out_dir, unsigned jobs) const {
    BatchOptions o;
    o.tune = run.options();
    o.out_dir = out_dir;
    o.jobs = jobs;
    o.write_files = !reports_only;
    o.best_effort = best_effort;
    o.uris = input.uris();
    return o;
  }
};

// --html needs three.js to inline: checked before the work, so a missing one fails at once.
inline void check_html_tools() {
  try {
    three_dir();
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("--html: ") + e.what());
  }
}

// A single progress line on stderr, rewritten in place; only on a terminal.
inline std::function<void(std::size_t, std::size_t)> terminal_progress(const std::string& label, bool quiet) {
  if (quiet || !::isatty(2)) return nullptr;
  return [label](std::size_t done, std::size_t total) {
    std::fprintf(stderr, "\r%s: scored %zu of %zu candidates", label.c_str(), done, total);
    std::fflush(stderr);
  };
}

}  // namespace jt::cli
