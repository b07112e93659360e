// Writers for every output format. Each writes to a temporary name in the target folder and renames
// (see write_file_atomically), so a failure leaves no partial file. All throw MeshIoError.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace jt {

// Text OBJ with full double precision; "v x y z r g b" when the mesh has colours, vt/vn and
// v/vt/vn corners when it has those attributes.
void save_obj(const Mesh& mesh, const std::string& path);

// An extra per-vertex PLY property (e.g. a distortion value); `values` has one entry per vertex.
struct PlyVertexProperty {
  std::string name;
  std::vector<double> values;
};
// Binary little-endian PLY: double x y z, uchar red green blue when mesh.colors is set, each extra
// property as double, faces as "list uchar uint vertex_indices".
void save_ply(const Mesh& mesh, const std::string& path, const std::vector<PlyVertexProperty>& extra = {});

// Uncompressed glTF 2.0 binary: float32 positions, uint32 indices, NORMAL / TEXCOORD_0 / COLOR_0
// when present. glTF attributes are per vertex, so vertices are split where normals or texture
// coordinates have seams. This is the "no codec" size baseline.
std::vector<std::uint8_t> uncompressed_glb_bytes(const Mesh& mesh);
void save_glb(const Mesh& mesh, const std::string& path);

// Draco quantization used by save_drc. 0 bits means no quantization for that attribute.
struct DrcWriteOptions {
  int position_bits = 16;  // high precision: well below the visibility thresholds jodtune searches
  int normal_bits = 10;
  int texcoord_bits = 12;
  int color_bits = 8;
  int encoding_speed = 5;  // Draco's default trade-off (0 slowest/best .. 10 fastest)
};
std::vector<std::uint8_t> drc_bytes(const Mesh& mesh, const DrcWriteOptions& options = {});
void save_drc(const Mesh& mesh, const std::string& path, const DrcWriteOptions& options = {});

}  // namespace jt
