// The 12 per-vertex attributes whose differences Guo et al. 2015 (section 4) test as local
// distortion maps, computed for one mesh with lengths taken from the reference's bounding box so that
// the two meshes of a pair are measured alike.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/mesh.h"
#include "metric/geometry/mesh_graph.h"

namespace jt::metric {

enum class LocalAttribute {
  min_curvature,       // K1 = the smaller principal curvature (signed)
  max_curvature,       // K2 = the larger one
  mean_curvature,      // (K1 + K2) / 2
  gaussian_curvature,  // K1 · K2
  shape_index,         // 2/π · atan((K2 + K1) / (K2 − K1)): +1 on a convex sphere, −1 on a concave one
  curvedness,          // sqrt((K1² + K2²) / 2)
  position,            // the vertex (3D)
  dihedral_angle,      // mean over the vertex's interior edges of the angle between the two face normals
  normal,              // area-weighted unit vertex normal (3D)
  saliency,            // Lee et al. 2005 mesh saliency of the mean curvature
  laplacian,           // graph (umbrella) Laplacian p − mean of the neighbours (3D)
  laplacian_of_gaussian_curvature,  // cotangent Laplacian of the angle defect, over its diagonal
};
inline constexpr int kNumLocalAttributes = 12;

const char* attribute_name(LocalAttribute a);
std::optional<LocalAttribute> parse_attribute(std::string_view name);
// All names, comma-separated, for help and errors.
std::string attribute_names();
// 3 for position, normal and laplacian, 1 for the others.
int attribute_dimensions(LocalAttribute a);

// Lengths every attribute of a pair is measured with, from the REFERENCE mesh.
struct AttributeScale {
  double largest_side = 1.0;  // R of Guo et al.: the bounding box's maximum length
  double diagonal = 1.0;      // Lee et al.'s saliency scale is a fraction of the diagonal
  static AttributeScale of(const jt::Mesh& reference);
};

struct LocalAttributeOptions {
  // Curvature tensor radius, as a fraction of R. Guo et al. take the fixed-size sphere
  // neighbourhood "as in" MSDM2 without printing a radius; MSDM2's radii are 0.002–0.004 R and
  // MSDM's 0.005 R. The largest keeps several rings in the region on the coarse meshes tests use.
  double curvature_radius = 0.005;
  // Lee et al.'s ε: the saliency scales are σ = 2ε … 6ε, ε a fraction of the bounding-box diagonal.
  double saliency_epsilon = 0.003;
};

// One attribute over a mesh: dims values per vertex, flattened.
struct AttributeField {
  int dims = 1;
  std::vector<double> values;
  double at(std::size_t v, int d = 0) const { return values[v * dims + d]; }
};

// A mesh's attributes, computed when first asked for (the six curvature attributes share one
// tensor pass) and kept; `mesh` must outlive the set. Not thread-safe; each call is parallel inside.
class AttributeSet {
 public:
  AttributeSet(const jt::Mesh& mesh, AttributeScale scale, LocalAttributeOptions options = {});
  const AttributeField& get(LocalAttribute a);
  const jt::Mesh& mesh() const { return mesh_; }
  const MeshGraph& graph() const { return graph_; }

 private:
  const jt::Mesh& mesh_;
  AttributeScale scale_;
  LocalAttributeOptions options_;
  MeshGraph graph_;
  std::array<std::unique_ptr<AttributeField>, kNumLocalAttributes> fields_;
};

}  // namespace jt::metric
