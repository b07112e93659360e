// One search for the whole file, images included, under the rendered-JOD budget. The geometry
// search (tuner/search.h) has already run with the images as read; this then spends the budget
// on both, judging each combination by the rendered JOD of the whole asset (so a normal map's loss
// that the base colour masks is seen as masked):
//  1. an anchor geometry: the cheapest scored candidate whose own JOD leaves the images their share
//     of the budget (the images' share of the chosen file's bytes, within [0.2, 0.8]);
//  2. each image the renderer draws, largest first, with the others at their current choice: a
//     bisection along its candidates (tuner/image_candidate_set.h, cheapest to the original) for
//     the cheapest within a running budget that reaches -threshold at the last image, each image
//     taking a share in proportion to its bytes;
//  3. the geometry again, images fixed: a bisection over the scored candidates cheaper than the
//     anchor that passed on their own, for the cheapest whose whole asset is still within budget;
//  4. the result against the geometry search's own choice with every image kept: the smaller file
//     wins, so tuning images never grows the file.
// Every judged combination passed (or failed) on the render, so the choice's JOD is a measured one.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/gltf_image_replacement.h"
#include "tuner/asset_candidates.h"
#include "tuner/candidate_grid.h"
#include "tuner/image_options.h"
#include "tuner/image_outcome.h"
#include "tuner/search.h"

namespace jt::tuner {

struct ImageSearchResult {
  std::vector<ImageOutcome> images;            // one per asset image
  std::vector<ImageReplacement> replacements;  // one per asset image; empty bytes: kept
  bool fallback = false;
  std::size_t geometry = 0;            // the final geometry: index into TuneResult::candidates
  std::size_t anchor = 0;              // step 1's geometry, the same way
  std::size_t file_bytes = 0;          // the GLB with the final geometry and images
  std::size_t keep_file_bytes = 0;     // the geometry search's choice with every image kept
  std::optional<double> rendered_jod;  // the final combination's (when anything was replaced)
  std::size_t judged = 0;              // combinations rendered
  std::size_t encoded = 0;             // image candidates encoded
  double seconds = 0, encode_seconds = 0;
  std::string note;  // one line on how the geometry moved, or why nothing changed

  // The writer's view (core/gltf_image_replacement.h): the replaced images, the rest kept.
  ImageReplacements slots() const;
  bool any_replaced() const;
};

// Every image as read, each with `reason` (for --images keep, and for assets whose images the
// search cannot judge).
std::vector<ImageOutcome> kept_images(const GltfAsset& asset, const std::string& reason);

// Runs steps 1-4 over the geometry search's scored `candidates` (at `index` in `grid`; `chosen` is
// its choice, within budget). The grid must judge by the rendered JOD. Throws MeshIoError naming
// the asset when an image cannot be decoded.
ImageSearchResult search_images(const CandidateGrid& grid, const AssetSource& source,
                                const std::vector<CandidateRecord>& candidates,
                                const std::vector<GridIndex>& index, std::size_t chosen,
                                const SearchOptions& search, const ImageSearchOptions& options);

}  // namespace jt::tuner
