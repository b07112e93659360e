#include "metric/appearance/appearance_surface.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <stdexcept>
#include <string>

namespace jt::metric {

namespace {

jt::Mesh without_zero_area_faces(const jt::Mesh& mesh, const char* role) {
  jt::Mesh out;
  out.positions = mesh.positions;
  out.faces.reserve(mesh.faces.size());
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    if (jt::face_area(mesh, f) > 0.0) out.faces.push_back(mesh.faces[f]);
  if (out.faces.empty())
    throw std::invalid_argument(std::string("appearance: the ") + role +
                                " mesh has no face of non-zero area");
  return out;
}

// Σ body(i) for i in [0, n), split the same way on every run.
template <class Body>
double deterministic_sum(std::size_t n, const Body& body) {
  return tbb::parallel_deterministic_reduce(
      tbb::blocked_range<std::size_t>(0, n, 512), 0.0,
      [&](const tbb::blocked_range<std::size_t>& r, double acc) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) acc += body(i);
        return acc;
      },
      [](double a, double b) { return a + b; });
}

// The 16 sub-triangle centroids in barycentric coordinates. Upward sub-triangles
// (i+1,j,k),(i,j+1,k),(i,j,k+1)/4 for i+j+k = 3 have centroid (i+1/3, j+1/3, k+1/3)/4; downward
// ones (i+1,j+1,k),(i+1,j,k+1),(i,j+1,k+1)/4 for i+j+k = 2 have (i+2/3, j+2/3, k+2/3)/4.
std::vector<std::array<double, 3>> make_centroids() {
  std::vector<std::array<double, 3>> c;
  for (int up = 0; up < 2; ++up) {
    const int n = up ? 3 : 2;
    const double offset = up ? 1.0 / 3.0 : 2.0 / 3.0;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j)
        c.push_back({(i + offset) / 4.0, (j + offset) / 4.0, (n - i - j + offset) / 4.0});
  }
  return c;
}

// On the 4×4 barycentric grid, a triangle's corner touches 1 of the 16 sub-triangles, a point inside
// an edge 3, an inner point 6; each sub-triangle (1/16 of the area) gives a third to each corner.
constexpr double kCornerShare = 1.0 / 48.0, kEdgeShare = 3.0 / 48.0, kInnerShare = 6.0 / 48.0;

}  // namespace

AppearanceSurface::AppearanceSurface(const jt::Mesh& mesh, const char* role, Shading shading)
    : projector_(without_zero_area_faces(mesh, role)), shading_(shading) {
  const jt::Mesh& m = projector_.mesh();
  const std::size_t nf = m.faces.size();
  face_normals_.resize(nf);
  face_areas_.resize(nf);
  std::vector<jt::Vec3> sums(m.positions.size(), jt::Vec3::Zero());
  for (std::size_t f = 0; f < nf; ++f) {
    const jt::Tri& t = m.faces[f];
    const jt::Vec3 cross =
        (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]);
    const double len = cross.norm();
    face_normals_[f] = cross / len;
    face_areas_[f] = 0.5 * len;
    area_ += face_areas_[f];
    // |cross| is twice the area, so summing the raw cross products weighs each face by its area.
    for (std::uint32_t v : t) sums[v] += cross;
  }
  vertex_normals_.resize(sums.size());
  for (std::size_t v = 0; v < sums.size(); ++v) {
    const double len = sums[v].norm();
    vertex_normals_[v] = len > 0.0 ? jt::Vec3(sums[v] / len) : jt::Vec3::Zero();
  }
  if (shading_ != Shading::Phong) return;

  // Group every face corner and face side by its vertex / vertex pair (sorted keys, no hash maps),
  // summing the sub-triangle shares of the faces around it.
  struct Entry {
    std::uint64_t key;
    std::uint32_t face;
  };
  std::vector<Entry> entries;
  entries.reserve(6 * nf);
  for (std::size_t f = 0; f < nf; ++f) {
    const jt::Tri& t = m.faces[f];
    for (int c = 0; c < 3; ++c) {
      const std::uint64_t a = t[c], b = t[(c + 1) % 3];
      entries.push_back({a << 32 | a, static_cast<std::uint32_t>(f)});
      entries.push_back({std::min(a, b) << 32 | std::max(a, b), static_cast<std::uint32_t>(f)});
    }
  }
  std::sort(entries.begin(), entries.end(),
            [](const Entry& x, const Entry& y) { return x.key != y.key ? x.key < y.key : x.face < y.face; });
  for (std::size_t i = 0; i < entries.size();) {
    const std::uint64_t key = entries[i].key;
    const auto a = static_cast<std::uint32_t>(key >> 32), b = static_cast<std::uint32_t>(key & 0xffffffffu);
    Shared s{{a, b}, entries[i].face, 0.0};
    const double share = a == b ? kCornerShare : kEdgeShare;
    for (; i < entries.size() && entries[i].key == key; ++i) s.weight += share * face_areas_[entries[i].face];
    shared_.push_back(s);
  }
}

jt::Vec3 AppearanceSurface::unit_or_face(const jt::Vec3& n, std::uint32_t f) const {
  const double len = n.norm();
  return len > 0.0 ? jt::Vec3(n / len) : face_normals_[f];
}

jt::Vec3 AppearanceSurface::shading_normal(std::uint32_t f, const std::array<double, 3>& b) const {
  if (shading_ == Shading::Flat) return face_normals_[f];
  const jt::Tri& t = mesh().faces[f];
  return unit_or_face(
      b[0] * vertex_normals_[t[0]] + b[1] * vertex_normals_[t[1]] + b[2] * vertex_normals_[t[2]], f);
}

double AppearanceSurface::integrate(const SampleFn& fn) const {
  return shading_ == Shading::Flat ? integrate_flat(fn) : integrate_phong(fn);
}

double AppearanceSurface::integrate_flat(const SampleFn& fn) const {
  static const std::vector<std::array<double, 3>> centroids = make_centroids();
  const jt::Mesh& m = mesh();
  return deterministic_sum(m.faces.size(), [&](std::size_t f) {
    const jt::Tri& t = m.faces[f];
    double sum = 0.0;
    for (const auto& w : centroids)
      sum += fn(w[0] * m.positions[t[0]] + w[1] * m.positions[t[1]] + w[2] * m.positions[t[2]],
                face_normals_[f]);
    return face_areas_[f] / 16.0 * sum;
  });
}

double AppearanceSurface::integrate_phong(const SampleFn& fn) const {
  const jt::Mesh& m = mesh();
  // Inner points (2,1,1)/4 and its rotations.
  const double inner = deterministic_sum(m.faces.size(), [&](std::size_t f) {
    const jt::Tri& t = m.faces[f];
    double sum = 0.0;
    for (int c = 0; c < 3; ++c) {
      std::array<double, 3> b = {0.25, 0.25, 0.25};
      b[c] = 0.5;
      const jt::Vec3 p = b[0] * m.positions[t[0]] + b[1] * m.positions[t[1]] + b[2] * m.positions[t[2]];
      sum += fn(p, shading_normal(static_cast<std::uint32_t>(f), b));
    }
    return kInnerShare * face_areas_[f] * sum;
  });
  // Mesh vertices, and the points at 1/4, 1/2, 3/4 of each edge.
  const double shared = deterministic_sum(shared_.size(), [&](std::size_t i) {
    const Shared& s = shared_[i];
    const jt::Vec3 &pa = m.positions[s.ends[0]], &pb = m.positions[s.ends[1]];
    const jt::Vec3 &na = vertex_normals_[s.ends[0]], &nb = vertex_normals_[s.ends[1]];
    if (s.ends[0] == s.ends[1]) return s.weight * fn(pa, unit_or_face(na, s.face));
    double sum = 0.0;
    for (double u : {0.25, 0.5, 0.75})
      sum += fn((1 - u) * pa + u * pb, unit_or_face((1 - u) * na + u * nb, s.face));
    return s.weight * sum;
  });
  return inner + shared;
}

}  // namespace jt::metric
