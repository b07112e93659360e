// New keyframes for some animation samplers, for the writer (core/gltf_writer.h): each replaced
// sampler gets a new input accessor (float times, min/max given, identical time lists shared) and a
// new output accessor, stored as plain floats or as EXT_meshopt_compression views (its
// "Compressing animation data": times unfiltered, rotations int16 with the quaternion filter,
// translations and scales with the exponential filter). Every other sampler, channel and
// animation passes through as read.
// Specification: glTF 2.0 §3.11 (animation samplers: input min/max required; rotation outputs may be
// normalized shorts), EXT_meshopt_compression.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "core/meshopt_views.h"
#include "core/primitive_geometry.h"

namespace jt {

struct SamplerReplacement {
  std::vector<float> times;
  // What the output decodes to, `components` floats per key (for the accessor's count and as the
  // plain FLOAT data when no meshopt views are given).
  std::vector<float> values;
  int components = 0;
  // EXT_meshopt_compression: both views set, the output's accessor type as given.
  std::optional<MeshoptView> meshopt_input, meshopt_output;
  ComponentType output_type = ComponentType::Float;
  bool output_normalized = false;
};

// by_animation[a][s] replaces sampler s of animation a (nullptr, or a missing entry, keeps it).
struct AnimationReplacements {
  std::vector<std::vector<const SamplerReplacement*>> by_animation;
  const SamplerReplacement* find(std::size_t animation, std::size_t sampler) const {
    if (animation >= by_animation.size() || sampler >= by_animation[animation].size()) return nullptr;
    return by_animation[animation][sampler];
  }
};

}  // namespace jt
