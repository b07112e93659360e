#include "core/process_memory.h"

#include <malloc.h>

namespace jt {

void keep_freed_memory_in_process() {
  // Large blocks come from the heap rather than from mmap (which unmaps them on free), and the heap
  // is not trimmed below 512 MB of free space.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
}

}  // namespace jt
