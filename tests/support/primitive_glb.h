// Writes generated primitives as a plain GLB (float attributes, uint32 indices, one mesh and one
// node per piece), for tests that need assets of a particular shape: split seams, non-manifold
// fans, coincident or touching primitives, degenerate triangles.
#pragma once

#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/mesh.h"
#include "core/primitive_geometry.h"

namespace jt::test {

struct GlbPiece {
  PrimitiveGeometry geometry;  // float attributes only
  std::array<double, 3> translation{0, 0, 0};
};

// A GLB container around a document and its BIN chunk (padded as the specification asks).
std::string glb_container(const nlohmann::json& doc, const std::string& bin);

void write_pieces_glb(const std::filesystem::path& path, const std::vector<GlbPiece>& pieces);

// A mesh as a primitive: POSITION only, one glTF vertex per mesh vertex.
PrimitiveGeometry primitive_of(const jt::Mesh& mesh);

}  // namespace jt::test
