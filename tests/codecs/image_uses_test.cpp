// Image uses from materials (codecs/image_uses): roles, alpha under MASK/BLEND, sources named
// through the texture-format extensions, and labels.
#include "codecs/image_uses.h"

#include <gtest/gtest.h>

namespace {

using jt::codecs::ImageKind;
using nlohmann::json;

TEST(ImageUses, FromMaterials) {
  const json doc = json::parse(R"({
    "images": [{}, {}, {}, {}, {}, {}],
    "textures": [{"source": 0}, {"source": 1},
                 {"extensions": {"EXT_texture_webp": {"source": 2}}},
                 {"source": 3}, {"source": 5, "extensions": {"EXT_texture_avif": {"source": 4}}}],
    "materials": [
      {"alphaMode": "BLEND", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}},
       "normalTexture": {"index": 1}},
      {"emissiveTexture": {"index": 2}, "pbrMetallicRoughness": {"baseColorTexture": {"index": 4}}},
      {"pbrMetallicRoughness": {"metallicRoughnessTexture": {"index": 3}}, "occlusionTexture": {"index": 3},
       "extensions": {"KHR_materials_sheen": {"sheenRoughnessTexture": {"index": 3}}}}
    ]})");
  const auto uses = jt::codecs::image_uses(doc);
  ASSERT_EQ(uses.size(), 6u);
  EXPECT_TRUE(uses[0].color);
  EXPECT_TRUE(uses[0].alpha);
  EXPECT_EQ(uses[0].kind(), ImageKind::Color);
  EXPECT_EQ(uses[0].labels, std::vector<std::string>{"baseColor:material 0"});
  EXPECT_EQ(uses[1].kind(), ImageKind::Normal);
  EXPECT_FALSE(uses[1].alpha);
  EXPECT_EQ(uses[1].labels, std::vector<std::string>{"normal:material 0"});
  EXPECT_EQ(uses[2].labels, std::vector<std::string>{"emissive:material 1"});
  EXPECT_EQ(uses[2].kind(), ImageKind::Color);
  EXPECT_FALSE(uses[4].alpha);  // OPAQUE ignores base colour alpha
  EXPECT_EQ(uses[4].labels, std::vector<std::string>{"baseColor:material 1"});
  EXPECT_EQ(uses[5].labels, uses[4].labels);  // the core fallback of the same texture
  EXPECT_EQ(uses[3].kind(), ImageKind::Data);
  EXPECT_TRUE(uses[3].alpha);  // sheen roughness is in alpha
  // In the order the material's members are read (nlohmann::json keeps them sorted by name).
  EXPECT_EQ(uses[3].labels, (std::vector<std::string>{"sheenRoughness:material 2", "occlusion:material 2",
                                                      "metallicRoughness:material 2"}));
}

TEST(ImageUses, MixedOrNoUseIsData) {
  jt::codecs::ImageUse u;
  EXPECT_FALSE(u.used());
  EXPECT_EQ(u.kind(), ImageKind::Data);
  u.normal = u.color = true;
  EXPECT_EQ(u.kind(), ImageKind::Data);
  const json doc = json::parse(R"({"images": [{}], "materials": [{"alphaMode": "MASK"}]})");
  EXPECT_FALSE(jt::codecs::image_uses(doc)[0].used());
}

}  // namespace
