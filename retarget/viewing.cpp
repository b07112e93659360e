#include "retarget/viewing.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace jt::retarget {

namespace {

constexpr double kDegToRad = M_PI / 180.0;

void check_angle(double deg, const char* what) {
  if (!(deg > 0 && deg < 180))
    throw std::invalid_argument(std::string(what) + " must be in (0, 180) degrees, got " +
                                std::to_string(deg));
}

}  // namespace

Viewing Viewing::from_distance(double distance, double me, double fov_deg, double display_fov_deg) {
  if (!(distance > 0) || !std::isfinite(distance))
    throw std::invalid_argument("viewing distance must be positive, got " + std::to_string(distance));
  if (!(me > 0) || !std::isfinite(me))
    throw std::invalid_argument("object half-size (me) must be positive, got " + std::to_string(me));
  check_angle(fov_deg, "camera field of view");
  const double s = (me / distance) / std::tan(0.5 * fov_deg * kDegToRad);
  return from_screen_fraction(s, display_fov_deg);
}

Viewing Viewing::from_screen_fraction(double s, double display_fov_deg) {
  if (!(s >= 0) || !std::isfinite(s))
    throw std::invalid_argument("screen fraction must be finite and >= 0, got " + std::to_string(s));
  check_angle(display_fov_deg, "display field of view");
  return from_visual_angle(2.0 * std::atan(s * std::tan(0.5 * display_fov_deg * kDegToRad)) / kDegToRad);
}

Viewing Viewing::from_visual_angle(double deg) {
  if (!(deg >= 0 && deg < 180))
    throw std::invalid_argument("visual angle must be in [0, 180) degrees, got " + std::to_string(deg));
  Viewing v;
  v.visual_angle_deg = deg;
  return v;
}

double Viewing::screen_fraction(double display_fov_deg) const {
  check_angle(display_fov_deg, "display field of view");
  return std::tan(0.5 * visual_angle_deg * kDegToRad) / std::tan(0.5 * display_fov_deg * kDegToRad);
}

double Viewing::distance(double me, double fov_deg, double display_fov_deg) const {
  check_angle(fov_deg, "camera field of view");
  const double s = screen_fraction(display_fov_deg);
  if (!(s > 0)) return std::numeric_limits<double>::infinity();
  return me / (s * std::tan(0.5 * fov_deg * kDegToRad));
}

}  // namespace jt::retarget
