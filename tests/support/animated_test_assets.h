// A glTF test asset with dense keyframe animations (glTF 2.0 §3.11), written by the tests themselves
// from skinned_tube_and_box, for key reduction, the writer's animation replacements and the
// animation search.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/gltf_test_assets.h"

namespace jt::test {

// The keys of animated_tube's animation 0: 121 times 0, 1/60, ..., 2 (shared by every sampler).
inline constexpr int kAnimatedTubeKeys = 121;

// dir/animated_tube.glb: skinned_tube_and_box(node_scale 1) with animation 0 "wave", all samplers
// on one input accessor of kAnimatedTubeKeys times (min/max given):
//  sampler 0 LINEAR rotation of node 3 "joint1": 30 + 40 sin(pi t) degrees about +z (a smooth
//    curve: some keys are needed, most are not);
//  sampler 1 LINEAR translation of node 2 "joint0": (0.25 t, 0, 0), a linear ramp;
//  sampler 2 LINEAR scale of node 4 "joint2": (1, 1, 1) at every key, a constant track;
//  sampler 3 STEP translation of node 5 (the box): (1.5, 0.5 + 0.25 floor(2 t), 0), 5 distinct values.
GltfAsset animated_tube(const std::filesystem::path& dir);

// animated_tube's document and binary chunk with `edit` applied to the JSON, written to
// dir/name (for hostile variants).
std::filesystem::path edited_animated_tube(const std::filesystem::path& dir, const std::string& name,
                                           void (*edit)(nlohmann::json& doc, std::string& bin));

}  // namespace jt::test
