// The tuner's defaults, each defined once: the option structs start from them and the command line
// shows them in --help, so a changed default changes everywhere together.
#pragma once

#include <string>
#include <vector>

#include "lod/simplify.h"

namespace jt::tuner {

// Draco position bits tried by tune, rd, tune-all and lod --qp auto: 6 (visibly coarse on every
// shared mesh) to 16 (invisible on every one).
inline constexpr int kFirstQp = 6, kLastQp = 16;
std::vector<int> default_qps();
// QEM levels of tune's grid, as fractions of the triangles; LOD tables add one more halving.
inline const std::vector<double> kTuneRatios = {1, 0.5, 0.25, 0.125, 0.0625};
inline const std::vector<double>& kLodRatios = lod::kDefaultChainRatios;
// tune's budget: JOD >= -1, one just-objectionable difference.
inline constexpr double kJodThreshold = 1.0;
// LOD's delta: Lavoué et al. found 0.7 JOD per swap matched an artist's choices for popping.
inline constexpr double kLodDelta = 0.7;

// "6:16", or "8,11,14" when not a contiguous run: the form parse_qp_list reads.
std::string format_qp_list(const std::vector<int>& qps);
// "1,0.5,0.25": the form parse_ratio_list reads.
std::string format_ratio_list(const std::vector<double>& ratios);

}  // namespace jt::tuner
