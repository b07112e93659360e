#include "tuner/asset_candidates.h"

#include <algorithm>
#include <limits>

#include "core/gltf_accessors.h"
#include "core/gltf_writer.h"
#include "core/mesh_readers.h"
#include "core/primitive_weld.h"
#include "tuner/primitive_encoding.h"

namespace jt::tuner {

namespace {

constexpr std::size_t kInput = std::numeric_limits<std::size_t>::max();

// Bytes a primitive's geometry takes stored plainly: each attribute in its own component type
// (rows padded to 4 bytes, as glTF requires for vertex attributes), indices as 16 or 32 bits.
std::size_t plain_bytes(const PrimitiveGeometry& g) {
  std::size_t total = 0;
  for (const VertexAttribute& a : g.attributes) {
    const std::size_t row =
        std::size_t(gltf::component_size(static_cast<int>(a.component_type))) * a.components;
    total += (row + 3) / 4 * 4 * a.count();
  }
  total += g.indices.size() * (g.num_vertices() > 65535 ? 4 : 2);
  return total;
}

// The writer's view of encoded primitives: a replacement for every tuned one that is not kept as
// read (`storage` holds them).
AssetReplacements encoded_slots(const GltfAsset& asset, const std::vector<PrimitiveEncoding>& prims,
                                std::vector<DracoReplacement>& storage) {
  storage.assign(prims.size(), {});
  AssetReplacements slots(prims.size(), nullptr);
  for (std::size_t i = 0; i < prims.size(); ++i)
    if (asset.primitives[i].tuned) slots[i] = prims[i].replacement(storage[i]);
  return slots;
}

}  // namespace

codecs::PrimitiveBits primitive_bits(const codecs::EncodeOptions& o) {
  codecs::PrimitiveBits bits;
  bits.position = o.qp;
  bits.normal = o.qn;
  bits.texcoord = o.qt;
  bits.color = o.qc;
  bits.speed = o.speed;
  return bits;
}

AssetSource::AssetSource(std::shared_ptr<const GltfAsset> asset, const AttributeRules& rules,
                         const codecs::EncodeOptions& base)
    : asset_(std::move(asset)) {
  inputs_.resize(asset_->primitives.size());
  for (std::size_t i = 0; i < inputs_.size(); ++i)
    if (asset_->primitives[i].tuned) inputs_[i] = merge_identical_vertices(asset_->primitives[i].geometry);
  chains_.resize(inputs_.size());
  plans_ = plan_attribute_bits(*asset_, inputs_, base, rules);
  grid_ = plan_position_grid(*asset_, inputs_);
}

std::optional<MeshGrid> AssetSource::grid_of(std::size_t i, int qp) const {
  if (inputs_[i].attributes.empty() || inputs_[i].attributes.front().component_type != ComponentType::Float)
    return std::nullopt;
  return mesh_grid(grid_, asset_->primitives[i].mesh, qp);
}

const PrimitiveGeometry& AssetSource::geometry(std::size_t i, std::size_t level) const {
  if (level == kInput || chains_[i].empty()) return inputs_[i];
  return chains_[i][std::min(level, chains_[i].size() - 1)].geometry;
}

std::vector<PrimitiveGeometry> AssetSource::level_primitives(std::size_t level) const {
  std::vector<PrimitiveGeometry> out(asset_->primitives.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    if (asset_->primitives[i].tuned) out[i] = geometry(i, level);
  return out;
}

const std::vector<lod::LodLevel>& AssetSource::build_levels(const std::vector<double>& ratios,
                                                            const lod::SimplifyOptions& options) {
  const auto& prims = asset_->primitives;
  chains_.assign(prims.size(), {});
  for (std::size_t i = 0; i < prims.size(); ++i)
    if (prims[i].tuned) chains_[i] = lod::simplify_primitive_chain(inputs_[i], ratios, options);

  std::vector<double> sorted = ratios;
  std::sort(sorted.rbegin(), sorted.rend());
  levels_.clear();
  for (std::size_t l = 0; l < sorted.size(); ++l) {
    lod::LodLevel level;
    level.ratio = sorted[l];
    level.reached_target = true;
    for (std::size_t i = 0; i < prims.size(); ++i) {
      if (chains_[i].empty()) continue;
      const lod::PrimitiveLevel& p = chains_[i][std::min(l, chains_[i].size() - 1)];
      level.target_faces += lod::target_face_count(inputs_[i].num_triangles(), sorted[l]);
      level.max_quadric_error = std::max(level.max_quadric_error, p.max_quadric_error);
      if (l >= chains_[i].size() || !p.reached_target) {
        level.reached_target = false;
        if (level.limit_reason.empty())
          level.limit_reason =
              p.limit_reason.empty() ? "a primitive could not be simplified further" : p.limit_reason;
      }
    }
    level.mesh =
        asset_world_mesh(*asset_, [&](std::size_t i) -> const PrimitiveGeometry& { return geometry(i, l); });
    CleanReport report;
    clean_mesh(level.mesh, asset_->name, report);
    level.faces = level.mesh.num_faces();
    // The chain ends at the first level that is no smaller than the one before it.
    if (!levels_.empty() && level.faces >= levels_.back().faces) break;
    levels_.push_back(std::move(level));
  }
  return levels_;
}

bool AssetSource::is_input_geometry(std::size_t i, std::size_t level) const {
  return level == kInput || chains_[i].empty() || (level < levels_.size() && levels_[level].ratio >= 1.0);
}

std::vector<PrimitiveEncoding> AssetSource::encode_all(std::size_t level,
                                                       const codecs::EncodeOptions& options) const {
  std::vector<PrimitiveEncoding> out(asset_->primitives.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!asset_->primitives[i].tuned) continue;
    out[i] = encode_tuned_primitive(geometry(i, level), asset_->primitives[i], plans_[i],
                                    grid_of(i, options.qp), options, is_input_geometry(i, level));
  }
  return out;
}

codecs::Encoded AssetSource::encode_at(std::size_t level, const codecs::EncodeOptions& options) const {
  std::vector<PrimitiveEncoding> prims = encode_all(level, options);
  codecs::Encoded out;
  out.qp = options.qp;
  std::vector<DracoReplacement> replacements;
  const AssetReplacements slots = encoded_slots(*asset_, prims, replacements);
  for (std::size_t i = 0; i < prims.size(); ++i) {
    if (!asset_->primitives[i].tuned) continue;
    out.drc_bytes += prims[i].stream_bytes();
    out.encode_seconds += prims[i].encode_seconds();
    out.decode_seconds += prims[i].decode_seconds();
  }
  out.glb_bytes = serialized_size(*asset_, slots, AssetFormat::Glb, "candidate");
  out.decoded = asset_world_mesh(
      *asset_, [&](std::size_t i) -> const PrimitiveGeometry& { return prims[i].decoded(); });
  CleanReport report;
  clean_mesh(out.decoded, asset_->name + " (candidate)", report);
  out.collapsed_faces = report.dropped_degenerate_faces;
  out.collapsed_vertices = report.dropped_unreferenced_vertices;
  out.primitives.resize(prims.size());
  for (std::size_t i = 0; i < prims.size(); ++i)
    if (asset_->primitives[i].tuned) out.primitives[i] = prims[i].release_decoded();
  return out;
}

codecs::Encoded AssetSource::encode(std::size_t level, const codecs::EncodeOptions& options) const {
  return encode_at(level, options);
}

codecs::Encoded AssetSource::encode_input(const codecs::EncodeOptions& options) const {
  return encode_at(kInput, options);
}

std::size_t AssetSource::write(std::size_t level, const codecs::EncodeOptions& options,
                               const std::string& path) const {
  return write(level, options, path, ImageReplacements{});
}

std::size_t AssetSource::write(std::size_t level, const codecs::EncodeOptions& options,
                               const std::string& path, const ImageReplacements& images,
                               const AnimationReplacements& animations) const {
  const std::vector<PrimitiveEncoding> prims = encode_all(level, options);
  std::vector<DracoReplacement> replacements;
  return write_asset(*asset_, encoded_slots(*asset_, prims, replacements), path, images, animations);
}

std::size_t AssetSource::glb_bytes(std::size_t level, const codecs::EncodeOptions& options,
                                   const ImageReplacements& images,
                                   const AnimationReplacements& animations) const {
  const std::vector<PrimitiveEncoding> prims = encode_all(level, options);
  std::vector<DracoReplacement> replacements;
  return serialized_size(*asset_, encoded_slots(*asset_, prims, replacements), AssetFormat::Glb, "candidate",
                         images, animations);
}

std::size_t AssetSource::write_uncompressed(std::size_t level, const std::string& path) const {
  return write_uncompressed(level, path, ImageReplacements{});
}

std::size_t AssetSource::write_uncompressed(std::size_t level, const std::string& path,
                                            const ImageReplacements& images) const {
  std::vector<DracoReplacement> replacements(asset_->primitives.size());
  return write_asset(*asset_, uncompressed_slots(level, replacements), path, images);
}

std::size_t AssetSource::uncompressed_level_bytes(std::size_t level) const {
  return uncompressed_level_bytes(level, ImageReplacements{});
}

std::size_t AssetSource::uncompressed_level_bytes(std::size_t level, const ImageReplacements& images) const {
  std::vector<DracoReplacement> replacements(asset_->primitives.size());
  return serialized_size(*asset_, uncompressed_slots(level, replacements), AssetFormat::Glb, "level", images);
}

AssetReplacements AssetSource::uncompressed_slots(std::size_t level,
                                                  std::vector<DracoReplacement>& storage) const {
  AssetReplacements slots(asset_->primitives.size(), nullptr);
  for (std::size_t i = 0; i < slots.size(); ++i) {
    if (!asset_->primitives[i].tuned) continue;
    storage[i].decoded = &geometry(i, level);
    slots[i] = &storage[i];
  }
  return slots;
}

std::size_t AssetSource::uncompressed_bytes() const {
  std::size_t total = asset_->input_bytes;
  for (const AssetPrimitive& p : asset_->primitives) {
    if (!p.tuned) continue;
    total += plain_bytes(p.geometry);
  }
  return total - std::min(total, asset_->tuned_geometry_bytes());
}

std::size_t AssetSource::uncompressed_geometry_bytes() const {
  std::size_t total = 0;
  for (const AssetPrimitive& p : asset_->primitives)
    total += p.tuned ? plain_bytes(p.geometry) : p.geometry_bytes;
  return total;
}

std::vector<AssetSource::PrimitivePair> AssetSource::primitive_pairs(
    std::size_t level, const codecs::EncodeOptions& options) const {
  const std::vector<PrimitiveEncoding> prims = encode_all(level, options);
  std::vector<PrimitivePair> out(prims.size());
  for (std::size_t i = 0; i < prims.size(); ++i) {
    if (!asset_->primitives[i].tuned) continue;
    const bool drawn =
        std::any_of(asset_->instances.begin(), asset_->instances.end(),
                    [&](const MeshInstance& inst) { return inst.mesh == asset_->primitives[i].mesh; });
    if (!drawn) continue;
    std::vector<const PrimitiveGeometry*> ref(prims.size(), nullptr), cand(prims.size(), nullptr);
    ref[i] = &asset_->primitives[i].geometry;
    cand[i] = &prims[i].decoded();
    out[i].reference = instances_world_mesh(*asset_, ref);
    out[i].candidate = instances_world_mesh(*asset_, cand);
    CleanReport report;
    clean_mesh(out[i].reference, asset_->name, report);
    clean_mesh(out[i].candidate, asset_->name + " (candidate)", report);
  }
  return out;
}

std::vector<PrimitiveEncoding> AssetSource::as_read() const {
  std::vector<PrimitiveEncoding> out(asset_->primitives.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].codec = PrimitiveCodec::Input;
    out[i].input = &asset_->primitives[i].geometry;
    out[i].input_bytes = out[i].bytes = asset_->primitives[i].geometry_bytes;
  }
  return out;
}

std::size_t AssetSource::unchanged_bytes() const {
  std::vector<DracoReplacement> replacements;
  return serialized_size(*asset_, encoded_slots(*asset_, as_read(), replacements), AssetFormat::Glb, "input");
}

std::size_t AssetSource::write_unchanged(const std::string& path) const {
  std::vector<DracoReplacement> replacements;
  return write_asset(*asset_, encoded_slots(*asset_, as_read(), replacements), path);
}

AssetOutcome AssetSource::describe_unchanged(const codecs::EncodeOptions& options) const {
  AssetOutcome out = describe_encoded(as_read(), options, {});
  out.position_step = 0.0;  // nothing was requantized
  return out;
}

AssetOutcome AssetSource::describe(std::size_t level, const codecs::EncodeOptions& options,
                                   const ImageReplacements& images) const {
  return describe_encoded(encode_all(level, options), options, images);
}

AssetOutcome AssetSource::describe_encoded(const std::vector<PrimitiveEncoding>& prims,
                                           const codecs::EncodeOptions& options,
                                           const ImageReplacements& images) const {
  AssetOutcome out;
  out.codec_choice = to_string(options.codec);
  out.input_bytes = asset_->input_bytes;
  out.image_bytes_in = asset_->image_bytes();
  out.image_bytes = out.image_bytes_in;
  // A replaced image's bytes instead of the input's; with a fallback, the input's stay as well.
  for (std::size_t i = 0; i < images.by_image.size() && i < asset_->images.size(); ++i) {
    const ImageReplacement* r = images.by_image[i];
    if (!r) continue;
    const bool beside = images.fallback && (r->mime == "image/webp" || r->mime == "image/avif") &&
                        (asset_->images[i].mime == "image/png" || asset_->images[i].mime == "image/jpeg");
    if (!beside) out.image_bytes -= asset_->images[i].bytes.size();
    out.image_bytes += r->bytes.size();
  }
  out.position_step = grid_.world_side / (std::ldexp(1.0, options.qp) - 1.0);
  std::vector<DracoReplacement> replacements;
  const AssetReplacements slots = encoded_slots(*asset_, prims, replacements);
  const nlohmann::json& meshes = asset_->doc["meshes"];
  for (std::size_t i = 0; i < prims.size(); ++i) {
    const AssetPrimitive& p = asset_->primitives[i];
    PrimitiveOutcome o;
    o.mesh = p.mesh;
    o.primitive = p.primitive;
    if (meshes[p.mesh].contains("name") && meshes[p.mesh]["name"].is_string())
      o.name = meshes[p.mesh]["name"];
    o.tuned = p.tuned;
    o.reason = p.reason;
    o.draco_input = p.draco;
    o.bytes_in = p.geometry_bytes;
    if (p.tuned) {
      o.faces_in = p.geometry.num_triangles();
      o.vertices_in = p.geometry.num_vertices();
      const PrimitiveEncoding& e = prims[i];
      o.faces_out = e.decoded().num_triangles();
      o.vertices_out = e.decoded().num_vertices();
      o.bytes_out = e.stream_bytes();
      o.codec = to_string(e.codec);
      o.codec_note = e.note;
      o.draco_bytes = e.draco_bytes;
      o.meshopt_bytes = e.meshopt_bytes;
      o.input_bytes = e.input_bytes;
      o.decode_seconds = e.decode_seconds();
      if (e.codec == PrimitiveCodec::Draco) out.decode_seconds_draco += o.decode_seconds;
      if (e.codec == PrimitiveCodec::Meshopt) out.decode_seconds_meshopt += o.decode_seconds;
      // Kept as read: none of the candidate's bits apply to it.
      if (e.codec != PrimitiveCodec::Input) {
        o.qp = options.qp;
        o.attribute_bits = plans_[i];
        for (const AttributeChoice& c : plans_[i]) {
          if (c.semantic == "NORMAL") o.qn = c.bits;
          if (c.semantic.rfind("TEXCOORD_", 0) == 0) o.qt = std::max(o.qt, c.bits);
          if (c.semantic.rfind("COLOR_", 0) == 0) o.qc = std::max(o.qc, c.bits);
          if (c.semantic == "TANGENT" || c.semantic.rfind("WEIGHTS_", 0) == 0) o.qg = std::max(o.qg, c.bits);
        }
        // Position: bits over the asset's largest side, and the largest error that leaves.
        const double step = grid_.world_side / (std::ldexp(1.0, options.qp) - 1.0);
        o.attribute_bits.insert(
            o.attribute_bits.begin(),
            AttributeChoice{"POSITION", options.qp,
                            "the asset's grid: " + std::to_string(options.qp) + " bits over its largest side",
                            step / 2 * std::sqrt(3.0), "units"});
      }
    } else {
      o.bytes_out = p.geometry_bytes;
      o.codec = "input";
    }
    ++out.codec_counts[o.codec];
    out.geometry_bytes_out += o.bytes_out;
    out.primitives.push_back(std::move(o));
  }
  out.geometry_bytes_in = out.geometry_bytes_out;
  for (const PrimitiveOutcome& p : out.primitives)
    if (p.tuned) out.geometry_bytes_in -= p.bytes_out;
  out.geometry_bytes_in += asset_->tuned_geometry_bytes();
  out.output_bytes = serialized_size(*asset_, slots, AssetFormat::Glb, "candidate", images);
  out.other_bytes = out.output_bytes - std::min(out.output_bytes, out.image_bytes + out.geometry_bytes_out);
  return out;
}

}  // namespace jt::tuner
