// glTF animations read and evaluated: channels (a node and the property they drive), samplers (key
// times, key values, interpolation) and the node local transforms they give at a time t.
// Specification: The Khronos Group, "glTF 2.0 Specification" (2021), §3.11 (animations: channels,
// samplers, accessor types per path, strictly increasing inputs) and Appendix C (interpolation:
// STEP, LINEAR with spherical linear interpolation for rotations, CUBICSPLINE Hermite splines;
// times outside the input range clamped to the first or last key).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace jt {

struct GltfAsset;
namespace gltf {
struct Document;
}

enum class AnimationPath { Translation, Rotation, Scale, Weights };
enum class Interpolation { Step, Linear, CubicSpline };

const char* animation_path_name(AnimationPath path);  // "translation", ...
const char* interpolation_name(Interpolation mode);   // "STEP", "LINEAR", "CUBICSPLINE"

// One sampler as read. `values` holds `components` floats per element (normalized integers mapped as
// §3.11 says); CUBICSPLINE stores three elements per key: in-tangent, value, out-tangent.
struct AnimationSampler {
  std::size_t input = 0, output = 0;  // accessor indices
  Interpolation interpolation = Interpolation::Linear;
  // The path of the channels that use it (empty when none does, or when they disagree: then the
  // sampler cannot be changed and is written back as read).
  std::optional<AnimationPath> path;
  int components = 0;  // 3 translation/scale, 4 rotation, the morph target count for weights
  std::vector<float> times, values;
  // The bytes it occupies: (bufferView, first byte, end) of its input and output accessors (a
  // compressed view counted as its whole stream), as core/gltf_asset.h's union_bytes takes them.
  std::vector<std::array<std::size_t, 3>> ranges;
  std::size_t keys() const { return times.size(); }
};

struct AnimationChannel {
  std::size_t sampler = 0;
  std::optional<std::size_t> node;  // none: the channel targets nothing a viewer moves
  AnimationPath path = AnimationPath::Translation;
};

struct AssetAnimation {
  std::string name;
  std::vector<AnimationChannel> channels;
  std::vector<AnimationSampler> samplers;
  // Why this animation cannot be evaluated or changed (empty when it can): sparse or data-less
  // accessors, KHR_animation_pointer channels. Such an animation is written back as read.
  std::string reason;
  float start = 0, end = 0;  // the earliest and latest key time over its samplers
};

// A node's translation, rotation (x, y, z, w) and scale: as stored, or glTF's defaults.
struct NodeTrs {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector4d rotation = Eigen::Vector4d(0, 0, 0, 1);
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  Eigen::Matrix4d matrix() const;  // T · R · S
};

// Reads doc["animations"] (internal to core/, called by the asset reader after the nodes are
// checked). Throws MeshIoError naming the file for anything §3.11 forbids: indices that name
// nothing, an input that is not a float SCALAR accessor or whose times are not finite and strictly
// increasing, an output whose count disagrees with the input's for its interpolation, values that
// are not finite, a component type or type the path does not allow, an unknown path or
// interpolation, a node with a matrix that is animated.
std::vector<AssetAnimation> read_animations(const gltf::Document& d, std::size_t node_count);

// The sampler's value at time t (glTF 2.0 Appendix C), `components` floats into `out`: clamped to
// the first or last key outside [times.front(), times.back()]; rotations slerped (the shorter way)
// and unit length. Weights are linear in every mode but STEP.
void sample(const AnimationSampler& s, AnimationPath path, double t, float* out);

// Every node's rest TRS (a node with a matrix: identity TRS, never animated).
std::vector<NodeTrs> rest_trs(const GltfAsset& asset);

// Every node's local matrix with `animation` applied at time t over `rest` (rest_trs): the node's
// stored matrix, or T · R · S with the animated properties replaced. Morph weights do not move
// nodes and are not applied here.
std::vector<Eigen::Matrix4d> animated_locals(const GltfAsset& asset, const std::vector<NodeTrs>& rest,
                                             const AssetAnimation& animation, double t);

// The union of the bytes every evaluable and non-evaluable animation's samplers occupy.
std::size_t animation_bytes(const GltfAsset& asset);
std::size_t animation_bytes(const AssetAnimation& animation);

}  // namespace jt
