// Builds a LOD table through the library: QEM levels and the distances (and Unity / Unreal screen
// sizes) at which each may replace the previous one without visible popping (0.7 JOD per swap).
// Usage: build_lod_table MESH
#include <cstdio>
#include <exception>

#include "core/mesh_io.h"
#include "tuner/lod_table.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s MESH\n", argv[0]);
    return 2;
  }
  try {
    const jt::LoadedMesh loaded = jt::load_mesh(argv[1]);
    jt::tuner::LodTableOptions options;  // paper's cumulative criterion, δ = 0.7, 60° camera
    const jt::tuner::LodTable table = jt::tuner::build_lod_table(loaded.mesh, options);
    std::printf("level  ratio    faces  swap distance  unity height  unreal size\n");
    double previous = 0.0;
    for (const auto& row : table.levels) {
      std::printf("%5zu  %5.3f  %7zu  %13.4g  %12.4f  %11.4f\n", row.level, row.ratio, row.faces,
                  row.swap_distance, row.unity_transition_height, row.unreal_screen_size);
      if (row.swap_distance < previous) {
        std::fprintf(stderr, "swap distances decrease at level %zu\n", row.level);
        return 1;
      }
      previous = row.swap_distance;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
    return 1;
  }
  return 0;
}
