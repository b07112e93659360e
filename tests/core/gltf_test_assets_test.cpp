// The generated glTF test assets (tests/support/gltf_test_assets.h) and the PNG writer behind their
// texture: each asset is written to a temporary folder, its container and JSON are read back, and
// the rules the Khronos validator enforces that matter most here are re-checked from the bytes:
// accessor ranges, POSITION min/max, unit normals and quaternions, skin weights summing to 1.
#include "support/gltf_test_assets.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "core/file_bytes.h"
#include "core/image_info.h"
#include "core/mesh_io.h"
#include "support/png_writer.h"
#include "support/test_support.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::uint32_t le32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(s.at(at + i));
  return v;
}

std::string unbase64(const std::string& s) {
  std::string out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (const char c : s) {
    int v;
    if (c >= 'A' && c <= 'Z')
      v = c - 'A';
    else if (c >= 'a' && c <= 'z')
      v = c - 'a' + 26;
    else if (c >= '0' && c <= '9')
      v = c - '0' + 52;
    else if (c == '+')
      v = 62;
    else if (c == '/')
      v = 63;
    else
      break;  // '=' padding ends the data
    acc = acc << 6 | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((acc >> bits) & 0xFF);
    }
  }
  return out;
}

struct Document {
  json doc;
  std::vector<std::string> buffers;
  fs::path dir;
};

// A .glb read strictly by the container rules, or a .gltf with its external or data-URI buffers.
Document load(const fs::path& path) {
  Document d;
  d.dir = path.parent_path();
  const std::string file = jt::read_file_bytes(path.string());
  if (path.extension() == ".glb") {
    EXPECT_EQ(file.substr(0, 4), "glTF");
    EXPECT_EQ(le32(file, 4), 2u);
    EXPECT_EQ(le32(file, 8), file.size());
    const std::uint32_t json_length = le32(file, 12);
    EXPECT_EQ(json_length % 4, 0u);
    EXPECT_EQ(file.substr(16, 4), "JSON");
    d.doc = json::parse(file.substr(20, json_length));  // trailing space padding is JSON whitespace
    const std::size_t bin_at = 20 + json_length;
    const std::uint32_t bin_length = le32(file, bin_at);
    EXPECT_EQ(bin_length % 4, 0u);
    EXPECT_EQ(file.substr(bin_at + 4, 4), std::string("BIN\0", 4));
    EXPECT_EQ(bin_at + 8 + bin_length, file.size());
    d.buffers.push_back(file.substr(bin_at + 8, bin_length));
    EXPECT_FALSE(d.doc["buffers"][0].contains("uri"));
  } else {
    d.doc = json::parse(file);
    for (const json& b : d.doc["buffers"]) {
      const std::string uri = b["uri"];
      if (uri.rfind("data:", 0) == 0) {
        EXPECT_EQ(uri.rfind("data:application/octet-stream;base64,", 0), 0u);
        d.buffers.push_back(unbase64(uri.substr(uri.find(',') + 1)));
      } else {
        d.buffers.push_back(jt::read_file_bytes((d.dir / uri).string()));
      }
    }
  }
  EXPECT_EQ(d.doc["asset"]["version"], "2.0");
  return d;
}

std::size_t component_size(int type) {
  return type == 5126 || type == 5125 ? 4 : type == 5123 || type == 5122 ? 2 : 1;
}
std::size_t components(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4" || type == "MAT2") return 4;
  if (type == "MAT3") return 9;
  return 16;
}

// An accessor's bytes after checking they lie inside its bufferView and buffer.
std::string accessor_bytes(const Document& d, std::size_t index) {
  const json& a = d.doc["accessors"].at(index);
  const json& v = d.doc["bufferViews"].at(a["bufferView"].get<std::size_t>());
  const std::size_t view_offset = v.value("byteOffset", std::size_t{0});
  const std::size_t length = v["byteLength"];
  EXPECT_EQ(view_offset % 4, 0u);
  EXPECT_FALSE(v.contains("byteStride"));
  const std::string& buffer = d.buffers.at(v["buffer"].get<std::size_t>());
  EXPECT_EQ(d.doc["buffers"][v["buffer"].get<std::size_t>()]["byteLength"], buffer.size());
  EXPECT_LE(view_offset + length, buffer.size());
  const std::size_t bytes =
      a["count"].get<std::size_t>() * components(a["type"]) * component_size(a["componentType"]);
  EXPECT_LE(bytes, length) << "accessor " << index;
  return buffer.substr(view_offset, std::min(bytes, length));
}

std::vector<float> floats_of(const Document& d, std::size_t index) {
  EXPECT_EQ(d.doc["accessors"][index]["componentType"], 5126);
  const std::string b = accessor_bytes(d, index);
  std::vector<float> out(b.size() / 4);
  std::memcpy(out.data(), b.data(), out.size() * 4);
  return out;
}

// min/max declared exactly as the data's own extremes, which the validator requires.
void expect_exact_bounds(const Document& d, std::size_t index) {
  const json& a = d.doc["accessors"][index];
  ASSERT_TRUE(a.contains("min") && a.contains("max")) << "accessor " << index;
  const std::size_t n = components(a["type"]);
  const std::vector<float> v = floats_of(d, index);
  for (std::size_t c = 0; c < n; ++c) {
    float lo = v[c], hi = v[c];
    for (std::size_t i = c; i < v.size(); i += n) lo = std::min(lo, v[i]), hi = std::max(hi, v[i]);
    EXPECT_EQ(a["min"][c].get<double>(), static_cast<double>(lo));
    EXPECT_EQ(a["max"][c].get<double>(), static_cast<double>(hi));
  }
}

void expect_unit_rows(const std::vector<float>& v, std::size_t n) {
  for (std::size_t i = 0; i + n <= v.size(); i += n) {
    double len2 = 0;
    for (std::size_t c = 0; c < n; ++c) len2 += double(v[i + c]) * v[i + c];
    EXPECT_NEAR(std::sqrt(len2), 1.0, 1e-6) << "element " << i / n;
  }
}

int target_of(const Document& d, std::size_t accessor) {
  const json& v = d.doc["bufferViews"][d.doc["accessors"][accessor]["bufferView"].get<std::size_t>()];
  return v.value("target", 0);
}

// Every primitive's attributes, indices and targets, and every animation's inputs and outputs.
void check_document(const Document& d) {
  for (const json& mesh : d.doc["meshes"])
    for (const json& p : mesh["primitives"]) {
      const std::size_t position = p["attributes"]["POSITION"];
      const std::size_t count = d.doc["accessors"][position]["count"];
      expect_exact_bounds(d, position);
      for (const auto& [name, accessor] : p["attributes"].items()) {
        EXPECT_EQ(d.doc["accessors"][accessor.get<std::size_t>()]["count"], count) << name;
        EXPECT_EQ(target_of(d, accessor), 34962) << name;
        if (name == "NORMAL") expect_unit_rows(floats_of(d, accessor), 3);
      }
      const std::size_t indices = p["indices"];
      EXPECT_EQ(target_of(d, indices), 34963);
      EXPECT_EQ(d.doc["accessors"][indices]["componentType"], 5123);
      const std::string ib = accessor_bytes(d, indices);
      EXPECT_EQ(d.doc["accessors"][indices]["count"].get<std::size_t>() % 3, 0u);
      for (std::size_t i = 0; i + 1 < ib.size(); i += 2) {
        std::uint16_t v;
        std::memcpy(&v, ib.data() + i, 2);
        EXPECT_LT(v, count);
      }
      for (const json& t : p.value("targets", json::array())) {
        EXPECT_EQ(d.doc["accessors"][t["POSITION"].get<std::size_t>()]["count"], count);
        expect_exact_bounds(d, t["POSITION"]);
      }
    }
  for (const json& anim : d.doc.value("animations", json::array()))
    for (const json& s : anim["samplers"]) {
      expect_exact_bounds(d, s["input"]);
      const std::vector<float> times = floats_of(d, s["input"]);
      for (std::size_t i = 1; i < times.size(); ++i) EXPECT_LT(times[i - 1], times[i]);
      EXPECT_EQ(d.doc["accessors"][s["output"].get<std::size_t>()]["count"], times.size());
      expect_unit_rows(floats_of(d, s["output"]), 4);
    }
  for (const json& ext : d.doc.value("extensionsRequired", json::array()))
    EXPECT_NE(std::find(d.doc["extensionsUsed"].begin(), d.doc["extensionsUsed"].end(), ext),
              d.doc["extensionsUsed"].end());
}

// Image `i`'s bytes, from its bufferView, file or data URI.
std::string image_bytes(const Document& d, std::size_t i) {
  const json& image = d.doc["images"][i];
  if (image.contains("bufferView")) {
    const json& v = d.doc["bufferViews"][image["bufferView"].get<std::size_t>()];
    EXPECT_FALSE(v.contains("target"));
    return d.buffers[v["buffer"].get<std::size_t>()].substr(v.value("byteOffset", std::size_t{0}),
                                                            v["byteLength"]);
  }
  const std::string uri = image["uri"];
  if (uri.rfind("data:image/png;base64,", 0) == 0) return unbase64(uri.substr(uri.find(',') + 1));
  return jt::read_file_bytes((d.dir / uri).string());
}

void expect_checker_image(const Document& d) {
  ASSERT_EQ(d.doc["images"].size(), 1u);
  const std::string png = image_bytes(d, 0);
  const jt::ImageInfo info = jt::read_image_info(png, d.doc["images"][0].value("mimeType", ""), "image 0");
  EXPECT_EQ(info.mime, "image/png");
  EXPECT_EQ(info.width, 64u);
  EXPECT_EQ(info.height, 64u);
  EXPECT_EQ(png, jt::test::checker_png());
  const json& texture = d.doc["textures"][0];
  EXPECT_EQ(texture["source"], 0);
  EXPECT_EQ(texture["sampler"], 0);
  EXPECT_EQ(d.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"], 0);
  EXPECT_TRUE(d.doc["meshes"][0]["primitives"][0]["attributes"].contains("TEXCOORD_0"));
}

// The raw bytes inside a zlib stream made only of stored deflate blocks, checking its framing.
std::string inflate_stored(const std::string& z) {
  EXPECT_EQ((static_cast<unsigned char>(z[0]) << 8 | static_cast<unsigned char>(z[1])) % 31, 0);
  std::string raw;
  std::size_t p = 2;
  for (bool last = false; !last;) {
    last = z.at(p) & 1;
    EXPECT_EQ((z[p] >> 1) & 3, 0);  // BTYPE 00: stored
    const std::uint32_t len = static_cast<unsigned char>(z[p + 1]) | static_cast<unsigned char>(z[p + 2])
                                                                         << 8;
    const std::uint32_t nlen = static_cast<unsigned char>(z[p + 3]) | static_cast<unsigned char>(z[p + 4])
                                                                          << 8;
    EXPECT_EQ(len ^ 0xFFFFu, nlen);
    raw += z.substr(p + 5, len);
    p += 5 + len;
  }
  std::uint32_t adler = 0;
  for (int i = 0; i < 4; ++i) adler = adler << 8 | static_cast<unsigned char>(z.at(p + i));
  EXPECT_EQ(adler, jt::test::adler32(raw));
  EXPECT_EQ(p + 4, z.size());
  return raw;
}

TEST(PngWriter, Adler32CheckValue) {
  EXPECT_EQ(jt::test::adler32("Wikipedia"), 0x11E60398u);
  EXPECT_EQ(jt::test::adler32(""), 1u);
}

TEST(PngWriter, ScanlinesSurviveStoredBlocksAcrossTheBlockLimit) {
  // 200 x 120 RGBA is 96,120 bytes of scanlines: two stored blocks.
  std::vector<std::uint8_t> px(200 * 120 * 4);
  for (std::size_t i = 0; i < px.size(); ++i) px[i] = static_cast<std::uint8_t>(i * 7 + i / 800);
  const std::string png = jt::test::encode_png(200, 120, 4, px);
  const jt::ImageInfo info = jt::read_image_info(png, "image/png", "test");
  EXPECT_EQ(info.width, 200u);
  EXPECT_EQ(info.height, 120u);
  EXPECT_EQ(png[25], 6);  // colour type RGBA
  // Chunks: IHDR (8 + 13 + 4 bytes from byte 8), then IDAT, then IEND.
  const std::size_t idat = 8 + 25;
  std::uint32_t length = 0;
  for (int i = 0; i < 4; ++i) length = length << 8 | static_cast<unsigned char>(png[idat + i]);
  ASSERT_EQ(png.substr(idat + 4, 4), "IDAT");
  const std::string raw = inflate_stored(png.substr(idat + 8, length));
  ASSERT_EQ(raw.size(), 120u * (200 * 4 + 1));
  for (std::size_t y = 0; y < 120; ++y) {
    EXPECT_EQ(raw[y * 801], '\0');  // filter None
    EXPECT_EQ(std::memcmp(raw.data() + y * 801 + 1, px.data() + y * 800, 800), 0) << "row " << y;
  }
  EXPECT_EQ(png.substr(png.size() - 12), std::string("\0\0\0\0IEND\xAE\x42\x60\x82", 12));
  EXPECT_THROW(jt::test::encode_png(2, 2, 3, px), std::invalid_argument);
  EXPECT_THROW(jt::test::encode_png(2, 2, 2, px), std::invalid_argument);
}

TEST(PngWriter, CheckerboardAlternatesColours) {
  const std::uint8_t a[3] = {1, 2, 3}, b[3] = {4, 5, 6};
  const auto px = jt::test::checkerboard_rgb(4, 4, 2, a, b);
  ASSERT_EQ(px.size(), 48u);
  EXPECT_EQ(px[0], 1);            // (0, 0): a
  EXPECT_EQ(px[2 * 3], 4);        // (2, 0): b
  EXPECT_EQ(px[(2 * 4) * 3], 4);  // (0, 2): b
  EXPECT_EQ(px[(2 * 4 + 2) * 3], 1);
}

TEST(GltfTestAssets, Base64RoundTrips) {
  EXPECT_EQ(jt::test::base64(""), "");
  EXPECT_EQ(jt::test::base64("f"), "Zg==");
  EXPECT_EQ(jt::test::base64("fo"), "Zm8=");
  EXPECT_EQ(jt::test::base64("foobar"), "Zm9vYmFy");
  std::string all;
  for (int i = 0; i < 256; ++i) all += static_cast<char>(i);
  EXPECT_EQ(unbase64(jt::test::base64(all)), all);
}

TEST(GltfTestAssets, TexturedQuad) {
  jt::test::TempDir dir;
  const auto asset = jt::test::textured_quad(dir.path());
  ASSERT_TRUE(fs::is_regular_file(asset.path));
  EXPECT_EQ(asset.files, std::vector<fs::path>{asset.path});
  const Document d = load(asset.path);
  check_document(d);
  expect_checker_image(d);
  const json& p = d.doc["meshes"][0]["primitives"][0];
  EXPECT_EQ(d.doc["accessors"][p["attributes"]["POSITION"].get<std::size_t>()]["count"], 4);
  EXPECT_EQ(d.doc["accessors"][p["indices"].get<std::size_t>()]["count"], 6);
  const auto m = jt::load_mesh(asset.path.string());
  EXPECT_EQ(m.mesh.num_vertices(), 4u);
  EXPECT_EQ(m.mesh.num_faces(), 2u);
  EXPECT_TRUE(m.mesh.has_texcoords());
}

TEST(GltfTestAssets, TexturedGrid) {
  jt::test::TempDir dir;
  const auto asset = jt::test::textured_grid(dir.path(), 5);
  const Document d = load(asset.path);
  check_document(d);
  expect_checker_image(d);
  const auto m = jt::load_mesh(asset.path.string());
  EXPECT_EQ(m.mesh.num_vertices(), 36u);
  EXPECT_EQ(m.mesh.num_faces(), 50u);
  const auto box = m.mesh.bbox();
  EXPECT_DOUBLE_EQ(box.min.x(), 0.0);
  EXPECT_DOUBLE_EQ(box.max.y(), 1.0);
  EXPECT_THROW(jt::test::textured_grid(dir.path(), 0), std::invalid_argument);
  EXPECT_THROW(jt::test::textured_grid(dir.path(), 255), std::invalid_argument);
}

TEST(GltfTestAssets, TwoMeshScene) {
  jt::test::TempDir dir;
  const auto asset = jt::test::two_mesh_scene(dir.path());
  const Document d = load(asset.path);
  check_document(d);
  const json& nodes = d.doc["nodes"];
  ASSERT_EQ(nodes.size(), 4u);
  EXPECT_EQ(nodes[0]["children"], json({1, 2}));
  expect_unit_rows({nodes[0]["rotation"][0].get<float>(), nodes[0]["rotation"][1].get<float>(),
                    nodes[0]["rotation"][2].get<float>(), nodes[0]["rotation"][3].get<float>()},
                   4);
  EXPECT_EQ(nodes[0]["extras"]["index"], 7);
  EXPECT_EQ(nodes[1]["matrix"].size(), 16u);
  EXPECT_FALSE(nodes[1].contains("translation"));
  EXPECT_EQ(nodes[3]["camera"], 0);
  EXPECT_EQ(d.doc["cameras"][0]["type"], "perspective");
  EXPECT_EQ(d.doc["asset"]["extras"]["test_asset"], "two_mesh_scene");
  EXPECT_EQ(d.doc["extensionsUsed"], json({"EXT_jodtune_test_unknown"}));
  EXPECT_FALSE(d.doc.contains("extensionsRequired"));
  EXPECT_TRUE(d.doc["materials"][0]["extensions"].contains("EXT_jodtune_test_unknown"));
  EXPECT_EQ(d.doc["scenes"][0]["nodes"], json({0, 3}));
  // Through the project's reader: both meshes, placed by the hierarchy (welding merges the box's
  // face-split corners: 25 grid + 8 box positions).
  const auto m = jt::load_mesh(asset.path.string());
  EXPECT_EQ(m.mesh.num_faces(), 32u + 12u);
  EXPECT_EQ(m.mesh.num_vertices(), 25u + 8u);
}

TEST(GltfTestAssets, SkinnedStrip) {
  jt::test::TempDir dir;
  const auto asset = jt::test::skinned_strip(dir.path());
  const Document d = load(asset.path);
  check_document(d);
  const json& attributes = d.doc["meshes"][0]["primitives"][0]["attributes"];
  const std::size_t joints = attributes["JOINTS_0"], weights = attributes["WEIGHTS_0"];
  EXPECT_EQ(d.doc["accessors"][joints]["componentType"], 5121);
  EXPECT_EQ(d.doc["accessors"][joints]["type"], "VEC4");
  const std::string j = accessor_bytes(d, joints);
  const std::vector<float> w = floats_of(d, weights);
  ASSERT_EQ(w.size(), 27u * 4);
  ASSERT_EQ(j.size(), 27u * 4);
  const json& skin = d.doc["skins"][0];
  ASSERT_EQ(skin["joints"].size(), 3u);
  for (std::size_t v = 0; v < 27; ++v) {
    float sum = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      sum += w[4 * v + k];
      EXPECT_LT(static_cast<unsigned char>(j[4 * v + k]), 3);
      if (w[4 * v + k] == 0.0f) {
        EXPECT_EQ(j[4 * v + k], 0) << "vertex " << v;
      }
      EXPECT_GE(w[4 * v + k], 0.0f);
    }
    EXPECT_EQ(sum, 1.0f) << "vertex " << v;
  }
  const std::vector<float> ibm = floats_of(d, skin["inverseBindMatrices"]);
  ASSERT_EQ(ibm.size(), 3u * 16);
  EXPECT_EQ(d.doc["accessors"][skin["inverseBindMatrices"].get<std::size_t>()]["type"], "MAT4");
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(ibm[16 * k + 13], -static_cast<float>(k));
    EXPECT_EQ(ibm[16 * k + 15], 1.0f);
  }
  const json& channel = d.doc["animations"][0]["channels"][0];
  EXPECT_EQ(channel["target"]["path"], "rotation");
  EXPECT_EQ(channel["target"]["node"], skin["joints"][1]);
  EXPECT_EQ(d.doc["animations"][0]["samplers"][0]["interpolation"], "LINEAR");
  EXPECT_FALSE(d.doc["nodes"][0].contains("translation"));
  const auto m = jt::load_mesh(asset.path.string());
  EXPECT_EQ(m.mesh.num_faces(), 32u);
}

TEST(GltfTestAssets, MorphPrimitive) {
  jt::test::TempDir dir;
  const auto asset = jt::test::morph_primitive(dir.path());
  const Document d = load(asset.path);
  check_document(d);
  const json& mesh = d.doc["meshes"][0];
  EXPECT_EQ(mesh["weights"], json({0.5}));
  ASSERT_EQ(mesh["primitives"][0]["targets"].size(), 1u);
  const std::vector<float> dz = floats_of(d, mesh["primitives"][0]["targets"][0]["POSITION"]);
  ASSERT_EQ(dz.size(), 25u * 3);
  EXPECT_EQ(dz[3 * 0 + 2], 0.0f);         // corner stays
  EXPECT_EQ(dz[3 * (5 + 1) + 2], 0.25f);  // interior vertex (1, 1) lifts
}

TEST(GltfTestAssets, TextureTransformMaterial) {
  jt::test::TempDir dir;
  const auto asset = jt::test::texture_transform_material(dir.path());
  const Document d = load(asset.path);
  check_document(d);
  expect_checker_image(d);
  const json& t = d.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"]
                       ["KHR_texture_transform"];
  EXPECT_EQ(t["scale"], json({2.0, 2.0}));
  EXPECT_EQ(t["offset"].size(), 2u);
  EXPECT_TRUE(t["rotation"].is_number());
  EXPECT_EQ(d.doc["extensionsUsed"], json({"KHR_texture_transform"}));
  EXPECT_EQ(d.doc["extensionsRequired"], json({"KHR_texture_transform"}));
}

TEST(GltfTestAssets, ExternalGltf) {
  jt::test::TempDir dir;
  const auto asset = jt::test::external_gltf(dir.path());
  ASSERT_EQ(asset.files.size(), 3u);
  for (const auto& f : asset.files) EXPECT_TRUE(fs::is_regular_file(f)) << f;
  EXPECT_EQ(asset.path.filename(), "asset.gltf");
  const Document d = load(asset.path);
  EXPECT_EQ(d.doc["buffers"][0]["uri"], "asset.bin");
  EXPECT_EQ(d.doc["images"][0]["uri"], "texture.png");
  check_document(d);
  expect_checker_image(d);
  const auto m = jt::load_mesh(asset.path.string());
  EXPECT_EQ(m.mesh.num_faces(), 32u);
}

TEST(GltfTestAssets, DataUriGltf) {
  jt::test::TempDir dir;
  const auto asset = jt::test::data_uri_gltf(dir.path());
  ASSERT_EQ(asset.files.size(), 1u);
  const Document d = load(asset.path);
  EXPECT_EQ(d.doc["images"][0]["uri"].get<std::string>().rfind("data:image/png;base64,", 0), 0u);
  check_document(d);
  expect_checker_image(d);
  const auto m = jt::load_mesh(asset.path.string());
  EXPECT_EQ(m.mesh.num_faces(), 32u);
}

}  // namespace
