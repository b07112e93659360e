// What a viewer spends decoding a glTF file's compressed geometry, per codec, measured with the
// libraries' own decoders: Draco's (draco::Decoder, KHR_draco_mesh_compression streams) and
// meshoptimizer's (meshopt_decodeVertexBuffer / meshopt_decodeIndexBuffer /
// meshopt_decodeIndexSequence and the view's filter, as the EXT_meshopt_compression specification
// has a loader decode each compressed buffer view). Only the decoders are timed: no JSON, no
// conversion into jodtune's types.
#pragma once

#include <cstddef>

#include "core/gltf_asset.h"

namespace jt::tuner {

struct DecodeSeconds {
  double draco = 0.0, meshopt = 0.0;  // the fastest of `repeats` decodes of every stream
  std::size_t draco_streams = 0, meshopt_views = 0;
};

// `asset` must have been read by read_gltf_asset (its compressed views and streams checked and
// decoded once already). Draco runs in this process: the streams decoded without fault when the
// asset was read. Throws MeshIoError naming the asset if a stream no longer decodes.
DecodeSeconds measure_decode_seconds(const GltfAsset& asset, int repeats = 5);

}  // namespace jt::tuner
