// `jodtune tune`: the cheapest Draco/QEM candidate whose predicted JOD is within budget.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tuner/animation_search.h"
#include "tuner/candidate_grid.h"
#include "tuner/image_search.h"
#include "tuner/search.h"
#include "tuner/viewing_spec.h"

namespace jt::tuner {

struct TuneOptions {
  GridOptions grid;
  ViewingSpec viewing;
  // mode, threshold (JOD ≥ −threshold), margin, appearance threshold (needs grid.shading)
  SearchOptions search;
  // The rendered JOD's views and samples (its camera and display are the tune's viewing's).
  // Used when grid.metric is Cvvdp (the inner loop) or check_rendered is set.
  RenderedOptions rendered;
  // tune --check cvvdp: the chosen candidate and the baselines get their rendered JOD, which does
  // not change the choice.
  bool check_rendered = false;
  // glTF assets: keep the images, or search them with the geometry under the rendered JOD.
  ImageSearchOptions images;
  // glTF assets: keep the animations, or search their tolerance ladder after the images.
  AnimationSearchOptions animations;
  // Called after every scoring round with (candidates scored so far, grid size).
  std::function<void(std::size_t, std::size_t)> progress;
};

// A reference point users compare against: what they would ship without the tuner.
struct Baseline {
  std::string name;         // "draco_default_qp11", "gltfpack_default_14bit", "uncompressed"
  std::string description;  // one line, for reports
  int qp = 0;               // 0 for uncompressed
  std::size_t bytes = 0;
  std::size_t geometry_bytes = 0;  // the geometry's share of bytes (Draco streams, or uncompressed)
  double jod = 0.0;
  MetricValues metrics;                // NaN for uncompressed (it is the original)
  std::optional<double> rendered_jod;  // when the rendered JOD was computed, or known without it
  // Whether rendered_jod comes from rendering the baseline. The uncompressed baseline is the
  // reference geometry itself, so its rendered JOD is 0 by construction and it is not drawn.
  bool rendered = false;
  bool within_budget = true;
  // What the chosen candidate saves against it (negative when the baseline is smaller).
  long long saved_bytes = 0;
  double saved_fraction = 0.0;
  // The same against the geometry alone.
  long long saved_geometry_bytes = 0;
  double saved_geometry_fraction = 0.0;
};

struct TuneTimings {
  double levels = 0, encode = 0, reference = 0, scoring = 0, baselines = 0, images = 0, total = 0;
  double animations = 0;
};

struct TuneResult {
  std::size_t vertices = 0, faces = 0;
  double me = 0.0;  // half the largest bounding-box side
  retarget::Viewing viewing;
  std::size_t levels = 0;     // QEM levels the chain produced (it stops when a level cannot shrink)
  std::size_t grid_size = 0;  // levels × qps
  std::vector<CandidateRecord> candidates;  // every scored candidate, in evaluation order
  std::vector<GridIndex> candidate_index;   // their places in the grid
  // Index into candidates: the cheapest within budget, or with nothing within budget the best JOD
  // (then within_budget is false). Empty only for an empty grid.
  std::optional<std::size_t> chosen;
  bool within_budget = false;
  std::vector<Baseline> baselines;
  SearchResult search;
  TuneTimings timings;
  // The rendered JOD's settings, with the resolved camera and display, when it was used.
  std::optional<RenderedOptions> rendered;
  // glTF assets under --images auto: what the image search chose. `chosen` is then its geometry,
  // and the baselines' savings are against its file.
  std::optional<ImageSearchResult> images;
  // glTF assets with animations under --animations auto: what the animation search chose (the
  // baselines' savings are then against its file).
  std::optional<AnimationSearchResult> animations;
};

// The grid stays alive so the chosen candidate can be written.
struct TuneRun {
  TuneResult result;
  std::unique_ptr<CandidateGrid> grid;
  // Bytes written, with the image search's images; throws when nothing was chosen.
  std::size_t write_chosen(const std::string& path) const;
  // The chosen candidate's settings (qp and the rest), for describing it.
  codecs::EncodeOptions chosen_options() const;
};

// `source` supplies the candidates (a glTF asset's, tuner/asset_candidates.h); without one the mesh
// itself is simplified and encoded. `mesh` is what the metrics compare against either way.
TuneRun tune(const Mesh& mesh, const TuneOptions& options, std::unique_ptr<CandidateSource> source = nullptr);

}  // namespace jt::tuner
