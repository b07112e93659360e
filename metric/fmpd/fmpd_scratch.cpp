#include "metric/fmpd/fmpd_scratch.h"

#include <mutex>

namespace jt::metric {

namespace {
// Leases come back here and stay for the process's lifetime: at most as many as were ever in use
// at once, each a few bytes per vertex of the largest mesh seen.
struct Pool {
  std::mutex mutex;
  std::vector<std::unique_ptr<FmpdScratch>> idle;
};
Pool& pool() {
  static Pool p;
  return p;
}
}  // namespace

FmpdScratchLease::FmpdScratchLease() {
  Pool& p = pool();
  {
    std::lock_guard<std::mutex> lock(p.mutex);
    if (!p.idle.empty()) {
      scratch_ = std::move(p.idle.back());
      p.idle.pop_back();
    }
  }
  if (!scratch_) scratch_ = std::make_unique<FmpdScratch>();
}

FmpdScratchLease::~FmpdScratchLease() {
  Pool& p = pool();
  std::lock_guard<std::mutex> lock(p.mutex);
  p.idle.push_back(std::move(scratch_));
}

}  // namespace jt::metric
