// A decimater module that keeps per-corner attributes (normals, texture coordinates) valid through
// half-edge collapses, keeps seams in place, and records what the decimation did (internal to lod/).
#pragma once

#include <OpenMesh/Tools/Decimater/ModBaseT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/mesh.h"
#include "lod/om_mesh.h"

namespace jt::lod {

// Shared between the module and the code that drives the decimation.
struct CornerState {
  const jt::Mesh* input = nullptr;
  OmBuild* build = nullptr;
  bool has_seams = false;    // the input carries normals or texture coordinates
  bool slide_seams = false;  // seam vertices may move along their seam (lock_seams = false)
  std::vector<char> fixed;   // per vertex: locked whatever the seams do (boundary, split faces)
  std::size_t live_faces = 0;
  double max_error = 0.0;
};

template <class MeshT>
class ModCornersT : public OpenMesh::Decimater::ModBaseT<MeshT> {
 public:
  DECIMATING_MODULE(ModCornersT, MeshT, Corners);
  using Quadric = OpenMesh::Decimater::ModQuadricT<MeshT>;

  // Binary: the quadric module ranks the collapses; this one only follows them. Seam vertices are
  // held by the decimater's own rules: locked ones never move, and a feature vertex (sliding seam
  // vertex) only collapses along a feature edge (its seam).
  explicit ModCornersT(MeshT& mesh) : Base(mesh, true) {}

  void setup(CornerState* state, Quadric* quadric) {
    state_ = state;
    quadric_ = quadric;
  }

  // Marks seam edges and sets every vertex's seam status (locked or sliding).
  void initialize() override {
    if (!state_->has_seams) return;
    MeshT& m = Base::mesh();
    for (const auto e : m.edges()) m.status(e).set_feature(is_seam(e));
    for (const auto v : m.vertices()) update_vertex(v);
  }

  void preprocess_collapse(const CollapseInfo& ci) override {
    MeshT& m = Base::mesh();
    // The quadrics are still unmerged here (the quadric module merges after the collapse), so this
    // is the error of exactly this collapse.
    state_->max_error = std::max(state_->max_error, double(quadric_->collapse_priority(ci)));
    state_->live_faces -= std::size_t(ci.fl.is_valid()) + std::size_t(ci.fr.is_valid());

    // After the collapse, the faces around v0 hold v1 instead: their corner there must take v1's
    // attributes on the same side of any seam. Faces fl and fr are about to go.
    const std::uint32_t left = ci.fl.is_valid() ? corner(ci.v0v1) : kNoIndex;
    const std::uint32_t right = ci.fr.is_valid() ? corner(m.prev_halfedge_handle(ci.v1v0)) : kNoIndex;
    const bool seam_slide = state_->slide_seams && m.status(ci.v0).feature();
    if (!seam_slide) {
      // v0 is off every seam, so v0v1 is no seam and v1 has one value on both sides.
      const std::uint32_t c = left != kNoIndex ? left : right;
      for (const auto h : m.vih_range(ci.v0)) {
        const auto f = m.face_handle(h);
        if (f.is_valid() && f != ci.fl && f != ci.fr) corner(h) = c;
      }
      return;
    }
    // v0 lies on exactly two seam edges, one of them v0v1: walking around v0 from fl, faces before
    // the other seam edge are on fl's side, the rest on fr's.
    bool on_left = true;
    auto h = ci.v0v1;
    do {
      const auto f = m.face_handle(h);
      const auto incoming = m.prev_halfedge_handle(h);
      if (f.is_valid() && f != ci.fl && f != ci.fr) corner(incoming) = on_left ? left : right;
      if (m.status(m.edge_handle(incoming)).feature()) on_left = false;
      h = m.opposite_halfedge_handle(incoming);
    } while (h != ci.v0v1);
  }

  void postprocess_collapse(const CollapseInfo& ci) override {
    if (!state_->has_seams || !state_->slide_seams) return;
    // Edges around v1 may have merged; their seam status and the seam count of v1 and its ring are
    // recomputed from the corners.
    MeshT& m = Base::mesh();
    for (const auto e : m.ve_range(ci.v1)) m.status(e).set_feature(is_seam(e));
    update_vertex(ci.v1);
    for (const auto w : m.vv_range(ci.v1)) update_vertex(w);
  }

 private:
  std::uint32_t& corner(typename MeshT::HalfedgeHandle h) {
    return Base::mesh().property(state_->build->corner, h);
  }

  bool is_seam(typename MeshT::EdgeHandle e) {
    MeshT& m = Base::mesh();
    if (m.is_boundary(e)) return false;
    const auto h0 = m.halfedge_handle(e, 0), h1 = m.halfedge_handle(e, 1);
    return !same_corner_attributes(*state_->input, corner(h0), corner(m.prev_halfedge_handle(h1))) ||
           !same_corner_attributes(*state_->input, corner(m.prev_halfedge_handle(h0)), corner(h1));
  }

  // Locked seam mode: any seam vertex is locked. Sliding mode: a vertex inside one seam line (two seam
  // edges, not on the boundary) slides; seam ends, junctions and seams meeting the boundary stay.
  void update_vertex(typename MeshT::VertexHandle v) {
    MeshT& m = Base::mesh();
    if (m.status(v).deleted()) return;
    int seams = 0;
    for (const auto e : m.ve_range(v)) seams += m.status(e).feature() ? 1 : 0;
    const bool fixed = state_->fixed[v.idx()] != 0;
    const bool slides = state_->slide_seams && seams == 2 && !m.is_boundary(v);
    m.status(v).set_locked(fixed || (seams > 0 && !slides));
    m.status(v).set_feature(seams > 0);
  }

  CornerState* state_ = nullptr;
  Quadric* quadric_ = nullptr;
};

}  // namespace jt::lod
