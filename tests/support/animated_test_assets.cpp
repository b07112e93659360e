// The animated test asset (glTF 2.0 §3.11: samplers, channels, float inputs with min/max).
#include "support/animated_test_assets.h"

#include <cmath>
#include <cstring>

#include "core/file_bytes.h"
#include "support/meshopt_test_assets.h"

namespace jt::test {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Appends floats to the binary chunk as a new view and accessor; returns the accessor.
std::size_t add_floats(json& doc, std::string& bin, const std::vector<float>& v, int components,
                       const char* type, bool bounds) {
  while (bin.size() % 4) bin.push_back('\0');
  json view = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", v.size() * 4}};
  bin.append(reinterpret_cast<const char*>(v.data()), v.size() * 4);
  doc["bufferViews"].push_back(view);
  json acc = {{"bufferView", doc["bufferViews"].size() - 1},
              {"componentType", 5126},
              {"count", v.size() / components},
              {"type", type}};
  if (bounds) {
    acc["min"] = {v.front()};
    acc["max"] = {v.back()};
  }
  doc["accessors"].push_back(acc);
  return doc["accessors"].size() - 1;
}

}  // namespace

GltfAsset animated_tube(const fs::path& dir) {
  fs::create_directories(dir);
  GlbParts p = split_glb_file(skinned_tube_and_box(dir / "animated-source", 1.0).path);
  fs::remove_all(dir / "animated-source");
  std::vector<float> times, rotation, ramp, scale, steps;
  for (int k = 0; k < kAnimatedTubeKeys; ++k) {
    const double t = k / 60.0;
    times.push_back(float(t));
    const double half = 0.5 * (30.0 + 40.0 * std::sin(M_PI * t)) * M_PI / 180.0;
    rotation.insert(rotation.end(), {0.0f, 0.0f, float(std::sin(half)), float(std::cos(half))});
    ramp.insert(ramp.end(), {float(0.25 * t), 0.0f, 0.0f});
    scale.insert(scale.end(), {1.0f, 1.0f, 1.0f});
    steps.insert(steps.end(), {1.5f, float(0.5 + 0.25 * std::floor(2 * t)), 0.0f});
  }
  json& doc = p.doc;
  const std::size_t input = add_floats(doc, p.bin, times, 1, "SCALAR", true);
  const std::size_t outputs[4] = {
      add_floats(doc, p.bin, rotation, 4, "VEC4", false), add_floats(doc, p.bin, ramp, 3, "VEC3", false),
      add_floats(doc, p.bin, scale, 3, "VEC3", false), add_floats(doc, p.bin, steps, 3, "VEC3", false)};
  json samplers = json::array(), channels = json::array();
  const char* paths[4] = {"rotation", "translation", "scale", "translation"};
  const int nodes[4] = {3, 2, 4, 5};
  for (int s = 0; s < 4; ++s) {
    samplers.push_back(
        {{"input", input}, {"output", outputs[s]}, {"interpolation", s == 3 ? "STEP" : "LINEAR"}});
    channels.push_back({{"sampler", s}, {"target", {{"node", nodes[s]}, {"path", paths[s]}}}});
  }
  doc["animations"] = json::array({{{"name", "wave"}, {"samplers", samplers}, {"channels", channels}}});
  const fs::path path = dir / "animated_tube.glb";
  write_file_atomically(path.string(), join_glb(p));
  return {path, {path}};
}

fs::path edited_animated_tube(const fs::path& dir, const std::string& name,
                              void (*edit)(json& doc, std::string& bin)) {
  GlbParts p = split_glb_file(animated_tube(dir / ("source-" + name)).path);
  fs::remove_all(dir / ("source-" + name));
  edit(p.doc, p.bin);
  const fs::path path = dir / name;
  write_file_atomically(path.string(), join_glb(p));
  return path;
}

}  // namespace jt::test
