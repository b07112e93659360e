// Process-wide allocator settings for programs that do a lot of large, short-lived allocations.
#pragma once

namespace jt {

// Keeps freed memory in the process instead of returning it to the kernel, so that later large
// buffers reuse pages already faulted in. First writes to fresh pages are expensive on VMs (about
// 10 µs per 4 KB page on the 2-core development machine): without this a second MSDM2 call on
// lionstatue spends ~55 ms of its ~240 ms faulting pages back in. For executables (the CLI, the
// benchmarks), not for a library to call behind its host's back.
void keep_freed_memory_in_process();

}  // namespace jt
