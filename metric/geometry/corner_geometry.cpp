#include "metric/geometry/corner_geometry.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <stdexcept>
#include <string>

namespace jt::metric {

double fmpd_corner_cosine(const Mesh& mesh, std::uint32_t corner) {
  const Vec3& at = mesh.positions[mesh.faces[corner / 3][corner % 3]];
  return fmpd_corner_cosine(fmpd_unit_edge(at, mesh.positions[next_vertex(mesh, corner)]),
                            fmpd_unit_edge(at, mesh.positions[prev_vertex(mesh, corner)]));
}

void fmpd_corner_cosines(const Mesh& mesh, FmpdVector<double>& out) {
  const std::size_t nf = mesh.faces.size();
  out.resize(3 * nf);
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, nf, 4096), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t f = r.begin(); f != r.end(); ++f) {
          const Tri& t = mesh.faces[f];
          double* c = &out[3 * f];
          if (has_repeated_corner(t)) {
            c[0] = c[1] = c[2] = 0.0;
            continue;
          }
          const Vec3& p0 = mesh.positions[t[0]];
          const Vec3& p1 = mesh.positions[t[1]];
          const Vec3& p2 = mesh.positions[t[2]];
          const Vec3 u01 = fmpd_unit_edge(p0, p1), u12 = fmpd_unit_edge(p1, p2), u20 = fmpd_unit_edge(p2, p0);
          c[0] = fmpd_corner_cosine(u01, -u20);
          c[1] = fmpd_corner_cosine(u12, -u01);
          c[2] = fmpd_corner_cosine(u20, -u12);
        }
      });
}

void fmpd_cosines_to_weights(FmpdVector<double>& values) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, values.size(), 8192),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t c = r.begin(); c != r.end(); ++c)
                        values[c] = fmpd_half_cot_weight(values[c]);
                    });
}

void check_face_indices(const Mesh& mesh) {
  const std::size_t nv = mesh.positions.size();
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    for (std::uint32_t v : mesh.faces[f])
      if (v >= nv)
        throw std::invalid_argument("face " + std::to_string(f) + " references vertex " + std::to_string(v) +
                                    " of " + std::to_string(nv));
}

void build_vertex_corners(const Mesh& mesh, VertexCorners& vc) {
  check_face_indices(mesh);
  build_checked_vertex_corners(mesh, vc);
}

void build_checked_vertex_corners(const Mesh& mesh, VertexCorners& vc) {
  // Counting sort of the corners by vertex: linear, and keeps each vertex's corners in face order.
  const std::size_t nv = mesh.positions.size(), nf = mesh.faces.size();
  vc.offsets.assign(nv + 1, 0);
  for (std::size_t f = 0; f < nf; ++f) {
    const Tri& t = mesh.faces[f];
    if (has_repeated_corner(t)) continue;
    for (std::uint32_t v : t) ++vc.offsets[v + 1];
  }
  for (std::size_t v = 0; v < nv; ++v) vc.offsets[v + 1] += vc.offsets[v];
  vc.corners.resize(vc.offsets[nv]);
  // offsets[v] serves as v's write cursor, ending at v+1's start; shifting back restores it.
  for (std::size_t f = 0; f < nf; ++f) {
    const Tri& t = mesh.faces[f];
    if (has_repeated_corner(t)) continue;
    for (std::uint32_t i = 0; i < 3; ++i)
      vc.corners[vc.offsets[t[i]]++] = static_cast<std::uint32_t>(3 * f + i);
  }
  for (std::size_t v = nv; v > 0; --v) vc.offsets[v] = vc.offsets[v - 1];
  vc.offsets[0] = 0;
}

VertexCorners build_vertex_corners(const Mesh& mesh) {
  VertexCorners vc;
  build_vertex_corners(mesh, vc);
  return vc;
}

}  // namespace jt::metric
