// The "asset" part of tune's report: what the chosen file does to the input file's bytes and to each
// primitive.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "tuner/asset_candidates.h"

namespace jt::tuner {

// {input_bytes, output_bytes, image_bytes, geometry_bytes_in, geometry_bytes_out, other_bytes,
//  primitives:[{mesh, primitive, name, tuned, reason, reference, faces_in, faces_out, vertices_in,
//  vertices_out, qp, qn, qt, qc, bytes_in, bytes_out, codec, codec_note, codec_bytes, decode_seconds}],
//  codec: {choice, primitives: {codec: count}, rule}, decode_seconds: {draco, meshopt}, kept_input,
//  kept_input_reason}
nlohmann::json asset_json(const AssetOutcome& outcome);
// One entry of asset.images[]: {image, uses, in, out, kept, encoder, quality, scale, psnr_db,
// candidates, judged, reason}.
nlohmann::json image_outcome_json(const ImageOutcome& image);
// Lines for the printed summary: whole-file bytes before and after, geometry alone, and every
// primitive left as it was with its reason.
std::string asset_summary(const AssetOutcome& outcome);

}  // namespace jt::tuner
