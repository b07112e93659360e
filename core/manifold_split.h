// Making a triangle soup addable to a halfedge structure the way CGAL-based loaders do.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/mesh.h"

namespace jt {

struct ManifoldSplitReport {
  std::size_t duplicated_corners = 0;  // vertex copies appended after the original vertices
  std::size_t dropped_faces = 0;       // faces that could not be added even with fresh copies
};

// Each vertex's neighbours as the halfedge structure circulates them: from the vertex's own halfedge
// h (into the vertex), h -> opposite(next(h)) until back at h, which is how the reference
// implementation's walks enumerate neighbours. Where several fans of faces meet at one vertex (which
// add_face accepts when the fans are open), that cycle may cover only one of them: the reference's
// walks then never see the others' neighbours from that vertex, and agreeing with it needs the same
// neighbours.
struct VertexRings {
  struct Spoke {
    std::uint32_t to;       // the neighbour w
    std::int32_t face_in;   // the face holding w -> v, -1 on a border
    std::int32_t face_out;  // the face holding v -> w, -1 on a border
  };
  std::vector<std::uint32_t> offsets;  // spokes of v: [offsets[v], offsets[v + 1])
  std::vector<Spoke> spokes;
};

// Adds the faces one by one, in order, to a CGAL halfedge mesh (CGAL::Euler::add_face). A face that
// cannot be added gets a fresh copy of each corner that cannot be attached — a corner already
// surrounded by faces, or whose outgoing edge already has a face on that side — or, when no corner
// is at fault, fresh copies of all three; if it still cannot be added it is dropped. This is what the
// loader of the reference MSDM2 implementation (MEPP2) does, and the copies become border vertices
// that count in MSDM2's mean, so reproducing it keeps non-manifold inputs (lionstatue.obj) exact.
// The all-three fallback is that of MEPP2's current loader (mesh_from_vector_representation); an older
// version of its reader dropped such faces instead, which moves MSDM2 on Draco qp6 output by up to 0.3%.
//
// The result has only positions and faces: the original vertices keep their indices, copies are
// appended, and surviving faces keep their relative order. On a manifold mesh it returns the same
// geometry with an empty report. With `rings`, also the halfedge structure's rings (above), indexed
// like the result's vertices, faces numbered like the result's faces.
Mesh split_non_manifold_like_cgal_loader(const Mesh& mesh, ManifoldSplitReport* report = nullptr,
                                         VertexRings* rings = nullptr);

}  // namespace jt
