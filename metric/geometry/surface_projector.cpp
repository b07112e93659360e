#include "metric/geometry/surface_projector.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace jt::metric {

namespace {
using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using TriangleIt = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIt>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Point to_cgal(const Vec3& p) { return Point(p.x(), p.y(), p.z()); }
}  // namespace

struct SurfaceProjector::Impl {
  Mesh mesh;
  std::vector<Triangle> triangles;  // the tree's primitives point into this
  Tree tree;
};

SurfaceProjector::SurfaceProjector(const Mesh& target) : impl_(std::make_unique<Impl>()) {
  if (target.faces.empty()) throw std::invalid_argument("SurfaceProjector: the target mesh has no faces");
  impl_->mesh.positions = target.positions;
  impl_->mesh.faces = target.faces;
  const auto& pos = impl_->mesh.positions;
  impl_->triangles.reserve(target.faces.size());
  for (const Tri& t : target.faces)
    impl_->triangles.emplace_back(to_cgal(pos[t[0]]), to_cgal(pos[t[1]]), to_cgal(pos[t[2]]));
  impl_->tree.insert(impl_->triangles.cbegin(), impl_->triangles.cend());
  // The k-d tree that seeds each query is built BEFORE the hierarchy: building the hierarchy
  // reorders the primitives, and the seed decides which of several equally close faces is returned.
  // This order (constructor, accelerate_distance_queries(), build on first query) is what the
  // reference implementation gets, and reproducing it moves MSDM2 by up to 1e-4 on noisy pairs.
  // Both are built here rather than lazily, so concurrent queries never race to build them.
  impl_->tree.accelerate_distance_queries();
  impl_->tree.build();
}

SurfaceProjector::~SurfaceProjector() = default;
SurfaceProjector::SurfaceProjector(SurfaceProjector&&) noexcept = default;
SurfaceProjector& SurfaceProjector::operator=(SurfaceProjector&&) noexcept = default;

SurfaceProjector::Hit SurfaceProjector::closest(const Vec3& p) const {
  const auto pp = impl_->tree.closest_point_and_primitive(to_cgal(p));
  Hit hit;
  hit.point = Vec3(pp.first.x(), pp.first.y(), pp.first.z());
  hit.face = static_cast<std::uint32_t>(pp.second - impl_->triangles.cbegin());
  hit.squared_distance = (hit.point - p).squaredNorm();
  return hit;
}

const Mesh& SurfaceProjector::mesh() const { return impl_->mesh; }

std::array<double, 3> barycentric_weights(const Mesh& mesh, std::uint32_t f, const Vec3& p) {
  const Tri& t = mesh.faces[f];
  const Vec3& a = mesh.positions[t[0]];
  const Vec3 e0 = mesh.positions[t[1]] - a;
  const Vec3 e1 = mesh.positions[t[2]] - a;
  const Vec3 d = p - a;
  // Least-squares solve of d ≈ u·e0 + v·e1, i.e. the weights of p's projection onto the plane.
  const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1);
  const double d20 = d.dot(e0), d21 = d.dot(e1);
  const double denom = d00 * d11 - d01 * d01;
  if (!(denom > 0.0)) return {1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0};
  const double v = (d11 * d20 - d01 * d21) / denom;
  const double w = (d00 * d21 - d01 * d20) / denom;
  return {1.0 - v - w, v, w};
}

std::array<double, 3> heron_weights(const Mesh& mesh, std::uint32_t f, const Vec3& q) {
  const Tri& t = mesh.faces[f];
  const Vec3& x1 = mesh.positions[t[0]];
  const Vec3& x2 = mesh.positions[t[1]];
  const Vec3& x3 = mesh.positions[t[2]];
  const double l1 = (x3 - x2).norm(), l2 = (x1 - x3).norm(), l3 = (x1 - x2).norm();
  const double t1 = (x1 - q).norm(), t2 = (x2 - q).norm(), t3 = (x3 - q).norm();
  // Sub-triangle i is q with the edge opposite corner i; its area weighs corner i.
  auto heron = [](double a, double b, double c) {
    const double s = (a + b + c) / 2;
    const double product = s * (s - a) * (s - c) * (s - b);
    return product > 0 ? std::sqrt(product) : 0.0;
  };
  const double a1 = heron(l1, t2, t3), a2 = heron(l2, t1, t3), a3 = heron(l3, t2, t1);
  const double sum = a1 + a2 + a3;
  if (sum > 0) return {a1 / sum, a2 / sum, a3 / sum};
  return {1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0};
}

}  // namespace jt::metric
