#include "tuner/rendered_scorer.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/seconds_since.h"

namespace jt::tuner {

namespace {
void check_options(const RenderedOptions& o) {
  const int max_views = static_cast<int>(render::view_directions().size());
  if (o.views < 1 || o.views > max_views)
    throw std::invalid_argument("rendered JOD: views must be in 1.." + std::to_string(max_views) + ", got " +
                                std::to_string(o.views));
  if (!(o.viewing.distance > 0) || !std::isfinite(o.viewing.distance))
    throw std::invalid_argument("rendered JOD: the camera distance must be positive, got " +
                                std::to_string(o.viewing.distance));
}
}  // namespace

RenderedOptions rendered_at(RenderedOptions options, const ViewingSpec& viewing, double me) {
  const double margin = options.viewing.margin;
  options.viewing = viewing.camera(me);
  options.viewing.margin = margin;
  return options;
}

metric::cvvdp::Image to_cvvdp_image(const render::RgbImage& image) {
  metric::cvvdp::Image out;
  out.width = image.width;
  out.height = image.height;
  out.rgb.resize(image.rgb.size());
  for (std::size_t i = 0; i < image.rgb.size(); ++i) out.rgb[i] = float(image.rgb[i]) / 255.0f;
  return out;
}

RenderedScorer::RenderedScorer(const Mesh& reference, const RenderedOptions& options) : options_(options) {
  check_options(options_);
  reference_scene_ = std::make_shared<const render::Scene>(render::build_scene(reference, "reference"));
  frame_bounds_ = render::drawn_bounds(*reference_scene_);
  prepare();
}

RenderedScorer::RenderedScorer(std::shared_ptr<const GltfAsset> asset, const RenderedOptions& options)
    : options_(options), asset_(std::move(asset)) {
  check_options(options_);
  materials_ = render::load_materials(*asset_);
  reference_scene_ = std::make_shared<const render::Scene>(render::build_scene(
      *asset_, [this](std::size_t i) -> const PrimitiveGeometry& { return asset_->primitives[i].geometry; },
      materials_));
  frame_bounds_ = render::drawn_bounds(*reference_scene_);
  prepare();
}

RenderedScorer::RenderedScorer(const RenderedScorer& from, double camera_distance,
                               std::shared_ptr<const render::Scene> reference)
    : options_(from.options_),
      asset_(from.asset_),
      materials_(from.materials_),
      reference_scene_(reference ? std::move(reference) : from.reference_scene_),
      frame_bounds_(from.frame_bounds_) {
  options_.viewing.distance = camera_distance;
  check_options(options_);
  prepare();
}

std::unique_ptr<RenderedScorer> RenderedScorer::at_distance(
    double camera_distance, std::shared_ptr<const render::Scene> reference) const {
  return std::unique_ptr<RenderedScorer>(new RenderedScorer(*this, camera_distance, std::move(reference)));
}

RenderedScorer::~RenderedScorer() = default;

void RenderedScorer::prepare() {
  const auto start = std::chrono::steady_clock::now();
  const render::Scene& reference = *reference_scene_;
  cameras_ = render::frame_views(frame_bounds_, options_.views, options_.viewing);
  std::vector<std::unique_ptr<metric::cvvdp::Reference>> refs(cameras_.size());
  tbb::parallel_for(std::size_t(0), cameras_.size(), [&](std::size_t k) {
    refs[k] = std::make_unique<metric::cvvdp::Reference>(
        to_cvvdp_image(render::render(reference, cameras_[k], options_.settings)), options_.viewing.display);
  });
  for (auto& r : refs) references_.push_back(std::move(*r));
  reference_seconds_ = seconds_since(start);
}

RenderedScore RenderedScorer::score_scene(const render::Scene& scene, const RenderedStop* stop) const {
  const auto start = std::chrono::steady_clock::now();
  RenderedScore s;
  const std::size_t n = cameras_.size();
  s.view_cvvdp.assign(n, std::numeric_limits<double>::quiet_NaN());
  auto judge = [&](std::size_t k) {
    s.view_cvvdp[k] =
        references_[k].compare(to_cvvdp_image(render::render(scene, cameras_[k], options_.settings))).jod;
  };
  if (!stop) {
    tbb::parallel_for(std::size_t(0), n, judge);
    s.views_judged = n;
  } else {
    if (stop->order.size() != n)
      throw std::logic_error("rendered scorer: the stopping order must list every view");
    for (std::size_t first = 0; first < n; first += RenderedStop::kViewsAtOnce) {
      const std::size_t last = std::min(n, first + RenderedStop::kViewsAtOnce);
      tbb::parallel_for(first, last, [&](std::size_t i) { judge(stop->order[i]); });
      s.views_judged = last;
      bool failed = false;
      for (std::size_t i = first; i < last; ++i)
        failed = failed || s.view_cvvdp[stop->order[i]] < stop->below_cvvdp;
      if (failed) break;
    }
    s.stopped_early = s.views_judged < n;
  }
  bool any = false;
  for (std::size_t k = 0; k < n; ++k) {
    if (std::isnan(s.view_cvvdp[k])) continue;
    if (!any || s.view_cvvdp[k] < s.view_cvvdp[s.worst_view]) s.worst_view = k;
    any = true;
  }
  s.cvvdp_jod = s.view_cvvdp[s.worst_view];
  // ColorVideoVDP can exceed 10 by rounding for identical images; the tuner's scale stops at 0.
  s.jod = std::min(0.0, s.cvvdp_jod - 10.0);
  s.seconds = seconds_since(start);
  return s;
}

RenderedScore RenderedScorer::score_mesh(const Mesh& candidate) const {
  if (asset_) throw std::logic_error("rendered scorer: built on an asset, given a bare mesh");
  return score_scene(render::build_scene(candidate, "candidate"));
}

render::Scene RenderedScorer::primitives_scene(const std::vector<PrimitiveGeometry>& primitives) const {
  if (!asset_) throw std::logic_error("rendered scorer: built on a bare mesh, given asset primitives");
  if (primitives.size() != asset_->primitives.size())
    throw std::logic_error("rendered scorer: the candidate has " + std::to_string(primitives.size()) +
                           " primitives, the asset " + std::to_string(asset_->primitives.size()));
  return render::build_scene(
      *asset_,
      [&](std::size_t i) -> const PrimitiveGeometry& {
        return asset_->primitives[i].tuned ? primitives[i] : asset_->primitives[i].geometry;
      },
      materials_);
}

RenderedScore RenderedScorer::score_primitives(const std::vector<PrimitiveGeometry>& primitives) const {
  return score_scene(primitives_scene(primitives));
}

RenderedScore RenderedScorer::score(const codecs::Encoded& candidate, const RenderedStop* stop) const {
  return score_scene(candidate_scene(candidate), stop);
}

render::Scene RenderedScorer::candidate_scene(const codecs::Encoded& candidate) const {
  return asset_ ? primitives_scene(candidate.primitives)
                : render::build_scene(candidate.decoded, "candidate");
}

}  // namespace jt::tuner
