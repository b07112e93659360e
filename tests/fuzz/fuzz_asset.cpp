// libFuzzer target for the glTF asset reader and the reader -> writer round trip (built by
// scripts/fuzz). Whatever the reader accepts, the writer must write, with every tuned primitive
// replaced by its own geometry stored plainly, and the reader must read that back to the same
// primitives: the same tuned set, the same attribute values, the same triangles.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/gltf_asset.h"
#include "core/gltf_writer.h"
#include "core/mesh_io.h"

namespace {

bool same_geometry(const jt::PrimitiveGeometry& a, const jt::PrimitiveGeometry& b) {
  if (a.indices != b.indices || a.attributes.size() != b.attributes.size()) return false;
  for (const jt::VertexAttribute& x : a.attributes) {
    const jt::VertexAttribute* y = b.find(x.semantic);
    if (!y || y->components != x.components || y->component_type != x.component_type || y->values != x.values)
      return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  jt::GltfAsset asset;
  try {
    asset = jt::parse_gltf_asset(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz-input");
  } catch (const jt::MeshIoError&) {
    return 0;  // rejected cleanly
  }
  std::vector<jt::DracoReplacement> storage(asset.primitives.size());
  jt::AssetReplacements slots(asset.primitives.size(), nullptr);
  for (std::size_t i = 0; i < slots.size(); ++i)
    if (asset.primitives[i].tuned) {
      storage[i].decoded = &asset.primitives[i].geometry;
      slots[i] = &storage[i];
    }
  const jt::AssetFiles files = jt::serialize_asset(asset, slots, jt::AssetFormat::Glb, "round-trip");
  jt::GltfAsset again;
  try {
    again = jt::parse_gltf_asset(files.files.front().second, "round-trip");
  } catch (const jt::MeshIoError&) {
    __builtin_trap();  // the writer wrote something its own reader refuses
  }
  if (again.primitives.size() != asset.primitives.size()) __builtin_trap();
  for (std::size_t i = 0; i < asset.primitives.size(); ++i) {
    if (again.primitives[i].tuned != asset.primitives[i].tuned) __builtin_trap();
    // Strips and fans come back as the triangle lists they were read as.
    if (asset.primitives[i].tuned &&
        !same_geometry(asset.primitives[i].geometry, again.primitives[i].geometry))
      __builtin_trap();
  }
  return 0;
}
