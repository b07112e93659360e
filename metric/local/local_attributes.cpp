#include "metric/local/local_attributes.h"

#include <cmath>
#include <stdexcept>

#include "metric/local/local_attributes_curvature.h"
#include "metric/local/local_attributes_geometry.h"
#include "metric/local/local_attributes_saliency.h"

namespace jt::metric {
namespace {

constexpr const char* kNames[kNumLocalAttributes] = {
    "min_curvature", "max_curvature", "mean_curvature", "gaussian_curvature",
    "shape_index",   "curvedness",    "position",       "dihedral_angle",
    "normal",        "saliency",      "laplacian",      "laplacian_of_gaussian_curvature"};

int index(LocalAttribute a) { return static_cast<int>(a); }

}  // namespace

const char* attribute_name(LocalAttribute a) { return kNames[index(a)]; }

std::optional<LocalAttribute> parse_attribute(std::string_view name) {
  for (int i = 0; i < kNumLocalAttributes; ++i)
    if (name == kNames[i]) return static_cast<LocalAttribute>(i);
  return std::nullopt;
}

std::string attribute_names() {
  std::string names;
  for (const char* n : kNames) {
    if (!names.empty()) names += ", ";
    names += n;
  }
  return names;
}

int attribute_dimensions(LocalAttribute a) {
  return a == LocalAttribute::position || a == LocalAttribute::normal || a == LocalAttribute::laplacian ? 3
                                                                                                        : 1;
}

AttributeScale AttributeScale::of(const Mesh& reference) {
  const BBox box = reference.bbox();
  AttributeScale s;
  s.largest_side = box.largest_side();
  s.diagonal = box.diagonal();
  if (!(s.largest_side > 0.0) || !std::isfinite(s.diagonal))
    throw std::invalid_argument("local attributes: the reference's bounding box is empty or not finite");
  return s;
}

AttributeSet::AttributeSet(const Mesh& mesh, AttributeScale scale, LocalAttributeOptions options)
    : mesh_(mesh), scale_(scale), options_(options), graph_(mesh) {
  if (mesh.faces.empty()) throw std::invalid_argument("local attributes: the mesh has no faces");
}

const AttributeField& AttributeSet::get(LocalAttribute a) {
  auto& slot = fields_[index(a)];
  if (slot) return *slot;
  const std::size_t n = mesh_.num_vertices();
  auto make = [](int dims, std::vector<double> values) {
    auto f = std::make_unique<AttributeField>();
    f->dims = dims;
    f->values = std::move(values);
    return f;
  };
  switch (a) {
    case LocalAttribute::min_curvature:
    case LocalAttribute::max_curvature:
    case LocalAttribute::mean_curvature:
    case LocalAttribute::gaussian_curvature:
    case LocalAttribute::shape_index:
    case LocalAttribute::curvedness: {
      // One tensor pass fills all six, which are usually compared together.
      PrincipalCurvatureField k =
          principal_curvature_field(mesh_, graph_, options_.curvature_radius * scale_.largest_side);
      std::vector<double> mean(n), gauss(n), si(n), curv(n);
      for (std::size_t v = 0; v < n; ++v) {
        mean[v] = 0.5 * (k.kmin[v] + k.kmax[v]);
        gauss[v] = k.kmin[v] * k.kmax[v];
        si[v] = shape_index(k.kmin[v], k.kmax[v]);
        curv[v] = curvedness(k.kmin[v], k.kmax[v]);
      }
      auto fill = [&](LocalAttribute which, std::vector<double>& values) {
        if (!fields_[index(which)]) fields_[index(which)] = make(1, std::move(values));
      };
      fill(LocalAttribute::min_curvature, k.kmin);
      fill(LocalAttribute::max_curvature, k.kmax);
      fill(LocalAttribute::mean_curvature, mean);
      fill(LocalAttribute::gaussian_curvature, gauss);
      fill(LocalAttribute::shape_index, si);
      fill(LocalAttribute::curvedness, curv);
      return *slot;
    }
    case LocalAttribute::position: {
      std::vector<double> p(3 * n);
      for (std::size_t v = 0; v < n; ++v)
        for (int d = 0; d < 3; ++d) p[3 * v + d] = mesh_.positions[v][d];
      slot = make(3, std::move(p));
      break;
    }
    case LocalAttribute::dihedral_angle:
      slot = make(1, mean_dihedral_angles(mesh_, graph_));
      break;
    case LocalAttribute::normal:
      slot = make(3, vertex_normals(mesh_));
      break;
    case LocalAttribute::saliency:
      slot = make(1, mesh_saliency(mesh_, graph_, get(LocalAttribute::mean_curvature).values,
                                   options_.saliency_epsilon * scale_.diagonal));
      break;
    case LocalAttribute::laplacian:
      slot = make(3, graph_laplacian(mesh_, graph_));
      break;
    case LocalAttribute::laplacian_of_gaussian_curvature:
      slot = make(1, laplacian_of_gaussian_curvature(mesh_));
      break;
  }
  return *slot;
}

}  // namespace jt::metric
