// How well local distortion maps predict where observers saw artifacts (Guo et al. 2015 section
// 5.1): per test-mesh vertex, the fraction of observers who marked it; a vertex counts as distorted
// when that fraction reaches a threshold; each map's ROC curve and AUC against those vertices. The
// maps are the caller's (metric/local): only their values come in.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "retarget/study/statistics.h"

namespace jt::retarget {

// One probability per line (blank lines skipped), each in [0, 1], exactly `expected` of them.
// Throws std::runtime_error "PATH:LINE: problem" or "PATH: N probabilities for M vertices".
std::vector<double> read_vertex_probabilities(const std::string& path, std::size_t expected);

struct MarkedVertices {
  std::vector<bool> distorted;
  std::size_t count = 0;
};
// Vertices whose probability is >= threshold. Throws std::invalid_argument naming `path` when none
// or all are, since a ROC curve is then undefined.
MarkedVertices mark_distorted(const std::vector<double>& probabilities, double threshold,
                              const std::string& path);

// Throws std::runtime_error "NAME: the map has a non-finite value".
Roc map_roc(const std::string& name, const std::vector<double>& map, const MarkedVertices& marked);

// [{threshold, fpr, tpr}, ...]: every k-th point and the last, at most max_points (0 = all), so a
// large mesh's curve stays readable; the AUC stays the full curve's.
nlohmann::json roc_points_json(const Roc& roc, std::size_t max_points);

}  // namespace jt::retarget
