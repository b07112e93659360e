#include "tuner/viewing_spec.h"

#include <stdexcept>

namespace jt::tuner {

namespace {
const char* kind_name(ViewingSpec::Kind kind) {
  switch (kind) {
    case ViewingSpec::Kind::Distance:
      return "distance";
    case ViewingSpec::Kind::ScreenFraction:
      return "screen_fraction";
    case ViewingSpec::Kind::VisualAngle:
      return "visual_angle";
    case ViewingSpec::Kind::Default:
      break;
  }
  return "default";
}
}  // namespace

double object_half_size(const Mesh& mesh) { return 0.5 * mesh.bbox().largest_side(); }

retarget::Viewing ViewingSpec::resolve(double me) const {
  try {
    switch (kind) {
      case Kind::Distance:
        return retarget::Viewing::from_distance(distance, me, fov_deg, display_fov_deg);
      case Kind::ScreenFraction:
        return retarget::Viewing::from_screen_fraction(screen_fraction, display_fov_deg);
      case Kind::VisualAngle:
        return retarget::Viewing::from_visual_angle(visual_angle_deg);
      case Kind::Default:
        break;
    }
    return retarget::Viewing::from_visual_angle(retarget::kReferenceAngleDeg);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("viewing geometry: ") + e.what());
  }
}

retarget::Viewing ViewingSpec::at_distance(double d, double me) const {
  return retarget::Viewing::from_distance(d, me, fov_deg, display_fov_deg);
}

nlohmann::json ViewingSpec::to_json(double me) const {
  const retarget::Viewing v = resolve(me);
  nlohmann::json j;
  j["mode"] = kind_name(kind);
  j["visual_angle_deg"] = v.visual_angle_deg;
  j["screen_fraction"] = v.screen_fraction(display_fov_deg);
  j["distance"] = kind == Kind::Distance ? distance : v.distance(me, fov_deg, display_fov_deg);
  j["fov_deg"] = fov_deg;
  j["display_fov_deg"] = display_fov_deg;
  j["me"] = me;
  return j;
}

}  // namespace jt::tuner
