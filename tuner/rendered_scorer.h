// The rendered JOD: a candidate judged by what the viewer sees. The reference (a glTF asset with its
// materials and textures, or a bare mesh with the renderer's default material) is rendered once from
// a fixed set of views (render/camera.h) from the tune's camera distance on a display model (the
// geometry the geometric model is told, tuner/viewing_spec.h), and the
// ColorVideoVDP reference side of every view is kept (metric/cvvdp/cvvdp.h); a candidate is rendered
// from the same cameras (framed on the ORIGINAL's bounds, so a shrunken or shifted candidate is seen
// as such) and compared view by view.
//
// Aggregate: the WORST view (lowest ColorVideoVDP JOD), not the mean. The tuner's budget is a promise
// ("no worse than -1 JOD"), and a viewer who turns the object is not shielded from a damaged side by
// the undamaged ones: a simplification that collapses one silhouette would be averaged away by the
// mean over six views. Taking the worst is also the rule the geometric side already follows (the
// larger |JOD| of MSDM2 and FMPD, of the quantization and simplification predictions decides).
//
// Scale: the tuner's JOD is 0 for an invisible change and negative for worse ones, so
// rendered_jod = cvvdp_jod - 10.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "codecs/draco_codec.h"
#include "core/gltf_asset.h"
#include "core/mesh.h"
#include "metric/cvvdp/cvvdp.h"
#include "render/renderer.h"
#include "retarget/viewing.h"
#include "tuner/viewing_spec.h"

namespace jt::tuner {

struct RenderedOptions {
  // The camera distance and field of view, and the display whose pixels the images are; the same
  // display record is ColorVideoVDP's (its viewer moved when the display's angle is given).
  render::ViewingCondition viewing;
  int views = render::kDefaultViews;  // the first `views` of render::view_directions()
  render::RenderSettings settings;
};

// `options` at the camera of `viewing` for an object of half-size `me` (the viewing the geometric
// model is told), so both judge one scene.
RenderedOptions rendered_at(RenderedOptions options, const ViewingSpec& viewing, double me);

struct RenderedScore {
  // ColorVideoVDP JOD of each view (10 = indistinguishable); NaN for a view not judged because an
  // earlier one already fell below the stopping point (RenderedStop).
  std::vector<double> view_cvvdp;
  std::size_t worst_view = 0;
  double cvvdp_jod = 10;  // the worst judged view's: when stopped early, an upper bound of the worst
  double jod = 0;         // cvvdp_jod - 10: the tuner's scale (<= 0)
  std::size_t views_judged = 0;
  bool stopped_early = false;  // some views were not judged
  double seconds = 0;          // rendering and comparing this candidate
};

// Stopping a candidate's judgement at its first view that fails by enough: the worst view decides,
// so once one view is below `below_cvvdp` no other can bring the candidate back. Views are judged
// in `order` (every view once), kViewsAtOnce at a time in parallel, so which views a stopped
// candidate was judged on depends on the order alone, not on threads or timing.
struct RenderedStop {
  static constexpr std::size_t kViewsAtOnce = 2;
  double below_cvvdp = 0;
  std::vector<std::size_t> order;
};

class RenderedScorer {
 public:
  // Throws std::invalid_argument on bad options, MeshIoError when the reference draws nothing.
  RenderedScorer(const Mesh& reference, const RenderedOptions& options);
  RenderedScorer(std::shared_ptr<const GltfAsset> asset, const RenderedOptions& options);
  ~RenderedScorer();

  // A bare mesh candidate (drawn with the default material).
  RenderedScore score_mesh(const Mesh& candidate) const;
  // A candidate of the asset: the decoded geometry of each of asset.primitives (empty for untuned
  // primitives, which are drawn as read).
  RenderedScore score_primitives(const std::vector<PrimitiveGeometry>& primitives) const;
  // Either, by what the scorer was built on: Encoded::primitives for assets, Encoded::decoded otherwise.
  RenderedScore score(const codecs::Encoded& candidate, const RenderedStop* stop = nullptr) const;
  // Any scene, seen from the reference's cameras; every view, or until `stop` says.
  RenderedScore score_scene(const render::Scene& scene, const RenderedStop* stop = nullptr) const;

  // The scene a candidate draws as, built once when it is scored from several scorers (LOD
  // tables judge one level at many distances).
  render::Scene candidate_scene(const codecs::Encoded& candidate) const;

  // The same reference (or `reference`, e.g. the previous level of detail, when given) from another
  // camera distance, with the cameras still framed on the original and the reference scene, asset
  // and materials shared, not rebuilt.
  std::unique_ptr<RenderedScorer> at_distance(double camera_distance,
                                              std::shared_ptr<const render::Scene> reference = nullptr) const;
  // The original's bounding box, which every camera is framed on.
  const render::Bounds& frame_bounds() const { return frame_bounds_; }

  bool renders_asset() const { return asset_ != nullptr; }
  const std::vector<render::Camera>& cameras() const { return cameras_; }
  const RenderedOptions& options() const { return options_; }
  double reference_seconds() const { return reference_seconds_; }

 private:
  RenderedScorer(const RenderedScorer& from, double camera_distance,
                 std::shared_ptr<const render::Scene> reference);
  void prepare();
  render::Scene primitives_scene(const std::vector<PrimitiveGeometry>& primitives) const;

  RenderedOptions options_;
  std::shared_ptr<const GltfAsset> asset_;
  std::shared_ptr<const render::MaterialSet> materials_;  // the asset's, decoded once
  std::shared_ptr<const render::Scene> reference_scene_;
  // The original's bounding box: every scorer derived from this one frames its cameras on it.
  render::Bounds frame_bounds_;
  std::vector<render::Camera> cameras_;
  std::vector<metric::cvvdp::Reference> references_;
  double reference_seconds_ = 0;
};

// 8-bit sRGB -> ColorVideoVDP's display-encoded floats in [0, 1].
metric::cvvdp::Image to_cvvdp_image(const render::RgbImage& image);

}  // namespace jt::tuner
