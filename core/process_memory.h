// Process-wide allocator settings for programs that do a lot of large, short-lived allocations.
#pragma once

namespace jt {

// Sets up the process's heap so that large buffers cost few page faults. First writes to fresh 4 KB
// pages are expensive on VMs (5-10 µs each on the 2-core development machine; a one-off MSDM2 run
// on lionstatue touched ~13,800 of them). So:
//  - freed memory stays in the process, and large blocks come from the heap rather than from mmap
//    (which unmaps them on free), so later buffers reuse pages already faulted in;
//  - every thread allocates from the one main heap, whose first 192 MB are marked for transparent
//    huge pages (one fault per 2 MB; a no-op where the kernel has them disabled).
// For executables (the CLI, the benchmarks), not for a library to call behind its host's back; call
// it first thing in main, before any thread allocates.
void configure_process_heap();

}  // namespace jt
