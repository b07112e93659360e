// Image headers (PNG, JPEG, WebP, KTX2): good headers of each kind built byte by byte, each way a
// header can lie, and the images embedded in the real glTF assets of ../shared/assets.
#include "core/image_info.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/crc32.h"
#include "core/file_bytes.h"
#include "core/mesh_io.h"
#include "support/png_writer.h"
#include "support/test_support.h"

namespace {

void be32(std::string& s, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) s += static_cast<char>((v >> shift) & 0xFF);
}
void be16(std::string& s, std::uint32_t v) {
  s += static_cast<char>((v >> 8) & 0xFF);
  s += static_cast<char>(v & 0xFF);
}
void le32(std::string& s, std::uint32_t v) {
  for (int shift = 0; shift < 32; shift += 8) s += static_cast<char>((v >> shift) & 0xFF);
}
void le16(std::string& s, std::uint32_t v) {
  s += static_cast<char>(v & 0xFF);
  s += static_cast<char>((v >> 8) & 0xFF);
}
void le24(std::string& s, std::uint32_t v) {
  le16(s, v & 0xFFFF);
  s += static_cast<char>((v >> 16) & 0xFF);
}

// Signature and an IHDR chunk with a correct CRC: the 33 bytes read_image_info looks at.
std::string png_header(std::uint32_t width, std::uint32_t height, int depth = 8, int colour = 2) {
  std::string s("\x89PNG\r\n\x1A\n", 8);
  be32(s, 13);
  std::string chunk = "IHDR";
  be32(chunk, width);
  be32(chunk, height);
  chunk += static_cast<char>(depth);
  chunk += static_cast<char>(colour);
  chunk += std::string(3, '\0');
  s += chunk;
  be32(s, jt::crc32(chunk));
  return s;
}

std::string segment(std::uint8_t marker, const std::string& payload) {
  std::string s = "\xFF";
  s += static_cast<char>(marker);
  be16(s, static_cast<std::uint32_t>(payload.size() + 2));
  return s + payload;
}

std::string sof_payload(std::uint32_t width, std::uint32_t height) {
  std::string p(1, '\x08');  // precision
  be16(p, height);
  be16(p, width);
  p += '\x03';  // components, three bytes each
  p += std::string("\x01\x22\x00\x02\x11\x01\x03\x11\x01", 9);
  return p;
}

// SOI, APP0 (JFIF), DQT, DHT (C4: in the SOF range but not a frame), then `rest`.
std::string jpeg_prefix() {
  std::string s("\xFF\xD8", 2);
  s += segment(0xE0, std::string("JFIF\0\x01\x02\0\0\x01\0\x01\0\0", 14));
  s += segment(0xDB, std::string(65, '\x01'));
  s += segment(0xC4, std::string(20, '\x02'));
  return s;
}

std::string jpeg(std::uint32_t width, std::uint32_t height, std::uint8_t sof = 0xC0) {
  std::string s = jpeg_prefix();
  s += "\xFF\xFF";  // fill bytes before the next marker
  s += segment(sof, sof_payload(width, height));
  s += segment(0xDA, std::string("\x03\x01\x00\x02\x11\x03\x11\x00\x3F\x00", 10));
  s += std::string("\x12\x34\xFF\x00\x56", 5);
  s += "\xFF\xD9";
  return s;
}

std::string riff(const std::string& fourcc, const std::string& payload) {
  std::string chunk = fourcc;
  le32(chunk, static_cast<std::uint32_t>(payload.size()));
  chunk += payload;
  if (chunk.size() % 2) chunk += '\0';
  std::string s = "RIFF";
  le32(s, static_cast<std::uint32_t>(4 + chunk.size()));
  return s + "WEBP" + chunk;
}

std::string vp8(std::uint32_t width_field, std::uint32_t height_field, bool key_frame = true) {
  std::string p;
  le24(p, key_frame ? 0x10 : 0x11);  // show_frame set; bit 0 clear for a key frame
  p += std::string("\x9D\x01\x2A", 3);
  le16(p, width_field);
  le16(p, height_field);
  p += std::string(8, '\0');
  return riff("VP8 ", p);
}

std::string vp8l(std::uint32_t width, std::uint32_t height) {
  std::string p = "\x2F";
  le32(p, (width - 1) | (height - 1) << 14);
  p += std::string(3, '\0');
  return riff("VP8L", p);
}

std::string vp8x(std::uint32_t width, std::uint32_t height) {
  std::string p(4, '\0');  // flags and reserved bytes
  le24(p, width - 1);
  le24(p, height - 1);
  return riff("VP8X", p);
}

std::string ktx2(std::uint32_t width, std::uint32_t height, std::uint32_t depth = 0,
                 std::uint32_t faces = 1) {
  std::string s("\xABKTX 20\xBB\r\n\x1A\n", 12);
  le32(s, 0);  // vkFormat: VK_FORMAT_UNDEFINED, as Basis Universal payloads use
  le32(s, 1);  // typeSize
  le32(s, width);
  le32(s, height);
  le32(s, depth);
  le32(s, 0);  // layerCount
  le32(s, faces);
  le32(s, 1);                  // levelCount
  le32(s, 1);                  // supercompressionScheme: BasisLZ
  s += std::string(32, '\0');  // index: DFD, KVD, SGD offsets and lengths
  s += std::string(24, '\0');  // one level index entry
  return s;
}

// The exception message, or "" when no exception was thrown.
std::string error_of(const std::string& bytes, const std::string& mime = "") {
  try {
    jt::read_image_info(bytes, mime, "x.gltf: image 2");
  } catch (const jt::MeshIoError& e) {
    return e.what();
  }
  return "";
}

void expect_size(const std::string& bytes, const char* mime, std::uint32_t w, std::uint32_t h) {
  const jt::ImageInfo info = jt::read_image_info(bytes, "", "test");
  EXPECT_EQ(info.mime, mime);
  EXPECT_EQ(info.width, w);
  EXPECT_EQ(info.height, h);
}

TEST(Crc32, MatchesTheStandardCheckValueAndContinues) {
  EXPECT_EQ(jt::crc32("123456789"), 0xCBF43926u);  // the CRC-32 check value
  EXPECT_EQ(jt::crc32(""), 0u);
  EXPECT_EQ(jt::crc32("56789", jt::crc32("1234")), 0xCBF43926u);
}

TEST(ImageInfo, PngHeaderAndWholeEncodedPng) {
  expect_size(png_header(935, 581), "image/png", 935, 581);
  const std::uint8_t a[3] = {255, 0, 0}, b[3] = {0, 0, 255};
  const std::string png = jt::test::encode_png(5, 3, 3, jt::test::checkerboard_rgb(5, 3, 1, a, b));
  const jt::ImageInfo info = jt::read_image_info(png, "image/png", "test");
  EXPECT_EQ(info.width, 5u);
  EXPECT_EQ(info.height, 3u);
}

TEST(ImageInfo, PngLies) {
  EXPECT_EQ(error_of(png_header(4, 4).substr(0, 20)), "x.gltf: image 2: PNG header is truncated");
  EXPECT_EQ(error_of(std::string("\x89PNG", 4)), "x.gltf: image 2: PNG header is truncated");
  std::string bad_crc = png_header(4, 4);
  bad_crc[29] ^= 1;
  EXPECT_EQ(error_of(bad_crc), "x.gltf: image 2: PNG IHDR CRC does not match");
  std::string changed_width = png_header(4, 4);
  changed_width[19] = 5;  // the CRC no longer covers what the header says
  EXPECT_EQ(error_of(changed_width), "x.gltf: image 2: PNG IHDR CRC does not match");
  EXPECT_EQ(error_of(png_header(0, 4)), "x.gltf: image 2: PNG has zero width");
  EXPECT_EQ(error_of(png_header(4, 0)), "x.gltf: image 2: PNG has zero height");
  EXPECT_NE(error_of(png_header(0x80000000u, 4)).find("exceeds 2^31-1"), std::string::npos);
  EXPECT_NE(error_of(png_header(4, 4, 16, 3)).find("colour type 3 with bit depth 16"), std::string::npos);
  std::string crlf = png_header(4, 4);
  crlf[4] = '\n';  // a transfer that turned CRLF into LF
  EXPECT_NE(error_of(crlf).find("PNG signature is damaged"), std::string::npos);
  std::string not_ihdr = png_header(4, 4);
  not_ihdr[12] = 'i';
  EXPECT_EQ(error_of(not_ihdr), "x.gltf: image 2: PNG first chunk is not a 13-byte IHDR");
}

TEST(ImageInfo, DeclaredMimeMustMatchTheBytes) {
  EXPECT_EQ(error_of(jpeg(8, 8), "image/png"),
            "x.gltf: image 2: declared image/png but the bytes are a JPEG");
  EXPECT_EQ(error_of(png_header(8, 8), "image/jpeg"),
            "x.gltf: image 2: declared image/jpeg but the bytes are a PNG");
  EXPECT_EQ(error_of(vp8l(8, 8), "image/png"),
            "x.gltf: image 2: declared image/png but the bytes are a WebP");
  EXPECT_EQ(error_of(ktx2(8, 8), "image/webp"),
            "x.gltf: image 2: declared image/webp but the bytes are a KTX2");
  EXPECT_EQ(error_of(png_header(8, 8), "image/png"), "");
  EXPECT_EQ(error_of(jpeg(8, 8), "image/jpeg"), "");
}

TEST(ImageInfo, JpegWalksSegmentsToTheFrameHeader) {
  expect_size(jpeg(1011, 639), "image/jpeg", 1011, 639);
  expect_size(jpeg(1024, 768, 0xC2), "image/jpeg", 1024, 768);  // progressive
  // A restart marker stands alone, without a length, and must not derail the walk.
  std::string with_rst = jpeg_prefix() + "\xFF\xD0" + segment(0xC1, sof_payload(17, 9));
  expect_size(with_rst, "image/jpeg", 17, 9);
}

TEST(ImageInfo, JpegLies) {
  std::string no_sof = jpeg_prefix() + segment(0xDA, std::string(10, '\x01')) + "\xFF\xD9";
  EXPECT_EQ(error_of(no_sof), "x.gltf: image 2: JPEG has no SOF marker before its image data");
  EXPECT_EQ(error_of(jpeg_prefix() + "\xFF\xD9"),
            "x.gltf: image 2: JPEG reaches its end (EOI) without a SOF marker");
  EXPECT_EQ(error_of(jpeg_prefix()), "x.gltf: image 2: JPEG data ends before a SOF marker");
  EXPECT_EQ(error_of(jpeg_prefix() + "\xFF\xFF"), "x.gltf: image 2: JPEG data ends before a SOF marker");
  // A segment whose length runs past the end of the data.
  std::string long_app = std::string("\xFF\xD8\xFF\xE1\x01\x00", 6) + std::string(20, 'x');
  EXPECT_NE(error_of(long_app).find("runs past the end of the data"), std::string::npos);
  const std::string sof = segment(0xC0, sof_payload(64, 64));
  EXPECT_EQ(error_of(jpeg_prefix() + sof.substr(0, 9)), "x.gltf: image 2: JPEG segment at byte " +
                                                            std::to_string(jpeg_prefix().size()) +
                                                            " (length 17) runs past the end of the data");
  EXPECT_EQ(error_of(jpeg_prefix() + segment(0xC0, sof_payload(0, 64))),
            "x.gltf: image 2: JPEG has zero width");
  EXPECT_EQ(error_of(jpeg_prefix() + segment(0xC0, sof_payload(64, 0))),
            "x.gltf: image 2: JPEG has zero height");
  EXPECT_NE(error_of(jpeg_prefix() + "junk").find("expected a marker at byte"), std::string::npos);
  EXPECT_NE(error_of(std::string("\xFF\xD8\xFF\xE0\x00\x01", 6)).find("has length 1"), std::string::npos);
  EXPECT_EQ(error_of(std::string("\xFF\xD8\xFF\xE0\x00", 5)).find("JPEG data ends inside the marker"), 17u);
}

TEST(ImageInfo, WebpLossyLosslessAndExtended) {
  expect_size(vp8(300, 200), "image/webp", 300, 200);
  expect_size(vp8(300 | 0xC000, 200 | 0x4000), "image/webp", 300, 200);  // upscaling bits are not size
  expect_size(vp8l(16384, 1), "image/webp", 16384, 1);
  expect_size(vp8x(1 << 24, 3), "image/webp", 1 << 24, 3);
}

TEST(ImageInfo, WebpLies) {
  std::string past_end = vp8l(4, 4);
  past_end[4] = static_cast<char>(past_end[4] + 8);  // RIFF size 8 bytes larger than the data
  EXPECT_EQ(error_of(past_end),
            "x.gltf: image 2: WebP RIFF size 28 is larger than the 20 bytes that follow it");
  EXPECT_EQ(error_of(vp8l(4, 4).substr(0, 10)), "x.gltf: image 2: WebP header is truncated");
  EXPECT_EQ(error_of(vp8(0, 5)), "x.gltf: image 2: WebP has zero width");
  EXPECT_EQ(error_of(vp8(5, 0)), "x.gltf: image 2: WebP has zero height");
  EXPECT_EQ(error_of(vp8(5, 5, false)), "x.gltf: image 2: WebP VP8 frame is not a key frame");
  std::string bad_start = vp8(5, 5);
  bad_start[23] = 0;
  EXPECT_NE(error_of(bad_start).find("not 9D 01 2A"), std::string::npos);
  std::string bad_signature = vp8l(4, 4);
  bad_signature[20] = 0x2E;
  EXPECT_NE(error_of(bad_signature).find("VP8L signature"), std::string::npos);
  EXPECT_NE(error_of(riff("ALPH", "1234")).find("not VP8, VP8L or VP8X"), std::string::npos);
  EXPECT_NE(error_of(vp8x(1 << 24, 1 << 24)).find("exceeds 2^32-1"), std::string::npos);
  // A chunk that claims more than the RIFF data holds.
  std::string long_chunk = vp8l(4, 4);
  long_chunk[16] = 100;
  EXPECT_NE(error_of(long_chunk).find("runs past the RIFF data"), std::string::npos);
}

TEST(ImageInfo, Ktx2) {
  expect_size(ktx2(256, 128), "image/ktx2", 256, 128);
  EXPECT_EQ(error_of(ktx2(256, 0)),
            "x.gltf: image 2: KTX2 pixelHeight is 0: a 1D texture, and glTF textures must be 2D");
  EXPECT_EQ(error_of(ktx2(0, 4)), "x.gltf: image 2: KTX2 has zero width");
  EXPECT_NE(error_of(ktx2(4, 4, 4)).find("a 3D texture"), std::string::npos);
  EXPECT_NE(error_of(ktx2(4, 4, 0, 6)).find("faceCount is 6"), std::string::npos);
  EXPECT_EQ(error_of(ktx2(4, 4).substr(0, 40)), "x.gltf: image 2: KTX2 header is truncated");
  std::string damaged = ktx2(4, 4);
  damaged[10] = 'x';
  EXPECT_NE(error_of(damaged).find("KTX2 identifier is damaged"), std::string::npos);
}

TEST(ImageInfo, UnknownBytesAreNamed) {
  EXPECT_EQ(error_of("GIF89a\x01\x00\x01\x00"),
            "x.gltf: image 2: the bytes are a GIF, not a PNG, JPEG, WebP, AVIF or KTX2 image");
  EXPECT_EQ(error_of(std::string("\xABKTX 11\xBB\r\n\x1A\n", 12)),
            "x.gltf: image 2: the bytes are a KTX 1 texture, not a PNG, JPEG, WebP, AVIF or KTX2 image");
  EXPECT_EQ(
      error_of("<svg xmlns=\"http://www.w3.org/2000/svg\"/>"),
      "x.gltf: image 2: the bytes are text (XML, SVG or HTML), not a PNG, JPEG, WebP, AVIF or KTX2 image");
  EXPECT_EQ(
      error_of(std::string("\x00\x01\x02\x03\x04\x05\x06\x07\x08\x09", 10)),
      "x.gltf: image 2: not a PNG, JPEG, WebP, AVIF or KTX2 image (first bytes 00 01 02 03 04 05 06 07)");
  EXPECT_EQ(error_of(""), "x.gltf: image 2: the image is empty (0 bytes)");
  // Mismatched mime types are checked only once the bytes are known to be an image.
  EXPECT_NE(error_of("GIF89a", "image/png").find("a GIF"), std::string::npos);
}

// Every image of a GLB: its bufferView's bytes and declared mimeType.
std::vector<jt::ImageInfo> glb_images(const std::string& path) {
  const std::string file = jt::read_file_bytes(path);
  auto u32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(file.at(at + i));
    return v;
  };
  const std::uint32_t json_length = u32(12);
  const auto doc = nlohmann::json::parse(file.substr(20, json_length));
  const std::size_t bin = 20 + json_length + 8;  // BIN payload follows its 8-byte chunk header
  std::vector<jt::ImageInfo> out;
  const auto& images = doc.at("images");
  for (std::size_t i = 0; i < images.size(); ++i) {
    const auto& view = doc.at("bufferViews").at(images[i].at("bufferView").get<std::size_t>());
    const std::string bytes =
        file.substr(bin + view.value("byteOffset", std::size_t{0}), view.at("byteLength").get<std::size_t>());
    out.push_back(
        jt::read_image_info(bytes, images[i].value("mimeType", ""), path + ": image " + std::to_string(i)));
  }
  return out;
}

TEST(ImageInfo, SharedAssetsImages) {
  JT_REQUIRE_SHARED();
  const auto assets = jt::test::shared_dir() / "assets";
  const auto duck = glb_images((assets / "Duck.glb").string());
  ASSERT_EQ(duck.size(), 1u);
  EXPECT_EQ(duck[0].mime, "image/png");
  EXPECT_EQ(duck[0].width, 512u);
  EXPECT_EQ(duck[0].height, 512u);

  const auto avocado = glb_images((assets / "Avocado.glb").string());
  ASSERT_EQ(avocado.size(), 2u);
  EXPECT_EQ(avocado[0].mime, "image/png");
  EXPECT_EQ(avocado[0].width, 935u);
  EXPECT_EQ(avocado[0].height, 581u);
  EXPECT_EQ(avocado[1].mime, "image/jpeg");
  EXPECT_EQ(avocado[1].width, 1011u);
  EXPECT_EQ(avocado[1].height, 639u);

  const auto cesium = glb_images((assets / "CesiumMan.glb").string());
  ASSERT_EQ(cesium.size(), 1u);
  EXPECT_EQ(cesium[0].mime, "image/jpeg");
  EXPECT_EQ(cesium[0].width, 1024u);
  EXPECT_EQ(cesium[0].height, 1024u);

  const auto box = glb_images((assets / "BoxTextured.glb").string());
  ASSERT_EQ(box.size(), 1u);
  EXPECT_EQ(box[0].mime, "image/png");
  EXPECT_EQ(box[0].width, 256u);
  EXPECT_EQ(box[0].height, 256u);
}

}  // namespace
