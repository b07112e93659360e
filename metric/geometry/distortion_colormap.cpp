#include "metric/geometry/distortion_colormap.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace jt::metric {

Vec3f ramp_color(double value, double lo, double hi) {
  if (std::isnan(value)) return Vec3f(0.5f, 0.5f, 0.5f);
  static const std::array<Vec3f, 5> stops = {Vec3f(0, 0, 1), Vec3f(0, 1, 1), Vec3f(0, 1, 0), Vec3f(1, 1, 0),
                                             Vec3f(1, 0, 0)};
  const double t = hi > lo ? std::clamp((value - lo) / (hi - lo), 0.0, 1.0) : 0.0;
  const double x = t * (stops.size() - 1);
  const auto i = std::min(static_cast<std::size_t>(x), stops.size() - 2);
  const float f = static_cast<float>(x - static_cast<double>(i));
  return (1.0f - f) * stops[i] + f * stops[i + 1];
}

std::vector<Vec3f> distortion_colors(const std::vector<double>& values) {
  double hi = 0.0;
  for (double v : values)
    if (std::isfinite(v)) hi = std::max(hi, v);
  std::vector<Vec3f> colors(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) colors[i] = ramp_color(values[i], 0.0, hi);
  return colors;
}

}  // namespace jt::metric
