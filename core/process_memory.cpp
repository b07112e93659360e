#include "core/process_memory.h"

#include <malloc.h>
#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>

namespace jt {

namespace {
constexpr std::size_t kHugePage = std::size_t(2) << 20;
constexpr int kMmapThreshold = 256 << 20;
constexpr std::size_t kHugePageHeap = std::size_t(192) << 20;
// Below the mmap threshold, or the block would be mapped apart from the heap and unmapped on free.
static_assert(kHugePageHeap >= kHugePage && kHugePageHeap < std::size_t(kMmapThreshold));

// Grows the heap by `bytes` and gives it straight back: the free space stays at the heap's top (it
// is below the trim threshold), and later allocations are carved from it, inside the range marked
// for huge pages. Nothing is touched here, so nothing is committed until it is used.
void reserve_heap_with_huge_pages(std::size_t bytes) {
  void* block = std::malloc(bytes);
  if (!block) return;
  const auto start = reinterpret_cast<std::uintptr_t>(block);
  const std::uintptr_t begin = (start + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t end = (start + bytes) & ~(kHugePage - 1);
  // Advice only: where transparent huge pages are off or unsupported, pages stay 4 KB.
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  std::free(block);
}
}  // namespace

void configure_process_heap() {
  mallopt(M_MMAP_THRESHOLD, kMmapThreshold);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  // Worker threads would otherwise get arenas of their own, mapped afresh in 4 KB pages; the hot
  // loops do not allocate, so sharing one arena costs no measurable contention (tuner run unchanged).
  mallopt(M_ARENA_MAX, 1);
  reserve_heap_with_huge_pages(kHugePageHeap);
}

}  // namespace jt
