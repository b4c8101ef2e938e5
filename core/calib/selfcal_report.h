// The report of `chiro calib selfcal --report`: the residuals per camera and overall,
// and the scale and axes applied (docs/calibration.md, "chiro calib selfcal").
#pragma once

#include <string>
#include <vector>

#include "core/calib/metric_alignment.h"

namespace chiro::calib {

// One camera's reprojection residuals over the observations the solver used
// (the field names of the solver's per-camera statistics).
struct SelfCalCameraReport {
  std::string name;
  int points = 0;  // observations of kept points in this camera
  double mean_px = 0;
  double p95_px = 0;
  bool dropped = false;  // left out for a residual above --drop-above
  int rejected = 0;         // observations left out as outliers
  double mean_all_px = 0;   // over the used and the rejected ones: MultiCamSelfCal's statistic
};

struct SelfCalReport {
  double mean_px = 0;  // over all observations used
  int points = 0;      // 3D points kept
  int observations = 0;
  std::vector<SelfCalCameraReport> cameras;
  MetricAlignment alignment;
};

// JSON: mean_px, points, observations, cameras [{name, points, mean_px, p95_px, dropped, rejected, mean_all_px}],
// metric, world ("metres" or "up to a similarity") and alignment {axes, scale, rotation
// (rows), translation, and the wand, floor or camera_centres used}.
std::string FormatSelfCalReport(const SelfCalReport& report);

}  // namespace chiro::calib
