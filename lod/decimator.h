// The one decimation engine behind lod/simplify.h (internal to lod/).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace jt::lod {

struct LevelSnapshot {
  jt::Mesh mesh;
  std::size_t target = 0;
  std::size_t faces = 0;
  double max_error = 0.0;
  bool reached = false;
  std::string limit_reason;
};

struct DecimationRun {
  std::vector<LevelSnapshot> levels;
  std::size_t nonmanifold_faces = 0;
  std::string stop_reason;  // why the smallest target was not reached; empty when it was
};

// One pass of QEM decimation from `input` down to the smallest of `targets` (face counts, sorted
// descending), snapshotting the mesh as it passes each target. Stops early, after a last snapshot
// with reached = false, when no legal collapse remains; levels below that are not produced.
DecimationRun decimate_levels(const jt::Mesh& input, const std::vector<std::size_t>& targets,
                              bool lock_boundary, bool lock_seams);

}  // namespace jt::lod
