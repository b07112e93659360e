// make_test_assets DIR [NAME...]: writes the project's own small glTF test assets (tests/support/
// gltf_test_assets.h) into DIR, one subfolder each, and prints their paths one per line, for the
// node tests that validate and render what jodtune writes from them. Without names it writes the
// set every tune-and-validate test runs on; with names, those assets (any of the list below).
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "codecs/image_candidates.h"
#include "core/gltf_asset.h"
#include "core/gltf_writer.h"
#include "support/animated_test_assets.h"
#include "support/gltf_test_assets.h"
#include "support/meshopt_test_assets.h"

namespace {

namespace fs = std::filesystem;
using Writer = std::function<jt::test::GltfAsset(const fs::path&)>;

// textured_grid(24) with its image re-encoded (full size, quality 90) by codecs/image_candidates and
// written by the asset writer as d/<file>: how WebP and AVIF textures leave jodtune. The WebP ones
// are lossless, so a render shows the format's path alone: lossy WebP's 4:2:0 chroma blurs the
// checker's red/blue edges by a texel, which at 8 screen pixels per texel is 17% of the pixels.
Writer recoded(const std::string& file, jt::codecs::ImageEncoder encoder, bool fallback) {
  return [=](const fs::path& d) {
    const jt::GltfAsset in = jt::read_gltf_asset(jt::test::textured_grid(d / "source", 24).path.string());
    const std::vector<jt::codecs::ImageUse> uses = jt::codecs::image_uses(in.doc);
    std::vector<jt::ImageReplacement> images;
    for (std::size_t i = 0; i < in.images.size(); ++i) {
      const jt::codecs::EncodedImage e =
          jt::codecs::encode_image_candidate(in.images[i].bytes, uses[i], 1.0, encoder, 90, in.name);
      images.push_back({e.bytes, e.mime});
    }
    jt::ImageReplacements replacements;
    replacements.fallback = fallback;
    for (const jt::ImageReplacement& r : images) replacements.by_image.push_back(&r);
    const fs::path out = d / file;
    jt::write_asset(in, jt::AssetReplacements(in.primitives.size()), out.string(), replacements);
    return jt::test::GltfAsset{out, {out}};
  };
}

const std::map<std::string, Writer>& writers() {
  static const std::map<std::string, Writer> w = {
      {"textured_grid", [](const fs::path& d) { return jt::test::textured_grid(d, 24); }},
      {"two_mesh_scene", jt::test::two_mesh_scene},
      {"skinned_strip", jt::test::skinned_strip},
      {"morph_primitive", jt::test::morph_primitive},
      {"texture_transform", jt::test::texture_transform_material},
      {"grazing_checker", jt::test::grazing_checker},
      {"external", jt::test::external_gltf},
      {"data_uri", jt::test::data_uri_gltf},
      {"emissive", jt::test::emissive_material},
      {"occlusion", jt::test::occlusion_material},
      {"alpha_mask", jt::test::alpha_mask_material},
      {"alpha_blend", jt::test::alpha_blend_material},
      {"skinned_tube_and_box", [](const fs::path& d) { return jt::test::skinned_tube_and_box(d, 2.0); }},
      {"gpu_instanced_boxes", jt::test::gpu_instanced_boxes},
      {"webp_textured", recoded("webp_textured.glb", jt::codecs::ImageEncoder::WebpLossless, false)},
      {"webp_fallback", recoded("webp_fallback.glb", jt::codecs::ImageEncoder::WebpLossless, true)},
      {"avif_textured", recoded("avif_textured.glb", jt::codecs::ImageEncoder::Avif, false)},
      {"meshopt_grid", jt::test::meshopt_grid},
      {"meshopt_skinned_strip", jt::test::meshopt_skinned_strip},
      {"animated_tube", jt::test::animated_tube},
  };
  return w;
}

const std::vector<std::string> kDefault = {"textured_grid",   "two_mesh_scene",    "skinned_strip",
                                           "morph_primitive", "texture_transform", "external",
                                           "data_uri"};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: make_test_assets DIR [NAME...]\n";
    return 2;
  }
  const fs::path dir = argv[1];
  std::vector<std::string> names(argv + 2, argv + argc);
  if (names.empty()) names = kDefault;
  try {
    for (const std::string& name : names) {
      const auto it = writers().find(name);
      if (it == writers().end()) {
        std::cerr << "make_test_assets: no test asset named " << name << "\n";
        return 2;
      }
      std::cout << it->second(dir / name).path.string() << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "make_test_assets: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
