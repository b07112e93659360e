#include "core/manifold_split.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>

#include <array>

namespace jt {

namespace {
template <class Graph>
VertexRings rings_of(const Graph& g) {
  VertexRings rings;
  const std::size_t nv = g.number_of_vertices();
  rings.offsets.assign(nv + 1, 0);
  rings.spokes.reserve(g.number_of_halfedges());
  auto face_index = [&](typename Graph::Halfedge_index h) {
    const auto f = g.face(h);
    return f == Graph::null_face() ? std::int32_t(-1) : static_cast<std::int32_t>(f);
  };
  for (std::size_t v = 0; v < nv; ++v) {
    const auto start = g.halfedge(typename Graph::Vertex_index(static_cast<typename Graph::size_type>(v)));
    if (start != Graph::null_halfedge()) {
      auto h = start;
      // Bounded by the halfedge count, in case a cycle never returns (it always does in a valid
      // structure).
      for (std::size_t guard = 0; guard < g.number_of_halfedges(); ++guard) {
        rings.spokes.push_back(
            {static_cast<std::uint32_t>(g.source(h)), face_index(h), face_index(g.opposite(h))});
        h = g.opposite(g.next(h));
        if (h == start) break;
      }
    }
    rings.offsets[v + 1] = static_cast<std::uint32_t>(rings.spokes.size());
  }
  return rings;
}
}  // namespace

Mesh split_non_manifold_like_cgal_loader(const Mesh& mesh, ManifoldSplitReport* report, VertexRings* rings) {
  // Only the connectivity matters here; the halfedge mesh carries no coordinates.
  using Graph = CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3>;
  using Vertex = Graph::Vertex_index;
  Graph g;
  g.reserve(static_cast<Graph::size_type>(mesh.num_vertices()),
            static_cast<Graph::size_type>(3 * mesh.num_faces() / 2 + 3),
            static_cast<Graph::size_type>(mesh.num_faces()));
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v) g.add_vertex();

  Mesh out;
  out.positions = mesh.positions;
  out.faces.reserve(mesh.num_faces());
  ManifoldSplitReport counts;
  std::array<Vertex, 3> corners;
  for (const Tri& t : mesh.faces) {
    for (int i = 0; i < 3; ++i) corners[i] = Vertex(static_cast<Graph::size_type>(t[i]));
    if (CGAL::Euler::add_face(corners, g) == Graph::null_face()) {
      auto duplicate = [&](int i) {
        const std::size_t source = corners[i];
        corners[i] = g.add_vertex();
        out.positions.push_back(out.positions[source]);
        ++counts.duplicated_corners;
      };
      bool any = false;
      for (int i = 0; i < 3; ++i) {
        const Vertex a = corners[i], b = corners[(i + 1) % 3];
        const auto [h, exists] = CGAL::halfedge(a, b, g);
        const bool surrounded = !CGAL::internal::is_isolated(a, g) && !CGAL::is_border(a, g);
        if (surrounded || (exists && !CGAL::is_border(h, g))) {
          duplicate(i);
          any = true;
        }
      }
      if (!any)
        for (int i = 0; i < 3; ++i) duplicate(i);
      if (CGAL::Euler::add_face(corners, g) == Graph::null_face()) {
        ++counts.dropped_faces;
        continue;
      }
    }
    out.faces.push_back({static_cast<std::uint32_t>(corners[0]), static_cast<std::uint32_t>(corners[1]),
                         static_cast<std::uint32_t>(corners[2])});
  }
  if (report) *report = counts;
  if (rings) *rings = rings_of(g);
  return out;
}

}  // namespace jt
