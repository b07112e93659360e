// Candidates of a glTF asset: every tuned primitive is simplified on its own (lod/simplify_primitive.h,
// its attributes kept whole) and encoded with all its attributes as a KHR_draco_mesh_compression
// stream or EXT_meshopt_compression views, or kept as read, whichever the codec choice picks
// (tuner/primitive_encoding.h); the candidate is the whole asset written back (core/gltf_writer.h), so its
// bytes are the file's bytes, images and all. The metrics see the world-space triangles of every instance of
// every tuned primitive, merged as the reader merges them, so scoring a candidate and reading the
// written file give the same geometry.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "codecs/draco_primitive_codec.h"
#include "core/gltf_asset.h"
#include "core/gltf_writer.h"
#include "lod/simplify_primitive.h"
#include "tuner/attribute_plan.h"
#include "tuner/candidate_source.h"
#include "tuner/image_outcome.h"
#include "tuner/position_grid.h"
#include "tuner/primitive_encoding.h"

namespace jt::tuner {

// One primitive of a candidate, for the report.
struct PrimitiveOutcome {
  std::size_t mesh = 0, primitive = 0;
  std::string name;  // the mesh's name, when it has one
  bool tuned = false;
  std::string reason;  // why not tuned
  // The input was already Draco-compressed: the reference the metrics compare against is the decoded
  // input, not an original the file no longer holds.
  bool draco_input = false;
  std::size_t faces_in = 0, faces_out = 0, vertices_in = 0, vertices_out = 0;
  int qp = 0, qn = 0, qt = 0, qc = 0;  // 0 where the primitive has no such attribute (or is not tuned)
  int qg = 0;                          // generic attributes (tangents, weights, custom): 0 = lossless
  PrimitivePlan attribute_bits;        // every attribute's bits, rule and largest error
  // The primitive scored on its own (its instances in world space) at the asset's viewing, with the
  // geometric metrics: for the report only; the asset's JOD is the merged mesh's.
  std::optional<double> jod, msdm2, fmpd;
  std::size_t bytes_in = 0, bytes_out = 0;
  // How it is written: "draco", "meshopt" or "input" (its own encoding as read; every untuned
  // primitive), why a codec could not take it, what each option cost the file when tried (0: not
  // tried; tuner/primitive_encoding.h), and the chosen codec's decoding time for it.
  std::string codec = "input", codec_note;
  std::size_t draco_bytes = 0, meshopt_bytes = 0, input_bytes = 0;
  double decode_seconds = 0.0;
};

struct AssetOutcome {
  // image_bytes: the output's images (the input's when they are kept); image_bytes_in: the input's.
  std::size_t input_bytes = 0, output_bytes = 0, image_bytes = 0, image_bytes_in = 0;
  std::size_t geometry_bytes_in = 0, geometry_bytes_out = 0, other_bytes = 0;
  double position_step = 0.0;  // the asset grid's world-space step at the candidate's qp
  // The tuned primitive with the worst JOD of its own (index into primitives), when scored.
  std::optional<std::size_t> worst_primitive;
  std::vector<PrimitiveOutcome> primitives;
  std::vector<ImageOutcome> images;  // one per image of the asset (finish_tune fills them in)
  // The image search's figures, when it ran: renders, encodes, seconds, the combination's
  // rendered JOD, the file the geometry search's choice makes with every image kept, and a note.
  std::optional<std::size_t> images_judged, images_encoded, keep_file_bytes;
  std::optional<double> images_seconds, images_rendered_jod;
  std::string images_note;
  // --codec as asked ("auto", "draco", "meshopt"), how many primitives each codec writes, and the
  // libraries' decoding time of the primitives written with each (their own decoders).
  std::string codec_choice = "auto";
  std::map<std::string, std::size_t> codec_counts;
  // Until a file is written, the candidate's streams as each was decoded once after encoding; then
  // the file's (tuner/decode_cost.h). `decode_measured_on` says which.
  double decode_seconds_draco = 0.0, decode_seconds_meshopt = 0.0;
  std::string decode_measured_on = "the candidate's tuned primitives, each decoded once after encoding";
  // The whole input written unchanged because every candidate within budget was larger (Auto).
  bool kept_input = false;
  std::string kept_input_reason;
};

codecs::PrimitiveBits primitive_bits(const codecs::EncodeOptions& options);

class AssetSource : public CandidateSource {
 public:
  // `rules` and `base` (--qn, --qt, --qc) decide the attribute bits once (tuner/attribute_plan.h);
  // positions go on the asset's grid (tuner/position_grid.h) at each candidate's qp.
  explicit AssetSource(std::shared_ptr<const GltfAsset> asset, const AttributeRules& rules = {},
                       const codecs::EncodeOptions& base = {});
  const std::vector<PrimitivePlan>& attribute_plans() const { return plans_; }
  // The grid of asset.primitives[i]'s mesh at `qp` (none for integer positions).
  std::optional<MeshGrid> grid_of(std::size_t i, int qp) const;
  const PositionGridPlan& position_grid() const { return grid_; }

  const std::vector<lod::LodLevel>& build_levels(const std::vector<double>& ratios,
                                                 const lod::SimplifyOptions& options) override;
  codecs::Encoded encode(std::size_t level, const codecs::EncodeOptions& options) const override;
  codecs::Encoded encode_input(const codecs::EncodeOptions& options) const override;
  std::size_t write(std::size_t level, const codecs::EncodeOptions& options,
                    const std::string& path) const override;
  // The same with some images replaced (tuner/image_search.h chooses them), and some animation
  // samplers (tuner/animation_search.h).
  std::size_t write(std::size_t level, const codecs::EncodeOptions& options, const std::string& path,
                    const ImageReplacements& images, const AnimationReplacements& animations = {}) const;
  // The GLB bytes of that file, without writing it.
  std::size_t glb_bytes(std::size_t level, const codecs::EncodeOptions& options,
                        const ImageReplacements& images, const AnimationReplacements& animations = {}) const;
  std::size_t uncompressed_bytes() const override;
  std::size_t uncompressed_geometry_bytes() const override;

  // The level with its geometry uncompressed (plain accessors in each attribute's own type), for
  // `simplify`; returns the bytes written.
  std::size_t write_uncompressed(std::size_t level, const std::string& path) const override;
  std::size_t uncompressed_level_bytes(std::size_t level) const override;
  // The same with some images replaced (a level of detail's, tuner/lod_images.h).
  std::size_t write_uncompressed(std::size_t level, const std::string& path,
                                 const ImageReplacements& images) const;
  std::size_t uncompressed_level_bytes(std::size_t level, const ImageReplacements& images) const;
  std::vector<PrimitiveGeometry> level_primitives(std::size_t level) const override;
  // Each tuned primitive alone, in world space over all its instances: the input's and the
  // candidate's (empty meshes for primitives that are not tuned).
  struct PrimitivePair {
    Mesh reference, candidate;
  };
  std::vector<PrimitivePair> primitive_pairs(std::size_t level, const codecs::EncodeOptions& options) const;
  // What the candidate does to each primitive and to the file's bytes. `level` SIZE_MAX is the input.
  // `images`: the replacements the file is written with (image_bytes is then the output's).
  AssetOutcome describe(std::size_t level, const codecs::EncodeOptions& options,
                        const ImageReplacements& images = {}) const;
  // The input as it came in (every primitive and image as read): what its file costs, the file
  // written, and its description (codec "input" everywhere). `options` only names the codec choice.
  std::size_t unchanged_bytes() const;
  std::size_t write_unchanged(const std::string& path) const;
  AssetOutcome describe_unchanged(const codecs::EncodeOptions& options) const;
  const GltfAsset& asset() const { return *asset_; }
  std::shared_ptr<const GltfAsset> gltf_asset() const override { return asset_; }

 private:
  // The geometry of primitive i at `level` (SIZE_MAX: the input).
  const PrimitiveGeometry& geometry(std::size_t i, std::size_t level) const;
  AssetReplacements uncompressed_slots(std::size_t level, std::vector<DracoReplacement>& storage) const;
  std::vector<PrimitiveEncoding> encode_all(std::size_t level, const codecs::EncodeOptions& options) const;
  std::vector<PrimitiveEncoding> as_read() const;
  AssetOutcome describe_encoded(const std::vector<PrimitiveEncoding>& prims,
                                const codecs::EncodeOptions& options, const ImageReplacements& images) const;
  // Primitive i's geometry at `level` is the input's own (so its encoding as read is a candidate).
  bool is_input_geometry(std::size_t i, std::size_t level) const;
  codecs::Encoded encode_at(std::size_t level, const codecs::EncodeOptions& options) const;

  std::shared_ptr<const GltfAsset> asset_;
  // Each tuned primitive with identical vertices merged (core/primitive_weld.h): the input the
  // levels and encodings start from. Empty for primitives that are not tuned.
  std::vector<PrimitiveGeometry> inputs_;
  std::vector<PrimitivePlan> plans_;
  PositionGridPlan grid_;
  std::vector<std::vector<lod::PrimitiveLevel>> chains_;  // per primitive (empty for untuned ones)
  std::vector<lod::LodLevel> levels_;
};

}  // namespace jt::tuner
