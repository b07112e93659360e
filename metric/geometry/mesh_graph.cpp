#include "metric/geometry/mesh_graph.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace jt::metric {

namespace {
// A halfedge keyed by its undirected edge (lo, hi), so both directions sort next to each other.
struct HalfedgeRecord {
  std::uint64_t key;  // lo << 32 | hi
  std::uint32_t face;
  bool forward;  // lo -> hi
};
}  // namespace

MeshGraph::MeshGraph(const Mesh& mesh) {
  const std::size_t nv = mesh.num_vertices();
  std::vector<HalfedgeRecord> records;
  records.reserve(3 * mesh.num_faces());
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const Tri& t = mesh.faces[f];
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = t[i], b = t[(i + 1) % 3];
      if (a == b) continue;
      const std::uint64_t lo = std::min(a, b), hi = std::max(a, b);
      records.push_back({lo << 32 | hi, static_cast<std::uint32_t>(f), a < b});
    }
  }
  // Stable on the face index, so 'first face in load order' is well defined for duplicates.
  tbb::parallel_sort(records.begin(), records.end(), [](const HalfedgeRecord& x, const HalfedgeRecord& y) {
    return x.key != y.key ? x.key < y.key : x.face < y.face;
  });

  struct Edge {
    std::uint32_t lo, hi;
    std::int32_t face_fwd = -1, face_bwd = -1;  // faces holding lo -> hi and hi -> lo
  };
  std::vector<Edge> edges;
  edges.reserve(records.size() / 2 + 1);
  for (std::size_t i = 0; i < records.size();) {
    Edge e{static_cast<std::uint32_t>(records[i].key >> 32), static_cast<std::uint32_t>(records[i].key)};
    const std::uint64_t key = records[i].key;
    for (; i < records.size() && records[i].key == key; ++i) {
      std::int32_t& side = records[i].forward ? e.face_fwd : e.face_bwd;
      if (side < 0) side = static_cast<std::int32_t>(records[i].face);
    }
    edges.push_back(e);
  }

  offsets_.assign(nv + 1, 0);
  for (const Edge& e : edges) {
    ++offsets_[e.lo + 1];
    ++offsets_[e.hi + 1];
  }
  for (std::size_t v = 0; v < nv; ++v) offsets_[v + 1] += offsets_[v];
  spokes_.resize(offsets_[nv]);
  std::vector<std::uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
  for (const Edge& e : edges) {
    spokes_[fill[e.lo]++] = Spoke{e.hi, e.face_bwd, e.face_fwd};
    spokes_[fill[e.hi]++] = Spoke{e.lo, e.face_fwd, e.face_bwd};
  }
}

MeshGraph::MeshGraph(const VertexRings& rings) : offsets_(rings.offsets) {
  if (offsets_.empty()) offsets_.assign(1, 0);
  spokes_.reserve(rings.spokes.size());
  for (const auto& s : rings.spokes) spokes_.push_back(Spoke{s.to, s.face_in, s.face_out});
}

std::vector<Vec3> unit_face_normals_or_nan(const Mesh& mesh) {
  std::vector<Vec3> normals(mesh.num_faces());
  tbb::parallel_for(std::size_t(0), mesh.num_faces(), [&](std::size_t f) {
    const Tri& t = mesh.faces[f];
    const Vec3& p0 = mesh.positions[t[0]];
    const Vec3& p1 = mesh.positions[t[1]];
    const Vec3& p2 = mesh.positions[t[2]];
    const Vec3 n = (p2 - p1).cross(p0 - p1);
    // Dividing by a zero length gives NaN, which is the point (see the header).
    normals[f] = n / std::sqrt(n.squaredNorm());
  });
  return normals;
}

}  // namespace jt::metric
