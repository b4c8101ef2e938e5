#include "core/synth/sensor_noise.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "core/util/check.h"

namespace chiro::synth {
namespace {

constexpr int kTableSize = 1 << 20;
constexpr int kFractionBits = 8;  // fixed point of the table and of the sigmas

const std::vector<int16_t>& StandardNormalTable() {
  static const std::vector<int16_t> table = [] {
    std::vector<int16_t> t(kTableSize);
    std::mt19937 random(20261216);
    std::normal_distribution<double> normal(0, 1);
    for (int16_t& x : t) x = static_cast<int16_t>(std::lround(std::clamp(normal(random), -8.0, 8.0) * 256));
    return t;
  }();
  return table;
}

}  // namespace

void AddSensorNoise(cv::Mat& image, double read_grey, double shot_gain, unsigned seed) {
  CHIRO_CHECK(image.depth() == CV_8U, "sensor noise needs an 8-bit image");
  std::array<int32_t, 256> sigma{};  // per grey level, fixed point
  for (int v = 0; v < 256; ++v) {
    sigma[static_cast<size_t>(v)] =
        static_cast<int32_t>(std::lround(std::sqrt(read_grey * read_grey + shot_gain * v) * (1 << kFractionBits)));
  }
  const std::vector<int16_t>& table = StandardNormalTable();
  const int row_length = image.cols * image.channels();
  CHIRO_CHECK(row_length <= kTableSize, "an image row longer than the noise table");
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> offset(0, kTableSize - row_length);
  constexpr int32_t kHalf = 1 << (2 * kFractionBits - 1);
  for (int r = 0; r < image.rows; ++r) {
    uchar* row = image.ptr<uchar>(r);
    const int16_t* n = table.data() + offset(random);
    for (int i = 0; i < row_length; ++i) {
      const int32_t noise = (n[i] * sigma[row[i]] + kHalf) >> (2 * kFractionBits);
      row[i] = cv::saturate_cast<uchar>(row[i] + noise);
    }
  }
}

}  // namespace chiro::synth
