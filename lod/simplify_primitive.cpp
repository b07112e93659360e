#include "lod/simplify_primitive.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <stdexcept>

#include "core/mesh.h"
#include "core/weld.h"

namespace jt::lod {

namespace {

void check_primitive(const PrimitiveGeometry& g) {
  if (g.attributes.empty() || g.attributes.front().semantic != "POSITION" ||
      g.attributes.front().components != 3 || g.attributes.front().component_type != ComponentType::Float)
    throw std::invalid_argument("simplify_primitive: the first attribute must be a float VEC3 POSITION");
  const std::size_t n = g.num_vertices();
  if (n >= 0xffffffffu) throw std::invalid_argument("simplify_primitive: too many vertices");
  for (const VertexAttribute& a : g.attributes)
    if (a.components < 1 || a.components > 4 || a.values.size() != n * std::size_t(a.components))
      throw std::invalid_argument("simplify_primitive: " + a.semantic +
                                  " does not have one value per vertex");
  if (g.indices.size() % 3 != 0)
    throw std::invalid_argument("simplify_primitive: the index count is not a multiple of 3");
  for (const std::uint32_t i : g.indices)
    if (i >= n)
      throw std::invalid_argument("simplify_primitive: index " + std::to_string(i) + " of " +
                                  std::to_string(n) + " vertices");
  for (const float c : g.attributes.front().values)
    if (!std::isfinite(c)) throw std::invalid_argument("simplify_primitive: a position is not finite");
}

// Identical bits, not float ==: the output copies one representative per wedge, and that copy must be
// exact for every vertex of the wedge (-0 and +0 stay apart).
int compare_vertex(const PrimitiveGeometry& g, std::uint32_t a, std::uint32_t b) {
  for (const VertexAttribute& attr : g.attributes) {
    const int r = std::memcmp(attr.at(a), attr.at(b), std::size_t(attr.components) * sizeof(float));
    if (r != 0) return r;
  }
  return 0;
}

// The engine recognises a seam where two corners at one vertex have different texture coordinates
// (lod/om_mesh.cpp same_corner_attributes), carries each corner's input corner through the collapses,
// and hands the texture coordinates of those corners back. So each wedge gets a texture coordinate no
// other wedge has, exactly representable in a float (integers below 2^24): "same texture coordinate"
// then means "same wedge", every attribute border is a seam the engine locks, and the output
// coordinate names the wedge. Nothing in the engine measures texture coordinates, so the keys steer
// no collapse. This leaves the engine untouched instead of giving it a second per-corner channel.
Vec2f wedge_key(std::uint32_t w) { return Vec2f(float(w & 0xffffffu), float(w >> 24)); }

std::uint32_t wedge_of_key(const Vec2f& k) { return std::uint32_t(k.x()) | (std::uint32_t(k.y()) << 24); }

}  // namespace

std::vector<PrimitiveLevel> simplify_primitive_chain(const PrimitiveGeometry& g,
                                                     const std::vector<double>& ratios,
                                                     const SimplifyOptions& options) {
  check_primitive(g);
  const std::size_t n = g.num_vertices();
  const VertexAttribute& position = g.attributes.front();

  jt::Mesh mesh;
  std::vector<Vec3> points(n);
  for (std::size_t v = 0; v < n; ++v)
    points[v] = Vec3(position.at(v)[0], position.at(v)[1], position.at(v)[2]);
  const std::vector<std::uint32_t> welded = weld_exact(points, mesh.positions);

  // Wedges: glTF vertices equal in every attribute (position included). Sorting groups them; the
  // index tie-break makes each group's representative its first glTF vertex.
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    if (welded[a] != welded[b]) return welded[a] < welded[b];
    const int c = compare_vertex(g, a, b);
    return c != 0 ? c < 0 : a < b;
  });
  std::vector<std::uint32_t> wedge(n);
  std::vector<std::uint32_t> representative;
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 0 || welded[order[i]] != welded[order[i - 1]] || compare_vertex(g, order[i], order[i - 1]) != 0)
      representative.push_back(order[i]);
    wedge[order[i]] = static_cast<std::uint32_t>(representative.size() - 1);
  }

  const std::size_t nf = g.num_triangles();
  mesh.faces.resize(nf);
  mesh.texcoord_faces.resize(nf);
  mesh.texcoords.resize(representative.size());
  for (std::size_t w = 0; w < representative.size(); ++w) mesh.texcoords[w] = wedge_key(std::uint32_t(w));
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = g.indices[3 * f + k];
      mesh.faces[f][k] = welded[v];
      mesh.texcoord_faces[f][k] = wedge[v];
    }

  std::vector<LodLevel> chain = simplify_chain(mesh, ratios, options);
  std::vector<PrimitiveLevel> out;
  out.reserve(chain.size());
  std::vector<std::uint32_t> new_index(representative.size());
  for (LodLevel& level : chain) {
    PrimitiveLevel p;
    p.ratio = level.ratio;
    p.faces = level.faces;
    p.target_faces = level.target_faces;
    p.reached_target = level.reached_target;
    p.limit_reason = level.limit_reason;
    p.max_quadric_error = level.max_quadric_error;
    if (level.ratio == 1.0) {
      // No collapse has happened yet; the engine's copy would be compacted and wedge-merged, the
      // caller wants the primitive exactly as it came.
      p.geometry = g;
      out.push_back(std::move(p));
      continue;
    }
    const jt::Mesh& m = level.mesh;
    std::fill(new_index.begin(), new_index.end(), 0xffffffffu);
    std::vector<std::uint32_t> used;  // wedges in first-use order
    p.geometry.indices.resize(3 * m.faces.size());
    for (std::size_t f = 0; f < m.faces.size(); ++f)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t w = wedge_of_key(m.texcoords[m.texcoord_faces[f][k]]);
        // Half-edge collapses keep vertices where they were and corners on their own vertex, so a
        // corner's wedge must sit exactly at the corner's position; anything else is an engine bug.
        if (w >= representative.size() ||
            m.positions[m.faces[f][k]] != mesh.positions[welded[representative[w]]])
          throw std::logic_error("simplify_primitive: a corner lost its wedge");
        if (new_index[w] == 0xffffffffu) {
          new_index[w] = static_cast<std::uint32_t>(used.size());
          used.push_back(w);
        }
        p.geometry.indices[3 * f + std::size_t(k)] = new_index[w];
      }
    p.geometry.attributes.reserve(g.attributes.size());
    for (const VertexAttribute& a : g.attributes) {
      VertexAttribute c;
      c.semantic = a.semantic;
      c.components = a.components;
      c.component_type = a.component_type;
      c.normalized = a.normalized;
      c.values.resize(used.size() * std::size_t(a.components));
      for (std::size_t i = 0; i < used.size(); ++i)
        std::copy_n(a.at(representative[used[i]]), a.components,
                    c.values.data() + i * std::size_t(a.components));
      p.geometry.attributes.push_back(std::move(c));
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace jt::lod
