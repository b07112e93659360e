#include "codecs/attribute_bits.h"

#include <draco/compression/attributes/normal_compression_utils.h>

#include <algorithm>
#include <cmath>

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

}  // namespace jt::codecs
