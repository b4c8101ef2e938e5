#include "core/synth/sensor_noise.h"

#include <gtest/gtest.h>

#include <cmath>

namespace chiro::synth {
namespace {

TEST(SensorNoise, EachGreyLevelGetsTheReadAndShotNoiseOfItsLevelAroundAnUnchangedMean) {
  const double read = 5, gain = 0.1;
  for (const int grey : {22, 120, 200}) {
    cv::Mat image(720, 1280, CV_8UC3, cv::Scalar::all(grey));
    AddSensorNoise(image, read, gain, 7);
    cv::Scalar mean, deviation;
    cv::meanStdDev(image.reshape(1), mean, deviation);
    const double expected = std::sqrt(read * read + gain * grey);
    EXPECT_NEAR(mean[0], grey, 0.05) << grey;
    // Rounding to whole grey levels adds 1/12 to the variance.
    EXPECT_NEAR(deviation[0], std::sqrt(expected * expected + 1.0 / 12), 0.02 * expected) << grey;
  }
}

TEST(SensorNoise, OneSeedGivesOneNoiseAndAnotherSeedAnother) {
  const cv::Mat flat(100, 200, CV_8UC3, cv::Scalar::all(60));
  cv::Mat a = flat.clone(), b = flat.clone(), c = flat.clone();
  AddSensorNoise(a, 5, 0.1, 1);
  AddSensorNoise(b, 5, 0.1, 1);
  AddSensorNoise(c, 5, 0.1, 2);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_L1) / static_cast<double>(a.total() * 3), 3) << "about 5 grey levels apart";
}

}  // namespace
}  // namespace chiro::synth
