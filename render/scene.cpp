#include "render/scene.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/gltf_drawable.h"
#include "core/gltf_materials.h"
#include "core/gltf_skin.h"
#include "core/mesh_io.h"
#include "render/accelerator.h"

namespace jt::render {
namespace {

using nlohmann::json;

// Reads tolerate wrong JSON types (the asset reader checks structure, not every material field): a
// field of the wrong type counts as absent rather than throwing nlohmann's multi-line errors.
const json* member(const json& j, const char* key) {
  if (!j.is_object()) return nullptr;
  auto it = j.find(key);
  return it == j.end() ? nullptr : &*it;
}
double number_or(const json& j, const char* key, double fallback) {
  const json* m = member(j, key);
  return m && m->is_number() ? m->get<double>() : fallback;
}
long index_or(const json& j, const char* key, long fallback) {
  const json* m = member(j, key);
  return m && m->is_number_integer() ? m->get<long>() : fallback;
}
Wrap wrap_of(long v) {
  if (v == long(Wrap::ClampToEdge)) return Wrap::ClampToEdge;
  if (v == long(Wrap::MirroredRepeat)) return Wrap::MirroredRepeat;
  return Wrap::Repeat;
}

struct MaterialReader {
  const GltfAsset& asset;
  MaterialSet& set;
  std::vector<int> image_state;  // -1 not looked at, 0 usable, 1 not decodable (warned)

  bool image_usable(long image) {
    if (image < 0 || std::size_t(image) >= asset.images.size()) return false;
    int& state = image_state[std::size_t(image)];
    if (state >= 0) return state == 0;
    const AssetImage& img = asset.images[std::size_t(image)];
    const std::string label = asset.name + ": image " + std::to_string(image);
    if (img.mime == "image/ktx2") {
      set.warnings.push_back(label +
                             " is KTX2 (KHR_texture_basisu), which cannot be decoded: drawn with the "
                             "material's factors only");
      state = 1;
      return false;
    }
    set.images[std::size_t(image)] = to_rgba(decode_image(img.bytes, label));
    state = 0;
    return true;
  }

  // A textureInfo object -> the texture it names, or an invalid ref when there is none usable.
  TextureRef texture(const json* info) {
    TextureRef ref;
    if (!info || !info->is_object()) return ref;
    const long tex = index_or(*info, "index", -1);
    const json& textures = asset.doc.contains("textures") ? asset.doc["textures"] : json();
    if (tex < 0 || !textures.is_array() || std::size_t(tex) >= textures.size()) return ref;
    const json& t = textures[std::size_t(tex)];
    // The image a viewer shows: the AVIF or WebP alternative before the core source.
    for (long c : texture_image_choices(asset.doc, std::size_t(tex))) {
      if (c >= 0 && image_usable(c)) {
        ref.image = int(c);
        break;
      }
    }
    if (!ref.valid()) return ref;
    const long sampler = index_or(t, "sampler", -1);
    const json& samplers = asset.doc.contains("samplers") ? asset.doc["samplers"] : json();
    if (sampler >= 0 && samplers.is_array() && std::size_t(sampler) < samplers.size()) {
      ref.wrap_s = wrap_of(index_or(samplers[std::size_t(sampler)], "wrapS", long(Wrap::Repeat)));
      ref.wrap_t = wrap_of(index_or(samplers[std::size_t(sampler)], "wrapT", long(Wrap::Repeat)));
      // NEAREST (9728) and LINEAR (9729) read level 0 only; absent and the four *_MIPMAP_* filters
      // (9984-9987) minify through the mipmaps (three.js's default is LINEAR_MIPMAP_LINEAR).
      const long min_filter = index_or(samplers[std::size_t(sampler)], "minFilter", 9987);
      ref.mipmaps = min_filter != 9728 && min_filter != 9729;
    }
    ref.texcoord = int(std::clamp(index_or(*info, "texCoord", 0), 0L, 15L));
    const json* ext = member(*info, "extensions");
    const json* tt = ext ? member(*ext, "KHR_texture_transform") : nullptr;
    if (tt && tt->is_object()) {
      float offset[2] = {0, 0}, scale[2] = {1, 1};
      const json* o = member(*tt, "offset");
      const json* s = member(*tt, "scale");
      for (int k = 0; k < 2; ++k) {
        if (o && o->is_array() && o->size() == 2 && (*o)[std::size_t(k)].is_number())
          offset[k] = (*o)[std::size_t(k)].get<float>();
        if (s && s->is_array() && s->size() == 2 && (*s)[std::size_t(k)].is_number())
          scale[k] = (*s)[std::size_t(k)].get<float>();
      }
      const float r = float(number_or(*tt, "rotation", 0)), c = std::cos(r), sn = std::sin(r);
      // KHR_texture_transform: T * R * S with R = [[cos, sin], [-sin, cos]].
      ref.transform = {c * scale[0], sn * scale[1], offset[0], -sn * scale[0], c * scale[1], offset[1]};
      ref.texcoord = int(std::clamp(index_or(*tt, "texCoord", ref.texcoord), 0L, 15L));
    }
    return ref;
  }

  Material material(const json& m) {
    Material out;
    if (const json* pbr = member(m, "pbrMetallicRoughness")) {
      const json* f = member(*pbr, "baseColorFactor");
      if (f && f->is_array() && f->size() == 4)
        for (int k = 0; k < 4; ++k)
          if ((*f)[std::size_t(k)].is_number()) out.base_color_factor[k] = (*f)[std::size_t(k)].get<float>();
      out.base_color = texture(member(*pbr, "baseColorTexture"));
      out.metallic = float(std::clamp(number_or(*pbr, "metallicFactor", 1), 0.0, 1.0));
      out.roughness = float(std::clamp(number_or(*pbr, "roughnessFactor", 1), 0.0, 1.0));
      out.metallic_roughness = texture(member(*pbr, "metallicRoughnessTexture"));
    }
    const json* normal = member(m, "normalTexture");
    out.normal = texture(normal);
    if (normal) out.normal_scale = float(number_or(*normal, "scale", 1));
    if (const json* ext = member(m, "extensions"))
      if (const json* spec = member(*ext, "KHR_materials_specular"))
        out.specular = float(std::clamp(number_or(*spec, "specularFactor", 1), 0.0, 1.0));
    const json* ds = member(m, "doubleSided");
    out.double_sided = ds && ds->is_boolean() && ds->get<bool>();
    const json* occlusion = member(m, "occlusionTexture");
    out.occlusion = texture(occlusion);
    if (occlusion) out.occlusion_strength = float(std::clamp(number_or(*occlusion, "strength", 1), 0.0, 1.0));
    out.emissive = texture(member(m, "emissiveTexture"));
    const json* e = member(m, "emissiveFactor");
    if (e && e->is_array() && e->size() == 3)
      for (int k = 0; k < 3; ++k)
        if ((*e)[std::size_t(k)].is_number())
          out.emissive_factor[k] = std::max(0.f, (*e)[std::size_t(k)].get<float>());
    if (const json* ext = member(m, "extensions"))
      if (const json* strength = member(*ext, "KHR_materials_emissive_strength"))
        out.emissive_factor *= float(std::max(0.0, number_or(*strength, "emissiveStrength", 1)));
    const json* mode = member(m, "alphaMode");
    if (mode && mode->is_string()) {
      if (*mode == "MASK") out.alpha_mode = AlphaMode::Mask;
      if (*mode == "BLEND") out.alpha_mode = AlphaMode::Blend;
    }
    out.alpha_cutoff = float(std::max(0.0, number_or(m, "alphaCutoff", 0.5)));
    return out;
  }
};

Material grey_material() {
  Material m;
  m.base_color_factor = {0.8f, 0.8f, 0.8f, 1.f};
  m.metallic = 0;
  m.roughness = 0.6f;
  m.double_sided = true;
  return m;
}

// Triangles collected by group (Scene::triangles' order) before they are concatenated.
struct TriangleList {
  // [0] opaque single-sided, [1] opaque double-sided, [2] MASK or BLEND
  std::vector<std::array<std::uint32_t, 3>> tris[3];
  std::vector<std::uint32_t> material[3];
  std::vector<std::uint8_t> flat[3];
  void add(const std::array<std::uint32_t, 3>& t, std::uint32_t mat, bool flat_shaded, const Material& m) {
    const int k = m.alpha_mode != AlphaMode::Opaque ? 2 : m.double_sided ? 1 : 0;
    tris[k].push_back(t);
    material[k].push_back(mat);
    flat[k].push_back(flat_shaded ? 1 : 0);
  }
};

// Per-vertex tangents from UV derivatives: each triangle's dP/du accumulated on its corners,
// Gram-Schmidt against the vertex normal, w = sign of (N x T) . dP/dv -- the rule MikkTSpace
// follows, without its vertex splitting (vertices here are the asset's).
void generate_tangents(Scene& s, std::size_t first_vertex,
                       const std::vector<std::array<std::uint32_t, 3>>& tris) {
  const std::size_t n = s.positions.size() - first_vertex;
  std::vector<Eigen::Vector3d> tan(n, Eigen::Vector3d::Zero()), bit(n, Eigen::Vector3d::Zero());
  const std::vector<Eigen::Vector2f>& uv = s.uv[1];
  for (const auto& t : tris) {
    const Eigen::Vector3d p0 = s.positions[t[0]].cast<double>(), p1 = s.positions[t[1]].cast<double>(),
                          p2 = s.positions[t[2]].cast<double>();
    const Eigen::Vector2d w0 = uv[t[0]].cast<double>(), w1 = uv[t[1]].cast<double>(),
                          w2 = uv[t[2]].cast<double>();
    const Eigen::Vector3d e1 = p1 - p0, e2 = p2 - p0;
    const Eigen::Vector2d d1 = w1 - w0, d2 = w2 - w0;
    const double det = d1.x() * d2.y() - d2.x() * d1.y();
    if (std::abs(det) < 1e-20) continue;
    // Weighting by the triangle's area in UV space comes for free from not dividing by |det|.
    const double sign = det > 0 ? 1.0 : -1.0;
    const Eigen::Vector3d dpdu = (e1 * d2.y() - e2 * d1.y()) * sign;
    const Eigen::Vector3d dpdv = (e2 * d1.x() - e1 * d2.x()) * sign;
    for (int k = 0; k < 3; ++k) {
      tan[t[std::size_t(k)] - first_vertex] += dpdu;
      bit[t[std::size_t(k)] - first_vertex] += dpdv;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d nrm = s.normals[first_vertex + i].cast<double>();
    Eigen::Vector3d t = tan[i] - nrm * nrm.dot(tan[i]);
    if (t.squaredNorm() < 1e-30) {
      // No UV gradient: any tangent perpendicular to the normal keeps the normal map's z axis right.
      t = std::abs(nrm.x()) < 0.9 ? Eigen::Vector3d::UnitX().cross(nrm) : Eigen::Vector3d::UnitY().cross(nrm);
    }
    t.normalize();
    const double w = nrm.cross(t).dot(bit[i]) < 0 ? -1.0 : 1.0;
    s.tangents[first_vertex + i] = Eigen::Vector4f(float(t.x()), float(t.y()), float(t.z()), float(w));
  }
}

void finish(Scene& s, TriangleList& list, const std::string& name) {
  if (list.tris[0].empty() && list.tris[1].empty() && list.tris[2].empty())
    throw MeshIoError(name + ": no triangles to render");
  s.single_sided = list.tris[0].size();
  s.first_alpha = s.single_sided + list.tris[1].size();
  for (int k = 0; k < 3; ++k) {
    s.triangles.insert(s.triangles.end(), list.tris[k].begin(), list.tris[k].end());
    s.triangle_material.insert(s.triangle_material.end(), list.material[k].begin(), list.material[k].end());
    s.triangle_flat.insert(s.triangle_flat.end(), list.flat[k].begin(), list.flat[k].end());
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  for (const auto& t : s.triangles)
    for (std::uint32_t v : t) {
      lo = lo.cwiseMin(s.positions[v].cast<double>());
      hi = hi.cwiseMax(s.positions[v].cast<double>());
    }
  s.center = 0.5 * (lo + hi);
  double r2 = 0;
  for (const auto& t : s.triangles)
    for (std::uint32_t v : t) r2 = std::max(r2, (s.positions[v].cast<double>() - s.center).squaredNorm());
  s.radius = std::sqrt(r2);
  if (!std::isfinite(s.radius) || s.radius <= 0)
    throw MeshIoError(name + ": the drawn geometry has no extent");
  s.warnings.insert(s.warnings.begin(), s.materials->warnings.begin(), s.materials->warnings.end());
  s.accel = std::make_shared<AcceleratorSlot>();
}

void append_primitive(Scene& s, TriangleList& list, const PrimitiveGeometry& g, const Eigen::Matrix4d& world,
                      std::uint32_t mat_index, const std::string& label) {
  const Material& mat = s.materials->materials[mat_index];
  const VertexAttribute* pos = g.find("POSITION");
  if (!pos || pos->components != 3) throw MeshIoError(label + ": no POSITION to render");
  const std::size_t n = pos->count();
  const VertexAttribute* nrm = g.find("NORMAL");
  if (nrm && (nrm->components != 3 || nrm->count() != n)) nrm = nullptr;
  const VertexAttribute* tng = g.find("TANGENT");
  if (tng && (tng->components != 4 || tng->count() != n)) tng = nullptr;
  const VertexAttribute* col = g.find("COLOR_0");
  if (col && ((col->components != 3 && col->components != 4) || col->count() != n)) col = nullptr;
  const VertexAttribute* uv[kTextureSlots] = {};
  for (int k = 0; k < kTextureSlots; ++k) {
    if (!mat.slot(k).valid()) continue;
    uv[k] = g.find("TEXCOORD_" + std::to_string(mat.slot(k).texcoord));
    if (uv[k] && (uv[k]->components != 2 || uv[k]->count() != n)) uv[k] = nullptr;
  }
  const Eigen::Matrix3d a = world.topLeftCorner<3, 3>();
  const Eigen::Vector3d shift = world.topRightCorner<3, 1>();
  const double det = a.determinant();
  if (!std::isfinite(det) || std::abs(det) < 1e-300) return;  // a node scaled to nothing draws nothing
  const Eigen::Matrix3d normal_matrix = a.inverse().transpose();
  const bool flat = nrm == nullptr;
  const bool need_tangents = mat.normal.valid() && !flat;
  const std::size_t first = s.positions.size();
  if (first + n > std::size_t(UINT32_MAX)) throw MeshIoError(label + ": too many vertices to render");
  for (std::size_t v = 0; v < n; ++v) {
    const float* p = pos->at(v);
    s.positions.push_back((a * Eigen::Vector3d(p[0], p[1], p[2]) + shift).cast<float>());
    Eigen::Vector3f nv = Eigen::Vector3f::UnitZ();
    if (nrm) {
      const float* q = nrm->at(v);
      const Eigen::Vector3d w = normal_matrix * Eigen::Vector3d(q[0], q[1], q[2]);
      if (w.squaredNorm() > 0) nv = w.normalized().cast<float>();
    }
    s.normals.push_back(nv);
    Eigen::Vector4f tv = Eigen::Vector4f::Zero();
    if (need_tangents && tng) {
      const float* q = tng->at(v);
      const Eigen::Vector3d w = a * Eigen::Vector3d(q[0], q[1], q[2]);
      // A mirroring transform flips the bitangent relative to the transformed normal and tangent.
      const float hand = (q[3] < 0 ? -1.f : 1.f) * (det < 0 ? -1.f : 1.f);
      if (w.squaredNorm() > 0)
        tv = Eigen::Vector4f(float(w.normalized().x()), float(w.normalized().y()), float(w.normalized().z()),
                             hand);
    }
    s.tangents.push_back(tv);
    for (int k = 0; k < kTextureSlots; ++k) {
      Eigen::Vector2f t = Eigen::Vector2f::Zero();
      if (uv[k]) t = mat.slot(k).apply(uv[k]->at(v)[0], uv[k]->at(v)[1]);
      s.uv[k].push_back(t);
    }
    Eigen::Vector4f c = Eigen::Vector4f::Ones();
    if (col)
      for (int k = 0; k < col->components; ++k) c[k] = col->at(v)[k];
    s.colors.push_back(c);
  }
  std::vector<std::array<std::uint32_t, 3>> tris;
  tris.reserve(g.num_triangles());
  for (std::size_t t = 0; t < g.num_triangles(); ++t) {
    std::array<std::uint32_t, 3> tri = {g.indices[3 * t], g.indices[3 * t + 1], g.indices[3 * t + 2]};
    for (std::uint32_t& i : tri) {
      if (i >= n)
        throw MeshIoError(label + ": index " + std::to_string(i) + " beyond its " + std::to_string(n) +
                          " vertices");
      i += std::uint32_t(first);
    }
    // glTF: a transform with negative determinant reverses the winding of front faces.
    if (det < 0) std::swap(tri[1], tri[2]);
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) continue;
    tris.push_back(tri);
    list.add(tri, mat_index, flat, mat);
  }
  if (need_tangents && !tng) generate_tangents(s, first, tris);
}

Scene build_mesh_scene(const Mesh& mesh, const std::string& name,
                       std::shared_ptr<const MaterialSet> materials);

}  // namespace

std::shared_ptr<const MaterialSet> load_materials(const GltfAsset& asset) {
  auto set = std::make_shared<MaterialSet>();
  set->images.resize(asset.images.size());
  MaterialReader reader{asset, *set, std::vector<int>(asset.images.size(), -1)};
  const json* materials = member(asset.doc, "materials");
  if (materials && materials->is_array())
    for (const json& m : *materials) set->materials.push_back(reader.material(m));
  // glTF's default material: white, metallic 1, roughness 1, single-sided.
  set->materials.push_back(Material{});
  // Mipmaps for each way a mipmapped texture reads its image: colour slots as sRGB, the rest as data.
  std::vector<char> srgb_use(set->images.size(), 0), linear_use(set->images.size(), 0);
  for (const Material& m : set->materials)
    for (int k = 0; k < kTextureSlots; ++k) {
      const TextureRef& ref = m.slot(k);
      if (!ref.valid() || !ref.mipmaps) continue;
      const bool srgb = k == kBaseColorSlot || k == kEmissiveSlot;
      (srgb ? srgb_use : linear_use)[std::size_t(ref.image)] = 1;
    }
  for (std::size_t i = 0; i < set->images.size(); ++i) {
    if (srgb_use[i]) build_mipmaps(set->images[i], true);
    if (linear_use[i]) build_mipmaps(set->images[i], false);
  }
  return set;
}

std::shared_ptr<const MaterialSet> default_materials() {
  static const std::shared_ptr<const MaterialSet> set = [] {
    auto s = std::make_shared<MaterialSet>();
    s->materials.push_back(grey_material());
    return s;
  }();
  return set;
}

Scene build_scene(const GltfAsset& asset, const GeometryOf& geometry_of,
                  std::shared_ptr<const MaterialSet> materials) {
  return build_scene(asset, geometry_of, std::move(materials), nullptr);
}

Scene build_scene(const GltfAsset& asset, const GeometryOf& geometry_of,
                  std::shared_ptr<const MaterialSet> materials,
                  const std::vector<Eigen::Matrix4d>* node_worlds) {
  Scene s;
  s.materials = std::move(materials);
  TriangleList list;
  std::vector<std::uint8_t> warned(asset.primitives.size(), 0);
  // Untuned primitives as read, kept for the next instance drawn with the same morph weights.
  std::vector<DrawableGeometry> as_read(asset.primitives.size());
  std::vector<std::vector<double>> as_read_weights(asset.primitives.size());
  std::vector<std::uint8_t> read_once(asset.primitives.size(), 0);
  SkinPose pose;              // computed on the first skinned instance
  PrimitiveGeometry skinned;  // the current skinned instance's world-space geometry
  for (const MeshInstance& inst : asset.instances) {
    for (std::size_t i = 0; i < asset.primitives.size(); ++i) {
      const AssetPrimitive& prim = asset.primitives[i];
      if (prim.mesh != inst.mesh) continue;
      const std::string label =
          asset.name + ": mesh " + std::to_string(prim.mesh) + " primitive " + std::to_string(prim.primitive);
      const PrimitiveGeometry* g = nullptr;
      std::string not_drawn;
      if (prim.tuned) {
        g = &geometry_of(i);
      } else {
        std::vector<double> weights = default_morph_weights(asset, inst);
        if (!read_once[i] || weights != as_read_weights[i]) {
          as_read[i] = read_drawable_primitive(asset, i, weights);
          as_read_weights[i] = std::move(weights);
          read_once[i] = 1;
        }
        g = &as_read[i].geometry;
        not_drawn = as_read[i].not_drawn;
      }
      if (g->num_triangles() == 0) {
        if (!warned[i])
          s.warnings.push_back(label + " not drawn" + (not_drawn.empty() ? "" : ": " + not_drawn));
        warned[i] = 1;
        continue;
      }
      std::size_t mat = s.materials->default_material();
      if (prim.material && *prim.material < s.materials->default_material()) mat = *prim.material;
      if (inst.skin) {
        // Skinned at the rest pose into world space (the skinned node's own transform ignored, a GPU
        // instance's TRS applied after), as glTF and three.js draw it.
        if (pose.joints.empty()) pose = node_worlds ? skin_pose(asset, *node_worlds) : rest_pose(asset);
        skinned = skin_geometry(*g, pose.joints[*inst.skin], inst.instance, label);
        append_primitive(s, list, skinned, Eigen::Matrix4d::Identity(), std::uint32_t(mat), label);
      } else {
        // Posed, the node's world at the pose times its GPU instance's TRS (inst.world at rest).
        const bool posed = node_worlds && inst.node < node_worlds->size();
        append_primitive(s, list, *g,
                         posed ? Eigen::Matrix4d((*node_worlds)[inst.node] * inst.instance) : inst.world,
                         std::uint32_t(mat), label);
      }
    }
  }
  finish(s, list, asset.name);
  return s;
}

Scene build_scene(const GltfAsset& asset, const GeometryOf& geometry_of) {
  return build_scene(asset, geometry_of, load_materials(asset));
}

Scene build_scene(const GltfAsset& asset) {
  return build_scene(
      asset, [&asset](std::size_t i) -> const PrimitiveGeometry& { return asset.primitives[i].geometry; });
}

Scene build_scene(const Mesh& mesh, const std::string& name) {
  return build_mesh_scene(mesh, name, default_materials());
}

Scene build_scene(const Mesh& mesh, const std::string& name, const Material& material) {
  auto set = std::make_shared<MaterialSet>();
  set->materials.push_back(material);
  Material& m = set->materials.back();
  m.base_color = m.normal = m.metallic_roughness = m.occlusion = m.emissive = TextureRef{};
  return build_mesh_scene(mesh, name, std::move(set));
}

namespace {
Scene build_mesh_scene(const Mesh& mesh, const std::string& name,
                       std::shared_ptr<const MaterialSet> materials) {
  Scene s;
  s.materials = std::move(materials);
  // Without normals the mesh is drawn flat, as glTF draws a primitive without NORMAL: that is how
  // the files jodtune writes for it look in every glTF viewer, so it is what a viewer judges.
  const bool flat = !mesh.has_normals();
  TriangleList list;
  const std::size_t n = mesh.faces.size() * 3;
  if (n > std::size_t(UINT32_MAX)) throw MeshIoError(name + ": too many triangles to render");
  s.positions.reserve(n);
  s.normals.reserve(n);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const Tri& tri = mesh.faces[f];
    std::array<std::uint32_t, 3> out{};
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = tri[std::size_t(k)];
      if (v >= mesh.positions.size()) throw MeshIoError(name + ": face index out of range");
      out[std::size_t(k)] = std::uint32_t(s.positions.size());
      s.positions.push_back(mesh.positions[v].cast<float>());
      Eigen::Vector3f nv = Eigen::Vector3f::UnitZ();
      if (!flat && mesh.normal_faces[f][std::size_t(k)] < mesh.normals.size())
        nv = mesh.normals[mesh.normal_faces[f][std::size_t(k)]];
      if (nv.squaredNorm() > 0) nv.normalize();
      s.normals.push_back(nv);
      s.tangents.push_back(Eigen::Vector4f::Zero());
      for (auto& uv : s.uv) uv.push_back(Eigen::Vector2f::Zero());
      s.colors.push_back(
          mesh.has_colors() ? Eigen::Vector4f(mesh.colors[v].x(), mesh.colors[v].y(), mesh.colors[v].z(), 1.f)
                            : Eigen::Vector4f::Ones());
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) continue;
    list.add(out, 0, flat, s.materials->materials[0]);
  }
  finish(s, list, name);
  return s;
}

}  // namespace

}  // namespace jt::render
