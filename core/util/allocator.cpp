#include "core/util/allocator.h"

#include <malloc.h>

namespace chiro::util {

void KeepLargeAllocationsInHeap() {
  mallopt(M_MMAP_THRESHOLD, 256 << 20);  // allocations below 256 MiB come from the heap
  mallopt(M_TRIM_THRESHOLD, 512 << 20);  // and freed memory stays mapped for reuse
}

}  // namespace chiro::util
