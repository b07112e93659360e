// Corner geometry as the FMPD authors compute it (shared by FMPD and the local attributes), and
// vertex->corner incidence. Corner c = 3·f + i is corner i of face f.
//
// Only the corner cosines are stored (one face-parallel pass); angles, weights and areas are derived
// where they are used. On this kind of machine first-writing a fresh megabyte costs several ms —
// as much as recomputing a hundred thousand corners — so FMPD keeps its tables few and small.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "core/mesh.h"

namespace jt::metric {

// An allocator whose resize() leaves new elements unwritten, so the parallel loop that fills an
// array is also the one that first touches its pages (a serial zero-fill would fault them all in
// on one thread, at a cost that rivals the arithmetic here).
template <typename T>
struct FillLaterAllocator : std::allocator<T> {
  template <typename U>
  struct rebind {
    using other = FillLaterAllocator<U>;
  };
  FillLaterAllocator() = default;
  template <typename U>
  FillLaterAllocator(const FillLaterAllocator<U>&) noexcept {}
  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
template <typename T>
using FmpdVector = std::vector<T, FillLaterAllocator<T>>;

// Edges shorter than this are not normalised (the authors divide them by 1), so their corners get a
// cosine of about 0 instead of a NaN.
inline constexpr double kFmpdShortEdge = 1e-10;
// Bounds on each corner's half-cotangent weight, as in the authors' Laplacian.
inline constexpr double kFmpdMinCotWeight = 0.001;
inline constexpr double kFmpdMaxCotWeight = 1000.0;

inline Vec3 fmpd_unit_edge(const Vec3& from, const Vec3& to) {
  const Vec3 e = to - from;
  const double len = e.norm();
  return len < kFmpdShortEdge ? e : Vec3(e * (1.0 / len));
}

// Cosine of the corner between unit (or near-zero) edges u and w, clamped to [-1, 1].
inline double fmpd_corner_cosine(const Vec3& u, const Vec3& w) { return std::clamp(u.dot(w), -1.0, 1.0); }

// cot(acos(c))/2 clamped to [0.001, 1000]. (1-c)(1+c) keeps the sine accurate near 0 and π; c = ±1
// gives ±inf, which the clamp turns into the bounds as the authors' cot does.
inline double fmpd_half_cot_weight(double cosine) {
  const double w = 0.5 * cosine / std::sqrt((1.0 - cosine) * (1.0 + cosine));
  if (!(w >= kFmpdMinCotWeight)) return kFmpdMinCotWeight;
  return std::min(w, kFmpdMaxCotWeight);
}

// The cosine of one corner of the mesh, computed as above.
double fmpd_corner_cosine(const Mesh& mesh, std::uint32_t corner);
// All 3·F corner cosines into `out` (resized), in parallel; 0 for faces with a repeated corner,
// which FMPD ignores. Each edge is normalised once per face. The face indices must be valid
// (check_face_indices()).
void fmpd_corner_cosines(const Mesh& mesh, FmpdVector<double>& out);
// Turns corner cosines into fmpd_half_cot_weight() in place, in parallel: each weight is then
// computed once, though two vertices use it.
void fmpd_cosines_to_weights(FmpdVector<double>& values);

inline bool has_repeated_corner(const Tri& t) { return t[0] == t[1] || t[1] == t[2] || t[2] == t[0]; }

// Corners around each vertex in CSR form: corners[offsets[v] .. offsets[v+1]) are the corners at
// vertex v, in face order. Faces with a repeated corner are left out.
struct VertexCorners {
  std::vector<std::uint32_t> offsets;
  FmpdVector<std::uint32_t> corners;
  std::uint32_t begin(std::size_t v) const { return offsets[v]; }
  std::uint32_t end(std::size_t v) const { return offsets[v + 1]; }
};

// Throws std::invalid_argument when a face indexes past the vertex array.
void check_face_indices(const Mesh& mesh);

// Rebuilds `vc` in place (reusing its storage). Throws std::invalid_argument when a face indexes
// past the vertex array.
void build_vertex_corners(const Mesh& mesh, VertexCorners& vc);
// The same for a mesh already checked with check_face_indices().
void build_checked_vertex_corners(const Mesh& mesh, VertexCorners& vc);
VertexCorners build_vertex_corners(const Mesh& mesh);

// The vertex after / before corner c in its face's winding order.
inline std::uint32_t next_vertex(const Mesh& mesh, std::uint32_t c) {
  return mesh.faces[c / 3][(c % 3 + 1) % 3];
}
inline std::uint32_t prev_vertex(const Mesh& mesh, std::uint32_t c) {
  return mesh.faces[c / 3][(c % 3 + 2) % 3];
}

}  // namespace jt::metric
