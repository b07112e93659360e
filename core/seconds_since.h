// Wall-clock seconds since a steady_clock time point, for the timings reports and benchmarks give.
#pragma once

#include <chrono>

namespace jt {

inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace jt
