#include "tuner/report.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace jt::tuner {

namespace {

nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json prediction_json(const retarget::JodPrediction& p) {
  return {{"type", p.type},
          {"jod", p.jod},
          {"extrapolated", p.extrapolated},
          {"clamped", p.clamped},
          {"below_visibility", p.below_visibility}};
}

nlohmann::json candidate_jod_json(const retarget::CandidateJod& c) {
  nlohmann::json j = nlohmann::json::object();
  if (!c.quantization.type.empty()) j["quantization"] = prediction_json(c.quantization);
  if (!c.simplification.type.empty()) j["simplification"] = prediction_json(c.simplification);
  j["decided"] = c.decided.type;
  return j;
}

std::string format_bytes(std::size_t bytes) {
  char buf[64];
  if (bytes >= 1000000)
    std::snprintf(buf, sizeof buf, "%.2f MB", bytes / 1e6);
  else if (bytes >= 1000)
    std::snprintf(buf, sizeof buf, "%.1f KB", bytes / 1e3);
  else
    std::snprintf(buf, sizeof buf, "%zu B", bytes);
  return buf;
}

std::string csv_number(double v) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

}  // namespace

InputFacts input_facts(const std::string& path, const LoadedMesh& loaded) {
  InputFacts f;
  f.path = path;
  f.format = loaded.format;
  f.vertices = loaded.mesh.num_vertices();
  f.faces = loaded.mesh.num_faces();
  f.bbox = loaded.mesh.bbox();
  f.clean = loaded.clean;
  return f;
}

nlohmann::json candidate_json(const CandidateRecord& r) {
  const Judgement& j = r.judgement;
  nlohmann::json c;
  c["ratio"] = r.ratio;
  c["qp"] = r.qp;
  c["faces"] = r.faces;
  c["vertices"] = r.vertices;
  c["bytes"] = r.bytes;
  c["msdm2"] = number_or_null(r.metrics.msdm2);
  c["fmpd"] = number_or_null(r.metrics.fmpd);
  c["jod_msdm2"] = j.has_msdm2 ? nlohmann::json(j.msdm2.decided.jod) : nlohmann::json(nullptr);
  c["jod_fmpd"] = j.has_fmpd ? nlohmann::json(j.fmpd.decided.jod) : nlohmann::json(nullptr);
  c["jod"] = j.jod;
  c["appearance"] = number_or_null(r.metrics.appearance);
  c["within_budget"] = r.within_budget;
  c["level"] = r.level;
  c["glb_bytes"] = r.glb_bytes;
  c["drc_bytes"] = r.drc_bytes;
  c["decided_by"] = j.decided_metric;
  c["decided_type"] = j.decided_type;
  c["extrapolated"] = j.extrapolated;
  nlohmann::json predictions = nlohmann::json::object();
  if (j.has_msdm2) predictions["msdm2"] = candidate_jod_json(j.msdm2);
  if (j.has_fmpd) predictions["fmpd"] = candidate_jod_json(j.fmpd);
  c["predictions"] = predictions;
  if (r.rendered) {
    c["rendered_jod"] = r.rendered->jod;
    c["rendered_view_cvvdp"] = r.rendered->view_cvvdp;
    c["rendered_worst_view"] = r.rendered->worst_view;
    c["rendered_views_judged"] = r.rendered->views_judged;
    c["rendered_seconds"] = r.rendered->seconds;
  }
  c["seconds"] = r.seconds;
  return c;
}

nlohmann::json tune_report(const InputFacts& input, const TuneOptions& options, const TuneResult& result) {
  nlohmann::json report;
  report["input"] = {{"path", input.path},
                     {"format", input.format},
                     {"vertices", input.vertices},
                     {"faces", input.faces},
                     {"bbox_min", {input.bbox.min.x(), input.bbox.min.y(), input.bbox.min.z()}},
                     {"bbox_max", {input.bbox.max.x(), input.bbox.max.y(), input.bbox.max.z()}},
                     {"me", result.me},
                     {"dropped_unreferenced_vertices", input.clean.dropped_unreferenced_vertices},
                     {"dropped_degenerate_faces", input.clean.dropped_degenerate_faces},
                     {"triangulated_polygons", input.clean.triangulated_polygons}};
  report["viewing"] = options.viewing.to_json(result.me);
  report["threshold"] = options.search.threshold;
  // The appearance error has no JOD mapping: its shading and threshold are stated once here, and
  // each candidate carries the raw value.
  report["shading"] = options.grid.shading ? nlohmann::json(metric::shading_name(*options.grid.shading))
                                           : nlohmann::json(nullptr);
  report["appearance_threshold"] = options.search.appearance_threshold
                                       ? nlohmann::json(*options.search.appearance_threshold)
                                       : nlohmann::json(nullptr);

  const GridOptions& g = options.grid;
  report["parameters"] = {
      {"ratios", g.ratios},
      {"qp", g.qps},
      {"metric", to_string(g.metric)},
      {"container", to_string(g.container)},
      {"search", to_string(options.search.mode)},
      {"search_margin", options.search.margin},
      {"distance_model", g.distance_model == retarget::DistanceModel::Fitted ? "fitted" : "paper"},
      {"qn", g.encode.qn},
      {"qt", g.encode.qt},
      {"speed", g.encode.speed},
      {"quantization_type", g.params ? g.params->types.quantization : retarget::TypeTable{}.quantization},
      {"simplification_type",
       g.params ? g.params->types.simplification : retarget::TypeTable{}.simplification},
      {"params", g.params ? nlohmann::json(g.params->path) : nlohmann::json("shipped")},
      {"images",
       {{"mode", to_string(options.images.mode)},
        {"encoders", options.images.encoders},
        {"qualities", options.images.qualities},
        {"min_side", options.images.min_side},
        {"fallback", options.images.fallback}}}};
  if (result.rendered) {
    const RenderedOptions& ro = *result.rendered;
    report["parameters"]["rendered"] = {{"views", ro.views},
                                        {"display", ro.viewing.display.name},
                                        {"visual_angle_deg", result.viewing.visual_angle_deg},
                                        {"camera_distance", ro.viewing.distance},
                                        {"fov_deg", ro.viewing.fov_deg},
                                        {"pixels_per_degree", ro.viewing.display.pixels_per_degree()},
                                        {"samples_per_side", ro.settings.samples_per_side},
                                        {"aggregate", "worst view"},
                                        {"check", options.check_rendered}};
  }

  nlohmann::json candidates = nlohmann::json::array();
  for (const auto& r : result.candidates) candidates.push_back(candidate_json(r));
  report["candidates"] = candidates;
  report["chosen"] =
      result.chosen ? candidate_json(result.candidates[*result.chosen]) : nlohmann::json(nullptr);
  report["within_budget"] = result.within_budget;

  nlohmann::json baselines = nlohmann::json::array();
  for (const Baseline& b : result.baselines) {
    nlohmann::json j = {{"name", b.name},
                        {"description", b.description},
                        {"bytes", b.bytes},
                        {"jod", b.jod},
                        {"within_budget", b.within_budget},
                        {"msdm2", number_or_null(b.metrics.msdm2)},
                        {"fmpd", number_or_null(b.metrics.fmpd)},
                        {"appearance", number_or_null(b.metrics.appearance)},
                        {"saved_bytes", b.saved_bytes},
                        {"saved_fraction", b.saved_fraction},
                        {"geometry_bytes", b.geometry_bytes},
                        {"saved_geometry_bytes", b.saved_geometry_bytes},
                        {"saved_geometry_fraction", b.saved_geometry_fraction}};
    if (b.qp) j["qp"] = b.qp;
    if (b.rendered_jod) {
      j["rendered_jod"] = *b.rendered_jod;
      j["rendered"] = b.rendered;
    }
    baselines.push_back(j);
  }
  report["baselines"] = baselines;

  nlohmann::json violations = nlohmann::json::array();
  for (const auto& v : result.search.violations)
    violations.push_back({{"worse_expected",
                           {{"level", v.worse_expected.level},
                            {"qp", g.qps[v.worse_expected.qp_index]},
                            {"jod", v.jod_worse_expected},
                            {"appearance", number_or_null(v.appearance_worse_expected)}}},
                          {"better_expected",
                           {{"level", v.better_expected.level},
                            {"qp", g.qps[v.better_expected.qp_index]},
                            {"jod", v.jod_better_expected},
                            {"appearance", number_or_null(v.appearance_better_expected)}}},
                          {"quantity", v.appearance ? "appearance" : "jod"}});
  report["search"] = {{"mode", to_string(options.search.mode)},
                      {"grid_size", result.grid_size},
                      {"levels", result.levels},
                      {"evaluated", result.candidates.size()},
                      {"rounds", result.search.rounds},
                      {"monotonicity_violations", violations},
                      {"exhaustive_levels", result.search.exhaustive_levels}};
  const TuneTimings& t = result.timings;
  report["timings"] = {{"levels_seconds", t.levels},       {"encode_seconds", t.encode},
                       {"reference_seconds", t.reference}, {"scoring_seconds", t.scoring},
                       {"baselines_seconds", t.baselines}, {"images_seconds", t.images},
                       {"total_seconds", t.total}};
  return report;
}

std::string candidates_csv(const std::vector<CandidateRecord>& candidates) {
  std::ostringstream out;
  out << "ratio,qp,faces,vertices,bytes,msdm2,fmpd,jod_msdm2,jod_fmpd,jod,within_budget,level,"
         "glb_bytes,drc_bytes,decided_by,decided_type,extrapolated,appearance\n";
  for (const auto& r : candidates) {
    const Judgement& j = r.judgement;
    out << csv_number(r.ratio) << ',' << r.qp << ',' << r.faces << ',' << r.vertices << ',' << r.bytes << ','
        << csv_number(r.metrics.msdm2) << ',' << csv_number(r.metrics.fmpd) << ','
        << (j.has_msdm2 ? csv_number(j.msdm2.decided.jod) : "") << ','
        << (j.has_fmpd ? csv_number(j.fmpd.decided.jod) : "") << ',' << csv_number(j.jod) << ','
        << (r.within_budget ? "true" : "false") << ',' << r.level << ',' << r.glb_bytes << ',' << r.drc_bytes
        << ',' << j.decided_metric << ',' << j.decided_type << ',' << (j.extrapolated ? "true" : "false")
        << ',' << csv_number(r.metrics.appearance) << '\n';
  }
  return out.str();
}

std::string tune_summary(const InputFacts& input, const TuneOptions& options, const TuneResult& result) {
  std::ostringstream out;
  char buf[256];
  out << input.path << ": " << input.vertices << " vertices, " << input.faces << " triangles\n";
  std::snprintf(
      buf, sizeof buf,
      "viewing: visual angle %.2f deg; budget JOD >= -%.2f; %s search, %zu of %zu candidates scored\n",
      result.viewing.visual_angle_deg, options.search.threshold, to_string(options.search.mode).c_str(),
      result.candidates.size(), result.grid_size);
  out << buf;
  if (options.grid.shading) {
    out << "appearance (" << metric::shading_name(*options.grid.shading) << " shading, raw, no JOD mapping)";
    if (options.search.appearance_threshold) {
      std::snprintf(buf, sizeof buf, ": budget <= %.4g", *options.search.appearance_threshold);
      out << buf;
    }
    out << "\n";
  }
  if (!result.chosen) {
    out << "no candidate\n";
    return out.str();
  }
  const CandidateRecord& c = result.candidates[*result.chosen];
  std::snprintf(buf, sizeof buf,
                "%s: ratio %g (%zu triangles), Draco qp %d, %s (%s), JOD %.3f (decided by %s%s)\n",
                result.within_budget ? "chosen" : "best effort (NOT within budget)", c.ratio, c.faces, c.qp,
                format_bytes(c.bytes).c_str(), to_string(options.grid.container).c_str(), c.judgement.jod,
                c.judgement.decided_metric.c_str(), c.judgement.extrapolated ? ", extrapolated" : "");
  out << buf;
  if (result.images && result.images->any_replaced() && result.images->rendered_jod) {
    std::snprintf(buf, sizeof buf,
                  "  with its images tuned: %s (glb), rendered JOD %.3f for the whole asset\n",
                  format_bytes(result.images->file_bytes).c_str(), *result.images->rendered_jod);
    out << buf;
  }
  // Under the rendered JOD the JOD above is the rendered one; say only which view decided.
  const bool rendered_decides = options.grid.metric == MetricChoice::Cvvdp;
  if (c.rendered) {
    std::snprintf(buf, sizeof buf, "  %s%s%.3f (ColorVideoVDP, worst of %zu views: view %zu)\n",
                  rendered_decides ? "rendered: " : "rendered JOD ",
                  c.rendered->stopped_early ? "at most " : "", c.rendered->jod, c.rendered->views_judged,
                  c.rendered->worst_view);
    out << buf;
  }
  if (std::isfinite(c.metrics.appearance)) {
    std::snprintf(buf, sizeof buf, "  appearance error %.4g\n", c.metrics.appearance);
    out << buf;
  }
  for (const Baseline& b : result.baselines) {
    const std::string size = format_bytes(b.bytes);
    const std::string delta = format_bytes(std::size_t(std::llabs(b.saved_bytes)));
    // A baseline smaller than the choice is one the budget rejects (or ties): say so plainly.
    std::snprintf(buf, sizeof buf,
                  "  vs %-24s %10s  JOD %7.3f%-15s %s %s%s (%.1f%% of the file, %.1f%% of the geometry)\n",
                  b.name.c_str(), size.c_str(), b.jod, b.within_budget ? "" : " (over budget)",
                  b.saved_bytes >= 0 ? "saves" : "costs", delta.c_str(), b.saved_bytes >= 0 ? "" : " more",
                  100.0 * std::fabs(b.saved_fraction), 100.0 * b.saved_geometry_fraction);
    out << buf;
    if (b.rendered_jod && !b.rendered) {
      std::snprintf(buf, sizeof buf, "     %-24s not rendered: the original's own geometry, JOD 0\n", "");
      out << buf;
    } else if (b.rendered_jod && !rendered_decides) {
      std::snprintf(buf, sizeof buf, "     %-24s rendered JOD %7.3f\n", "", *b.rendered_jod);
      out << buf;
    }
  }
  return out.str();
}

}  // namespace jt::tuner
