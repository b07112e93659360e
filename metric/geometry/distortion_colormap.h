// Colouring a per-vertex distortion map for viewing.
#pragma once

#include <vector>

#include "core/mesh.h"

namespace jt::metric {

// A blue -> cyan -> green -> yellow -> red ramp over [lo, hi] (values outside are clamped; NaN is
// shown grey). With lo = hi every value maps to blue.
jt::Vec3f ramp_color(double value, double lo, double hi);
// One colour per value, the ramp spanning [0, max value] so that 0 (no distortion) is always blue
// and maps of different pairs are comparable in hue order.
std::vector<jt::Vec3f> distortion_colors(const std::vector<double>& values);

}  // namespace jt::metric
