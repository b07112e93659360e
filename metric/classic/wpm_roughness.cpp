#include "metric/classic/wpm_roughness.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/topology.h"
#include "metric/geometry/mesh_graph.h"

namespace jt::metric {

namespace {

// Mean dihedral angle over each face's interior edges (edges with exactly two faces, both with a
// normal); NaN for a face that has none, so it is left out of the statistics rather than counted flat.
std::vector<double> face_dihedral_means(const Mesh& mesh) {
  const std::size_t nf = mesh.num_faces();
  std::vector<Vec3> normals(nf);
  for (std::size_t f = 0; f < nf; ++f) normals[f] = face_normal(mesh, f);
  struct Record {
    std::uint64_t key;
    std::uint32_t face;
  };
  std::vector<Record> records;
  records.reserve(3 * nf);
  for (std::size_t f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) {
      const std::uint64_t a = mesh.faces[f][i], b = mesh.faces[f][(i + 1) % 3];
      if (a == b) continue;
      records.push_back({std::min(a, b) << 32 | std::max(a, b), static_cast<std::uint32_t>(f)});
    }
  tbb::parallel_sort(records.begin(), records.end(),
                     [](const Record& x, const Record& y) { return x.key < y.key; });
  std::vector<double> sum(nf, 0.0);
  std::vector<std::uint32_t> count(nf, 0);
  for (std::size_t i = 0; i < records.size();) {
    std::size_t j = i;
    while (j < records.size() && records[j].key == records[i].key) ++j;
    if (j - i == 2) {  // a border or non-manifold edge has no single dihedral angle
      const std::uint32_t f = records[i].face, g = records[i + 1].face;
      const Vec3& n = normals[f];
      const Vec3& m = normals[g];
      if (n.squaredNorm() > 0.0 && m.squaredNorm() > 0.0) {
        const double angle = std::atan2(n.cross(m).norm(), n.dot(m));
        sum[f] += angle;
        sum[g] += angle;
        ++count[f];
        ++count[g];
      }
    }
    i = j;
  }
  std::vector<double> mean(nf);
  for (std::size_t f = 0; f < nf; ++f) mean[f] = count[f] ? sum[f] / count[f] : std::nan("");
  return mean;
}

// Faces around each vertex, CSR.
struct VertexFaces {
  explicit VertexFaces(const Mesh& mesh) : offsets(mesh.num_vertices() + 1, 0) {
    for (const Tri& t : mesh.faces)
      for (std::uint32_t v : t) ++offsets[v + 1];
    for (std::size_t v = 0; v < mesh.num_vertices(); ++v) offsets[v + 1] += offsets[v];
    faces.resize(offsets.back());
    std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::size_t f = 0; f < mesh.num_faces(); ++f)
      for (std::uint32_t v : mesh.faces[f]) faces[fill[v]++] = static_cast<std::uint32_t>(f);
  }
  std::vector<std::uint32_t> offsets, faces;
};

// Per-thread buffers of the ring walk; stamps avoid clearing the marks between vertices.
struct RingScratch {
  std::vector<std::uint32_t> vertex_stamp, face_stamp;
  std::uint32_t current = 0;
  std::vector<std::uint32_t> layer, next, faces;
  void begin(std::size_t nv, std::size_t nf) {
    if (vertex_stamp.size() != nv || face_stamp.size() != nf) {
      vertex_stamp.assign(nv, 0);
      face_stamp.assign(nf, 0);
      current = 0;
    }
    if (++current == 0) {
      std::fill(vertex_stamp.begin(), vertex_stamp.end(), 0);
      std::fill(face_stamp.begin(), face_stamp.end(), 0);
      current = 1;
    }
    layer.clear();
    next.clear();
    faces.clear();
  }
};

double variance_of(const std::vector<std::uint32_t>& faces, const std::vector<double>& value) {
  double n = 0.0, mean = 0.0;
  for (std::uint32_t f : faces)
    if (!std::isnan(value[f])) {
      mean += value[f];
      n += 1.0;
    }
  if (n < 2.0) return 0.0;
  mean /= n;
  double var = 0.0;
  for (std::uint32_t f : faces)
    if (!std::isnan(value[f])) var += (value[f] - mean) * (value[f] - mean);
  return var / n;
}

// Σ over ring sizes 1..rings of the variance of the face values on the r-ring of v (the faces
// touching a vertex at most r − 1 edges away from v).
double multi_ring_roughness(const Mesh& mesh, const VertexFaces& vf, const std::vector<double>& face_value,
                            std::uint32_t v, int rings, RingScratch& s) {
  s.begin(mesh.num_vertices(), mesh.num_faces());
  s.vertex_stamp[v] = s.current;
  s.layer.push_back(v);
  double total = 0.0;
  for (int r = 1; r <= rings; ++r) {
    s.next.clear();
    for (std::uint32_t u : s.layer)
      for (std::uint32_t i = vf.offsets[u]; i < vf.offsets[u + 1]; ++i) {
        const std::uint32_t f = vf.faces[i];
        if (s.face_stamp[f] == s.current) continue;
        s.face_stamp[f] = s.current;
        s.faces.push_back(f);
        for (std::uint32_t w : mesh.faces[f])
          if (s.vertex_stamp[w] != s.current) {
            s.vertex_stamp[w] = s.current;
            s.next.push_back(w);
          }
      }
    total += variance_of(s.faces, face_value);
    std::swap(s.layer, s.next);
  }
  return total;
}

// One uniform-Laplacian step p += factor·(mean of neighbours − p); boundary vertices stay put so
// an open mesh does not shrink from its border.
void laplacian_step(const MeshGraph& graph, const std::vector<std::uint8_t>& fixed, double factor,
                    const std::vector<Vec3>& in, std::vector<Vec3>& out) {
  tbb::parallel_for(std::uint32_t(0), static_cast<std::uint32_t>(in.size()), [&](std::uint32_t v) {
    const std::uint32_t degree = graph.degree(v);
    if (fixed[v] || degree == 0) {
      out[v] = in[v];
      return;
    }
    Vec3 mean = Vec3::Zero();
    for (const Spoke* s = graph.begin(v); s != graph.end(v); ++s) mean += in[s->to];
    mean /= degree;
    out[v] = in[v] + factor * (mean - in[v]);
  });
}

}  // namespace

double dihedral_roughness(const Mesh& mesh, int rings) {
  if (rings < 1) throw std::invalid_argument("3dwpm1: the number of rings must be at least 1");
  const std::size_t nv = mesh.num_vertices();
  if (nv == 0) return 0.0;
  const std::vector<double> face_value = face_dihedral_means(mesh);
  const VertexFaces vf(mesh);
  std::vector<double> per_vertex(nv, 0.0);
  tbb::enumerable_thread_specific<RingScratch> scratches;
  tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, static_cast<std::uint32_t>(nv), 256),
                    [&](const tbb::blocked_range<std::uint32_t>& r) {
                      RingScratch& scratch = scratches.local();
                      for (std::uint32_t v = r.begin(); v != r.end(); ++v)
                        per_vertex[v] = multi_ring_roughness(mesh, vf, face_value, v, rings, scratch);
                    });
  double sum = 0.0;
  for (double x : per_vertex) sum += x;
  return sum / static_cast<double>(nv);
}

double smoothing_roughness(const Mesh& mesh, int iterations) {
  if (iterations < 0) throw std::invalid_argument("3dwpm2: the smoothing iterations must be >= 0");
  const std::size_t nv = mesh.num_vertices();
  if (nv == 0) return 0.0;
  const double length = mesh.bbox().largest_side();
  if (!(length > 0.0)) return 0.0;

  // Taubin's λ|μ pair for a pass-band of 0.1: removes the high frequencies without the shrinking
  // plain Laplacian smoothing would add to every difference.
  constexpr double kLambda = 0.6307, kMu = -0.6732;
  const MeshGraph graph(mesh);
  const std::vector<std::uint8_t> fixed = boundary_vertex_flags(mesh);
  std::vector<Vec3> smooth = mesh.positions, buffer(nv);
  for (int i = 0; i < iterations; ++i) {
    laplacian_step(graph, fixed, kLambda, smooth, buffer);
    laplacian_step(graph, fixed, kMu, buffer, smooth);
  }

  // Area-weighted vertex normals of the original surface.
  std::vector<Vec3> normal(nv, Vec3::Zero());
  for (const Tri& t : mesh.faces) {
    const Vec3 n =
        (mesh.positions[t[1]] - mesh.positions[t[0]]).cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
    for (std::uint32_t v : t) normal[v] += n;
  }
  double n = 0.0, mean = 0.0;
  std::vector<double> difference(nv, std::nan(""));
  for (std::size_t v = 0; v < nv; ++v) {
    const double norm = normal[v].norm();
    if (graph.degree(static_cast<std::uint32_t>(v)) == 0 || !(norm > 0.0)) continue;
    difference[v] = (mesh.positions[v] - smooth[v]).dot(normal[v] / norm) / length;
    mean += difference[v];
    n += 1.0;
  }
  if (n < 2.0) return 0.0;
  mean /= n;
  double var = 0.0;
  for (double d : difference)
    if (!std::isnan(d)) var += (d - mean) * (d - mean);
  return var / n;
}

WpmResult wpm_from_roughness(double roughness_ref, double roughness_test, double k) {
  if (!(k > 0.0) || !std::isfinite(k)) throw std::invalid_argument("3dwpm: k must be positive");
  // Both roughness measures are dimensionless; below this they are rounding noise (a flat plane's
  // dihedral angles come out around 1e-16 rad), and dividing by them would turn noise into a score.
  constexpr double kNoRoughness = 1e-24;
  WpmResult r;
  r.roughness_ref = roughness_ref;
  r.roughness_test = roughness_test;
  if (!(roughness_ref > kNoRoughness)) {
    if (roughness_test > kNoRoughness)
      throw std::domain_error(
          "the reference has zero roughness, so the relative roughness change is undefined");
    return r;
  }
  r.relative_change = (roughness_test - roughness_ref) / roughness_ref;
  // log(|x| + k) − log(k), written so that small changes keep their digits.
  r.value = std::log1p(std::abs(r.relative_change) / k);
  r.signed_value = r.relative_change < 0.0 ? -r.value : r.value;
  return r;
}

WpmResult wpm1(const Mesh& reference, const Mesh& test, const WpmOptions& options) {
  return wpm_from_roughness(dihedral_roughness(reference, options.rings),
                            dihedral_roughness(test, options.rings), options.k);
}

WpmResult wpm2(const Mesh& reference, const Mesh& test, const WpmOptions& options) {
  return wpm_from_roughness(smoothing_roughness(reference, options.smoothing_iterations),
                            smoothing_roughness(test, options.smoothing_iterations), options.k);
}

}  // namespace jt::metric
