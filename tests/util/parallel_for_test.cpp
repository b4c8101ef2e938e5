// util::ParallelFor: every index runs exactly once, on as many threads as asked, including none to do.
#include "core/util/parallel_for.h"

#include <gtest/gtest.h>

#include <atomic>
#include <vector>

namespace chiro::util {
namespace {

TEST(ParallelFor, RunsEveryIndexExactlyOnce) {
  for (int threads : {0, 1, 2, 5}) {
    std::vector<std::atomic<int>> runs(37);
    ParallelFor(runs.size(), threads, [&](size_t i) { ++runs[i]; });
    for (size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].load(), 1) << "index " << i << ", " << threads;
  }
  int calls = 0;
  ParallelFor(0, 4, [&](size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

}  // namespace
}  // namespace chiro::util
