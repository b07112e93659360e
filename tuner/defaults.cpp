#include "tuner/defaults.h"

#include <sstream>

namespace jt::tuner {

std::vector<int> default_qps() {
  std::vector<int> qps;
  for (int qp = kFirstQp; qp <= kLastQp; ++qp) qps.push_back(qp);
  return qps;
}

std::string format_qp_list(const std::vector<int>& qps) {
  bool contiguous = qps.size() > 1;
  for (std::size_t i = 1; i < qps.size(); ++i) contiguous = contiguous && qps[i] == qps[i - 1] + 1;
  if (contiguous) return std::to_string(qps.front()) + ":" + std::to_string(qps.back());
  std::string out;
  for (int qp : qps) out += (out.empty() ? "" : ",") + std::to_string(qp);
  return out;
}

std::string format_ratio_list(const std::vector<double>& ratios) {
  std::ostringstream out;
  for (std::size_t i = 0; i < ratios.size(); ++i) out << (i ? "," : "") << ratios[i];
  return out.str();
}

}  // namespace jt::tuner
