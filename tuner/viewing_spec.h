// The viewing geometry as the user gave it (distance + fields of view, screen fraction, or visual
// angle), kept so reports can echo it, and resolved to the visual angle the model needs.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/mesh.h"
#include "retarget/viewing.h"

namespace jt::tuner {

struct ViewingSpec {
  enum class Kind { Default, Distance, ScreenFraction, VisualAngle };
  Kind kind = Kind::Default;  // Default: the study's close view, θ = 18°, the strictest
  double distance = 0.0;      // scene units, with `me` from the mesh
  double fov_deg = retarget::kDefaultCameraFovDeg;
  double display_fov_deg = retarget::kDefaultDisplayFovDeg;
  double screen_fraction = 0.0;
  double visual_angle_deg = retarget::kReferenceAngleDeg;

  // `me` is half the largest side of the mesh's bounding box. Throws std::runtime_error on values
  // the conversion rejects.
  retarget::Viewing resolve(double me) const;
  // {"mode", the given values, "visual_angle_deg", "screen_fraction", "distance"} after resolving.
  nlohmann::json to_json(double me) const;
  // The same geometry at another camera distance (for LOD tables, which vary the distance).
  retarget::Viewing at_distance(double distance, double me) const;
};

// Half the largest side of the bounding box: the paper's `me`.
double object_half_size(const Mesh& mesh);

}  // namespace jt::tuner
