// Small statistics shared by the benchmarks and reports.
#pragma once

#include <vector>

namespace chiro::util {

// The middle value (the upper one of an even count); NaN when empty.
double Median(std::vector<double> values);

}  // namespace chiro::util
