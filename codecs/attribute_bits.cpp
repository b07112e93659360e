#include "codecs/attribute_bits.h"

#include <draco/compression/attributes/normal_compression_utils.h>

#include <algorithm>
#include <cmath>

#include "codecs/attribute_round_trip.h"

namespace jt::codecs {

int texcoord_bits_for(double uv_range, double texels) {
  const double steps = uv_range * texels;
  for (int b = 1; b < 30; ++b)
    if (std::ldexp(1.0, b) - 1.0 >= steps) return b;
  return 30;
}

double texcoord_error_texels(double uv_range, double texels, int bits) {
  return uv_range * texels / (std::ldexp(1.0, bits) - 1.0) / 2.0;
}

double uv_range(const VertexAttribute& t) {
  if (t.count() == 0 || t.components < 2) return 0.0;
  float lo[2] = {t.at(0)[0], t.at(0)[1]}, hi[2] = {lo[0], lo[1]};
  for (std::size_t i = 1; i < t.count(); ++i)
    for (int k = 0; k < 2; ++k) {
      lo[k] = std::min(lo[k], t.at(i)[k]);
      hi[k] = std::max(hi[k], t.at(i)[k]);
    }
  return std::max(double(hi[0]) - lo[0], double(hi[1]) - lo[1]);
}

double octahedral_error_deg(const VertexAttribute& normals, int bits) {
  draco::OctahedronToolBox box;
  if (!box.SetQuantizationBits(bits)) return 180.0;
  double worst_cos = 1.0;
  for (std::size_t i = 0; i < normals.count(); ++i) {
    const float* n = normals.at(i);
    const double len = std::sqrt(double(n[0]) * n[0] + double(n[1]) * n[1] + double(n[2]) * n[2]);
    if (!(len > 0.0)) continue;  // a zero normal has no direction to lose
    const float unit[3] = {float(n[0] / len), float(n[1] / len), float(n[2] / len)};
    int32_t s = 0, t = 0;
    box.FloatVectorToQuantizedOctahedralCoords(unit, &s, &t);
    float back[3];
    box.QuantizedOctahedralCoordsToUnitVector(s, t, back);
    const double cos_angle =
        (double(unit[0]) * back[0] + double(unit[1]) * back[1] + double(unit[2]) * back[2]) /
        std::sqrt(double(back[0]) * back[0] + double(back[1]) * back[1] + double(back[2]) * back[2]);
    worst_cos = std::min(worst_cos, cos_angle);
  }
  return std::acos(std::clamp(worst_cos, -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
}

NormalBits normal_bits_for(const VertexAttribute& normals, double max_error_deg) {
  NormalBits out;
  for (int b = 4; b <= 30; ++b) {
    out.bits = b;
    out.max_error_deg = octahedral_error_deg(normals, b);
    if (out.max_error_deg <= max_error_deg) break;
  }
  return out;
}

double worst_angle_deg(const VertexAttribute& original, const VertexAttribute& decoded) {
  double worst_cos = 1.0;
  const std::size_t n = std::min(original.count(), decoded.count());
  for (std::size_t i = 0; i < n; ++i) {
    const float* a = original.at(i);
    const float* b = decoded.at(i);
    const double la = std::sqrt(double(a[0]) * a[0] + double(a[1]) * a[1] + double(a[2]) * a[2]);
    if (!(la > 0.0)) continue;
    const double lb = std::sqrt(double(b[0]) * b[0] + double(b[1]) * b[1] + double(b[2]) * b[2]);
    const double dot = double(a[0]) * b[0] + double(a[1]) * b[1] + double(a[2]) * b[2];
    worst_cos = std::min(worst_cos, lb > 0.0 ? dot / (la * lb) : -1.0);
  }
  return std::acos(std::clamp(worst_cos, -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
}

double worst_handedness_error(const VertexAttribute& original, const VertexAttribute& decoded) {
  if (original.components < 4 || decoded.components < 4) return 0.0;
  double worst = 0.0;
  const std::size_t n = std::min(original.count(), decoded.count());
  for (std::size_t i = 0; i < n; ++i)
    worst = std::max(worst, std::fabs(double(decoded.at(i)[3]) - original.at(i)[3]));
  return worst;
}

namespace {

double srgb_encoded(double linear) {
  const double c = std::clamp(linear, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

}  // namespace

double srgb_step_error(const VertexAttribute& original, const VertexAttribute& decoded) {
  double worst = 0.0;
  const std::size_t n = std::min(original.count(), decoded.count());
  const int components = std::min(original.components, decoded.components);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < components; ++k) {
      const double a = original.at(i)[k], b = decoded.at(i)[k];
      const double shown = k < 3 ? std::fabs(srgb_encoded(b) - srgb_encoded(a))
                                 : std::fabs(std::clamp(b, 0.0, 1.0) - std::clamp(a, 0.0, 1.0));
      worst = std::max(worst, shown * 255.0);
    }
  return worst;
}

namespace {

bool in_unit_range(const VertexAttribute& a) {
  return std::all_of(a.values.begin(), a.values.end(), [](float v) { return v >= 0.0f && v <= 1.0f; });
}

}  // namespace

MeasuredBits draco_tangent_bits(const VertexAttribute& tangents, double max_error_deg) {
  return fewest_bits_within(4, 24, max_error_deg, [&](int bits) {
    return worst_angle_deg(tangents, draco_round_trip(tangents, bits));
  });
}

MeasuredBits meshopt_tangent_bits(const VertexAttribute& tangents, double max_error_deg) {
  return fewest_bits_within(4, 16, max_error_deg, [&](int bits) {
    return worst_angle_deg(tangents, meshopt_round_trip(tangents, meshopt_with(&MeshoptBits::tangent, bits)));
  });
}

MeasuredBits meshopt_normal_bits(const VertexAttribute& normals, double max_error_deg) {
  return fewest_bits_within(4, 16, max_error_deg, [&](int bits) {
    return worst_angle_deg(normals, meshopt_round_trip(normals, meshopt_with(&MeshoptBits::normal, bits)));
  });
}

MeasuredBits draco_color_bits(const VertexAttribute& colors, int min_bits, double max_steps) {
  return fewest_bits_within(std::clamp(min_bits, 1, 30), 30, max_steps, [&](int bits) {
    return srgb_step_error(colors, draco_round_trip(colors, bits));
  });
}

MeasuredBits meshopt_color_bits(const VertexAttribute& colors, int min_bits, double max_steps) {
  if (!in_unit_range(colors)) return {0, 0.0, true};
  return fewest_bits_within(std::clamp(min_bits, 1, 16), 16, max_steps, [&](int bits) {
    return srgb_step_error(colors, meshopt_round_trip(colors, meshopt_with(&MeshoptBits::color, bits)));
  });
}

}  // namespace jt::codecs
