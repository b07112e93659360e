// Writes the README's demo mesh: a blob with smooth lobes and a rough equatorial band.
// Usage: make_demo_mesh OUT.obj [--subdivisions N] [--seed S]
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "core/mesh_io.h"
#include "tuner/demo_mesh.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s OUT.obj|.ply|.glb [--subdivisions N] [--seed S]\n", argv[0]);
    return 2;
  }
  jt::tuner::DemoMeshOptions options;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--subdivisions") {
      options.subdivisions = std::atoi(argv[i + 1]);
    } else if (flag == "--seed") {
      options.seed = static_cast<std::uint32_t>(std::strtoul(argv[i + 1], nullptr, 10));
    } else {
      std::fprintf(stderr, "%s: unknown option %s\n", argv[0], flag.c_str());
      return 2;
    }
  }
  if (options.subdivisions < 0 || options.subdivisions > 8) {
    std::fprintf(stderr, "%s: --subdivisions must be in 0..8\n", argv[0]);
    return 2;
  }
  try {
    const jt::Mesh mesh = jt::tuner::make_demo_mesh(options);
    jt::save_mesh(mesh, argv[1]);
    std::printf("%s: %zu vertices, %zu triangles\n", argv[1], mesh.num_vertices(), mesh.num_faces());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
    return 1;
  }
  return 0;
}
