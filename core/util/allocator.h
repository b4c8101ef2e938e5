// Keeps large allocations in the heap instead of fresh mmap'd pages.
//
// The filters allocate and free megabyte matrices every frame. glibc serves
// those with mmap and returns them with munmap, so every frame page-faults its
// working set in again; on this project's virtual machines that cost 3-4x the
// arithmetic (measured: standard UKF update 9-13 ms/frame before, 2.5 ms after).
// Executables call this once at start-up.
#pragma once

namespace chiro::util {

void KeepLargeAllocationsInHeap();

}  // namespace chiro::util
