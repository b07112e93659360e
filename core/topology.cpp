#include "core/topology.h"

#include <tbb/parallel_sort.h>

#include <numeric>

namespace jt {
namespace {

// Union-find with path halving; union by smaller index keeps labels deterministic.
struct DisjointSets {
  std::vector<std::uint32_t> parent;
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a), b = find(b);
    if (a == b) return;
    if (a < b) std::swap(a, b);
    parent[a] = b;
  }
};

// One entry per half-edge: the undirected edge key (low vertex in the high bits) and the corner
// that starts it, sorted so the faces around an edge are adjacent.
struct HalfEdge {
  std::uint64_t key;
  std::uint32_t corner;
  bool operator<(const HalfEdge& o) const { return key < o.key || (key == o.key && corner < o.corner); }
};

std::vector<HalfEdge> sorted_half_edges(const Mesh& mesh) {
  std::vector<HalfEdge> h(mesh.faces.size() * 3);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t a = mesh.faces[f][k], b = mesh.faces[f][(k + 1) % 3];
      h[3 * f + k] = {a < b ? (a << 32 | b) : (b << 32 | a), static_cast<std::uint32_t>(3 * f + k)};
    }
  tbb::parallel_sort(h.begin(), h.end());
  return h;
}

std::uint32_t corner_vertex(const Mesh& mesh, std::uint32_t c) { return mesh.faces[c / 3][c % 3]; }
std::uint32_t next_corner(std::uint32_t c) { return c - c % 3 + (c % 3 + 1) % 3; }

}  // namespace

TopologyFacts topology_facts(const Mesh& mesh) {
  TopologyFacts facts;
  const std::vector<HalfEdge> h = sorted_half_edges(mesh);
  // Corners around a vertex are joined across each two-face edge; a vertex whose corners end up in
  // more than one group has several fans (a bow-tie or a non-manifold edge through it).
  DisjointSets fans(h.size());
  for (std::size_t i = 0; i < h.size();) {
    std::size_t j = i;
    while (j < h.size() && h[j].key == h[i].key) ++j;
    const std::size_t n = j - i;
    ++facts.edges;
    if (n == 1) ++facts.boundary_edges;
    if (n > 2) ++facts.non_manifold_edges;
    if (n == 2) {
      const std::uint32_t c1 = h[i].corner, c2 = h[i + 1].corner;
      const std::uint32_t c1n = next_corner(c1), c2n = next_corner(c2);
      // Pair the corners that sit on the same vertex in the two faces.
      if (corner_vertex(mesh, c1) == corner_vertex(mesh, c2)) {
        fans.unite(c1, c2);
        fans.unite(c1n, c2n);
      } else {
        fans.unite(c1, c2n);
        fans.unite(c1n, c2);
      }
    }
    i = j;
  }
  std::vector<std::uint32_t> first_group(mesh.positions.size(), UINT32_MAX);
  std::vector<std::uint8_t> non_manifold(mesh.positions.size(), 0);
  for (std::uint32_t c = 0; c < h.size(); ++c) {
    const std::uint32_t v = corner_vertex(mesh, c), g = fans.find(c);
    if (first_group[v] == UINT32_MAX)
      first_group[v] = g;
    else if (first_group[v] != g)
      non_manifold[v] = 1;
  }
  for (std::size_t v = 0; v < first_group.size(); ++v) {
    facts.non_manifold_vertices += non_manifold[v];
    facts.isolated_vertices += first_group[v] == UINT32_MAX;
  }
  std::vector<std::uint32_t> labels;
  facts.components = connected_components(mesh, labels) - facts.isolated_vertices;
  return facts;
}

std::size_t connected_components(const Mesh& mesh, std::vector<std::uint32_t>& vertex_component) {
  DisjointSets sets(mesh.positions.size());
  for (const Tri& t : mesh.faces) {
    sets.unite(t[0], t[1]);
    sets.unite(t[1], t[2]);
  }
  vertex_component.assign(mesh.positions.size(), UINT32_MAX);
  std::uint32_t count = 0;
  for (std::uint32_t v = 0; v < mesh.positions.size(); ++v) {
    const std::uint32_t r = sets.find(v);
    if (vertex_component[r] == UINT32_MAX) vertex_component[r] = count++;
    vertex_component[v] = vertex_component[r];
  }
  return count;
}

std::vector<std::uint8_t> boundary_vertex_flags(const Mesh& mesh) {
  std::vector<std::uint8_t> flags(mesh.positions.size(), 0);
  const std::vector<HalfEdge> h = sorted_half_edges(mesh);
  for (std::size_t i = 0; i < h.size();) {
    std::size_t j = i;
    while (j < h.size() && h[j].key == h[i].key) ++j;
    if (j - i == 1) {
      flags[h[i].key >> 32] = 1;
      flags[h[i].key & 0xffffffffu] = 1;
    }
    i = j;
  }
  return flags;
}

}  // namespace jt
