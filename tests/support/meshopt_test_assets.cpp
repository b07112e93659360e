// EXT_meshopt_compression test assets (EXT_meshopt_compression specification: compressed views,
// fallback buffers, modes and filters).
#include "support/meshopt_test_assets.h"

#include <cstring>
#include <functional>
#include <stdexcept>

#include "codecs/meshopt_primitive_codec.h"
#include "codecs/meshopt_streams.h"
#include "core/file_bytes.h"
#include "core/gltf_accessors.h"
#include "core/gltf_asset.h"
#include "core/gltf_document.h"
#include "core/gltf_writer.h"
#include "support/gltf_test_assets.h"

namespace jt::test {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

void pad4(std::string& s, char c) {
  while (s.size() % 4) s += c;
}

int component_bytes(int type) {
  return type == 5120 || type == 5121 ? 1 : type == 5122 || type == 5123 ? 2 : 4;
}

}  // namespace

GlbParts split_glb_file(const fs::path& path) {
  const std::string bytes = read_file_bytes(path.string());
  const gltf::Container c = gltf::split_glb(bytes, path.string());
  return {json::parse(c.json_text), std::string(c.bin)};
}

std::string join_glb(const GlbParts& parts) {
  json doc = parts.doc;
  std::string bin = parts.bin;
  pad4(bin, '\0');
  doc["buffers"][0]["byteLength"] = bin.size();
  return glb_of_text(doc.dump(), bin);
}

GltfAsset meshopt_grid(const fs::path& dir) {
  fs::create_directories(dir);
  const jt::GltfAsset in = read_gltf_asset(textured_grid(dir / "source", 4).path.string());
  const codecs::MeshoptEncoded e = codecs::encode_meshopt_primitive(in.primitives.at(0).geometry, {});
  DracoReplacement r;
  r.decoded = &e.decoded;
  r.meshopt = &e.views;
  const fs::path path = dir / "meshopt_grid.glb";
  write_asset(in, {&r}, path.string());
  fs::remove_all(dir / "source");
  return {path, {path}};
}

GltfAsset meshopt_skinned_strip(const fs::path& dir) {
  fs::create_directories(dir);
  GlbParts p = split_glb_file(skinned_strip(dir / "source").path);
  fs::remove_all(dir / "source");
  json& doc = p.doc;
  const json& views = doc["bufferViews"];
  std::vector<int> index_size(views.size(), 0);  // views holding primitive indices
  for (const json& m : doc["meshes"])
    for (const json& prim : m["primitives"])
      if (prim.contains("indices")) {
        const json& acc = doc["accessors"][prim["indices"].get<std::size_t>()];
        index_size[acc["bufferView"].get<std::size_t>()] = component_bytes(acc["componentType"].get<int>());
      }
  std::vector<std::size_t> rotation_output(views.size(), 0), rotation_input(views.size(), 0);
  for (const json& an : doc["animations"])
    for (const json& ch : an["channels"])
      if (ch["target"]["path"] == "rotation") {
        const json& s = an["samplers"][ch["sampler"].get<std::size_t>()];
        const std::size_t out = s["output"].get<std::size_t>();
        rotation_output[doc["accessors"][out]["bufferView"].get<std::size_t>()] = out + 1;
        rotation_input[doc["accessors"][out]["bufferView"].get<std::size_t>()] =
            s["input"].get<std::size_t>() + 1;
      }
  auto floats_of = [&](std::size_t a) {
    const json& acc = doc["accessors"][a];
    const json& v = views[acc["bufferView"].get<std::size_t>()];
    const std::size_t n =
        acc["count"].get<std::size_t>() * gltf::type_components(acc["type"].get<std::string>());
    std::vector<float> out(n);
    std::memcpy(
        out.data(),
        p.bin.data() + v.value("byteOffset", std::size_t(0)) + acc.value("byteOffset", std::size_t(0)),
        4 * n);
    return out;
  };
  std::string bin;
  std::size_t fallback = 0;
  json out_views = json::array();
  auto place = [&](json view, const MeshoptView& mv) {
    pad4(bin, '\0');
    json ext = {{"buffer", 0},
                {"byteOffset", bin.size()},
                {"byteLength", mv.stream.size()},
                {"byteStride", mv.byte_stride},
                {"count", mv.count},
                {"mode", meshopt_mode_name(mv.mode)}};
    if (mv.filter != MeshoptFilter::None) ext["filter"] = meshopt_filter_name(mv.filter);
    bin.append(reinterpret_cast<const char*>(mv.stream.data()), mv.stream.size());
    fallback = (fallback + 3) / 4 * 4;
    view["buffer"] = 1;
    view["byteOffset"] = fallback;
    view["byteLength"] = mv.decoded_bytes();
    fallback += mv.decoded_bytes();
    view["extensions"]["EXT_meshopt_compression"] = ext;
    out_views.push_back(view);
  };
  for (std::size_t v = 0; v < views.size(); ++v) {
    const json& view = views[v];
    const std::size_t offset = view.value("byteOffset", std::size_t(0)), length = view["byteLength"];
    if (index_size[v] == 2 || index_size[v] == 4) {
      std::vector<std::uint32_t> idx(length / index_size[v]);
      for (std::size_t i = 0; i < idx.size(); ++i) {
        std::uint32_t x = 0;
        std::memcpy(&x, p.bin.data() + offset + i * index_size[v], index_size[v]);
        idx[i] = x;
      }
      place(view, codecs::index_sequence_view(idx, 65536, index_size[v]));
      continue;
    }
    if (rotation_output[v]) {
      const std::size_t out = rotation_output[v] - 1;
      const codecs::MeshoptSampler s =
          codecs::encode_meshopt_sampler(floats_of(rotation_input[v] - 1), floats_of(out), 4, "rotation", 12);
      doc["accessors"][out]["componentType"] = 5122;
      doc["accessors"][out]["normalized"] = true;
      json plain = view;
      plain.erase("byteStride");
      place(plain, s.output);
      continue;
    }
    std::size_t stride = view.value("byteStride", std::size_t(0));
    for (const json& acc : doc["accessors"])
      if (!stride && acc.value("bufferView", std::size_t(-1)) == v)
        stride = std::size_t(component_bytes(acc["componentType"].get<int>())) *
                 gltf::type_components(acc["type"].get<std::string>());
    if (stride && stride % 4 == 0 && stride <= 256 && length % stride == 0) {
      const std::vector<std::uint8_t> bytes(p.bin.begin() + offset, p.bin.begin() + offset + length);
      place(view, codecs::attribute_view(bytes, length / stride, stride, MeshoptFilter::None, 0));
      continue;
    }
    pad4(bin, '\0');  // left plain (images, byte-sized components)
    json plain = view;
    plain["byteOffset"] = bin.size();
    bin.append(p.bin, offset, length);
    out_views.push_back(plain);
  }
  doc["bufferViews"] = out_views;
  doc["buffers"] = json::array(
      {{{"byteLength", 0}},
       {{"byteLength", fallback}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}}});
  for (const char* key : {"extensionsUsed", "extensionsRequired"}) {
    if (!doc.contains(key)) doc[key] = json::array();
    doc[key].push_back("EXT_meshopt_compression");
  }
  const fs::path path = dir / "meshopt_skinned_strip.glb";
  write_file_atomically(path.string(), join_glb({doc, bin}));
  return {path, {path}};
}

void add_meshopt_hostile_files(const fs::path& dir, std::vector<HostileFile>& out) {
  const GlbParts base = split_glb_file(meshopt_grid(dir / "meshopt-source").path);
  fs::remove_all(dir / "meshopt-source");
  // The first compressed view (POSITION) and the last (the triangles).
  std::size_t first = 0, last = 0;
  for (std::size_t v = 0; v < base.doc["bufferViews"].size(); ++v)
    if (base.doc["bufferViews"][v].contains("extensions")) {
      if (!first) first = v;
      last = v;
    }
  auto add = [&](const std::string& name,
                 const std::function<void(json&, std::string&, json & pos, json & tri)>& edit) {
    GlbParts p = base;
    json& pos = p.doc["bufferViews"][first];
    json& tri = p.doc["bufferViews"][last];
    edit(p.doc, p.bin, pos["extensions"]["EXT_meshopt_compression"],
         tri["extensions"]["EXT_meshopt_compression"]);
    const fs::path path = dir / (name + ".glb");
    write_file_atomically(path.string(), join_glb(p));
    out.push_back({name, path, {}});
  };
  add("meshopt-stream-past-buffer",
      [](json&, std::string&, json& pos, json&) { pos["byteOffset"] = 1ull << 40; });
  add("meshopt-stream-length-lies",
      [](json&, std::string&, json& pos, json&) { pos["byteLength"] = 1ull << 33; });
  add("meshopt-count-huge", [](json& doc, std::string&, json& pos, json&) {
    pos["count"] = 1ull << 40;
    doc["bufferViews"][1]["byteLength"] = (1ull << 40) * 12;  // POSITION's view, as the count says
  });
  add("meshopt-stride-not-multiple-of-4",
      [](json&, std::string&, json& pos, json&) { pos["byteStride"] = 6; });
  add("meshopt-stride-huge", [](json&, std::string&, json& pos, json&) { pos["byteStride"] = 1 << 30; });
  add("meshopt-view-length-mismatch", [](json& doc, std::string&, json& pos, json&) {
    pos["count"] = pos["count"].get<std::size_t>() - 1;
    (void)doc;
  });
  add("meshopt-stream-truncated", [](json&, std::string&, json& pos, json&) {
    pos["byteLength"] = pos["byteLength"].get<std::size_t>() / 2;
  });
  add("meshopt-stream-garbled", [](json&, std::string& bin, json& pos, json&) {
    const std::size_t at = pos.value("byteOffset", std::size_t(0));
    for (std::size_t i = 0; i < pos["byteLength"].get<std::size_t>(); ++i) bin[at + i] = '\xff';
  });
  add("meshopt-triangles-truncated", [](json&, std::string&, json&, json& tri) { tri["byteLength"] = 5; });
  add("meshopt-triangles-count-not-multiple-of-3",
      [](json&, std::string&, json&, json& tri) { tri["count"] = tri["count"].get<std::size_t>() - 1; });
  add("meshopt-mode-unknown", [](json&, std::string&, json& pos, json&) { pos["mode"] = "STRIPS"; });
  add("meshopt-filter-on-triangles",
      [](json&, std::string&, json&, json& tri) { tri["filter"] = "OCTAHEDRAL"; });
  add("meshopt-quaternion-stride",
      [](json&, std::string&, json& pos, json&) { pos["filter"] = "QUATERNION"; });
  add("meshopt-stream-in-fallback", [](json&, std::string&, json& pos, json&) { pos["buffer"] = 1; });
  add("meshopt-stream-buffer-to-nothing", [](json&, std::string&, json& pos, json&) { pos["buffer"] = 9; });
  add("meshopt-fallback-huge",
      [](json& doc, std::string&, json&, json&) { doc["buffers"][1]["byteLength"] = 1ull << 50; });
  add("meshopt-fallback-too-small",
      [](json& doc, std::string&, json&, json&) { doc["buffers"][1]["byteLength"] = 16; });
  add("meshopt-plain-view-in-fallback", [](json& doc, std::string&, json&, json&) {
    doc["bufferViews"][0]["buffer"] = 1;  // the image's view, not compressed
  });
  add("meshopt-count-missing", [](json&, std::string&, json& pos, json&) { pos.erase("count"); });
}

}  // namespace jt::test
