#include "retarget/model.h"

#include <cmath>
#include <stdexcept>

namespace jt::retarget {

namespace {

double exponent(const ModelParams& p, DistanceModel model) {
  return model == DistanceModel::Paper ? 1.0 : p.c;
}

// |a * X^b| at the reference angle, before the clamp.
double reference_magnitude(const ModelParams& p, double x) {
  return x > 0 ? std::fabs(p.a * std::pow(x, p.b)) : 0.0;
}

void check_metric_value(const ModelParams& p, double x) {
  if (!(x >= 0) || !std::isfinite(x))
    throw std::invalid_argument(p.metric + " value " + std::to_string(x) +
                                " is not a valid metric value (must be finite and >= 0)");
}

}  // namespace

const ModelParams& params(const std::string& metric, const std::string& type) {
  return params(fitted_params(), metric, type);
}

const ModelParams& params(const std::vector<ModelParams>& table, const std::string& metric,
                          const std::string& type) {
  for (const auto& p : table)
    if (p.metric == metric && p.type == type) return p;
  std::string known;
  for (const auto& p : table) known += (known.empty() ? "" : " ") + p.metric + "/" + p.type;
  throw std::out_of_range("no retargeting parameters for metric '" + metric + "' and distortion type '" +
                          type + "' (known: " + known + ")");
}

bool has_params(const std::string& metric, const std::string& type) {
  for (const auto& p : fitted_params())
    if (p.metric == metric && p.type == type) return true;
  return false;
}

double distance_factor(const ModelParams& p, const Viewing& viewing, DistanceModel model) {
  if (viewing.below_visibility()) return 0.0;
  return std::pow(viewing.visual_angle_deg / kReferenceAngleDeg, exponent(p, model));
}

JodPrediction predict_jod(const ModelParams& p, double x, const Viewing& viewing, DistanceModel model) {
  check_metric_value(p, x);
  JodPrediction out;
  out.metric = p.metric;
  out.type = p.type;
  out.metric_value = x;
  out.visual_angle_deg = viewing.visual_angle_deg;
  out.extrapolated = x > 0 && (x < p.x_min || x > p.x_max);
  out.distance_extrapolated =
      viewing.visual_angle_deg < kFarAngleDeg || viewing.visual_angle_deg > kReferenceAngleDeg;
  out.below_visibility = viewing.below_visibility();
  if (out.below_visibility || x == 0) return out;
  const double y = distance_factor(p, viewing, model) * p.a * std::pow(x, p.b);
  // The power law has no ceiling (FMPD/Noise_f2.00 at FMPD's maximum of 1 would say -64 JOD); the
  // data never went below min_jod, so neither does the prediction.
  if (y < p.min_jod) {
    out.jod = p.min_jod;
    out.clamped = true;
  } else {
    out.jod = std::min(y, 0.0);
  }
  return out;
}

JodPrediction predict_jod(const std::string& metric, const std::string& type, double x,
                          const Viewing& viewing, DistanceModel model) {
  return predict_jod(params(metric, type), x, viewing, model);
}

const JodPrediction& more_visible(const JodPrediction& first, const JodPrediction& second) {
  return std::fabs(second.jod) > std::fabs(first.jod) ? second : first;
}

std::string type_for(CandidateKind kind, const TypeTable& table) {
  return kind == CandidateKind::Simplification ? table.simplification : table.quantization;
}

CandidateJod predict_candidate(const std::string& metric, CandidateKind kind, double x,
                               const Viewing& viewing, DistanceModel model, const TypeTable& table) {
  return predict_candidate(fitted_params(), metric, kind, x, viewing, model, table);
}

CandidateJod predict_candidate(const std::vector<ModelParams>& params_table, const std::string& metric,
                               CandidateKind kind, double x, const Viewing& viewing, DistanceModel model,
                               const TypeTable& table) {
  CandidateJod out;
  out.kind = kind;
  if (kind == CandidateKind::Both && table.simplification_includes_quantization)
    kind = CandidateKind::Simplification;
  if (kind != CandidateKind::Simplification)
    out.quantization = predict_jod(params(params_table, metric, table.quantization), x, viewing, model);
  if (kind != CandidateKind::Quantization)
    out.simplification = predict_jod(params(params_table, metric, table.simplification), x, viewing, model);
  switch (kind) {
    case CandidateKind::Quantization:
      out.decided = out.quantization;
      break;
    case CandidateKind::Simplification:
      out.decided = out.simplification;
      break;
    case CandidateKind::Both:
      out.decided = more_visible(out.quantization, out.simplification);
      break;
  }
  return out;
}

double min_distance_within_budget(const ModelParams& p, double x, double budget, double me, double fov_deg,
                                  double display_fov_deg, DistanceModel model) {
  check_metric_value(p, x);
  if (!(budget > 0) || !std::isfinite(budget))
    throw std::invalid_argument("JOD budget must be positive, got " + std::to_string(budget));
  const double j0 = reference_magnitude(p, x);
  const double ceiling = std::fabs(p.min_jod);
  if (!(me > 0) || !std::isfinite(me))
    throw std::invalid_argument("object half-size (me) must be positive, got " + std::to_string(me));
  // No distortion, or a budget above anything the model can predict: any distance will do.
  if (j0 == 0 || budget >= ceiling) return 0.0;
  const double c = exponent(p, model);
  const Viewing limit = Viewing::from_visual_angle(kVisibilityLimitDeg);
  if (c <= 0) {
    // Visibility does not fall with distance until the object vanishes below 0.11 degrees, so the
    // worst case is just before that.
    const double worst = std::min(j0 * std::pow(kVisibilityLimitDeg / kReferenceAngleDeg, c), ceiling);
    return worst <= budget ? 0.0 : limit.distance(me, fov_deg, display_fov_deg);
  }
  // |Y(theta)| = j0 * (theta / theta_ref)^c, increasing in theta: solve |Y| = budget for theta.
  const double theta = kReferenceAngleDeg * std::pow(budget / j0, 1.0 / c);
  if (theta >= 180.0) return 0.0;
  if (theta < kVisibilityLimitDeg) return limit.distance(me, fov_deg, display_fov_deg);
  return Viewing::from_visual_angle(theta).distance(me, fov_deg, display_fov_deg);
}

double min_distance_within_budget(const std::string& metric, const std::string& type, double x, double budget,
                                  double me, double fov_deg, double display_fov_deg, DistanceModel model) {
  return min_distance_within_budget(params(metric, type), x, budget, me, fov_deg, display_fov_deg, model);
}

}  // namespace jt::retarget
