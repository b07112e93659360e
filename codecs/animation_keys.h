// Keyframe reduction of one animation sampler under an error bound, measured on the curve a viewer
// evaluates (glTF 2.0 Appendix C: LINEAR, slerp for rotations, STEP): a key is dropped only when the
// sampler's own interpolation between the keys around it reproduces the original curve within the
// bound. The method is Lowe-style greedy curve simplification (the line-fitting family of
// Douglas & Peucker, "Algorithms for the reduction of the number of points required to represent a
// digitized line", Cartographica 10(2), 1973): from each kept key the next kept key is the farthest
// one whose span passes, found by doubling then bisecting the span, every tried span checked in full.
//
// The check covers every original key time inside the span and, for rotations, the midpoint of every
// original key interval too. For translation, scale and weights under LINEAR that is exact: the
// difference of two piecewise-linear curves whose breakpoints are the original keys is linear
// between them, so its norm peaks at a key. Slerped rotations are checked at the midpoints as well
// (their difference is not linear in time, but smooth at the scale of one key interval).
#pragma once

#include <vector>

#include "core/gltf_animation.h"

namespace jt::codecs {

// The error between two values of a path, in the path's unit: rotations the angle between the
// quaternions (radians, q and -q alike); translations the distance; scales the largest per-axis
// difference relative to the original's magnitude (at least 1e-3); weights the largest absolute
// difference. `b` is the original.
double value_error(AnimationPath path, const float* a, const float* b, int components);

struct ReducedKeys {
  std::vector<float> times, values;  // the kept keys, values as the viewer gets them (decoded)
  std::vector<std::size_t> kept;     // their indices in the original
  double max_error = 0;              // checked: the largest error found anywhere
};

// The keys of a STEP or LINEAR sampler (`original`) that reproduce its curve within `bound`, their
// values taken from `decoded` (the original's values after quantization, same layout; the
// original's own when stored as floats). A track that one key reproduces everywhere (a constant
// one) keeps that key alone. Throws std::invalid_argument for a CUBICSPLINE sampler or mismatched
// sizes.
ReducedKeys reduce_keys(const AnimationSampler& original, AnimationPath path,
                        const std::vector<float>& decoded, double bound);

// The largest error of the curve (times, values) under `original`'s interpolation against the
// original's curve, at every original key, `per_interval` evenly spaced points inside every
// original key interval, and every reduced key time: what tests and the final check measure.
double curve_error(const AnimationSampler& original, AnimationPath path, const std::vector<float>& times,
                   const std::vector<float>& values, int per_interval);

}  // namespace jt::codecs
