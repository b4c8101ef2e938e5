// A shared synthetic scene for the tests: a camera rig and points in its volume.
#pragma once

#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

#include "core/camera/camera.h"

namespace chiro::test {

std::vector<camera::Camera> MakeTestRig(int num_cameras = 8);
// Points uniformly in a cube of half-width half_width_m around the rig's target.
std::vector<Eigen::Vector3d> RandomPointsInVolume(int count, unsigned seed, double half_width_m = 0.4);
// DLT coefficients of the cameras as easyWand writes them: 11 rows x N columns.
std::string DltCoefficientsCsv(const std::vector<camera::Camera>& cameras);
// A fresh empty folder under the system temp folder, named after the running test.
std::string MakeTempDir();
void WriteFile(const std::string& path, const std::string& text);
std::string ReadFile(const std::string& path);

}  // namespace chiro::test
