// jodtune info MESH [--json]: what the loader made of a file (counts, cleaning, topology, bounds).
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/command_registry.h"
#include "cli/json_commands.h"
#include "core/file_bytes.h"
#include "core/gltf_asset.h"
#include "core/gltf_scene_facts.h"
#include "core/mesh_io.h"
#include "core/mesh_readers.h"
#include "core/topology.h"

namespace {

// A glTF asset is read once, whole: its scene is described and its tuned primitives are the mesh.
jt::LoadedMesh load(const std::string& path, nlohmann::json& scene) {
  const std::string ext = jt::lower_extension(path);
  if (ext != "glb" && ext != "gltf") return jt::load_mesh(path);
  const jt::GltfAsset asset = jt::read_gltf_asset(path);
  scene = jt::scene_facts(asset);
  jt::LoadedMesh loaded;
  loaded.format = ext;
  loaded.mesh = jt::asset_world_mesh(asset);
  jt::clean_mesh(loaded.mesh, path, loaded.clean);
  return loaded;
}

nlohmann::json mesh_facts(const std::string& path) {
  nlohmann::json scene;
  const jt::LoadedMesh loaded = load(path, scene);
  const jt::Mesh& m = loaded.mesh;
  const jt::TopologyFacts topo = jt::topology_facts(m);
  const jt::BBox box = m.bbox();
  nlohmann::json j;
  j["file"] = path;
  j["format"] = loaded.format;
  j["vertices"] = m.num_vertices();
  j["faces"] = m.num_faces();
  j["dropped_unreferenced_vertices"] = loaded.clean.dropped_unreferenced_vertices;
  j["dropped_degenerate_faces"] = loaded.clean.dropped_degenerate_faces;
  j["triangulated_polygons"] = loaded.clean.triangulated_polygons;
  j["edges"] = topo.edges;
  j["boundary_edges"] = topo.boundary_edges;
  j["non_manifold_edges"] = topo.non_manifold_edges;
  j["non_manifold_vertices"] = topo.non_manifold_vertices;
  j["components"] = topo.components;
  j["bbox_min"] = {box.min.x(), box.min.y(), box.min.z()};
  j["bbox_max"] = {box.max.x(), box.max.y(), box.max.z()};
  j["bbox_diagonal"] = box.diagonal();
  j["surface_area"] = jt::surface_area(m);
  j["has_normals"] = m.has_normals();
  j["has_texcoords"] = m.has_texcoords();
  j["has_colors"] = m.has_colors();
  if (!scene.is_null()) j["scene"] = scene;
  return j;
}

void print_text(const nlohmann::json& j) {
  auto vec = [](const nlohmann::json& v) {
    return std::to_string(v[0].get<double>()) + " " + std::to_string(v[1].get<double>()) + " " +
           std::to_string(v[2].get<double>());
  };
  std::cout << j["file"].get<std::string>() << " (" << j["format"].get<std::string>() << ")\n"
            << "  vertices:                 " << j["vertices"] << "\n"
            << "  triangles:                " << j["faces"] << "\n"
            << "  polygons triangulated:    " << j["triangulated_polygons"] << "\n"
            << "  dropped unreferenced v:   " << j["dropped_unreferenced_vertices"] << "\n"
            << "  dropped degenerate faces: " << j["dropped_degenerate_faces"] << "\n"
            << "  edges:                    " << j["edges"] << "\n"
            << "  boundary edges:           " << j["boundary_edges"] << "\n"
            << "  non-manifold edges:       " << j["non_manifold_edges"] << "\n"
            << "  non-manifold vertices:    " << j["non_manifold_vertices"] << "\n"
            << "  components:               " << j["components"] << "\n"
            << "  bbox min:                 " << vec(j["bbox_min"]) << "\n"
            << "  bbox max:                 " << vec(j["bbox_max"]) << "\n"
            << "  bbox diagonal:            " << j["bbox_diagonal"].get<double>() << "\n"
            << "  surface area:             " << j["surface_area"].get<double>() << "\n"
            << "  attributes:               " << (j["has_normals"].get<bool>() ? "normals " : "")
            << (j["has_texcoords"].get<bool>() ? "texcoords " : "")
            << (j["has_colors"].get<bool>() ? "colors" : "") << "\n";
  if (!j.contains("scene")) return;
  const nlohmann::json& s = j["scene"];
  std::cout << "  scene: " << s["meshes"] << " meshes, " << s["primitives"].size() << " primitives, "
            << s["nodes"] << " nodes, " << s["materials"] << " materials, " << s["textures"] << " textures, "
            << s["images"].size() << " images, " << s["skins"] << " skins, " << s["animations"]
            << " animations, " << s["cameras"] << " cameras\n";
  for (const auto& p : s["primitives"]) {
    std::cout << "    mesh " << p["mesh"] << " primitive " << p["primitive"] << ": mode " << p["mode"]
              << ", ";
    for (const auto& a : p["attributes"]) std::cout << a.get<std::string>() << " ";
    std::cout << (p["material"].is_null() ? "" : "material " + p["material"].dump() + " ")
              << (p["targets"].get<std::size_t>() ? p["targets"].dump() + " morph targets " : "")
              << (p["draco"].get<bool>() ? "(Draco) " : "")
              << (p["tuned"].get<bool>() ? "" : "- kept as is: " + p["reason"].get<std::string>()) << "\n";
  }
  for (const auto& i : s["images"])
    std::cout << "    image: " << i["mime"].get<std::string>() << " " << i["width"] << "x" << i["height"]
              << ", " << i["bytes"] << " bytes\n";
  auto names = [](const nlohmann::json& list) {
    std::string out;
    for (const auto& e : list) out += (out.empty() ? "" : ", ") + e.get<std::string>();
    return out.empty() ? std::string("none") : out;
  };
  std::cout << "    extensions used: " << names(s["extensions_used"])
            << "; required: " << names(s["extensions_required"]) << "\n";
}

jt::cli::RegisterCommand reg{
    "info", "Print a mesh's counts, cleaning, topology and bounds", [](CLI::App& app) {
      auto path = std::make_shared<std::string>();
      auto json = std::make_shared<bool>(false);
      app.add_option("mesh", *path, "Mesh file (.obj .ply .off .stl .gltf .glb .drc)")->required();
      app.add_flag("--json", *json, "Print one JSON object instead of text");
      return [=]() -> int {
        const nlohmann::json facts = mesh_facts(*path);
        if (*json)
          std::cout << facts.dump() << "\n";
        else
          print_text(facts);
        return 0;
      };
    }};

jt::cli::RegisterJsonCommand json_reg{"info", [](CLI::App& app) {
                                        auto path = std::make_shared<std::string>();
                                        app.add_option("mesh", *path, "Mesh file")->required();
                                        return [=]() { return mesh_facts(*path); };
                                      }};

}  // namespace
