#include "lod/om_mesh.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace jt::lod {

namespace {

using VH = OmMesh::VertexHandle;

// OpenMesh's add_face refuses (and logs to omerr) a face at a vertex that is already closed or at an
// edge whose halfedge in this direction is taken; checking first keeps its log quiet for the common
// cases. The remaining case (a patch it cannot re-link) is still caught by its invalid return.
bool can_attach(const OmMesh& mesh, const VH v[3]) {
  for (int k = 0; k < 3; ++k) {
    if (!mesh.is_boundary(v[k])) return false;
    const auto h = mesh.find_halfedge(v[k], v[(k + 1) % 3]);
    if (h.is_valid() && !mesh.is_boundary(h)) return false;
  }
  return true;
}

void record_corners(OmBuild& b, OmMesh::FaceHandle f, const VH v[3], std::uint32_t face_index) {
  for (const auto h : b.mesh.fh_range(f)) {
    const VH to = b.mesh.to_vertex_handle(h);
    const std::uint32_t k = to == v[0] ? 0 : (to == v[1] ? 1 : 2);
    b.mesh.property(b.corner, h) = 3 * face_index + k;
  }
}

}  // namespace

void build_om_mesh(const jt::Mesh& input, OmBuild& b) {
  OmMesh& mesh = b.mesh;
  mesh.request_vertex_status();
  mesh.request_edge_status();
  mesh.request_halfedge_status();
  mesh.request_face_status();
  mesh.request_face_normals();
  mesh.add_property(b.corner);

  const std::size_t nv = input.positions.size();
  mesh.reserve(nv, 3 * input.faces.size() / 2, input.faces.size());
  b.source_vertex.resize(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    const Vec3& p = input.positions[i];
    mesh.add_vertex(OmMesh::Point(p.x(), p.y(), p.z()));
    b.source_vertex[i] = static_cast<std::uint32_t>(i);
  }

  std::vector<std::uint32_t> split_faces;
  for (std::size_t f = 0; f < input.faces.size(); ++f) {
    const Tri& t = input.faces[f];
    for (const std::uint32_t i : t)
      if (i >= nv)
        throw std::invalid_argument("simplify: face " + std::to_string(f) + " uses vertex " +
                                    std::to_string(i) + " of " + std::to_string(nv));
    VH v[3] = {VH{int(t[0])}, VH{int(t[1])}, VH{int(t[2])}};
    const bool distinct = t[0] != t[1] && t[1] != t[2] && t[0] != t[2];
    OmMesh::FaceHandle fh;
    if (distinct && can_attach(mesh, v)) fh = mesh.add_face(v[0], v[1], v[2]);
    if (!fh.is_valid()) {
      for (int k = 0; k < 3; ++k) {
        v[k] = mesh.add_vertex(mesh.point(v[k]));
        b.source_vertex.push_back(t[k]);
      }
      fh = mesh.add_face(v[0], v[1], v[2]);
      split_faces.push_back(static_cast<std::uint32_t>(f));
    }
    record_corners(b, fh, v, static_cast<std::uint32_t>(f));
  }
  b.nonmanifold_faces = split_faces.size();

  // Freeze every split face's neighbourhood: its copies, its original vertices and their one-rings.
  // No vertex next to an original can then disappear, so no collapse can rebuild the split face (or
  // any face at those vertices) in the main surface, and the weld stays exact.
  for (const std::uint32_t f : split_faces) {
    for (const std::uint32_t i : input.faces[f]) {
      const VH orig{int(i)};
      mesh.status(orig).set_locked(true);
      for (const VH w : mesh.vv_range(orig)) mesh.status(w).set_locked(true);
    }
  }
  for (std::size_t i = nv; i < b.source_vertex.size(); ++i) mesh.status(VH{int(i)}).set_locked(true);
  for (const VH v : mesh.vertices())
    if (mesh.status(v).locked()) ++b.split_locked_vertices;
  mesh.update_face_normals();
}

bool OmMesh::is_collapse_ok(HalfedgeHandle v0v1) {
  const HalfedgeHandle v1v0 = opposite_halfedge_handle(v0v1);
  const VertexHandle v0 = to_vertex_handle(v1v0), v1 = to_vertex_handle(v0v1);
  if (status(edge_handle(v0v1)).deleted() || status(v0).deleted() || status(v1).deleted()) return false;
  VertexHandle vl, vr;
  if (!is_boundary(v0v1)) {
    const HalfedgeHandle h1 = next_halfedge_handle(v0v1), h2 = next_halfedge_handle(h1);
    vl = to_vertex_handle(h1);
    if (is_boundary(opposite_halfedge_handle(h1)) && is_boundary(opposite_halfedge_handle(h2))) return false;
  }
  if (!is_boundary(v1v0)) {
    const HalfedgeHandle h1 = next_halfedge_handle(v1v0), h2 = next_halfedge_handle(h1);
    vr = to_vertex_handle(h1);
    if (is_boundary(opposite_halfedge_handle(h1)) && is_boundary(opposite_halfedge_handle(h2))) return false;
  }
  if (vl == vr) return false;  // the same apex on both sides, or an edge without faces
  if (is_boundary(v0) && is_boundary(v1) && !is_boundary(v0v1) && !is_boundary(v1v0)) return false;

  if (stamp_.size() < n_vertices()) stamp_.resize(n_vertices(), 0);
  if (++generation_ == 0) {  // wrapped: old stamps could collide
    std::fill(stamp_.begin(), stamp_.end(), 0);
    generation_ = 1;
  }
  // Plain walks over the outgoing halfedges (cheaper than OpenMesh's circulators in this hot path).
  const HalfedgeHandle first0 = halfedge_handle(v0);
  HalfedgeHandle h = first0;
  do {
    stamp_[to_vertex_handle(h).idx()] = generation_;
    h = next_halfedge_handle(opposite_halfedge_handle(h));
  } while (h != first0);
  const HalfedgeHandle first1 = halfedge_handle(v1);
  h = first1;
  do {
    const VertexHandle w = to_vertex_handle(h);
    if (stamp_[w.idx()] == generation_ && w != vl && w != vr) return false;
    h = next_halfedge_handle(opposite_halfedge_handle(h));
  } while (h != first1);
  return true;
}

bool same_corner_attributes(const jt::Mesh& input, std::uint32_t a, std::uint32_t b) {
  if (input.has_normals()) {
    const std::uint32_t na = input.normal_faces[a / 3][a % 3], nb = input.normal_faces[b / 3][b % 3];
    if (na != nb && input.normals[na] != input.normals[nb]) return false;
  }
  if (input.has_texcoords()) {
    const std::uint32_t ta = input.texcoord_faces[a / 3][a % 3], tb = input.texcoord_faces[b / 3][b % 3];
    if (ta != tb && input.texcoords[ta] != input.texcoords[tb]) return false;
  }
  return true;
}

namespace {

// Maps old indices to compact new ones in first-use order.
struct Compactor {
  std::vector<std::uint32_t> map;
  std::uint32_t next = 0;
  explicit Compactor(std::size_t n) : map(n, kNoIndex) {}
  // Returns the new index and whether it was assigned just now.
  std::pair<std::uint32_t, bool> use(std::uint32_t old) {
    if (map[old] != kNoIndex) return {map[old], false};
    map[old] = next;
    return {next++, true};
  }
};

}  // namespace

jt::Mesh extract_mesh(const OmBuild& b, const jt::Mesh& input, std::size_t live_faces) {
  const OmMesh& mesh = b.mesh;
  const bool normals = input.has_normals(), texcoords = input.has_texcoords(), colors = input.has_colors();
  jt::Mesh out;
  out.faces.reserve(live_faces);
  Compactor vmap(input.positions.size());
  Compactor nmap(normals ? input.normals.size() : 0);
  Compactor tmap(texcoords ? input.texcoords.size() : 0);
  for (const auto f : mesh.faces()) {  // skips deleted faces
    Tri tri, ntri, ttri;
    int k = 0;
    for (const auto h : mesh.fh_range(f)) {
      const std::uint32_t src = b.source_vertex[mesh.to_vertex_handle(h).idx()];
      const auto [vi, fresh] = vmap.use(src);
      if (fresh) {
        // A locked copy sits exactly on its original, so either position is the original's.
        const auto& p = mesh.point(mesh.to_vertex_handle(h));
        out.positions.emplace_back(p[0], p[1], p[2]);
        if (colors) out.colors.push_back(input.colors[src]);
      }
      tri[k] = vi;
      const std::uint32_t c = mesh.property(b.corner, h);
      if (normals) {
        const std::uint32_t ni = input.normal_faces[c / 3][c % 3];
        const auto [id, nfresh] = nmap.use(ni);
        if (nfresh) out.normals.push_back(input.normals[ni]);
        ntri[k] = id;
      }
      if (texcoords) {
        const std::uint32_t ti = input.texcoord_faces[c / 3][c % 3];
        const auto [id, tfresh] = tmap.use(ti);
        if (tfresh) out.texcoords.push_back(input.texcoords[ti]);
        ttri[k] = id;
      }
      ++k;
    }
    out.faces.push_back(tri);
    if (normals) out.normal_faces.push_back(ntri);
    if (texcoords) out.texcoord_faces.push_back(ttri);
  }
  return out;
}

}  // namespace jt::lod
