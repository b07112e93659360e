// One candidate for every animation of an asset at one tolerance: per sampler, the keys its own
// interpolation does not need dropped (codecs/animation_keys.h; a constant track keeps one key),
// then stored as floats or as EXT_meshopt_compression views (the specification's "Compressing
// animation data": rotations as int16 quaternions with the quaternion filter, translations and
// scales with the exponential filter, at the fewest bits whose rounding stays within half the
// bound, so that dropping keys has the other half). The decoded curve is checked against the
// original one at every original key and 3 points inside every key interval; a sampler whose check
// fails (or that would not shrink) is kept as read.
//
// What is kept as read, always: CUBICSPLINE samplers (their tangents are not reduced here), morph
// target weights (the renderer does not animate morph targets, so no change to them could be
// judged), samplers no channel or several paths use, channels on no node, animations with a
// KHR_animation_pointer channel or sparse accessors.
//
// The bound of each path at one tolerance (AnimationTolerance): rotations in degrees; translations
// in world units, divided by the world scale of the node's parent at rest (a local unit is that
// many world units); scales relative to the original.
#pragma once

#include <string>
#include <vector>

#include "core/gltf_animation.h"
#include "core/gltf_animation_replacement.h"
#include "core/gltf_asset.h"

namespace jt::codecs {

enum class AnimationEncoding { Float, Meshopt };
const char* animation_encoding_name(AnimationEncoding encoding);  // "float", "meshopt"

struct AnimationTolerance {
  double rotation_degrees = 0;
  double translation = 0;  // world units
  double scale = 0;        // relative
};

// The tolerance ladder, finest first: rotations from 0.05 degrees doubling over `levels` steps
// (0.05 ... 6.4 for 8), translations `size` (the asset's largest side) times the rotation in
// radians, the displacement of a point at the asset's far end when the root turns by it, and scales
// the rotation in radians (a point at distance r moves r times that).
std::vector<AnimationTolerance> animation_ladder(double size, int levels = 8);

struct SamplerOutcome {
  std::size_t keys_in = 0, keys_out = 0;
  bool replaced = false;
  int bits = 0;          // the meshopt filter's bits (0: floats)
  double bound = 0;      // in the path's unit (radians, local units, relative)
  double max_error = 0;  // the checked error of the replacement
  std::string reason;    // why it is kept (empty when replaced)
};

struct AnimationCandidate {
  AnimationTolerance tolerance;
  AnimationEncoding encoding = AnimationEncoding::Meshopt;
  // Per animation, per sampler: the replacement (times empty: kept as read) and what happened.
  std::vector<std::vector<SamplerReplacement>> samplers;
  std::vector<std::vector<SamplerOutcome>> outcomes;
  // The animations as a viewer evaluates the written file (decoded values), for rendering.
  std::vector<AssetAnimation> decoded;
  AnimationReplacements slots() const;  // the writer's view; points into `samplers`
  bool any_replaced() const;
};

AnimationCandidate animation_candidate(const GltfAsset& asset, const AnimationTolerance& tolerance,
                                       AnimationEncoding encoding);

}  // namespace jt::codecs
