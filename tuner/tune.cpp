#include "tuner/tune.h"

#include <chrono>
#include <stdexcept>

#include "core/seconds_since.h"
#include "tuner/asset_candidates.h"

namespace jt::tuner {

namespace {

// Forwards to the grid and reports progress after each scoring round.
class ProgressEvaluator : public CandidateEvaluator {
 public:
  ProgressEvaluator(CandidateGrid& grid, const std::function<void(std::size_t, std::size_t)>& cb)
      : grid_(grid), cb_(cb) {}
  std::size_t num_levels() const override { return grid_.num_levels(); }
  std::size_t num_qps() const override { return grid_.num_qps(); }
  std::size_t bytes(const GridIndex& c) const override { return grid_.bytes(c); }
  double appearance(const GridIndex& c) const override { return grid_.appearance(c); }
  std::vector<double> evaluate(const std::vector<GridIndex>& batch) override {
    auto jods = grid_.evaluate(batch);
    scored_ += batch.size();
    if (cb_) cb_(scored_, grid_.num_levels() * grid_.num_qps());
    return jods;
  }

 private:
  CandidateGrid& grid_;
  const std::function<void(std::size_t, std::size_t)>& cb_;
  std::size_t scored_ = 0;
};

Baseline make_baseline(const std::string& name, const std::string& description, const CandidateRecord& r) {
  Baseline b;
  b.name = name;
  b.description = description;
  b.qp = r.qp;
  b.bytes = r.bytes;
  b.geometry_bytes = r.drc_bytes;
  b.jod = r.judgement.jod;
  b.metrics = r.metrics;
  b.within_budget = r.within_budget;
  if (r.rendered) {
    b.rendered_jod = r.rendered->jod;
    b.rendered = true;
  }
  return b;
}

}  // namespace

TuneRun tune(const Mesh& mesh, const TuneOptions& options, std::unique_ptr<CandidateSource> source) {
  const auto start = std::chrono::steady_clock::now();
  TuneRun run;
  TuneResult& out = run.result;
  out.vertices = mesh.num_vertices();
  out.faces = mesh.num_faces();
  out.me = object_half_size(mesh);
  if (!(out.me > 0.0)) throw std::runtime_error("mesh has a degenerate bounding box");
  out.viewing = options.viewing.resolve(out.me);

  GridOptions grid_options = options.grid;
  const bool rendered = options.check_rendered || grid_options.metric == MetricChoice::Cvvdp;
  if (rendered) {
    // The cameras stand where the geometric model is told the viewer is, so both judge one scene.
    grid_options.rendered = rendered_at(options.rendered, options.viewing, out.me);
    out.rendered = grid_options.rendered;
  }
  // A candidate failing by more than the search's margin fails whatever its other views show, and
  // the smart search infers from it as from a complete judgement (tuner/search.h).
  if (grid_options.metric == MetricChoice::Cvvdp)
    grid_options.rendered_stop_below = -(options.search.threshold + options.search.margin);
  run.grid = std::make_unique<CandidateGrid>(std::move(source), mesh, grid_options, out.viewing,
                                             options.search.threshold, options.search.appearance_threshold);
  CandidateGrid& grid = *run.grid;
  out.levels = grid.num_levels();
  out.grid_size = grid.num_levels() * grid.num_qps();
  ProgressEvaluator evaluator(grid, options.progress);
  out.search = search(evaluator, options.search);

  const auto baseline_start = std::chrono::steady_clock::now();
  const double scoring_before = grid.scoring_seconds;
  out.baselines.push_back(make_baseline("draco_default_qp11",
                                        "Draco's default position quantization (11 bits), full resolution",
                                        grid.score_full_resolution(11, rendered)));
  out.baselines.push_back(
      make_baseline("gltfpack_default_14bit",
                    "gltfpack's default 14 position bits, encoded with Draco at qp 14, full resolution",
                    grid.score_full_resolution(14, rendered)));
  Baseline raw;
  raw.name = "uncompressed";
  raw.description = "the original as an uncompressed GLB (float32 positions, uint32 indices)";
  raw.bytes = grid.source().uncompressed_bytes();
  raw.geometry_bytes = grid.source().uncompressed_geometry_bytes();
  // The uncompressed file is the reference geometry itself, and the renderer is deterministic, so
  // its views are the reference's byte for byte: ColorVideoVDP's 10, i.e. 0 here. The report says
  // it was not rendered (`"rendered": false`).
  if (rendered) raw.rendered_jod = 0.0;
  out.baselines.push_back(raw);
  out.timings.baselines = seconds_since(baseline_start) - (grid.scoring_seconds - scoring_before);

  // Every scored grid candidate: the search's, then any the baselines added. The choice is made
  // over all of them with the same rule, so a baseline score can only confirm or improve it.
  out.candidate_index = out.search.evaluated;
  for (std::size_t l = 0; l < grid.num_levels(); ++l)
    for (std::size_t q = 0; q < grid.num_qps(); ++q) {
      const GridIndex c{l, q};
      if (!grid.evaluated(c)) continue;
      bool listed = false;
      for (const auto& e : out.candidate_index) listed = listed || e == c;
      if (!listed) out.candidate_index.push_back(c);
    }
  for (const auto& c : out.candidate_index) out.candidates.push_back(grid.record(c));

  std::vector<ScoredCandidate> scored;
  for (std::size_t i = 0; i < out.candidates.size(); ++i) {
    const CandidateRecord& r = out.candidates[i];
    scored.push_back({out.candidate_index[i], r.bytes, r.judgement.jod, r.within_budget});
  }
  if (const std::optional<Choice> c = choose(scored)) {
    out.chosen = c->position;
    out.within_budget = c->within_budget;
  }

  if (out.chosen && options.check_rendered) {
    grid.render_candidate(out.candidate_index[*out.chosen]);
    out.candidates[*out.chosen] = grid.record(out.candidate_index[*out.chosen]);
  }

  const auto* asset_source = dynamic_cast<const AssetSource*>(&grid.source());
  if (out.chosen && out.within_budget && asset_source && options.images.mode == ImageMode::Auto) {
    const auto images_start = std::chrono::steady_clock::now();
    out.images = search_images(grid, *asset_source, out.candidates, out.candidate_index, *out.chosen,
                               options.search, options.images);
    out.chosen = out.images->geometry;
    out.timings.images = seconds_since(images_start);
  }

  if (out.chosen && out.within_budget && asset_source && options.animations.mode == AnimationMode::Auto &&
      !asset_source->asset().animations.empty()) {
    const auto animations_start = std::chrono::steady_clock::now();
    out.animations =
        search_animations(grid, *asset_source, out.candidate_index[*out.chosen],
                          out.images ? &*out.images : nullptr, options.search, options.animations);
    out.timings.animations = seconds_since(animations_start);
  }

  if (out.chosen) {
    std::size_t chosen_bytes = out.candidates[*out.chosen].bytes;
    if (out.images && out.images->any_replaced()) chosen_bytes = out.images->file_bytes;
    if (out.animations && out.animations->chosen) chosen_bytes = out.animations->file_bytes;
    const std::size_t chosen_geometry = out.candidates[*out.chosen].drc_bytes;
    for (Baseline& b : out.baselines) {
      b.saved_bytes = static_cast<long long>(b.bytes) - static_cast<long long>(chosen_bytes);
      b.saved_fraction = b.bytes ? double(b.saved_bytes) / double(b.bytes) : 0.0;
      b.saved_geometry_bytes =
          static_cast<long long>(b.geometry_bytes) - static_cast<long long>(chosen_geometry);
      b.saved_geometry_fraction =
          b.geometry_bytes ? double(b.saved_geometry_bytes) / double(b.geometry_bytes) : 0.0;
    }
  }

  out.timings.levels = grid.levels_seconds;
  out.timings.encode = grid.encode_seconds;
  out.timings.reference = grid.reference_seconds;
  out.timings.scoring = grid.scoring_seconds;
  out.timings.total = seconds_since(start);
  return run;
}

codecs::EncodeOptions TuneRun::chosen_options() const {
  if (!result.chosen || !grid) throw std::runtime_error("no candidate was chosen");
  codecs::EncodeOptions e = grid->options().encode;
  e.qp = grid->options().qps[result.candidate_index[*result.chosen].qp_index];
  return e;
}

std::size_t TuneRun::write_chosen(const std::string& path) const {
  if (!result.chosen || !grid) throw std::runtime_error(path + ": no candidate to write");
  const GridIndex& c = result.candidate_index[*result.chosen];
  const bool images = result.images && result.images->any_replaced();
  const bool animations = result.animations && result.animations->chosen;
  if (images || animations) {
    const auto* asset_source = dynamic_cast<const AssetSource*>(&grid->source());
    if (!asset_source)
      throw std::logic_error("image or animation replacements for a source that is not an asset");
    return asset_source->write(c.level, chosen_options(), path,
                               images ? result.images->slots() : ImageReplacements{},
                               result.animations ? result.animations->slots() : AnimationReplacements{});
  }
  return grid->write(c, path);
}

}  // namespace jt::tuner
