// The test runner's main: as the tools do, keep large allocations in the heap
// so the filter tests run at the speed users see.
#include <gtest/gtest.h>

#include "core/util/allocator.h"

int main(int argc, char** argv) {
  chiro::util::KeepLargeAllocationsInHeap();
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
