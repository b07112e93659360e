// glTF animations (glTF 2.0 §3.11 and Appendix C; see gltf_animation.h). Accessors are read through
// the bounds-checked readers of core/gltf_accessors.h, after EXT_meshopt_compression views have been
// decoded into the buffers (core/meshopt_views.h), so compressed keyframes read as plain ones.
#include "core/gltf_animation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/gltf_accessors.h"
#include "core/gltf_asset.h"
#include "core/meshopt_views.h"

namespace jt {

using nlohmann::json;

const char* animation_path_name(AnimationPath path) {
  switch (path) {
    case AnimationPath::Translation:
      return "translation";
    case AnimationPath::Rotation:
      return "rotation";
    case AnimationPath::Scale:
      return "scale";
    default:
      return "weights";
  }
}

const char* interpolation_name(Interpolation mode) {
  switch (mode) {
    case Interpolation::Step:
      return "STEP";
    case Interpolation::CubicSpline:
      return "CUBICSPLINE";
    default:
      return "LINEAR";
  }
}

Eigen::Matrix4d NodeTrs::matrix() const {
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.translate(translation);
  Eigen::Quaterniond q(rotation[3], rotation[0], rotation[1], rotation[2]);
  if (q.norm() > 0) t.rotate(q.normalized());
  t.scale(scale);
  return t.matrix();
}

namespace {

std::optional<AnimationPath> path_of(const std::string& p) {
  if (p == "translation") return AnimationPath::Translation;
  if (p == "rotation") return AnimationPath::Rotation;
  if (p == "scale") return AnimationPath::Scale;
  if (p == "weights") return AnimationPath::Weights;
  return std::nullopt;
}

// The accessor types §3.11 allows for each path's output.
bool output_type_allowed(AnimationPath path, int type, bool normalized) {
  if (type == 5126) return true;
  const bool normalized_int = normalized && (type == 5120 || type == 5121 || type == 5122 || type == 5123);
  if (path == AnimationPath::Rotation) return normalized && (type == 5120 || type == 5122);
  return path == AnimationPath::Weights && normalized_int;
}

std::vector<std::array<std::size_t, 3>> accessor_ranges(const gltf::Document& d, std::size_t a) {
  const json& acc = d.doc["accessors"][a];
  if (!acc.contains("bufferView")) return {};
  const std::size_t view = acc["bufferView"].get<std::size_t>();
  if (gltf::is_meshopt_view(d.doc["bufferViews"][view]))
    return {{view, 0, gltf::meshopt_stream(d.doc["bufferViews"][view], d.buffers).size()}};
  const std::size_t begin = acc.value("byteOffset", std::size_t(0));
  return {{view, begin, begin + d.span_bytes(a)}};
}

class AnimationReader {
 public:
  AnimationReader(const gltf::Document& d, std::size_t nodes) : d_(d), nodes_(nodes) {}

  std::vector<AssetAnimation> read() {
    std::vector<AssetAnimation> out;
    const json& animations = d_.array("animations");
    for (std::size_t a = 0; a < animations.size(); ++a) out.push_back(read_one(animations[a], a));
    return out;
  }

 private:
  AssetAnimation read_one(const json& an, std::size_t index) {
    const std::string what = "animation " + std::to_string(index);
    if (!an.is_object()) d_.fail(what + " is not an object");
    AssetAnimation out;
    if (an.contains("name") && an["name"].is_string()) out.name = an["name"].get<std::string>();
    if (!an.contains("samplers") || !an["samplers"].is_array() || an["samplers"].empty())
      d_.fail(what + " has no samplers");
    if (!an.contains("channels") || !an["channels"].is_array() || an["channels"].empty())
      d_.fail(what + " has no channels");
    const json& samplers = an["samplers"];
    std::vector<std::vector<AnimationPath>> uses(samplers.size());
    for (std::size_t c = 0; c < an["channels"].size(); ++c) {
      const json& ch = an["channels"][c];
      const std::string cwhat = what + " channel " + std::to_string(c);
      AnimationChannel channel;
      channel.sampler = d_.index(ch, "sampler", samplers.size(), cwhat);
      if (!ch.contains("target") || !ch["target"].is_object()) d_.fail(cwhat + " has no target");
      const json& target = ch["target"];
      if (!target.contains("path") || !target["path"].is_string()) d_.fail(cwhat + " target has no path");
      const std::string path = target["path"].get<std::string>();
      if (path == "pointer") {  // KHR_animation_pointer: drives a property by JSON pointer
        if (out.reason.empty()) out.reason = cwhat + " is a KHR_animation_pointer channel";
        continue;
      }
      const std::optional<AnimationPath> p = path_of(path);
      if (!p) d_.fail(cwhat + ": target path \"" + path + "\" is not one glTF defines");
      channel.path = *p;
      if (target.contains("node")) {
        channel.node = d_.index(target, "node", nodes_, cwhat + " target");
        const json& node = d_.doc["nodes"][*channel.node];
        if (*p != AnimationPath::Weights && node.contains("matrix"))
          d_.fail(cwhat + " animates node " + std::to_string(*channel.node) +
                  ", which has a matrix (glTF allows only TRS nodes to be animated)");
      }
      uses[channel.sampler].push_back(*p);
      out.channels.push_back(channel);
    }
    bool any = false;
    for (std::size_t s = 0; s < samplers.size(); ++s) {
      AnimationSampler sampler =
          read_sampler(samplers[s], what + " sampler " + std::to_string(s), uses[s], out.reason);
      if (!sampler.times.empty()) {
        out.start = any ? std::min(out.start, sampler.times.front()) : sampler.times.front();
        out.end = any ? std::max(out.end, sampler.times.back()) : sampler.times.back();
        any = true;
      }
      out.samplers.push_back(std::move(sampler));
    }
    return out;
  }

  AnimationSampler read_sampler(const json& s, const std::string& what,
                                const std::vector<AnimationPath>& uses, std::string& reason) {
    if (!s.is_object()) d_.fail(what + " is not an object");
    const std::size_t n_acc = d_.array("accessors").size();
    AnimationSampler out;
    out.input = d_.index(s, "input", n_acc, what);
    out.output = d_.index(s, "output", n_acc, what);
    if (s.contains("interpolation")) {
      if (!s["interpolation"].is_string()) d_.fail(what + ": interpolation is not a string");
      const std::string mode = s["interpolation"].get<std::string>();
      if (mode == "STEP")
        out.interpolation = Interpolation::Step;
      else if (mode == "CUBICSPLINE")
        out.interpolation = Interpolation::CubicSpline;
      else if (mode != "LINEAR")
        d_.fail(what + ": interpolation \"" + mode + "\" is not STEP, LINEAR or CUBICSPLINE");
    }
    if (!uses.empty() && std::all_of(uses.begin(), uses.end(), [&](AnimationPath p) { return p == uses[0]; }))
      out.path = uses[0];
    for (std::size_t a : {out.input, out.output})
      for (const auto& r : accessor_ranges(d_, a)) out.ranges.push_back(r);

    const json& in = d_.doc["accessors"][out.input];
    const json& acc = d_.doc["accessors"][out.output];
    if (in["type"] != "SCALAR" || in["componentType"] != 5126)
      d_.fail(what + ": input accessor " + std::to_string(out.input) + " is not a float SCALAR");
    for (std::size_t a : {out.input, out.output})
      if (d_.is_sparse(a) || !d_.has_data(a)) {
        // Valid glTF that jodtune does not read here: the animation is written back as read.
        if (reason.empty())
          reason =
              what + ": accessor " + std::to_string(a) + (d_.is_sparse(a) ? " is sparse" : " has no data");
        return out;
      }
    const std::size_t keys = in["count"].get<std::size_t>(), elements = acc["count"].get<std::size_t>();
    const std::size_t per_key = out.interpolation == Interpolation::CubicSpline ? 3 : 1;
    out.components = d_.components(out.output);
    if (out.path == AnimationPath::Weights) {
      if (out.components != 1) d_.fail(what + ": weights output is not SCALAR");
      if (elements % (keys * per_key) != 0)
        d_.fail(what + ": weights output has " + std::to_string(elements) + " values, not a multiple of " +
                std::to_string(keys * per_key));
    } else if (elements != keys * per_key) {
      d_.fail(what + ": output has " + std::to_string(elements) + " elements for " + std::to_string(keys) +
              " keys (" + interpolation_name(out.interpolation) + " needs " + std::to_string(keys * per_key) +
              ")");
    }
    if (out.path) {
      const int want = *out.path == AnimationPath::Rotation ? 4 : *out.path == AnimationPath::Weights ? 1 : 3;
      if (out.components != want)
        d_.fail(what + ": " + animation_path_name(*out.path) + " output is not " +
                (want == 4   ? "VEC4"
                 : want == 3 ? "VEC3"
                             : "SCALAR"));
      const int type = acc["componentType"].get<int>();
      if (!output_type_allowed(*out.path, type, acc.value("normalized", false)))
        d_.fail(what + ": " + animation_path_name(*out.path) + " output's component type " +
                std::to_string(type) + " is not one glTF allows for it");
    }
    if (!out.path && out.components > 4) return out;  // no channel reads it: kept as read, unevaluated
    out.times = d_.read_floats(out.input, what + " input");
    for (std::size_t k = 0; k < out.times.size(); ++k)
      if (k > 0 && !(out.times[k] > out.times[k - 1]))
        d_.fail(what + ": input times are not strictly increasing (key " + std::to_string(k) + ": " +
                std::to_string(out.times[k]) + " after " + std::to_string(out.times[k - 1]) + ")");
    out.values = d_.read_attribute(out.output, "animation output").values;
    if (out.path == AnimationPath::Weights) out.components = int(elements / (keys * per_key));
    return out;
  }

  const gltf::Document& d_;
  std::size_t nodes_;
};

// Appendix C's slerp: the shorter arc, linear (then normalized) when the quaternions nearly agree.
void slerp(const float* a, const float* b, double s, float* out) {
  double d = 0;
  for (int k = 0; k < 4; ++k) d += double(a[k]) * b[k];
  const double sign = d < 0 ? -1.0 : 1.0;
  d = std::abs(d);
  double wa = 1 - s, wb = s;
  if (d < 0.9995) {
    const double angle = std::acos(std::min(d, 1.0)), sa = std::sin(angle);
    wa = std::sin((1 - s) * angle) / sa;
    wb = std::sin(s * angle) / sa;
  }
  double q[4], len = 0;
  for (int k = 0; k < 4; ++k) {
    q[k] = wa * a[k] + wb * sign * b[k];
    len += q[k] * q[k];
  }
  len = std::sqrt(len);
  for (int k = 0; k < 4; ++k) out[k] = float(len > 0 ? q[k] / len : (k == 3 ? 1.0 : 0.0));
}

void normalize_quaternion(float* q) {
  const double len =
      std::sqrt(double(q[0]) * q[0] + double(q[1]) * q[1] + double(q[2]) * q[2] + double(q[3]) * q[3]);
  for (int k = 0; k < 4; ++k) q[k] = float(len > 0 ? q[k] / len : (k == 3 ? 1.0 : 0.0));
}

}  // namespace

std::vector<AssetAnimation> read_animations(const gltf::Document& d, std::size_t node_count) {
  return AnimationReader(d, node_count).read();
}

void sample(const AnimationSampler& s, AnimationPath path, double t, float* out) {
  const int n = s.components;
  const std::size_t keys = s.times.size();
  const bool cubic = s.interpolation == Interpolation::CubicSpline;
  // The value of key k (the middle of its three elements for a cubic spline).
  auto value = [&](std::size_t k) { return &s.values[(cubic ? 3 * k + 1 : k) * n]; };
  if (keys == 0) return;
  std::size_t k = 0;
  if (t <= s.times.front() || keys == 1) {
    std::copy(value(0), value(0) + n, out);
  } else if (t >= s.times.back()) {
    std::copy(value(keys - 1), value(keys - 1) + n, out);
  } else {
    // The key interval holding t: times[k] <= t < times[k + 1].
    k = std::size_t(std::upper_bound(s.times.begin(), s.times.end(), float(t)) - s.times.begin()) - 1;
    if (k + 1 >= keys) k = keys - 2;
    const double t0 = s.times[k], t1 = s.times[k + 1], td = t1 - t0;
    const double u = std::clamp((t - t0) / td, 0.0, 1.0);
    if (s.interpolation == Interpolation::Step) {
      std::copy(value(k), value(k) + n, out);
    } else if (cubic) {
      const float* v0 = value(k);
      const float* b0 = &s.values[(3 * k + 2) * n];    // out-tangent of key k
      const float* a1 = &s.values[(3 * (k + 1)) * n];  // in-tangent of key k + 1
      const float* v1 = value(k + 1);
      const double u2 = u * u, u3 = u2 * u;
      const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
      for (int c = 0; c < n; ++c)
        out[c] = float(h00 * v0[c] + td * h10 * b0[c] + h01 * v1[c] + td * h11 * a1[c]);
    } else if (path == AnimationPath::Rotation) {
      slerp(value(k), value(k + 1), u, out);
    } else {
      const float* v0 = value(k);
      const float* v1 = value(k + 1);
      for (int c = 0; c < n; ++c) out[c] = float((1 - u) * v0[c] + u * v1[c]);
    }
  }
  if (path == AnimationPath::Rotation) normalize_quaternion(out);
}

std::vector<NodeTrs> rest_trs(const GltfAsset& asset) {
  std::vector<NodeTrs> out(asset.nodes.size());
  if (!asset.doc.contains("nodes")) return out;
  const json& nodes = asset.doc["nodes"];
  for (std::size_t n = 0; n < out.size() && n < nodes.size(); ++n) {
    const json& node = nodes[n];
    if (node.contains("matrix")) continue;
    // The reader has checked these arrays' lengths and numbers (core/gltf_asset.cpp).
    if (node.contains("translation"))
      for (int k = 0; k < 3; ++k) out[n].translation[k] = node["translation"][k].get<double>();
    if (node.contains("rotation"))
      for (int k = 0; k < 4; ++k) out[n].rotation[k] = node["rotation"][k].get<double>();
    if (node.contains("scale"))
      for (int k = 0; k < 3; ++k) out[n].scale[k] = node["scale"][k].get<double>();
  }
  return out;
}

std::vector<Eigen::Matrix4d> animated_locals(const GltfAsset& asset, const std::vector<NodeTrs>& rest,
                                             const AssetAnimation& animation, double t) {
  std::vector<Eigen::Matrix4d> locals(asset.nodes.size());
  for (std::size_t n = 0; n < locals.size(); ++n) locals[n] = asset.nodes[n].local;
  if (!animation.reason.empty()) return locals;
  std::vector<NodeTrs> posed = rest;
  std::vector<char> moved(asset.nodes.size(), 0);
  float v[4];
  for (const AnimationChannel& c : animation.channels) {
    if (!c.node || c.path == AnimationPath::Weights || *c.node >= posed.size()) continue;
    const AnimationSampler& s = animation.samplers[c.sampler];
    if (s.times.empty() || s.components != (c.path == AnimationPath::Rotation ? 4 : 3)) continue;
    sample(s, c.path, t, v);
    NodeTrs& trs = posed[*c.node];
    if (c.path == AnimationPath::Translation) trs.translation = Eigen::Vector3d(v[0], v[1], v[2]);
    if (c.path == AnimationPath::Rotation) trs.rotation = Eigen::Vector4d(v[0], v[1], v[2], v[3]);
    if (c.path == AnimationPath::Scale) trs.scale = Eigen::Vector3d(v[0], v[1], v[2]);
    moved[*c.node] = 1;
  }
  for (std::size_t n = 0; n < locals.size(); ++n)
    if (moved[n]) locals[n] = posed[n].matrix();
  return locals;
}

std::size_t animation_bytes(const AssetAnimation& animation) {
  std::vector<std::array<std::size_t, 3>> all;
  for (const AnimationSampler& s : animation.samplers)
    all.insert(all.end(), s.ranges.begin(), s.ranges.end());
  return union_bytes(std::move(all));
}

std::size_t animation_bytes(const GltfAsset& asset) {
  std::vector<std::array<std::size_t, 3>> all;
  for (const AssetAnimation& a : asset.animations)
    for (const AnimationSampler& s : a.samplers) all.insert(all.end(), s.ranges.begin(), s.ranges.end());
  return union_bytes(std::move(all));
}

}  // namespace jt
