#include "tuner/scorer.h"

#include <cmath>
#include <stdexcept>

#include "metric/appearance/appearance.h"
#include "metric/fmpd/fmpd.h"
#include "metric/msdm2/msdm2.h"

namespace jt::tuner {

MetricChoice parse_metric_choice(const std::string& name) {
  if (name == "both" || name == "msdm2,fmpd" || name == "fmpd,msdm2") return MetricChoice::Both;
  if (name == "msdm2") return MetricChoice::Msdm2;
  if (name == "fmpd") return MetricChoice::Fmpd;
  if (name == "cvvdp") return MetricChoice::Cvvdp;
  throw std::runtime_error("unknown metric '" + name + "' (expected msdm2, fmpd, both or cvvdp)");
}

std::string to_string(MetricChoice choice) {
  switch (choice) {
    case MetricChoice::Msdm2:
      return "msdm2";
    case MetricChoice::Fmpd:
      return "fmpd";
    case MetricChoice::Cvvdp:
      return "cvvdp";
    case MetricChoice::Both:
      break;
  }
  return "msdm2,fmpd";
}

ReferenceScorer::ReferenceScorer(const Mesh& reference, MetricChoice choice,
                                 std::optional<metric::Shading> shading)
    : choice_(choice), shading_(shading) {
  // Under the rendered JOD (the default) without a shading there is nothing to prepare: skip the
  // copy of the whole mesh.
  const bool geometric =
      choice == MetricChoice::Both || choice == MetricChoice::Msdm2 || choice == MetricChoice::Fmpd;
  if (!geometric && !shading) return;
  const Mesh geometry = reference.geometry_only();
  if (choice == MetricChoice::Both || choice == MetricChoice::Msdm2)
    msdm2_ = std::make_unique<metric::Msdm2Reference>(geometry);
  if (choice == MetricChoice::Both || choice == MetricChoice::Fmpd)
    fmpd_ = std::make_unique<metric::FmpdReference>(geometry);
  if (shading) {
    metric::AppearanceOptions o;
    o.shading = *shading;
    appearance_ = std::make_unique<metric::AppearanceReference>(geometry, o);
  }
}

ReferenceScorer::~ReferenceScorer() = default;
ReferenceScorer::ReferenceScorer(ReferenceScorer&&) noexcept = default;
ReferenceScorer& ReferenceScorer::operator=(ReferenceScorer&&) noexcept = default;

MetricValues ReferenceScorer::measure(const Mesh& test) const {
  MetricValues values;
  if (msdm2_) values.msdm2 = metric::msdm2(*msdm2_, test).symmetric;
  if (fmpd_) values.fmpd = metric::fmpd(*fmpd_, test).value;
  if (appearance_) values.appearance = metric::appearance_error(*appearance_, test).symmetric;
  return values;
}

bool appearance_within(double appearance, const std::optional<double>& threshold) {
  if (!threshold) return true;
  if (std::isnan(appearance))
    throw std::logic_error("appearance threshold set but no appearance error computed");
  return appearance <= *threshold;
}

void check_appearance_threshold(const std::optional<double>& threshold,
                                const std::optional<metric::Shading>& shading) {
  if (!threshold) return;
  if (!shading) throw std::runtime_error("an appearance threshold needs a shading (flat or phong)");
  if (!std::isfinite(*threshold) || *threshold < 0.0)
    throw std::runtime_error("appearance threshold must be a finite number >= 0, got " +
                             std::to_string(*threshold));
}

retarget::CandidateKind candidate_kind(std::size_t faces, std::size_t input_faces, bool quantized) {
  if (faces == input_faces) return retarget::CandidateKind::Quantization;
  return quantized ? retarget::CandidateKind::Both : retarget::CandidateKind::Simplification;
}

Judgement judge(const MetricValues& values, retarget::CandidateKind kind, const retarget::Viewing& viewing,
                retarget::DistanceModel model, const retarget::TypeTable& types,
                const std::vector<retarget::ModelParams>* params_table) {
  Judgement j;
  j.has_msdm2 = std::isfinite(values.msdm2);
  j.has_fmpd = std::isfinite(values.fmpd);
  if (!j.has_msdm2 && !j.has_fmpd) throw std::logic_error("judge: no metric value to predict from");
  const std::vector<retarget::ModelParams>& table = params_table ? *params_table : retarget::fitted_params();
  if (j.has_msdm2)
    j.msdm2 = retarget::predict_candidate(table, "MSDM2", kind, values.msdm2, viewing, model, types);
  if (j.has_fmpd)
    j.fmpd = retarget::predict_candidate(table, "FMPD", kind, values.fmpd, viewing, model, types);
  const bool msdm2_decides =
      j.has_msdm2 && (!j.has_fmpd || std::fabs(j.msdm2.decided.jod) >= std::fabs(j.fmpd.decided.jod));
  const retarget::JodPrediction& decided = msdm2_decides ? j.msdm2.decided : j.fmpd.decided;
  j.jod = decided.jod;
  j.decided_metric = msdm2_decides ? "msdm2" : "fmpd";
  j.decided_type = decided.type;
  j.extrapolated = decided.extrapolated;
  return j;
}

}  // namespace jt::tuner
