// Animation candidates at one tolerance (see animation_candidates.h; EXT_meshopt_compression
// specification, "Compressing animation data" and Appendix B's quaternion and exponential filters).
#include "codecs/animation_candidates.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "codecs/animation_keys.h"
#include "codecs/meshopt_primitive_codec.h"

namespace jt::codecs {

const char* animation_encoding_name(AnimationEncoding encoding) {
  return encoding == AnimationEncoding::Meshopt ? "meshopt" : "float";
}

std::vector<AnimationTolerance> animation_ladder(double size, int levels) {
  std::vector<AnimationTolerance> out;
  double degrees = 0.05;
  for (int l = 0; l < levels; ++l, degrees *= 2) {
    const double radians = degrees * M_PI / 180.0;
    out.push_back({degrees, size * radians, radians});
  }
  return out;
}

AnimationReplacements AnimationCandidate::slots() const {
  AnimationReplacements r;
  for (const auto& animation : samplers) {
    r.by_animation.emplace_back();
    for (const SamplerReplacement& s : animation)
      r.by_animation.back().push_back(s.times.empty() ? nullptr : &s);
  }
  return r;
}

bool AnimationCandidate::any_replaced() const {
  for (const auto& animation : samplers)
    for (const SamplerReplacement& s : animation)
      if (!s.times.empty()) return true;
  return false;
}

namespace {

// The values after the path's meshopt filter at `bits` and back: what a viewer decodes.
std::vector<float> filter_round_trip(const std::vector<float>& values, AnimationPath path, int bits) {
  if (path == AnimationPath::Rotation) {
    const std::size_t count = values.size() / 4;
    const std::vector<float> unit = unit_quaternions(values);
    std::vector<std::int16_t> encoded(count * 4);
    meshopt_encodeFilterQuat(encoded.data(), count, 8, bits, unit.data());
    meshopt_decodeFilterQuat(encoded.data(), count, 8);
    std::vector<float> out(values.size());
    // Normalized int16, as glTF §3.11 maps it (and as core's reader decodes it).
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = std::max(float(encoded[i]) / 32767.0f, -1.0f);
    return out;
  }
  const std::size_t count = values.size() / 3;
  std::vector<std::uint32_t> encoded(count * 3);
  meshopt_encodeFilterExp(encoded.data(), count, 12, bits, values.data());
  meshopt_decodeFilterExp(encoded.data(), count, 12);
  std::vector<float> out(values.size());
  std::memcpy(out.data(), encoded.data(), out.size() * 4);
  return out;
}

double key_error(AnimationPath path, const std::vector<float>& a, const std::vector<float>& b,
                 int components) {
  double worst = 0;
  for (std::size_t i = 0; i + components <= a.size(); i += components)
    worst = std::max(worst, value_error(path, &a[i], &b[i], components));
  return worst;
}

// The world scale of node n's parent at rest: how many world units one local unit of n's
// translation is (the largest axis, so the bound holds along every axis).
double parent_scale(const GltfAsset& asset, std::size_t n) {
  if (n >= asset.nodes.size() || !asset.nodes[n].parent) return 1.0;
  const Eigen::Matrix3d m = asset.nodes[*asset.nodes[n].parent].world.topLeftCorner<3, 3>();
  const double s = std::max({m.col(0).norm(), m.col(1).norm(), m.col(2).norm()});
  return s > 0 && std::isfinite(s) ? s : 1.0;
}

struct SamplerResult {
  SamplerReplacement replacement;
  SamplerOutcome outcome;
};

SamplerResult reduce_sampler(const GltfAsset& asset, const AssetAnimation& animation, std::size_t index,
                             const AnimationTolerance& tolerance, AnimationEncoding encoding) {
  const AnimationSampler& s = animation.samplers[index];
  SamplerResult r;
  r.outcome.keys_in = r.outcome.keys_out = s.keys();
  if (!animation.reason.empty()) return r.outcome.reason = animation.reason, r;
  if (!s.path) return r.outcome.reason = "no channel, or channels of several paths, use it", r;
  const AnimationPath path = *s.path;
  if (path == AnimationPath::Weights)
    return r.outcome.reason = "morph target weights are kept (the renderer does not animate them)", r;
  if (s.interpolation == Interpolation::CubicSpline) return r.outcome.reason = "CUBICSPLINE is kept", r;
  if (s.times.empty()) return r.outcome.reason = "no keys read", r;
  double bound =
      path == AnimationPath::Rotation ? tolerance.rotation_degrees * M_PI / 180.0 : tolerance.scale;
  if (path == AnimationPath::Translation) {
    bool on_node = false;
    for (const AnimationChannel& c : animation.channels)
      if (c.sampler == index && c.node) {
        const double local = tolerance.translation / parent_scale(asset, *c.node);
        bound = on_node ? std::min(bound, local) : local;
        on_node = true;
      }
    if (!on_node) return r.outcome.reason = "its channels target no node", r;
  }
  r.outcome.bound = bound;
  std::vector<float> decoded = s.values;
  int bits = 0;
  if (encoding == AnimationEncoding::Meshopt) {
    const bool rotation = path == AnimationPath::Rotation;
    const int lo = rotation ? 4 : 1, hi = rotation ? 16 : 24;
    for (bits = lo; bits <= hi; ++bits) {
      decoded = filter_round_trip(s.values, path, bits);
      if (key_error(path, decoded, s.values, s.components) <= 0.5 * bound) break;
    }
    bits = std::min(bits, hi);
  }
  const ReducedKeys reduced = reduce_keys(s, path, decoded, bound);
  SamplerReplacement& out = r.replacement;
  out.components = s.components;
  out.times = reduced.times;
  out.values = reduced.values;
  if (encoding == AnimationEncoding::Meshopt) {
    std::vector<float> original_kept;
    for (std::size_t k : reduced.kept)
      original_kept.insert(original_kept.end(), s.values.begin() + k * s.components,
                           s.values.begin() + (k + 1) * s.components);
    const MeshoptSampler m =
        encode_meshopt_sampler(reduced.times, original_kept, s.components, animation_path_name(path), bits);
    out.values = m.decoded_output;  // exactly what the views decode to
    out.meshopt_input = m.input;
    out.meshopt_output = m.output;
    out.output_type = m.output_type;
    out.output_normalized = m.output_normalized;
  }
  const double error = curve_error(s, path, out.times, out.values, 3);
  if (error > bound) {
    r.replacement = {};
    r.outcome.reason = "the reduced curve's check failed";
    return r;
  }
  if (encoding == AnimationEncoding::Float && reduced.kept.size() == s.keys()) {
    r.replacement = {};
    r.outcome.reason = "every key is needed";
    return r;
  }
  r.outcome.replaced = true;
  r.outcome.keys_out = out.times.size();
  r.outcome.bits = bits;
  r.outcome.max_error = error;
  return r;
}

}  // namespace

AnimationCandidate animation_candidate(const GltfAsset& asset, const AnimationTolerance& tolerance,
                                       AnimationEncoding encoding) {
  AnimationCandidate out;
  out.tolerance = tolerance;
  out.encoding = encoding;
  out.decoded = asset.animations;
  for (std::size_t a = 0; a < asset.animations.size(); ++a) {
    const AssetAnimation& animation = asset.animations[a];
    out.samplers.emplace_back();
    out.outcomes.emplace_back();
    for (std::size_t s = 0; s < animation.samplers.size(); ++s) {
      SamplerResult r = reduce_sampler(asset, animation, s, tolerance, encoding);
      out.samplers.back().push_back(std::move(r.replacement));
      out.outcomes.back().push_back(r.outcome);
    }
    // The clip lasts until its latest key: a constant track cut to its first key must not shorten
    // it, so the first such track gets a second key, at the end, with the same value.
    float end = 0;
    bool any = false;
    for (std::size_t s = 0; s < animation.samplers.size(); ++s) {
      const SamplerReplacement& r = out.samplers.back()[s];
      const std::vector<float>& times = r.times.empty() ? animation.samplers[s].times : r.times;
      if (times.empty()) continue;
      end = any ? std::max(end, times.back()) : times.back();
      any = true;
    }
    if (any && end < animation.end)
      for (std::size_t s = 0; s < animation.samplers.size(); ++s) {
        SamplerReplacement& r = out.samplers.back()[s];
        if (r.times.size() != 1) continue;
        const std::vector<float> value = r.values;
        r.times.push_back(animation.end);
        r.values.insert(r.values.end(), value.begin(), value.end());
        if (r.meshopt_input) {
          const AnimationSampler& original = animation.samplers[s];
          std::vector<float> kept_value(original.values.begin(),
                                        original.values.begin() + original.components);
          kept_value.insert(kept_value.end(), kept_value.begin(), kept_value.end());
          const MeshoptSampler m =
              encode_meshopt_sampler(r.times, kept_value, r.components, animation_path_name(*original.path),
                                     out.outcomes.back()[s].bits);
          r.values = m.decoded_output;
          r.meshopt_input = m.input;
          r.meshopt_output = m.output;
        }
        out.outcomes.back()[s].keys_out = 2;
        break;
      }
    for (std::size_t s = 0; s < animation.samplers.size(); ++s) {
      const SamplerReplacement& r = out.samplers.back()[s];
      if (r.times.empty()) continue;
      out.decoded[a].samplers[s].times = r.times;
      out.decoded[a].samplers[s].values = r.values;
    }
  }
  return out;
}

}  // namespace jt::codecs
