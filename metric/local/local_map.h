// Per-vertex distortion maps of Guo et al. 2015 (section 4): each vertex of the test mesh is
// projected onto the reference surface, the reference attribute is interpolated there, and the
// difference of attributes (eq. 1 simple, eq. 2 normalised) is optionally Gaussian-averaged over a
// sphere neighbourhood (eq. 3) at scale 0, 0.012·R or 0.036·R (R = the reference's largest
// bounding-box side).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "core/mesh.h"
#include "metric/geometry/surface_projector.h"
#include "metric/local/local_attributes.h"

namespace jt::metric {

enum class AttributeDifference { simple, normalized };
const char* difference_name(AttributeDifference d);
std::optional<AttributeDifference> parse_difference(std::string_view name);

// The averaging radius of scale 0, 1 or 2 (0, 0.012 R, 0.036 R, Lee et al.'s scales). Throws
// std::invalid_argument on another scale.
double averaging_radius(int scale, double largest_side);

// Where each test vertex lands on the reference: its closest point, that point's face and the
// barycentric weights there.
struct SurfaceCorrespondence {
  std::vector<jt::Vec3> point;
  std::vector<std::uint32_t> face;
  std::vector<std::array<double, 3>> weights;
};
SurfaceCorrespondence project_vertices(const SurfaceProjector& reference, const jt::Mesh& test);

struct LocalMapOptions {
  LocalAttributeOptions attributes;
  // Eq. 2's K, as a fraction of the mean |attribute| over the reference: it only has to keep the
  // denominator away from 0 in flat regions (the paper gives no value), and tying it to the
  // attribute's own magnitude keeps it unit-free across attributes and meshes.
  double normalization_floor = 0.1;
};

// Everything one pair needs, computed once and shared by every attribute, difference and scale
// asked of it; keeps references to both meshes, which must outlive it. Not thread-safe (attributes are
// computed on first use); each step is parallel.
class LocalMapper {
 public:
  // Throws std::invalid_argument when a mesh has no faces.
  LocalMapper(const jt::Mesh& reference, const jt::Mesh& test, LocalMapOptions options = {});
  ~LocalMapper();

  // f per test vertex. Eq. 1: |a − ā| (L2 norm for 3D attributes), ā the reference attribute
  // interpolated at the projection (re-normalised for normals; the projected point itself for
  // positions, so the position map is the distance to the reference surface). Eq. 2 for scalars:
  // |a − ā| / (max(|a|, |ā|) + K) — magnitudes, because several attributes are signed and a
  // negative maximum would flip or cancel the denominator. For the 3D attributes eq. 2 has no
  // denominator; the position difference is divided by R instead. Then averaged at `scale`.
  std::vector<double> attribute_map(LocalAttribute attribute, AttributeDifference difference, int scale);
  // Eq. 3 on any per-test-vertex map (e.g. a catalog metric's).
  std::vector<double> average(const std::vector<double>& map, int scale) const;

  double largest_side() const { return scale_.largest_side; }
  const SurfaceCorrespondence& correspondence() const { return correspondence_; }

 private:
  const jt::Mesh& reference_;
  const jt::Mesh& test_;
  LocalMapOptions options_;
  AttributeScale scale_;
  SurfaceProjector projector_;
  SurfaceCorrespondence correspondence_;
  AttributeSet reference_attributes_, test_attributes_;
};

}  // namespace jt::metric
