// STUB, in branch i16-scale only: the agreed signatures of the other issue-16 parts
// (core/calib/mcsc_points.h, light_detection.h, self_calibration.h), so that
// `chiro calib selfcal` compiles before they are merged. Every function fails with
// "not built yet". At merge: delete this file and calib_selfcal_stub.cpp and include
// the three real headers in calib_selfcal_command.cpp instead.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/calib/light_points.h"
#include "core/camera/calibration.h"
#include "core/util/expected.h"
#include "core/util/progress.h"

namespace chiro::calib {

struct McscPoints {
  LightPoints points;
  std::vector<std::optional<camera::LensDistortion>> lenses;
};
util::Expected<McscPoints> ReadMcscPoints(const std::string& points_path, const std::string& idmat_path,
                                          const std::string& res_path, const std::vector<std::string>& rad_paths);

struct LightDetectionOptions {};
struct LightDetection {
  LightPoints points;
};
util::Expected<LightDetection> DetectLight(const std::vector<std::string>& videos, const std::vector<int>& offsets,
                                           const LightDetectionOptions& options,
                                           const util::ProgressCallback& progress = {},
                                           const util::CancelToken* cancel = nullptr);

struct SelfCalOptions {
  double drop_above_px = 0;  // 0: keep every camera
  std::vector<std::optional<camera::LensDistortion>> lenses;
};
struct CameraResidualStats {
  std::string name;
  int points = 0;
  double mean_px = 0;
  double p95_px = 0;
  bool dropped = false;
};
struct SelfCalResult {
  camera::Calibration calibration;
  Eigen::Matrix3Xd points;
  std::vector<int> point_frames;
  std::vector<CameraResidualStats> cameras;
  double mean_px = 0;
  int observations = 0;
};
util::Expected<SelfCalResult> SelfCalibrate(const LightPoints& points, const SelfCalOptions& options,
                                            const util::ProgressCallback& progress = {},
                                            const util::CancelToken* cancel = nullptr);

}  // namespace chiro::calib
