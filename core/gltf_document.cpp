// GLB chunks, JSON and URIs of a glTF document (glTF 2.0 §4.4, §3.8; RFC 2397 for data URIs).
#include "core/gltf_document.h"

#include <cstdint>
#include <cstring>

#include "core/file_bytes.h"
#include "core/mesh_io.h"

namespace jt::gltf {

namespace {

std::uint32_t le32(const char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

int base64_value(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+' || c == '-') return 62;
  if (c == '/' || c == '_') return 63;
  return -1;
}

// Percent-decodes a relative URI path (glTF URIs are RFC 3986 references).
std::string percent_decode(const std::string& uri, const std::string& name, const std::string& what) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] != '%') {
      out.push_back(uri[i]);
      continue;
    }
    auto hex = [](char c) {
      if (c >= '0' && c <= '9') return c - '0';
      if (c >= 'a' && c <= 'f') return c - 'a' + 10;
      if (c >= 'A' && c <= 'F') return c - 'A' + 10;
      return -1;
    };
    if (i + 2 >= uri.size() || hex(uri[i + 1]) < 0 || hex(uri[i + 2]) < 0)
      throw MeshIoError(name + ": glTF: " + what + ": bad percent escape in URI '" + uri + "'");
    out.push_back(static_cast<char>(hex(uri[i + 1]) * 16 + hex(uri[i + 2])));
    i += 2;
  }
  return out;
}

}  // namespace

Container split_glb(std::string_view bytes, const std::string& name) {
  if (bytes.size() < 20 || std::memcmp(bytes.data(), "glTF", 4) != 0)
    throw MeshIoError(name + ": byte 0: expected the 'glTF' magic of a binary glTF file");
  if (le32(bytes.data() + 4) != 2) throw MeshIoError(name + ": byte 4: only GLB version 2 is supported");
  const std::uint64_t total = le32(bytes.data() + 8);
  if (total > bytes.size())
    throw MeshIoError(name + ": byte 8: GLB length " + std::to_string(total) + " exceeds the file's " +
                      std::to_string(bytes.size()) + " bytes");
  Container out;
  bool has_json = false;
  for (std::size_t at = 12; at + 8 <= total;) {
    const std::uint64_t len = le32(bytes.data() + at);
    const std::uint32_t type = le32(bytes.data() + at + 4);
    if (len > total - at - 8)
      throw MeshIoError(name + ": byte " + std::to_string(at) + ": GLB chunk runs past the end of the file");
    const std::string_view chunk = bytes.substr(at + 8, len);
    if (type == 0x4E4F534Au && !has_json)  // "JSON"
      out.json_text = chunk, has_json = true;
    else if (type == 0x004E4942u && !out.has_bin)  // "BIN\0"
      out.bin = chunk, out.has_bin = true;
    at += 8 + ((len + 3) & ~std::uint64_t(3));
  }
  if (!has_json) throw MeshIoError(name + ": byte 12: GLB has no JSON chunk");
  return out;
}

nlohmann::json parse_json_text(std::string_view text, const std::string& name) {
  try {
    return nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::exception& e) {
    std::string what = e.what();
    for (char& c : what)
      if (c == '\n' || c == '\r') c = ' ';
    throw MeshIoError(name + ": glTF JSON: " + what);
  }
}

std::string decode_base64(std::string_view s, const std::string& name, const std::string& what) {
  std::string out;
  out.reserve(s.size() / 4 * 3);
  std::uint32_t acc = 0;
  int bits = 0;
  std::size_t i = 0;
  for (; i < s.size() && s[i] != '='; ++i) {
    const int v = base64_value(s[i]);
    if (v < 0)
      throw MeshIoError(name + ": glTF: " + what + ": invalid base64 character at offset " +
                        std::to_string(i) + " of its data URI");
    acc = (acc << 6) | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((acc >> bits) & 0xff));
    }
  }
  // Only padding may follow, and a single leftover sextet cannot encode a byte.
  std::size_t padding = 0;
  for (; i < s.size(); ++i, ++padding)
    if (s[i] != '=') throw MeshIoError(name + ": glTF: " + what + ": invalid base64 (data after padding)");
  if (padding > 2 || bits == 6)
    throw MeshIoError(name + ": glTF: " + what + ": invalid base64 (bad length or padding)");
  return out;
}

std::string encode_base64(std::string_view bytes) {
  static const char* const kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = std::uint32_t(std::uint8_t(bytes[i])) << 16 |
                            std::uint32_t(std::uint8_t(bytes[i + 1])) << 8 | std::uint8_t(bytes[i + 2]);
    for (int k = 3; k >= 0; --k) out.push_back(kAlphabet[(v >> (6 * k)) & 63]);
  }
  if (i < bytes.size()) {
    std::uint32_t v = std::uint32_t(std::uint8_t(bytes[i])) << 16;
    if (i + 1 < bytes.size()) v |= std::uint32_t(std::uint8_t(bytes[i + 1])) << 8;
    out.push_back(kAlphabet[(v >> 18) & 63]);
    out.push_back(kAlphabet[(v >> 12) & 63]);
    out.push_back(i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=');
    out.push_back('=');
  }
  return out;
}

std::string resolve_uri(const std::string& uri, const std::filesystem::path& folder, const std::string& name,
                        const std::string& what, std::size_t* file_bytes) {
  if (uri.rfind("data:", 0) == 0) {
    const std::size_t comma = uri.find(',');
    if (comma == std::string::npos || uri.rfind(";base64", comma) == std::string::npos ||
        uri.rfind(";base64", comma) + 7 != comma)
      throw MeshIoError(name + ": glTF: " + what + ": data URI is not base64");
    return decode_base64(std::string_view(uri).substr(comma + 1), name, what);
  }
  if (uri.empty()) throw MeshIoError(name + ": glTF: " + what + ": empty URI");
  // A scheme (http:, file:, C:) or a leading slash is not a path relative to the asset.
  const std::size_t colon = uri.find(':'), slash = uri.find('/');
  if (uri[0] == '/' || uri[0] == '\\' ||
      (colon != std::string::npos && (slash == std::string::npos || colon < slash)))
    throw MeshIoError(name + ": glTF: " + what + ": URI '" + uri +
                      "' is absolute; only paths relative to the asset are read");
  const std::filesystem::path relative =
      std::filesystem::path(percent_decode(uri, name, what)).lexically_normal();
  if (relative.empty() || *relative.begin() == ".." || relative.is_absolute())
    throw MeshIoError(name + ": glTF: " + what + ": URI '" + uri + "' escapes the asset's folder");
  if (folder.empty())
    throw MeshIoError(name + ": glTF: " + what + ": external file '" + uri + "' in an asset given as bytes");
  const std::string path = (folder / relative).string();
  std::string bytes;
  try {
    bytes = read_file_bytes(path);
  } catch (const MeshIoError& e) {
    throw MeshIoError(name + ": glTF: " + what + ": " + e.what());
  }
  if (file_bytes) *file_bytes += bytes.size();
  return bytes;
}

}  // namespace jt::gltf
