// The real candidates: every QEM level × every Draco qp, encoded and decoded up front (bytes are
// cheap), scored with the metrics only when the search asks (scores are not).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "codecs/draco_codec.h"
#include "lod/simplify.h"
#include "retarget/model.h"
#include "tuner/attribute_plan.h"
#include "tuner/candidate_source.h"
#include "tuner/defaults.h"
#include "tuner/params_file.h"
#include "tuner/rendered_scorer.h"
#include "tuner/scorer.h"
#include "tuner/search.h"

namespace jt::tuner {

enum class Container { Glb, Drc };
Container parse_container(const std::string& name);  // "glb" | "drc"
std::string to_string(Container container);

struct GridOptions {
  std::vector<double> ratios = kTuneRatios;
  std::vector<int> qps = default_qps();
  MetricChoice metric = kDefaultMetric;
  std::optional<metric::Shading> shading;  // set: the appearance metric is computed too (raw)
  Container container = Container::Glb;
  retarget::DistanceModel distance_model = retarget::DistanceModel::Fitted;
  codecs::EncodeOptions encode;  // everything but qp (normals, texcoords, speed)
  AttributeRules attributes;     // glTF assets: --qt auto, --qn auto (tuner/attribute_plan.h)
  lod::SimplifyOptions simplify;
  // Set: the reference's views are rendered once and the rendered JOD is available: it decides
  // when metric is Cvvdp, is computed for every candidate alongside the geometric metrics when
  // render_every is set (calibration), and otherwise only on request (tune --check cvvdp).
  std::optional<RenderedOptions> rendered;
  bool render_every = false;
  // Set (tune sets it under the rendered JOD; rd, which draws every value, does not): a candidate
  // whose rendered JOD decides stops being judged at its first views below this JOD, which then
  // stands as an upper bound of its JOD (RenderedStop). The budget's answer is the same; a failing
  // candidate is judged on fewer views. The grid tries first the view that failed last.
  std::optional<double> rendered_stop_below;
  // Calibrated retargeting parameters (tune --params) instead of the shipped table.
  std::shared_ptr<const CalibratedParams> params;
};

// SHA-256 over everything a candidate draws and is measured by (each primitive's attributes and
// indices, or the bare mesh's arrays): equal digests, equal judgements.
std::string geometry_digest(const codecs::Encoded& encoded);

// The whole of `text` as an integer; std::runtime_error naming `what` otherwise.
int parse_integer(const std::string& text, const std::string& what);
// Parses "6:16", "6:16:2" or "8,11,14" into ascending, distinct qps in 1..30.
std::vector<int> parse_qp_list(const std::string& text);
// Parses "1,0.5,0.25" into distinct ratios in (0, 1], sorted descending.
std::vector<double> parse_ratio_list(const std::string& text);

struct CandidateRecord {
  std::size_t level = 0;
  double ratio = 1.0;  // the level's requested ratio
  int qp = 0;
  std::size_t faces = 0, vertices = 0;  // of the decoded candidate
  std::size_t bytes = 0;                // in the chosen container
  std::size_t glb_bytes = 0, drc_bytes = 0;
  MetricValues metrics;
  Judgement judgement;
  bool within_budget = false;             // the JOD budget and, when there is one, the appearance threshold
  double seconds = 0.0;                   // decoding is done up front; this is the metrics' time
  std::optional<RenderedScore> rendered;  // when the rendered JOD was computed for it
};

class CandidateGrid : public CandidateEvaluator {
 public:
  // Builds the levels (one decimation chain), encodes every candidate (in parallel) and prepares
  // the reference side of the metrics on `original`.
  CandidateGrid(const Mesh& original, const GridOptions& options, const retarget::Viewing& viewing,
                double threshold, std::optional<double> appearance_threshold = std::nullopt);
  // The same over another source of candidates (a glTF asset's primitives); `original` is the
  // source's input as the metrics see it.
  CandidateGrid(std::unique_ptr<CandidateSource> source, const Mesh& original, const GridOptions& options,
                const retarget::Viewing& viewing, double threshold,
                std::optional<double> appearance_threshold = std::nullopt);
  ~CandidateGrid() override;

  std::size_t num_levels() const override { return levels_->size(); }
  std::size_t num_qps() const override { return options_.qps.size(); }
  std::size_t bytes(const GridIndex& c) const override;
  // Scores the batch in parallel, keeping each candidate's record.
  std::vector<double> evaluate(const std::vector<GridIndex>& batch) override;
  double appearance(const GridIndex& c) const override { return records_[at(c)].metrics.appearance; }

  bool evaluated(const GridIndex& c) const { return done_[at(c)]; }
  const CandidateRecord& record(const GridIndex& c) const { return records_[at(c)]; }
  const codecs::Encoded& encoded(const GridIndex& c) const { return encoded_[at(c)]; }
  // A full-resolution candidate at any qp, in the grid or not (the baselines), scored on demand.
  // With `rendered`, its rendered JOD too (needs GridOptions::rendered).
  CandidateRecord score_full_resolution(int qp, bool rendered = false);
  // The rendered JOD of a grid candidate, computed once and kept in its record (which must have
  // been evaluated). Throws std::logic_error without GridOptions::rendered.
  const RenderedScore& render_candidate(const GridIndex& c);
  const RenderedScorer* rendered_scorer() const { return rendered_.get(); }
  const lod::LodLevel& level(std::size_t i) const { return (*levels_)[i]; }
  const CandidateSource& source() const { return *source_; }
  const GridOptions& options() const { return options_; }
  const ReferenceScorer& scorer() const { return *scorer_; }
  const Mesh& original() const { return original_; }
  // Writes a candidate (re-encoded with the same settings, so the bytes are the ones reported) as
  // .glb or .drc by extension, through a temporary file and a rename.
  std::size_t write(const GridIndex& c, const std::string& path) const;  // bytes written

  double levels_seconds = 0, encode_seconds = 0, reference_seconds = 0, scoring_seconds = 0;

 private:
  std::size_t at(const GridIndex& c) const { return c.level * options_.qps.size() + c.qp_index; }
  // Metrics and JOD of one decoded candidate; the caller fills in level, ratio and qp.
  CandidateRecord score(const codecs::Encoded& encoded, retarget::CandidateKind kind,
                        const RenderedStop* stop = nullptr) const;
  // The stopping rule for the next batch (null without rendered_stop_below).
  std::optional<RenderedStop> next_stop() const;
  retarget::CandidateKind kind_of(std::size_t level) const;

  GridOptions options_;
  retarget::Viewing viewing_;
  double threshold_;
  std::optional<double> appearance_threshold_;
  Mesh original_;
  std::size_t original_faces_;
  std::unique_ptr<CandidateSource> source_;
  const std::vector<lod::LodLevel>* levels_ = nullptr;  // owned by source_
  std::vector<codecs::Encoded> encoded_;                // at(level, qp)
  std::vector<CandidateRecord> records_;
  std::vector<char> done_;
  std::unique_ptr<ReferenceScorer> scorer_;
  std::unique_ptr<RenderedScorer> rendered_;
  std::vector<std::size_t> view_order_;  // the views in the order the next batch judges them
  // Level and decoded geometry (geometry_digest) -> the grid index scored for it.
  std::map<std::string, std::size_t> scored_geometry_;
};

}  // namespace jt::tuner
