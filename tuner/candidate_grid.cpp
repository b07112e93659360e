#include "tuner/candidate_grid.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/seconds_since.h"
#include "core/sha256.h"

namespace jt::tuner {

namespace {
std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, sep);) parts.push_back(part);
  return parts;
}
}  // namespace

int parse_integer(const std::string& s, const std::string& what) {
  std::size_t used = 0;
  int v = 0;
  try {
    v = std::stoi(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != s.size())
    throw std::runtime_error("bad " + what + " '" + s + "' (expected an integer)");
  return v;
}

Container parse_container(const std::string& name) {
  if (name == "glb") return Container::Glb;
  if (name == "drc") return Container::Drc;
  throw std::runtime_error("unknown container '" + name + "' (expected glb or drc)");
}

std::string to_string(Container container) { return container == Container::Glb ? "glb" : "drc"; }

std::vector<int> parse_qp_list(const std::string& text) {
  std::vector<int> qps;
  if (text.find(':') != std::string::npos) {
    const auto parts = split(text, ':');
    if (parts.size() < 2 || parts.size() > 3)
      throw std::runtime_error("bad qp range '" + text + "' (expected FIRST:LAST or FIRST:LAST:STEP)");
    const int first = parse_integer(parts[0], "qp"), last = parse_integer(parts[1], "qp");
    const int step = parts.size() == 3 ? parse_integer(parts[2], "qp step") : 1;
    if (step <= 0 || last < first)
      throw std::runtime_error("bad qp range '" + text + "' (needs FIRST <= LAST and STEP > 0)");
    for (int q = first; q <= last; q += step) qps.push_back(q);
  } else {
    for (const auto& part : split(text, ',')) qps.push_back(parse_integer(part, "qp"));
  }
  for (int q : qps)
    if (q < 1 || q > 30) throw std::runtime_error("qp " + std::to_string(q) + " is outside 1..30");
  std::sort(qps.begin(), qps.end());
  qps.erase(std::unique(qps.begin(), qps.end()), qps.end());
  if (qps.empty()) throw std::runtime_error("empty qp list '" + text + "'");
  return qps;
}

std::vector<double> parse_ratio_list(const std::string& text) {
  std::vector<double> ratios;
  for (const auto& part : split(text, ',')) {
    std::size_t used = 0;
    double r = 0;
    try {
      r = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != part.size() || !(r > 0.0) || r > 1.0)
      throw std::runtime_error("bad ratio '" + part + "' (expected a number in (0, 1])");
    ratios.push_back(r);
  }
  std::sort(ratios.rbegin(), ratios.rend());
  ratios.erase(std::unique(ratios.begin(), ratios.end()), ratios.end());
  if (ratios.empty()) throw std::runtime_error("empty ratio list '" + text + "'");
  return ratios;
}

CandidateGrid::CandidateGrid(const Mesh& original, const GridOptions& options,
                             const retarget::Viewing& viewing, double threshold,
                             std::optional<double> appearance_threshold)
    : CandidateGrid(nullptr, original, options, viewing, threshold, appearance_threshold) {}

CandidateGrid::CandidateGrid(std::unique_ptr<CandidateSource> source, const Mesh& original,
                             const GridOptions& options, const retarget::Viewing& viewing, double threshold,
                             std::optional<double> appearance_threshold)
    : options_(options),
      viewing_(viewing),
      threshold_(threshold),
      appearance_threshold_(appearance_threshold),
      original_(original),
      original_faces_(original.num_faces()),
      source_(source ? std::move(source) : mesh_source(original_)) {
  if (original.num_faces() == 0) throw std::runtime_error("mesh has no faces");
  if (options_.qps.empty() || options_.ratios.empty())
    throw std::runtime_error("empty candidate grid (no qp or no ratio)");
  check_appearance_threshold(appearance_threshold_, options_.shading);

  auto start = std::chrono::steady_clock::now();
  levels_ = &source_->build_levels(options_.ratios, options_.simplify);
  levels_seconds = seconds_since(start);

  start = std::chrono::steady_clock::now();
  const std::size_t n = levels_->size() * options_.qps.size();
  encoded_.resize(n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
    codecs::EncodeOptions e = options_.encode;
    e.qp = options_.qps[i % options_.qps.size()];
    encoded_[i] = source_->encode(i / options_.qps.size(), e);
  });
  encode_seconds = seconds_since(start);

  start = std::chrono::steady_clock::now();
  scorer_ = std::make_unique<ReferenceScorer>(original, options_.metric, options_.shading);
  if (options_.metric == MetricChoice::Cvvdp && !options_.rendered)
    throw std::logic_error("the cvvdp metric needs GridOptions::rendered");
  if (options_.rendered) {
    // Assets are drawn with their materials from the primitives as read; bare meshes in grey.
    const std::shared_ptr<const GltfAsset> asset = source_->gltf_asset();
    rendered_ = asset ? std::make_unique<RenderedScorer>(asset, *options_.rendered)
                      : std::make_unique<RenderedScorer>(original_, *options_.rendered);
  }
  reference_seconds = seconds_since(start);

  records_.resize(n);
  done_.assign(n, 0);
}

CandidateGrid::~CandidateGrid() = default;

std::size_t CandidateGrid::bytes(const GridIndex& c) const {
  const codecs::Encoded& e = encoded_[at(c)];
  return options_.container == Container::Glb ? e.glb_bytes : e.drc_bytes;
}

retarget::CandidateKind CandidateGrid::kind_of(std::size_t level) const {
  return candidate_kind((*levels_)[level].faces, original_faces_, /*quantized=*/true);
}

CandidateRecord CandidateGrid::score(const codecs::Encoded& encoded, retarget::CandidateKind kind,
                                     const RenderedStop* stop) const {
  const auto start = std::chrono::steady_clock::now();
  CandidateRecord r;
  r.faces = encoded.decoded.num_faces();
  r.vertices = encoded.decoded.num_vertices();
  r.glb_bytes = encoded.glb_bytes;
  r.drc_bytes = encoded.drc_bytes;
  r.bytes = options_.container == Container::Glb ? r.glb_bytes : r.drc_bytes;
  r.metrics = scorer_->measure(encoded.decoded);
  if (rendered_ && (options_.metric == MetricChoice::Cvvdp || options_.render_every))
    r.rendered = rendered_->score(encoded, options_.metric == MetricChoice::Cvvdp ? stop : nullptr);
  if (options_.metric == MetricChoice::Cvvdp) {
    r.judgement.jod = r.rendered->jod;
    r.judgement.decided_metric = "cvvdp";
    r.judgement.decided_type = "rendered";
  } else {
    r.judgement = judge(r.metrics, kind, viewing_, options_.distance_model,
                        options_.params ? options_.params->types : retarget::TypeTable{},
                        options_.params ? &options_.params->table : nullptr);
  }
  r.within_budget = within_budget(r.judgement.jod, r.metrics.appearance, threshold_, appearance_threshold_);
  r.seconds = seconds_since(start);
  return r;
}

namespace {

template <typename T>
void append_bytes(std::string& out, const std::vector<T>& values) {
  const std::uint64_t n = values.size();
  out.append(reinterpret_cast<const char*>(&n), sizeof n);
  out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

}  // namespace

std::string geometry_digest(const codecs::Encoded& e) {
  std::string bytes;
  if (!e.primitives.empty()) {
    for (const PrimitiveGeometry& g : e.primitives) {
      bytes += "primitive";
      for (const VertexAttribute& a : g.attributes) {
        bytes += a.semantic;
        bytes += char('0' + a.components);
        append_bytes(bytes, a.values);
      }
      append_bytes(bytes, g.indices);
    }
  } else {
    const Mesh& m = e.decoded;
    for (const auto* v : {&m.faces, &m.normal_faces, &m.texcoord_faces}) append_bytes(bytes, *v);
    append_bytes(bytes, m.positions);
    append_bytes(bytes, m.normals);
    append_bytes(bytes, m.texcoords);
    append_bytes(bytes, m.colors);
  }
  return sha256_hex(bytes);
}

std::optional<RenderedStop> CandidateGrid::next_stop() const {
  if (!rendered_ || !options_.rendered_stop_below) return std::nullopt;
  RenderedStop stop;
  stop.below_cvvdp = 10.0 + *options_.rendered_stop_below;
  stop.order = view_order_;
  return stop;
}

std::vector<double> CandidateGrid::evaluate(const std::vector<GridIndex>& batch) {
  const auto start = std::chrono::steady_clock::now();
  if (rendered_ && view_order_.empty())
    for (std::size_t k = 0; k < rendered_->cameras().size(); ++k) view_order_.push_back(k);
  // One order for the whole batch, so what each candidate is judged on does not depend on which
  // of the batch's candidates finished first.
  const std::optional<RenderedStop> stop = next_stop();
  // Candidates of one level that decode to the same geometry (more bits than the data has, a
  // qp past the grid the asset already sits on) are drawn and measured alike: one is scored, the
  // others take its judgement with their own bytes.
  std::vector<std::string> keys(batch.size());
  tbb::parallel_for(std::size_t(0), batch.size(), [&](std::size_t k) {
    keys[k] = std::to_string(batch[k].level) + ":" + geometry_digest(encoded_[at(batch[k])]);
  });
  // The first candidate of each new geometry is scored; the rest copy whichever scored it.
  std::vector<std::size_t> to_score;
  std::vector<char> scored(batch.size(), 0);
  std::set<std::string> new_keys;
  for (std::size_t k = 0; k < batch.size(); ++k)
    if (!scored_geometry_.count(keys[k]) && new_keys.insert(keys[k]).second) {
      to_score.push_back(k);
      scored[k] = 1;
    }
  auto place = [&](std::size_t k, CandidateRecord r) {
    const std::size_t i = at(batch[k]);
    r.level = batch[k].level;
    r.ratio = (*levels_)[batch[k].level].ratio;
    r.qp = options_.qps[batch[k].qp_index];
    records_[i] = std::move(r);
    done_[i] = 1;
  };
  tbb::parallel_for(std::size_t(0), to_score.size(), [&](std::size_t n) {
    const std::size_t k = to_score[n];
    place(k, score(encoded_[at(batch[k])], kind_of(batch[k].level), stop ? &*stop : nullptr));
  });
  for (std::size_t n : to_score) scored_geometry_[keys[n]] = at(batch[n]);
  for (std::size_t k = 0; k < batch.size(); ++k) {
    if (scored[k]) continue;
    CandidateRecord r = records_[scored_geometry_.at(keys[k])];
    const codecs::Encoded& e = encoded_[at(batch[k])];
    r.glb_bytes = e.glb_bytes;
    r.drc_bytes = e.drc_bytes;
    r.bytes = options_.container == Container::Glb ? r.glb_bytes : r.drc_bytes;
    r.seconds = 0;
    place(k, std::move(r));
  }
  scoring_seconds += seconds_since(start);
  // The next batch tries first the views that failed in this one (the last failure first): a view
  // that shows one candidate's damage tends to show its neighbours'.
  for (const auto& c : batch) {
    const CandidateRecord& r = records_[at(c)];
    if (!r.rendered || r.within_budget) continue;
    const auto it = std::find(view_order_.begin(), view_order_.end(), r.rendered->worst_view);
    if (it != view_order_.end()) std::rotate(view_order_.begin(), it, it + 1);
  }
  std::vector<double> jods;
  for (const auto& c : batch) jods.push_back(records_[at(c)].judgement.jod);
  return jods;
}

CandidateRecord CandidateGrid::score_full_resolution(int qp, bool rendered) {
  if (kind_of(0) == retarget::CandidateKind::Quantization) {
    const auto it = std::find(options_.qps.begin(), options_.qps.end(), qp);
    if (it != options_.qps.end()) {
      const GridIndex c{0, std::size_t(it - options_.qps.begin())};
      if (!evaluated(c)) evaluate({c});
      if (rendered) render_candidate(c);
      return record(c);
    }
  }
  // Not in the grid, or the grid has no full-resolution level: encode the original itself.
  codecs::EncodeOptions e = options_.encode;
  e.qp = qp;
  const auto start = std::chrono::steady_clock::now();
  const codecs::Encoded encoded = source_->encode_input(e);
  CandidateRecord r = score(encoded, retarget::CandidateKind::Quantization);
  if (rendered && !r.rendered) {
    if (!rendered_) throw std::logic_error("rendered JOD asked for without GridOptions::rendered");
    r.rendered = rendered_->score(encoded);
  }
  r.level = 0;
  r.ratio = 1.0;
  r.qp = qp;
  scoring_seconds += seconds_since(start);
  return r;
}

const RenderedScore& CandidateGrid::render_candidate(const GridIndex& c) {
  if (!rendered_) throw std::logic_error("rendered JOD asked for without GridOptions::rendered");
  if (!evaluated(c)) throw std::logic_error("render_candidate: the candidate was not evaluated");
  CandidateRecord& r = records_[at(c)];
  // A judgement stopped at its first failing views is judged on all of them when asked for.
  if (!r.rendered || r.rendered->stopped_early) {
    const auto start = std::chrono::steady_clock::now();
    r.rendered = rendered_->score(encoded_[at(c)]);
    // Where it decides, the complete judgement replaces the bound (failing still: the bound was
    // above every view's JOD).
    if (options_.metric == MetricChoice::Cvvdp) r.judgement.jod = r.rendered->jod;
    scoring_seconds += seconds_since(start);
  }
  return *r.rendered;
}

std::size_t CandidateGrid::write(const GridIndex& c, const std::string& path) const {
  codecs::EncodeOptions e = options_.encode;
  e.qp = options_.qps[c.qp_index];
  return source_->write(c.level, e, path);
}

}  // namespace jt::tuner
