// One side of the appearance comparison: a mesh's closest-point tree, the normals its shading uses
// and the samples of its surface integral, built once and then only read (safe to share between
// threads).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/mesh.h"
#include "metric/appearance/appearance_shading.h"
#include "metric/geometry/surface_projector.h"

namespace jt::metric {

class AppearanceSurface {
 public:
  // Keeps the welded geometry minus zero-area faces: they have no normal to shade with and no area
  // to sample, so neither side may project onto them. Throws std::invalid_argument naming `role`
  // ("reference", "test") when no face is left.
  AppearanceSurface(const jt::Mesh& mesh, const char* role, Shading shading);

  const jt::Mesh& mesh() const { return projector_.mesh(); }
  const SurfaceProjector& projector() const { return projector_; }
  Shading shading() const { return shading_; }
  double area() const { return area_; }

  // The unit normal the shading sees at barycentric position `b` of face f: the face normal for
  // flat shading; for Phong the normalised interpolation of the vertex normals (the face normal where
  // that interpolation vanishes).
  jt::Vec3 shading_normal(std::uint32_t f, const std::array<double, 3>& b) const;

  // Σ weight · fn(point, shading normal) over the surface integral's samples, the weights summing to
  // the area. Every triangle is split twice 1-to-4 into 16 sub-triangles. Flat shading samples their
  // centroids (1/16 of the area each): its colour jumps at edges. Phong's colour is continuous, so it
  // samples the sub-triangles' corners, each corner getting a third of every sub-triangle around it;
  // corners shared by neighbouring triangles (mesh vertices, the 3 points inside each edge) are
  // evaluated once with the weights summed, which halves the projections. Runs on TBB, summing
  // in a fixed order: the same inputs give the same bits.
  using SampleFn = std::function<double(const jt::Vec3& point, const jt::Vec3& normal)>;
  double integrate(const SampleFn& fn) const;

 private:
  jt::Vec3 unit_or_face(const jt::Vec3& n, std::uint32_t f) const;
  double integrate_flat(const SampleFn& fn) const;
  double integrate_phong(const SampleFn& fn) const;

  SurfaceProjector projector_;
  Shading shading_;
  std::vector<jt::Vec3> face_normals_;
  std::vector<double> face_areas_;
  // Area-weighted sums of the incident face normals, normalised: what a renderer computes for a mesh
  // without stored normals. Stored normals are ignored on purpose: simplification and quantization
  // change the geometry, and the viewer shades what it gets.
  std::vector<jt::Vec3> vertex_normals_;
  double area_ = 0.0;

  // Phong's shared samples: per vertex and per edge, the summed weight and one incident face (whose
  // normal stands in where the interpolated normal vanishes).
  struct Shared {
    std::array<std::uint32_t, 2> ends;  // a vertex has ends[0] == ends[1]
    std::uint32_t face;
    double weight;  // per sample point
  };
  std::vector<Shared> shared_;
};

}  // namespace jt::metric
