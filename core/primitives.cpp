#include "core/primitives.h"

#include <cmath>
#include <unordered_map>

namespace jt {

namespace {
constexpr double kPi = 3.14159265358979323846;

void add_quad(Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  m.faces.push_back({a, b, c});
  m.faces.push_back({a, c, d});
}
}  // namespace

Mesh make_icosphere(double radius, int levels) {
  Mesh m;
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const double base[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                              {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                              {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (const auto& p : base) m.positions.push_back(Vec3(p[0], p[1], p[2]).normalized());
  m.faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
             {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
             {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::unordered_map<std::uint64_t, std::uint32_t> midpoint;
    auto mid = [&](std::uint32_t a, std::uint32_t b) {
      const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      const auto id = static_cast<std::uint32_t>(m.positions.size());
      m.positions.push_back((m.positions[a] + m.positions[b]).normalized());
      midpoint.emplace(key, id);
      return id;
    };
    std::vector<Tri> next;
    next.reserve(m.faces.size() * 4);
    for (const Tri& f : m.faces) {
      const auto ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      next.push_back({f[0], ab, ca});
      next.push_back({f[1], bc, ab});
      next.push_back({f[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    m.faces = std::move(next);
  }
  for (Vec3& p : m.positions) p *= radius;
  return m;
}

Mesh make_grid_plane(int n, double size) {
  Mesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.positions.emplace_back(size * i / n, size * j / n, 0.0);
  auto id = [n](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) add_quad(m, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
  return m;
}

Mesh make_cylinder(double radius, double height, int around, int along) {
  Mesh m;
  for (int j = 0; j <= along; ++j)
    for (int i = 0; i < around; ++i) {
      const double a = 2.0 * kPi * i / around;
      m.positions.emplace_back(radius * std::cos(a), radius * std::sin(a), height * j / along);
    }
  auto id = [around](int i, int j) { return static_cast<std::uint32_t>(j * around + (i % around)); };
  for (int j = 0; j < along; ++j)
    for (int i = 0; i < around; ++i) add_quad(m, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
  return m;
}

Mesh make_torus(double R, double r, int around, int tube) {
  Mesh m;
  for (int j = 0; j < around; ++j)
    for (int i = 0; i < tube; ++i) {
      const double u = 2.0 * kPi * j / around, v = 2.0 * kPi * i / tube;
      const double w = R + r * std::cos(v);
      m.positions.emplace_back(w * std::cos(u), w * std::sin(u), r * std::sin(v));
    }
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>((j % around) * tube + (i % tube)); };
  for (int j = 0; j < around; ++j)
    for (int i = 0; i < tube; ++i) add_quad(m, id(i, j), id(i, j + 1), id(i + 1, j + 1), id(i + 1, j));
  return m;
}

}  // namespace jt
