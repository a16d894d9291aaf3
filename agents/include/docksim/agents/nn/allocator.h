// docksim nn — keep Eigen's large GEMM workspaces from costing page faults.
// Eigen puts a product's packing buffers on the stack up to 128 KiB and mallocs larger ones
// on every product (the [400,300,200,100] products need ~0.5 MiB). glibc serves requests above
// M_MMAP_THRESHOLD (128 KiB until its dynamic adjustment kicks in) with fresh mmap()s and
// trims freed memory back to the kernel above M_TRIM_THRESHOLD, so each product touches new
// pages: ~1000 minor page faults per TD3 update (DESIGN.md). tune_allocator() fixes both
// thresholds high so these buffers are recycled inside the heap: the mallocs remain (a few
// per product, cheap), the page faults go.
#pragma once

namespace docksim::nn {

// Call once, early in main(), before threads start. Process-wide; idempotent. Returns false
// (and does nothing) where the C library has no mallopt (non-glibc).
bool tune_allocator();

}  // namespace docksim::nn
