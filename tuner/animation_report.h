// The animation search's part of a tune report: asset.animations[] (one per animation: keys,
// bytes, tolerance, encoding, judged times), asset.animation_bytes_in / animation_bytes_out, and
// asset.animation_search (renders, seconds, rendered JODs, note); and its lines of the text summary.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "tuner/tune.h"

namespace jt::tuner {

// The run's animation result, or every animation kept with the reason (--animations keep, no
// candidate within budget).
AnimationSearchResult animation_result(const TuneResult& result, const GltfAsset& asset,
                                       const TuneOptions& options);

void add_animation_report(nlohmann::json& asset_json, const AnimationSearchResult& animations);

// Empty when the asset has no animations.
std::string animation_summary(const AnimationSearchResult& animations);

}  // namespace jt::tuner
