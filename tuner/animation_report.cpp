#include "tuner/animation_report.h"

#include <cstdio>

namespace jt::tuner {

namespace {
nlohmann::json optional_number(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}
}  // namespace

AnimationSearchResult animation_result(const TuneResult& result, const GltfAsset& asset,
                                       const TuneOptions& options) {
  if (result.animations) return *result.animations;
  if (asset.animations.empty()) return kept_animations(asset, "the asset has no animations");
  return kept_animations(asset, options.animations.mode == AnimationMode::Keep
                                    ? "kept: animations are kept as read (animation mode keep)"
                                    : "kept: no candidate within budget to build on");
}

void add_animation_report(nlohmann::json& asset_json, const AnimationSearchResult& r) {
  nlohmann::json list = nlohmann::json::array();
  for (const AnimationOutcome& a : r.animations)
    list.push_back(
        {{"animation", a.animation},
         {"name", a.name},
         {"channels", a.channels},
         {"keys_in", a.keys_in},
         {"keys_out", a.keys_out},
         {"bytes_in", a.bytes_in},
         {"bytes_out", a.bytes_out},
         {"tolerance", a.tolerance_degrees ? nlohmann::json({{"rotation_degrees", *a.tolerance_degrees},
                                                             {"translation", r.chosen->tolerance.translation},
                                                             {"scale", r.chosen->tolerance.scale}})
                                           : nlohmann::json(nullptr)},
         {"encoding", a.encoding},
         {"judged_times", a.judged_times},
         {"reason", a.reason}});
  asset_json["animations"] = list;
  asset_json["animation_bytes_in"] = r.bytes_in;
  asset_json["animation_bytes_out"] = r.bytes_out;
  asset_json["animation_search"] = {{"judged", r.judged},
                                    {"seconds", r.seconds},
                                    {"rendered_jod", optional_number(r.rendered_jod)},
                                    {"keep_rendered_jod", optional_number(r.keep_rendered_jod)},
                                    {"file_bytes", r.file_bytes},
                                    {"keep_file_bytes", r.keep_file_bytes},
                                    {"note", r.note}};
}

std::string animation_summary(const AnimationSearchResult& r) {
  if (r.animations.empty()) return "";
  std::string out;
  char buf[320];
  std::snprintf(buf, sizeof buf, "  animations: %zu -> %zu bytes; %s\n", r.bytes_in, r.bytes_out,
                r.note.c_str());
  out += buf;
  for (const AnimationOutcome& a : r.animations) {
    std::snprintf(buf, sizeof buf,
                  "  animation %zu%s%s%s: %zu channels, keys %zu -> %zu, %zu -> %zu bytes (%s)\n",
                  a.animation, a.name.empty() ? "" : " (", a.name.c_str(), a.name.empty() ? "" : ")",
                  a.channels, a.keys_in, a.keys_out, a.bytes_in, a.bytes_out, a.encoding.c_str());
    out += buf;
  }
  return out;
}

}  // namespace jt::tuner
