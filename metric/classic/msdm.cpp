#include "metric/classic/msdm.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "metric/geometry/curvature_tensor.h"
#include "metric/geometry/mesh_graph.h"
#include "metric/geometry/sphere_walk.h"

namespace jt::metric {

namespace {

// A third of the 1-ring area per vertex: the barycentric cells tile the surface, and each cell holds
// exactly half of every edge incident to its vertex, which is what the tensor below integrates.
std::vector<double> cell_areas(const Mesh& mesh) {
  std::vector<double> area(mesh.num_vertices(), 0.0);
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const double third = face_area(mesh, f) / 3.0;
    for (std::uint32_t v : mesh.faces[f]) area[v] += third;
  }
  return area;
}

// L, C or S with the zero-denominator conventions of the header.
double ratio_or_convention(double numerator, double denominator, double when_only_one_side) {
  if (denominator > 0.0) return numerator / denominator;
  return numerator > 0.0 ? when_only_one_side : 0.0;
}

struct WindowScratch {
  WalkScratch walk;
  std::vector<std::uint32_t> window;
};

// The vertices reachable from o through edges without leaving the sphere of radius r around it.
void gather_window(const MeshGraph& graph, const std::vector<Vec3>& pos, std::uint32_t o, double r,
                   WindowScratch& s) {
  s.window.clear();
  s.walk.begin(pos.size());
  s.walk.join(o, 1);
  s.walk.stack.push_back({o, 1});
  const double r2 = r * r;
  while (!s.walk.stack.empty()) {
    const std::uint32_t p = s.walk.stack.back().vertex;
    s.walk.stack.pop_back();
    s.window.push_back(p);
    for (const Spoke* e = graph.begin(p); e != graph.end(p); ++e) {
      if (s.walk.regions(e->to)) continue;
      if ((pos[e->to] - pos[o]).squaredNorm() > r2) continue;
      s.walk.join(e->to, 1);
      s.walk.stack.push_back({e->to, 1});
    }
  }
}

double local_msdm(const std::vector<std::uint32_t>& window, const std::vector<double>& ca,
                  const std::vector<double>& cb) {
  const double n = static_cast<double>(window.size());
  double mu_a = 0.0, mu_b = 0.0;
  for (std::uint32_t v : window) {
    mu_a += ca[v];
    mu_b += cb[v];
  }
  mu_a /= n;
  mu_b /= n;
  // Two passes: the one-pass E[x²] − E[x]² would leave rounding noise where both windows agree.
  double var_a = 0.0, var_b = 0.0, cov = 0.0;
  for (std::uint32_t v : window) {
    const double da = ca[v] - mu_a, db = cb[v] - mu_b;
    var_a += da * da;
    var_b += db * db;
    cov += da * db;
  }
  const double sigma_a = std::sqrt(var_a / n), sigma_b = std::sqrt(var_b / n);
  cov /= n;
  const double l = ratio_or_convention(std::abs(mu_a - mu_b), std::max(mu_a, mu_b), 1.0);
  const double c = ratio_or_convention(std::abs(sigma_a - sigma_b), std::max(sigma_a, sigma_b), 1.0);
  const double sigma_ab = sigma_a * sigma_b;
  // Only one window varying: no structure in common, the largest dissimilarity.
  const double s = sigma_ab > 0.0 ? std::abs(sigma_ab - cov) / sigma_ab : (sigma_a == sigma_b ? 0.0 : 1.0);
  return std::cbrt(0.4 * l * l * l + 0.4 * c * c * c + 0.2 * s * s * s);
}

}  // namespace

std::vector<double> msdm_curvature(const Mesh& mesh, double scale_length) {
  const MeshGraph graph(mesh);
  const std::vector<Vec3> normals = unit_face_normals_or_nan(mesh);
  const std::vector<double> area = cell_areas(mesh);
  std::vector<double> curvature(mesh.num_vertices(), 0.0);
  tbb::parallel_for(std::uint32_t(0), static_cast<std::uint32_t>(mesh.num_vertices()), [&](std::uint32_t v) {
    Eigen::Matrix3d tensor = Eigen::Matrix3d::Zero();
    bool any = false;
    for (const Spoke* s = graph.begin(v); s != graph.end(v); ++s) {
      if (s->is_border()) continue;
      const Vec3 edge = mesh.positions[s->to] - mesh.positions[v];
      const double length = edge.norm();
      const Vec3 unit = edge / length;
      const Vec3& n_in = normals[s->face_in];
      const Vec3& n_out = normals[s->face_out];
      // Signed angle between the normals, the sign fixed by the edge direction as in MSDM2's tensor;
      // atan2 keeps angles beyond 90° that asin would fold back.
      const double beta = std::atan2(n_in.cross(n_out).dot(unit), n_in.dot(n_out));
      tensor.noalias() += (beta * 0.5 * length) * (unit * unit.transpose());
      any = true;
    }
    if (!any || !(area[v] > 0.0)) return;
    const PrincipalCurvatures k = principal_curvatures(tensor / area[v]);
    if (k.valid) curvature[v] = 0.5 * (std::abs(k.k1) + std::abs(k.k2)) * scale_length;
  });
  return curvature;
}

MsdmResult msdm(const Mesh& reference, const Mesh& test, const MsdmOptions& options, bool want_map) {
  if (reference.num_vertices() == 0) throw std::invalid_argument("msdm: the reference mesh has no vertices");
  if (reference.num_vertices() != test.num_vertices() || reference.faces != test.faces)
    throw std::invalid_argument("msdm: the meshes must share vertex count and face list (" +
                                std::to_string(reference.num_vertices()) + " and " +
                                std::to_string(test.num_vertices()) + " vertices)");
  if (!(options.radius_fraction > 0.0) || !std::isfinite(options.radius_fraction))
    throw std::invalid_argument("msdm: the window radius fraction must be positive");

  const double length_ref = reference.bbox().largest_side();
  const double length_test = test.bbox().largest_side();
  const std::vector<double> ca = msdm_curvature(reference, length_ref);
  const std::vector<double> cb = msdm_curvature(test, length_test);

  MsdmResult result;
  result.radius = options.radius_fraction * length_ref;
  const MeshGraph graph(reference);
  const std::size_t n = reference.num_vertices();
  std::vector<double> local(n, 0.0);
  std::vector<std::uint32_t> window_size(n, 0);
  tbb::enumerable_thread_specific<WindowScratch> scratches;
  tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, static_cast<std::uint32_t>(n), 256),
                    [&](const tbb::blocked_range<std::uint32_t>& r) {
                      WindowScratch& scratch = scratches.local();
                      for (std::uint32_t v = r.begin(); v != r.end(); ++v) {
                        gather_window(graph, reference.positions, v, result.radius, scratch);
                        local[v] = local_msdm(scratch.window, ca, cb);
                        window_size[v] = static_cast<std::uint32_t>(scratch.window.size());
                      }
                    });
  double cubes = 0.0, windows = 0.0;
  for (std::size_t v = 0; v < n; ++v) {
    cubes += local[v] * local[v] * local[v];
    windows += window_size[v];
  }
  result.value = std::cbrt(cubes / static_cast<double>(n));
  result.mean_window = windows / static_cast<double>(n);
  if (want_map) result.local = std::move(local);
  return result;
}

}  // namespace jt::metric
