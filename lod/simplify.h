// QEM (Garland–Heckbert) simplification to a triangle target, and chains of levels of detail taken
// from one decimation pass. The decimation engine is hidden behind these functions (lod/decimator.h).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace jt::lod {

struct SimplifyOptions {
  double ratio = 0.5;            // fraction of the input triangles to keep
  std::size_t target_faces = 0;  // 0 = use ratio
  // Boundary vertices never move or disappear, so boundary loops (holes, open rims) stay in place.
  bool lock_boundary = true;
  // Vertices on a normal / texture-coordinate seam never move. Unlocked, a seam vertex may still
  // slide along its seam (never across it), and seam junctions stay fixed.
  bool lock_seams = true;
};

struct SimplifyResult {
  jt::Mesh mesh;
  std::size_t faces = 0;
  // Largest Garland–Heckbert error of any collapse performed: area-weighted sum of squared distances
  // to the planes of the merged faces (mesh units^4, since the weight is an area). 0 when nothing
  // collapsed.
  double max_quadric_error = 0.0;
  bool reached_target = false;
  // Why the target was not reached (empty when it was).
  std::string limit_reason;
  // Faces that could not join the surface as given (edge shared by more than two faces, flipped
  // orientation, pinched vertex): they are decimated as a locked separate patch and welded back, so
  // the output keeps exactly the input's connectivity there.
  std::size_t nonmanifold_faces = 0;
};

SimplifyResult simplify(const jt::Mesh& mesh, const SimplifyOptions& options);

struct LodLevel {
  double ratio = 1.0;  // requested fraction of the input triangles
  jt::Mesh mesh;
  std::size_t faces = 0;
  double max_quadric_error = 0.0;  // over every collapse from the input up to this level
  std::size_t target_faces = 0;
  bool reached_target = false;
  std::string limit_reason;
};

// The default chain: halvings down to 1/32 of the triangles.
inline const std::vector<double> kDefaultChainRatios = {1, 0.5, 0.25, 0.125, 0.0625, 0.03125};

// Levels in the order of `ratios` (sorted descending first), each snapshotted from the same
// decimation pass. The chain stops at the first level that could not be made smaller than the one
// before it; a level that got smaller but missed its target is kept with reached_target = false.
// options.ratio / target_faces are ignored; the locking options apply.
std::vector<LodLevel> simplify_chain(const jt::Mesh& mesh,
                                     const std::vector<double>& ratios = kDefaultChainRatios,
                                     const SimplifyOptions& options = {});

// The triangle count a ratio asks for: round(ratio * faces), at least 1 for a non-empty mesh.
std::size_t target_face_count(std::size_t input_faces, double ratio);

}  // namespace jt::lod
