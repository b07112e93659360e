// Writes the seed corpus for the fuzz targets: small valid files of every format, built with the
// project's own writers and the same hand-written forms the reader tests use.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "core/mesh_io.h"
#include "core/mesh_writers.h"
#include "core/primitives.h"

namespace fs = std::filesystem;

static void write(const fs::path& dir, const std::string& name, const std::string& bytes) {
  fs::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary) << bytes;
}

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_seeds OUTDIR\n";
    return 2;
  }
  const fs::path out = argv[1];
  jt::Mesh sphere = jt::make_icosphere(1.0, 1);
  jt::Mesh grid = jt::make_grid_plane(2, 1.0);
  grid.colors.assign(grid.positions.size(), jt::Vec3f(0.2f, 0.4f, 0.6f));
  grid.normals = {jt::Vec3f(0, 0, 1)};
  grid.normal_faces.assign(grid.faces.size(), jt::Tri{0, 0, 0});
  grid.texcoords = {jt::Vec2f(0, 0), jt::Vec2f(1, 0), jt::Vec2f(0, 1)};
  grid.texcoord_faces.assign(grid.faces.size(), jt::Tri{0, 1, 2});
  fs::create_directories(out / "obj");
  fs::create_directories(out / "ply");
  fs::create_directories(out / "glb");
  fs::create_directories(out / "drc");
  jt::save_obj(sphere, (out / "obj" / "sphere.obj").string());
  jt::save_obj(grid, (out / "obj" / "grid.obj").string());
  write(out / "obj", "forms.obj",
        "# c\no a\ng b\ns 1\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\r\n"
        "f 1/1/1 2/1/1 3/1/1 4/1/1\nf -4//1 -3//1 -1//1\nf 1/1 2/1 4/1");
  jt::save_ply(sphere, (out / "ply" / "sphere.ply").string());
  jt::save_ply(grid, (out / "ply" / "grid.ply").string(),
               {{"q", std::vector<double>(grid.positions.size(), 0.5)}});
  write(out / "ply", "ascii.ply",
        "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
        "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face 1\n"
        "property list uchar int vertex_indices\nelement tristrips 1\nproperty list int int vertex_indices\n"
        "end_header\n0 0 0 1 2 3\n1 0 0 4 5 6\n1 1 0 7 8 9\n0 1 0 1 1 1\n4 0 1 2 3\n6 0 1 2 -1 1 2 3\n");
  write(out / "ply", "be.ply",
        std::string(
            "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty short x\nproperty short y\n"
            "property short z\nelement face 1\nproperty list uchar ushort vertex_indices\nend_header\n") +
            std::string("\0\0\0\0\0\0\0\1\0\0\0\0\0\0\0\1\0\0\3\0\0\0\1\0\2", 25));
  write(out / "off", "square.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  write(out / "off", "color.off",
        "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2\n");
  write(
      out / "stl", "ascii.stl",
      "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
      "endsolid s\n");
  {
    std::string bin(80, ' ');
    const std::uint32_t n = 1;
    bin.append(reinterpret_cast<const char*>(&n), 4);
    const float tri[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
    bin.append(reinterpret_cast<const char*>(tri), sizeof tri);
    bin.append(2, '\0');
    write(out / "stl", "binary.stl", bin);
  }
  jt::save_glb(sphere, (out / "glb" / "sphere.glb").string());
  jt::save_glb(grid, (out / "glb" / "grid.glb").string());
  jt::save_drc(sphere, (out / "drc" / "sphere.drc").string());
  jt::save_drc(grid, (out / "drc" / "grid.drc").string());
  // The asset round trip starts from the same GLBs.
  fs::create_directories(out / "asset");
  for (const char* f : {"sphere.glb", "grid.glb"}) fs::copy_file(out / "glb" / f, out / "asset" / f);
  return 0;
}
