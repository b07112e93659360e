// Scoring a candidate mesh against one prepared reference with MSDM2 and FMPD, and turning the
// metric values into a JOD prediction with the retargeting model.
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh.h"
#include "metric/appearance/appearance_shading.h"
#include "retarget/model.h"

namespace jt::metric {
class Msdm2Reference;
class FmpdReference;
class AppearanceReference;
}  // namespace jt::metric

namespace jt::tuner {

// Which metrics decide. Both: the larger |JOD| of the two predictions (retarget's rule). Cvvdp: the
// rendered JOD (tuner/rendered_scorer.h) alone; no geometric metric is computed.
enum class MetricChoice { Both, Msdm2, Fmpd, Cvvdp };
// "both" | "msdm2,fmpd" | "msdm2" | "fmpd" | "cvvdp"
MetricChoice parse_metric_choice(const std::string& name);
// What decides when nothing is said: the rendered JOD, because it is what the budget promises (a
// viewer's judgement of what is drawn). The geometric metrics with the shipped Geo-metric fits
// under-predict the visible error of simplification and over-predict that of quantization on
// rendered views (README "Rendered JOD"); `msdm2,fmpd` reproduces results made against those fits.
inline constexpr MetricChoice kDefaultMetric = MetricChoice::Cvvdp;
std::string to_string(MetricChoice choice);

struct MetricValues {
  double msdm2 = std::numeric_limits<double>::quiet_NaN();  // symmetric MSDM2
  double fmpd = std::numeric_limits<double>::quiet_NaN();
  // Symmetric appearance error (squared colour distance) under the scorer's shading. It has no
  // fitted JOD mapping, so it never enters judge(): it is reported raw and may be thresholded.
  double appearance = std::numeric_limits<double>::quiet_NaN();
};

// The reference side of every metric, computed once; measure() is const and thread-safe, so
// candidates are scored concurrently against one ReferenceScorer.
class ReferenceScorer {
 public:
  // With a shading, the appearance metric (default AppearanceOptions otherwise) is prepared too and
  // measure() fills MetricValues::appearance; without one it costs nothing.
  ReferenceScorer(const Mesh& reference, MetricChoice choice,
                  std::optional<metric::Shading> shading = std::nullopt);
  ~ReferenceScorer();
  ReferenceScorer(ReferenceScorer&&) noexcept;
  ReferenceScorer& operator=(ReferenceScorer&&) noexcept;

  MetricValues measure(const Mesh& test) const;
  MetricChoice choice() const { return choice_; }
  std::optional<metric::Shading> shading() const { return shading_; }

 private:
  MetricChoice choice_;
  std::optional<metric::Shading> shading_;
  std::unique_ptr<metric::Msdm2Reference> msdm2_;
  std::unique_ptr<metric::FmpdReference> fmpd_;
  std::unique_ptr<metric::AppearanceReference> appearance_;
};

// Whether an appearance error is within an optional threshold (no threshold: always). A missing
// (NaN) error under a threshold is a caller bug, so it throws std::logic_error.
bool appearance_within(double appearance, const std::optional<double>& threshold);

// Throws std::runtime_error unless the threshold is a finite number >= 0 and a shading is set.
void check_appearance_threshold(const std::optional<double>& threshold,
                                const std::optional<metric::Shading>& shading);

// Both metrics' predictions and the one that decided.
struct Judgement {
  bool has_msdm2 = false, has_fmpd = false;
  retarget::CandidateJod msdm2, fmpd;
  double jod = 0.0;            // the deciding prediction, ≤ 0
  std::string decided_metric;  // "msdm2" | "fmpd"
  std::string decided_type;    // the Geo-metric distortion type whose parameters decided
  bool extrapolated = false;   // the deciding prediction is outside its calibrated range
};

// What changed a candidate, for picking the distortion types that predict it: a candidate that kept
// every triangle of the input was only quantized; otherwise it was simplified, and quantized too
// unless it ships uncompressed.
retarget::CandidateKind candidate_kind(std::size_t faces, std::size_t input_faces, bool quantized);

// Quantized only → quantization parameters; simplified (and quantized) → both types, larger |JOD|;
// both metrics → larger |JOD|, MSDM2 first on a tie.
// `params_table`: calibrated parameters (tune --params) instead of the shipped table.
Judgement judge(const MetricValues& values, retarget::CandidateKind kind, const retarget::Viewing& viewing,
                retarget::DistanceModel model = retarget::DistanceModel::Fitted,
                const retarget::TypeTable& types = retarget::TypeTable{},
                const std::vector<retarget::ModelParams>* params_table = nullptr);

}  // namespace jt::tuner
