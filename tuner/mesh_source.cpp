// The bare-mesh candidate source: the whole mesh is one QEM chain and one Draco stream.
#include <filesystem>
#include <stdexcept>

#include "core/mesh_io.h"
#include "tuner/candidate_source.h"

namespace jt::tuner {

namespace {

// The meshopt codec writes glTF primitives; a bare mesh's files are Draco's (.drc or a Draco GLB).
void check_codec(const codecs::EncodeOptions& options) {
  if (options.codec == codecs::CodecChoice::Meshopt)
    throw std::runtime_error(
        "codec meshopt: a bare mesh is written with Draco only; meshopt takes glTF assets");
}

class MeshSource : public CandidateSource {
 public:
  explicit MeshSource(const Mesh& mesh) : mesh_(mesh) {}

  const std::vector<lod::LodLevel>& build_levels(const std::vector<double>& ratios,
                                                 const lod::SimplifyOptions& options) override {
    levels_ = lod::simplify_chain(mesh_, ratios, options);
    return levels_;
  }
  codecs::Encoded encode(std::size_t level, const codecs::EncodeOptions& options) const override {
    check_codec(options);
    return codecs::encode(levels_[level].mesh, options);
  }
  codecs::Encoded encode_input(const codecs::EncodeOptions& options) const override {
    check_codec(options);
    return codecs::encode(mesh_, options);
  }
  std::size_t write(std::size_t level, const codecs::EncodeOptions& options,
                    const std::string& path) const override {
    codecs::write_encoded(levels_[level].mesh, options, path);
    return static_cast<std::size_t>(std::filesystem::file_size(path));
  }
  std::size_t write_uncompressed(std::size_t level, const std::string& path) const override {
    save_mesh(levels_[level].mesh, path);
    return static_cast<std::size_t>(std::filesystem::file_size(path));
  }
  std::size_t uncompressed_level_bytes(std::size_t level) const override {
    return codecs::uncompressed_glb_size(levels_[level].mesh);
  }
  std::size_t uncompressed_bytes() const override { return codecs::uncompressed_glb_size(mesh_); }
  std::size_t uncompressed_geometry_bytes() const override { return uncompressed_bytes(); }

 private:
  const Mesh& mesh_;
  std::vector<lod::LodLevel> levels_;
};

}  // namespace

std::unique_ptr<CandidateSource> mesh_source(const Mesh& mesh) { return std::make_unique<MeshSource>(mesh); }

}  // namespace jt::tuner
