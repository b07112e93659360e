// The asset's animations tuned under the rendered-JOD budget, after the geometry and image searches
// (tuner/search.h, tuner/image_search.h) have chosen: candidates are the tolerance ladder's levels
// (codecs/animation_candidates.h: keys dropped where the sampler's interpolation reproduces the
// curve within the level's bound, then quantized into EXT_meshopt_compression), each judged on the
// whole asset's render at the judged times of every animation:
//  - judged times, per animation: its first key time (the clip's first frame) and the 2 key times
//    at which the nodes' origins are displaced most from rest in total (the second at least a tenth
//    of the clip away from the first), so the poses judged are the ones far from the rest pose the
//    geometry was judged at; and, for each candidate, the key time or key-interval midpoint at
//    which its own decoded animation puts the node origins farthest from the input's, where its
//    dropped keys show most;
//  - the reference at each time: the input as read (geometry, images, animation) posed at that
//    time, rendered once per view from the rest pose's cameras; a candidate: the chosen geometry and
//    images with the candidate's decoded animation posed at the same time;
//  - the worst view at the worst time decides, against the same budget (JOD >= -threshold);
//  - the ladder is searched by bisection (finer levels pass when a coarser one does, assumed as
//    the image search assumes it), for the coarsest level within budget; it is kept only when the
//    file it makes is smaller than the one with every animation kept as read.
// Morph-target weights are not judged (the renderer does not animate morph targets) and are kept.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "codecs/animation_candidates.h"
#include "core/gltf_animation_replacement.h"
#include "tuner/asset_candidates.h"
#include "tuner/candidate_grid.h"
#include "tuner/image_search.h"
#include "tuner/search.h"

namespace jt::tuner {

enum class AnimationMode { Keep, Auto };
AnimationMode parse_animation_mode(const std::string& name);  // "keep" | "auto"
std::string to_string(AnimationMode mode);

struct AnimationSearchOptions {
  AnimationMode mode = AnimationMode::Auto;
  int levels = 8;  // the ladder's (codecs::animation_ladder)
  codecs::AnimationEncoding encoding = codecs::AnimationEncoding::Meshopt;
};

// One animation of the result, for the report.
struct AnimationOutcome {
  std::size_t animation = 0;
  std::string name;
  std::size_t channels = 0, keys_in = 0, keys_out = 0, bytes_in = 0, bytes_out = 0;
  std::optional<double> tolerance_degrees;  // the chosen level's rotation bound (none: kept)
  std::string encoding = "float";           // "float" (as read, or plain floats) or "meshopt"
  // The fixed judged times, then the chosen candidate's farthest-pose time when it is another.
  std::vector<double> judged_times;
  std::string reason;  // why it is kept, or how the level was chosen
};

struct AnimationSearchResult {
  std::optional<codecs::AnimationCandidate> chosen;  // none: every animation kept as read
  std::vector<AnimationOutcome> animations;          // one per asset animation
  std::size_t bytes_in = 0, bytes_out = 0;           // all animations' bytes, in and out
  std::size_t file_bytes = 0, keep_file_bytes = 0;   // the GLB with the choice / with them kept
  std::optional<double> rendered_jod;                // the choice's worst over the judged times and views
  std::optional<double> keep_rendered_jod;           // the same with the animations as read
  std::size_t judged = 0;                            // candidates rendered (the kept animations included)
  double seconds = 0;
  std::string note;
  AnimationReplacements slots() const;  // the writer's view (empty: kept)
};

// The fixed judged times of one animation (see the top of this file), ascending.
std::vector<double> judged_times(const GltfAsset& asset, const AssetAnimation& animation);

// Every animation as read, each with `reason` (for --animations keep and assets it cannot judge).
AnimationSearchResult kept_animations(const GltfAsset& asset, const std::string& reason);

// Runs the search for geometry `geometry` (an index of the grid) with the image search's choice
// (`images`, or none). The grid must judge by the rendered JOD; otherwise every animation is kept.
AnimationSearchResult search_animations(const CandidateGrid& grid, const AssetSource& source,
                                        const GridIndex& geometry, const ImageSearchResult* images,
                                        const SearchOptions& search, const AnimationSearchOptions& options);

}  // namespace jt::tuner
