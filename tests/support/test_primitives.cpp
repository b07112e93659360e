#include "test_primitives.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace jt::test {

namespace {

VertexAttribute attribute(const char* semantic, int components, ComponentType type, bool normalized) {
  VertexAttribute a;
  a.semantic = semantic;
  a.components = components;
  a.component_type = type;
  a.normalized = normalized;
  return a;
}

}  // namespace

PrimitiveGeometry seamed_sphere(int rings, int segments) {
  const double pi = std::acos(-1.0);
  const double theta_max = 0.8 * pi;  // stops short of the south pole: an open rim
  const int seam_ring = rings / 2;
  PrimitiveGeometry g;
  g.attributes = {attribute("POSITION", 3, ComponentType::Float, false),
                  attribute("NORMAL", 3, ComponentType::Float, false),
                  attribute("TANGENT", 4, ComponentType::Float, false),
                  attribute("TEXCOORD_0", 2, ComponentType::Float, false),
                  attribute("TEXCOORD_1", 2, ComponentType::Float, false),
                  attribute("COLOR_0", 4, ComponentType::Uint8, true),
                  attribute("JOINTS_0", 4, ComponentType::Uint8, false),
                  attribute("WEIGHTS_0", 4, ComponentType::Float, false)};
  // vertex[band][ring][column], created on first use; band 1 is below the seam ring.
  std::vector<std::uint32_t> vertex(std::size_t(2 * (rings + 1) * (segments + 1)), UINT32_MAX);
  const auto get = [&](int band, int i, int j) {
    std::uint32_t& slot = vertex[std::size_t((band * (rings + 1) + i) * (segments + 1) + j)];
    if (slot != UINT32_MAX) return slot;
    slot = static_cast<std::uint32_t>(g.num_vertices());
    const double theta = theta_max * i / rings, phi = 2 * pi * (j % segments) / segments;
    const double p[3] = {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
    auto& a = g.attributes;
    for (double c : p) a[0].values.push_back(float(c));
    for (double c : p) a[1].values.push_back(float(c));
    const float w = band == 0 ? 1.0f : -1.0f;
    a[2].values.insert(a[2].values.end(), {float(-std::sin(phi)), float(std::cos(phi)), 0.0f, w});
    a[3].values.insert(a[3].values.end(), {float(double(j) / segments), float(double(i) / rings)});
    a[4].values.insert(a[4].values.end(), {float(0.5 * j / segments), float(0.25 * i / rings + 0.5 * band)});
    a[5].values.insert(a[5].values.end(), {float((j * 10 % 256) / 255.0), float((i * 15 % 256) / 255.0),
                                           float((band ? 200 : 40) / 255.0), 1.0f});
    const int jm = j % segments;  // the u = 1 column skins like the u = 0 one
    a[6].values.insert(a[6].values.end(), {float(i % 5), float(5 + jm % 3), float(8 + (i + jm) % 2), 12.0f});
    const float w0 = float(0.1 + 0.5 * i / rings), w1 = float(0.2 * jm / segments), w2 = 0.05f;
    a[7].values.insert(a[7].values.end(), {w0, w1, w2, 1.0f - (w0 + w1 + w2)});
    return slot;
  };
  for (int i = 0; i < rings; ++i) {
    const int band = i < seam_ring ? 0 : 1;
    for (int j = 0; j < segments; ++j) {
      const std::uint32_t a = get(band, i, j), b = get(band, i + 1, j), c = get(band, i + 1, j + 1);
      g.indices.insert(g.indices.end(), {a, b, c});
      // The pole row is one fan of triangles (and makes no vertex it does not use).
      if (i > 0) g.indices.insert(g.indices.end(), {a, c, get(band, i, j + 1)});
    }
  }
  return g;
}

PrimitiveGeometry height_field(double x0, double x1, double step) {
  PrimitiveGeometry g;
  g.attributes = {attribute("POSITION", 3, ComponentType::Float, false),
                  attribute("NORMAL", 3, ComponentType::Float, false)};
  const int nx = int(std::lround((x1 - x0) / step)), ny = 20;
  const auto height = [](double x, double y) { return 0.05 * std::sin(5 * x) * std::cos(3 * y); };
  for (int r = 0; r <= ny; ++r)
    for (int i = 0; i <= nx; ++i) {
      const double x = x0 + i * step, y = double(r) / ny;
      g.attributes[0].values.insert(g.attributes[0].values.end(), {float(x), float(y), float(height(x, y))});
      const double dx = 0.25 * std::cos(5 * x) * std::cos(3 * y),
                   dy = -0.15 * std::sin(5 * x) * std::sin(3 * y);
      const double len = std::sqrt(dx * dx + dy * dy + 1);
      g.attributes[1].values.insert(g.attributes[1].values.end(),
                                    {float(-dx / len), float(-dy / len), float(1 / len)});
    }
  for (int r = 0; r < ny; ++r)
    for (int i = 0; i < nx; ++i) {
      const auto v = [&](int rr, int ii) { return static_cast<std::uint32_t>(rr * (nx + 1) + ii); };
      g.indices.insert(g.indices.end(),
                       {v(r, i), v(r, i + 1), v(r + 1, i + 1), v(r, i), v(r + 1, i + 1), v(r + 1, i)});
    }
  return g;
}

}  // namespace jt::test
