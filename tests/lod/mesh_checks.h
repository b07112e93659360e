// Topology facts the lod tests check, computed independently of the code under test.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/mesh.h"

namespace jt::test {

struct EdgeCounts {
  std::size_t nonmanifold = 0;        // undirected edges with more than two faces
  std::size_t boundary = 0;           // undirected edges with one face
  std::size_t repeated_directed = 0;  // a directed edge used twice (inconsistent orientation)
};

inline std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) { return (std::uint64_t(a) << 32) | b; }

inline EdgeCounts count_edges(const Mesh& m) {
  std::unordered_map<std::uint64_t, int> undirected, directed;
  for (const Tri& t : m.faces)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      ++undirected[edge_key(std::min(a, b), std::max(a, b))];
      ++directed[edge_key(a, b)];
    }
  EdgeCounts c;
  for (const auto& [key, n] : undirected) {
    if (n > 2) ++c.nonmanifold;
    if (n == 1) ++c.boundary;
  }
  for (const auto& [key, n] : directed)
    if (n > 1) ++c.repeated_directed;
  return c;
}

// Boundary edges as pairs of positions (sorted), to compare boundaries across re-indexing.
inline std::vector<std::pair<std::array<double, 3>, std::array<double, 3>>> boundary_segments(const Mesh& m) {
  std::unordered_map<std::uint64_t, int> undirected;
  for (const Tri& t : m.faces)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      ++undirected[edge_key(std::min(a, b), std::max(a, b))];
    }
  std::vector<std::pair<std::array<double, 3>, std::array<double, 3>>> out;
  for (const auto& [key, n] : undirected) {
    if (n != 1) continue;
    const Vec3& p = m.positions[key >> 32];
    const Vec3& q = m.positions[key & 0xffffffffu];
    std::array<double, 3> a{p.x(), p.y(), p.z()}, b{q.x(), q.y(), q.z()};
    if (b < a) std::swap(a, b);
    out.emplace_back(a, b);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace jt::test
