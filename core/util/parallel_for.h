// work(i) for every i in [0, n) on up to `threads` threads, the caller's one of them (0: one per core).
// Each i runs once; the order across threads is unspecified, so work must write only its own i's results.
#pragma once

#include <cstddef>
#include <functional>

namespace chiro::util {

void ParallelFor(size_t n, int threads, const std::function<void(size_t)>& work);

}  // namespace chiro::util
