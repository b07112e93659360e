#include "core/mesh.h"

#include <Eigen/Geometry>  // cross()

#include <limits>

namespace jt {

BBox Mesh::bbox() const {
  BBox box;
  if (positions.empty()) return box;
  box.min = Vec3::Constant(std::numeric_limits<double>::infinity());
  box.max = -box.min;
  for (const Vec3& p : positions) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  return box;
}

Mesh Mesh::geometry_only() const {
  Mesh out;
  out.positions = positions;
  out.faces = faces;
  return out;
}

static Vec3 face_cross(const Mesh& mesh, std::size_t f) {
  const Tri& t = mesh.faces[f];
  const Vec3& a = mesh.positions[t[0]];
  return (mesh.positions[t[1]] - a).cross(mesh.positions[t[2]] - a);
}

Vec3 face_normal(const Mesh& mesh, std::size_t f) {
  const Vec3 c = face_cross(mesh, f);
  const double n = c.norm();
  return n > 0.0 ? Vec3(c / n) : Vec3::Zero();
}

double face_area(const Mesh& mesh, std::size_t f) { return 0.5 * face_cross(mesh, f).norm(); }

double surface_area(const Mesh& mesh) {
  double area = 0.0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) area += face_area(mesh, f);
  return area;
}

}  // namespace jt
