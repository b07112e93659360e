// One glTF triangle primitive as the asset pipeline carries it: every vertex attribute the file had,
// decoded to floats, and a triangle list over the glTF vertices. Simplification (lod/) and encoding
// (codecs/) take and give this, so no attribute is lost on the way through.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace jt {

// glTF componentType values (glTF 2.0 §3.6.2.2).
enum class ComponentType : int {
  Int8 = 5120,
  Uint8 = 5121,
  Int16 = 5122,
  Uint16 = 5123,
  Uint32 = 5125,
  Float = 5126,
};

struct VertexAttribute {
  std::string semantic;  // "POSITION", "NORMAL", "TANGENT", "TEXCOORD_0", "COLOR_0", "JOINTS_0", ...
  int components = 0;    // 1..4 (SCALAR, VEC2, VEC3, VEC4)
  // How the file stored it, so it can be written back the same way. Normalized integers are decoded
  // to [0, 1] / [-1, 1]; other integers (JOINTS_n, KHR_mesh_quantization) to their integer values.
  ComponentType component_type = ComponentType::Float;
  bool normalized = false;
  std::vector<float> values;  // count() * components, vertex-major

  std::size_t count() const { return components > 0 ? values.size() / std::size_t(components) : 0; }
  const float* at(std::size_t vertex) const { return values.data() + vertex * std::size_t(components); }
};

struct PrimitiveGeometry {
  std::vector<VertexAttribute> attributes;  // POSITION first
  std::vector<std::uint32_t> indices;       // triangle list over the glTF vertices

  std::size_t num_vertices() const { return attributes.empty() ? 0 : attributes.front().count(); }
  std::size_t num_triangles() const { return indices.size() / 3; }
  const VertexAttribute* find(const std::string& semantic) const {
    for (const VertexAttribute& a : attributes)
      if (a.semantic == semantic) return &a;
    return nullptr;
  }
  VertexAttribute* find(const std::string& semantic) {
    for (VertexAttribute& a : attributes)
      if (a.semantic == semantic) return &a;
    return nullptr;
  }
};

}  // namespace jt
