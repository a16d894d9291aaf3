#include "docksim/agents/nn/allocator.h"

#include <cstdlib>  // defines __GLIBC__ on glibc
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace docksim::nn {

bool tune_allocator() {
#if defined(__GLIBC__)
  // 32 MiB is glibc's largest allowed mmap threshold on 64-bit (HEAP_MAX / 2); setting it
  // also switches off the dynamic threshold. Keep up to 512 MiB of free heap before trimming.
  const bool ok_mmap = mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024) == 1;
  const bool ok_trim = mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024) == 1;
  return ok_mmap && ok_trim;
#else
  return false;
#endif
}

}  // namespace docksim::nn
