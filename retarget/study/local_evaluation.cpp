#include "retarget/study/local_evaluation.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace jt::retarget {

std::vector<double> read_vertex_probabilities(const std::string& path, std::size_t expected) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the probabilities file");
  std::vector<double> values;
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    const char* begin = line.c_str() + first;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(begin, &end);
    const bool trailing_space_only =
        end != begin && std::string(end).find_first_not_of(" \t\r") == std::string::npos;
    if (end == begin || !trailing_space_only || errno == ERANGE || !std::isfinite(v))
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": not a number: '" +
                               line.substr(first) + "'");
    if (v < 0.0 || v > 1.0)
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": probability " +
                               line.substr(first) + " is outside [0, 1]");
    values.push_back(v);
    if (values.size() > expected) break;  // enough to know the count is wrong
  }
  if (values.size() != expected)
    throw std::runtime_error(path + ": " + (values.size() > expected ? "more than " : "") +
                             std::to_string(values.size()) + " probabilities for " +
                             std::to_string(expected) + " test-mesh vertices");
  return values;
}

MarkedVertices mark_distorted(const std::vector<double>& probabilities, double threshold,
                              const std::string& path) {
  MarkedVertices m;
  m.distorted.resize(probabilities.size());
  for (std::size_t v = 0; v < probabilities.size(); ++v)
    m.count += (m.distorted[v] = probabilities[v] >= threshold);
  if (m.count == 0 || m.count == m.distorted.size())
    throw std::invalid_argument(path + ": " + (m.count ? "every" : "no") + " vertex has a probability >= " +
                                std::to_string(threshold) + ", so a ROC curve is undefined");
  return m;
}

Roc map_roc(const std::string& name, const std::vector<double>& map, const MarkedVertices& marked) {
  for (double v : map)
    if (!std::isfinite(v)) throw std::runtime_error(name + ": the map has a non-finite value");
  return roc_curve(map, marked.distorted);
}

nlohmann::json roc_points_json(const Roc& roc, std::size_t max_points) {
  nlohmann::json points = nlohmann::json::array();
  const std::size_t n = roc.points.size();
  const std::size_t step =
      max_points == 0 || n <= max_points ? 1 : (n - 1 + max_points - 2) / (max_points - 1);
  for (std::size_t i = 0; i < n; i += step) {
    const auto& p = roc.points[i];
    points.push_back({{"threshold", p.threshold}, {"fpr", p.fpr}, {"tpr", p.tpr}});
  }
  if (n && (n - 1) % step != 0) {
    const auto& p = roc.points.back();
    points.push_back({{"threshold", p.threshold}, {"fpr", p.fpr}, {"tpr", p.tpr}});
  }
  return points;
}

}  // namespace jt::retarget
