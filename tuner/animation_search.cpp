#include "tuner/animation_search.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <stdexcept>

#include "core/gltf_skin.h"
#include "core/seconds_since.h"
#include "tuner/image_materials.h"

namespace jt::tuner {

namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::vector<Eigen::Matrix4d> posed_worlds(const GltfAsset& asset, const std::vector<NodeTrs>& rest,
                                          const AssetAnimation& animation, double t) {
  return node_world_transforms(asset, animated_locals(asset, rest, animation, t));
}

// The bytes an animation's samplers take in the written file: kept samplers' ranges (shared views
// once), replaced ones' streams or floats, each distinct replaced time list once.
std::size_t written_bytes(const AssetAnimation& animation, const std::vector<SamplerReplacement>* replaced) {
  std::vector<std::array<std::size_t, 3>> kept;
  std::map<std::pair<bool, std::vector<float>>, char> times;
  std::size_t bytes = 0;
  for (std::size_t s = 0; s < animation.samplers.size(); ++s) {
    const SamplerReplacement* r = replaced && !(*replaced)[s].times.empty() ? &(*replaced)[s] : nullptr;
    if (!r) {
      kept.insert(kept.end(), animation.samplers[s].ranges.begin(), animation.samplers[s].ranges.end());
      continue;
    }
    const bool meshopt = r->meshopt_input.has_value();
    bytes += meshopt ? r->meshopt_output->stream.size() : r->values.size() * 4;
    if (times.emplace(std::make_pair(meshopt, r->times), 0).second)
      bytes += meshopt ? r->meshopt_input->stream.size() : r->times.size() * 4;
  }
  return bytes + union_bytes(std::move(kept));
}

std::size_t keys_of(const AssetAnimation& animation) {
  std::size_t keys = 0;
  for (const AnimationSampler& s : animation.samplers) keys += s.keys();
  return keys;
}

// The reference posed at each judged time, rendered once per view; candidates are compared with it.
// The key time or key-interval midpoint of `original` at which `candidate` (the same animation,
// reduced) puts the nodes' origins farthest, in total, from where the original does: where dropping
// keys shows most.
double farthest_time(const GltfAsset& asset, const std::vector<NodeTrs>& rest, const AssetAnimation& original,
                     const AssetAnimation& candidate) {
  std::vector<double> times;
  for (const AnimationSampler& s : original.samplers)
    for (std::size_t k = 0; k < s.times.size(); ++k) {
      times.push_back(s.times[k]);
      if (k + 1 < s.times.size()) times.push_back(0.5 * (double(s.times[k]) + s.times[k + 1]));
    }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  double best = original.start, farthest = -1;
  for (double t : times) {
    const std::vector<Eigen::Matrix4d> a = posed_worlds(asset, rest, original, t);
    const std::vector<Eigen::Matrix4d> b = posed_worlds(asset, rest, candidate, t);
    double d = 0;
    for (std::size_t n = 0; n < a.size(); ++n)
      d += (a[n].topRightCorner<3, 1>() - b[n].topRightCorner<3, 1>()).norm();
    if (d > farthest) {
      farthest = d;
      best = t;
    }
  }
  return best;
}

class PoseJudge {
 public:
  PoseJudge(const RenderedScorer& scorer, const GltfAsset& asset)
      : scorer_(scorer), asset_(asset), rest_(rest_trs(asset)), materials_(render::load_materials(asset)) {}

  const std::vector<NodeTrs>& rest() const { return rest_; }

  // The worst JOD over the views at every (animation, time) of `times` of the candidate (geometry,
  // materials and the animations as decoded); stops at the first time whose worst view is below
  // `allowed`. The input posed at each time is rendered once, the first time it is judged.
  double score(const codecs::Encoded& geometry, const std::shared_ptr<const render::MaterialSet>& materials,
               const std::vector<AssetAnimation>& animations,
               const std::vector<std::pair<std::size_t, double>>& times, double allowed) {
    ++judged_;
    double worst = 0;
    const auto& cameras = scorer_.cameras();
    for (const auto& [animation, t] : times) {
      const std::vector<metric::cvvdp::Reference>& references = reference(animation, t);
      const std::vector<Eigen::Matrix4d> worlds = posed_worlds(asset_, rest_, animations[animation], t);
      const render::Scene scene = render::build_scene(
          asset_,
          [&](std::size_t i) -> const PrimitiveGeometry& {
            return asset_.primitives[i].tuned ? geometry.primitives[i] : asset_.primitives[i].geometry;
          },
          materials, &worlds);
      std::vector<double> jod(cameras.size());
      tbb::parallel_for(std::size_t(0), cameras.size(), [&](std::size_t k) {
        jod[k] = references[k]
                     .compare(to_cvvdp_image(render::render(scene, cameras[k], scorer_.options().settings)))
                     .jod -
                 10.0;
      });
      worst = std::min(worst, *std::min_element(jod.begin(), jod.end()));
      if (worst < allowed) break;
    }
    return worst;
  }
  std::size_t judged() const { return judged_; }

 private:
  const std::vector<metric::cvvdp::Reference>& reference(std::size_t animation, double t) {
    const auto key = std::make_pair(animation, t);
    auto it = references_.find(key);
    if (it != references_.end()) return it->second;
    const auto& cameras = scorer_.cameras();
    const std::vector<Eigen::Matrix4d> worlds = posed_worlds(asset_, rest_, asset_.animations[animation], t);
    const render::Scene scene = render::build_scene(
        asset_, [&](std::size_t i) -> const PrimitiveGeometry& { return asset_.primitives[i].geometry; },
        materials_, &worlds);
    std::vector<std::unique_ptr<metric::cvvdp::Reference>> refs(cameras.size());
    tbb::parallel_for(std::size_t(0), cameras.size(), [&](std::size_t k) {
      refs[k] = std::make_unique<metric::cvvdp::Reference>(
          to_cvvdp_image(render::render(scene, cameras[k], scorer_.options().settings)),
          scorer_.options().viewing.display);
    });
    std::vector<metric::cvvdp::Reference> out;
    for (auto& r : refs) out.push_back(std::move(*r));
    return references_.emplace(key, std::move(out)).first->second;
  }

  const RenderedScorer& scorer_;
  const GltfAsset& asset_;
  std::vector<NodeTrs> rest_;
  std::shared_ptr<const render::MaterialSet> materials_;
  std::map<std::pair<std::size_t, double>, std::vector<metric::cvvdp::Reference>> references_;
  std::size_t judged_ = 0;
};

}  // namespace

AnimationMode parse_animation_mode(const std::string& name) {
  if (name == "auto") return AnimationMode::Auto;
  if (name == "keep") return AnimationMode::Keep;
  throw std::invalid_argument("animation mode must be auto or keep, not '" + name + "'");
}

std::string to_string(AnimationMode mode) { return mode == AnimationMode::Auto ? "auto" : "keep"; }

AnimationReplacements AnimationSearchResult::slots() const {
  return chosen ? chosen->slots() : AnimationReplacements{};
}

std::vector<double> judged_times(const GltfAsset& asset, const AssetAnimation& animation) {
  if (!animation.reason.empty() || animation.samplers.empty()) return {};
  std::vector<double> keys;
  for (const AnimationSampler& s : animation.samplers)
    keys.insert(keys.end(), s.times.begin(), s.times.end());
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  if (keys.empty()) return {};
  const std::vector<NodeTrs> rest = rest_trs(asset);
  std::vector<double> displacement(keys.size(), 0.0);
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const std::vector<Eigen::Matrix4d> worlds = posed_worlds(asset, rest, animation, keys[k]);
    for (std::size_t n = 0; n < worlds.size(); ++n)
      displacement[k] +=
          (worlds[n].topRightCorner<3, 1>() - asset.nodes[n].world.topRightCorner<3, 1>()).norm();
  }
  std::vector<double> out = {keys.front()};
  const double gap = 0.1 * (keys.back() - keys.front());
  for (int pick = 0; pick < 2; ++pick) {
    std::optional<std::size_t> best;
    for (std::size_t k = 0; k < keys.size(); ++k) {
      bool near = false;
      for (double t : out) near = near || std::abs(keys[k] - t) < std::max(gap, 1e-9);
      if (!near && (!best || displacement[k] > displacement[*best])) best = k;
    }
    if (best) out.push_back(keys[*best]);
  }
  std::sort(out.begin(), out.end());
  return out;
}

AnimationSearchResult kept_animations(const GltfAsset& asset, const std::string& reason) {
  AnimationSearchResult out;
  for (std::size_t a = 0; a < asset.animations.size(); ++a) {
    const AssetAnimation& animation = asset.animations[a];
    AnimationOutcome o;
    o.animation = a;
    o.name = animation.name;
    o.channels = animation.channels.size();
    o.keys_in = o.keys_out = keys_of(animation);
    o.bytes_in = o.bytes_out = animation_bytes(animation);
    o.reason = animation.reason.empty() ? reason : "kept: " + animation.reason;
    out.animations.push_back(std::move(o));
  }
  out.bytes_in = out.bytes_out = animation_bytes(asset);
  out.note = reason;
  return out;
}

AnimationSearchResult search_animations(const CandidateGrid& grid, const AssetSource& source,
                                        const GridIndex& geometry, const ImageSearchResult* images,
                                        const SearchOptions& search, const AnimationSearchOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const GltfAsset& asset = source.asset();
  AnimationSearchResult out = kept_animations(asset, "");
  codecs::EncodeOptions encode = grid.options().encode;
  encode.qp = grid.options().qps[geometry.qp_index];
  const ImageReplacements image_slots = images ? images->slots() : ImageReplacements{};
  out.keep_file_bytes = out.file_bytes = source.glb_bytes(geometry.level, encode, image_slots);
  auto finish = [&](const std::string& note) {
    out.note = note;
    for (AnimationOutcome& o : out.animations)
      if (o.reason.empty()) o.reason = note;
    out.seconds = seconds_since(start);
    return out;
  };
  if (!grid.rendered_scorer() || grid.options().metric != MetricChoice::Cvvdp)
    return finish("kept: animations are judged by the rendered JOD, which this tune does not use");
  std::vector<std::vector<double>> times(asset.animations.size());
  bool any = false;
  for (std::size_t a = 0; a < asset.animations.size(); ++a) {
    times[a] = judged_times(asset, asset.animations[a]);
    out.animations[a].judged_times = times[a];
    any = any || !times[a].empty();
  }
  if (!any) return finish("kept: no animation can be evaluated");

  const RenderedScorer& scorer = *grid.rendered_scorer();
  PoseJudge judge(scorer, asset);
  std::vector<std::pair<std::size_t, double>> fixed_times;
  for (std::size_t a = 0; a < times.size(); ++a)
    for (double t : times[a]) fixed_times.emplace_back(a, t);
  ImageMaterials materials(render::load_materials(asset), asset.name);
  std::vector<ImageMaterials::Swap> swaps;
  if (images)
    for (std::size_t i = 0; i < images->replacements.size(); ++i)
      if (!images->replacements[i].bytes.empty())
        swaps.push_back({i, "chosen", &images->replacements[i].bytes});
  const std::shared_ptr<const render::MaterialSet> drawn = materials.with(swaps);
  const codecs::Encoded& encoded = grid.encoded(geometry);
  const double allowed = -search.threshold;

  out.keep_rendered_jod = judge.score(encoded, drawn, asset.animations, fixed_times, allowed);
  if (*out.keep_rendered_jod < allowed) {
    out.judged = judge.judged();
    return finish("kept: the chosen geometry and images with the animations as read are at JOD " +
                  fixed(*out.keep_rendered_jod, 3) + " at the judged times, below the budget");
  }

  // The asset's size: the largest side of its bounding box at rest, what the translation bound scales.
  const render::Bounds& bounds = scorer.frame_bounds();
  const double size = (bounds.hi - bounds.lo).maxCoeff();
  const std::vector<codecs::AnimationTolerance> ladder = codecs::animation_ladder(size, options.levels);
  std::map<std::size_t, codecs::AnimationCandidate> built;
  std::map<std::size_t, double> jods;
  auto candidate = [&](std::size_t level) -> const codecs::AnimationCandidate& {
    auto it = built.find(level);
    if (it == built.end())
      it = built.emplace(level, codecs::animation_candidate(asset, ladder[level], options.encoding)).first;
    return it->second;
  };
  // Each candidate is judged at the fixed times and, per animation, where its own pose strays
  // farthest from the input's.
  std::map<std::size_t, std::vector<std::pair<std::size_t, double>>> times_of;
  auto passes = [&](std::size_t level) {
    std::vector<std::pair<std::size_t, double>> at = fixed_times;
    for (std::size_t a = 0; a < times.size(); ++a)
      if (!times[a].empty())
        at.emplace_back(a,
                        farthest_time(asset, judge.rest(), asset.animations[a], candidate(level).decoded[a]));
    times_of[level] = at;
    const double jod = judge.score(encoded, drawn, candidate(level).decoded, at, allowed);
    jods[level] = jod;
    return jod >= allowed;
  };
  // The coarsest passing level: lo passes (-1: the animations as read), hi fails (size: none yet).
  long lo = -1, hi = long(ladder.size());
  while (hi - lo > 1) {
    const long mid = lo + (hi - lo) / 2;
    if (passes(std::size_t(mid)))
      lo = mid;
    else
      hi = mid;
  }
  out.judged = judge.judged();
  if (lo < 0)
    return finish("kept: even the finest tolerance (" + fixed(ladder[0].rotation_degrees, 2) +
                  " degrees) took the asset below the budget at a judged time");
  const codecs::AnimationCandidate& best = candidate(std::size_t(lo));
  const std::size_t bytes = source.glb_bytes(geometry.level, encode, image_slots, best.slots());
  if (!best.any_replaced() || bytes >= out.keep_file_bytes)
    return finish("kept: tolerance " + fixed(best.tolerance.rotation_degrees, 2) +
                  " degrees passed but does not make the file smaller");
  out.chosen = best;
  for (const auto& [a, t] : times_of[std::size_t(lo)])
    if (std::find(out.animations[a].judged_times.begin(), out.animations[a].judged_times.end(), t) ==
        out.animations[a].judged_times.end())
      out.animations[a].judged_times.push_back(t);
  out.file_bytes = bytes;
  out.rendered_jod = jods[std::size_t(lo)];
  out.bytes_out = 0;
  std::vector<std::array<std::size_t, 3>> untouched;
  for (std::size_t a = 0; a < asset.animations.size(); ++a) {
    const AssetAnimation& animation = asset.animations[a];
    AnimationOutcome& o = out.animations[a];
    o.keys_out = 0;
    bool replaced = false;
    for (std::size_t s = 0; s < animation.samplers.size(); ++s) {
      o.keys_out += out.chosen->outcomes[a][s].keys_out;
      replaced = replaced || out.chosen->outcomes[a][s].replaced;
    }
    o.bytes_out = written_bytes(animation, &out.chosen->samplers[a]);
    out.bytes_out += o.bytes_out;
    if (!replaced) {
      o.keys_out = o.keys_in;
      o.reason = animation.reason.empty() ? "kept: no sampler could be reduced or compressed" : o.reason;
      continue;
    }
    o.tolerance_degrees = best.tolerance.rotation_degrees;
    o.encoding = codecs::animation_encoding_name(best.encoding);
    o.reason = "the coarsest of " + std::to_string(ladder.size()) + " tolerances (" +
               fixed(ladder.front().rotation_degrees, 2) + " to " + fixed(ladder.back().rotation_degrees, 2) +
               " degrees) keeping the whole asset at JOD >= " + fixed(allowed, 2) +
               " at every judged time, found by bisection";
  }
  char note[256];
  std::snprintf(
      note, sizeof note,
      "tolerance %.2f degrees (translation %.3g world units, scale %.3g): rendered JOD %.3f at the judged "
      "times (%.3f with the animations as read)",
      best.tolerance.rotation_degrees, best.tolerance.translation, best.tolerance.scale, *out.rendered_jod,
      *out.keep_rendered_jod);
  out.note = note;
  out.seconds = seconds_since(start);
  return out;
}

}  // namespace jt::tuner
