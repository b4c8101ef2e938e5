// Sensor noise on a finished 8-bit image: read noise and photon shot noise, so a bright dot is noisier than the
// dark background around it. Each value v gets a Gaussian of variance read_grey^2 + shot_gain * v.
//
// The Gaussians come from a table of 2^20 standard normal samples (drawn once), read from a random offset for each
// row: a fresh draw per pixel (cv::randn) costs ~15 ms a 720p frame, the table ~2 ms. Within a row the samples are
// independent; a row's run of samples may reappear shifted in another row or frame, which nothing that looks for
// blobs can tell.
#pragma once

#include <opencv2/core.hpp>

namespace chiro::synth {

// Any number of 8-bit channels; the same seed gives the same noise.
void AddSensorNoise(cv::Mat& image, double read_grey, double shot_gain, unsigned seed);

}  // namespace chiro::synth
