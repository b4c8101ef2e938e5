#include "core/calib/selfcal_report.h"

#include <nlohmann/json.hpp>

namespace chiro::calib {
namespace {

using nlohmann::json;

json Vector(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json Alignment(const MetricAlignment& alignment, const std::vector<SelfCalCameraReport>& cameras) {
  const camera::Similarity& s = alignment.similarity;
  json rotation = json::array();
  for (int r = 0; r < 3; ++r) rotation.push_back(Vector(s.rotation.row(r).transpose()));
  json out = {
      {"axes", alignment.axes}, {"scale", s.scale}, {"rotation", rotation}, {"translation", Vector(s.translation)}};
  if (alignment.wand) {
    const WandScale& w = *alignment.wand;
    out["wand"] = {{"pairs", w.pairs},
                   {"mean_length", w.mean_length},
                   {"std_length", w.std_length},
                   {"score_percent", w.score_percent}};
  }
  if (alignment.floor) {
    out["floor"] = {{"centroid", Vector(alignment.floor->centroid)},
                    {"up", Vector(alignment.floor->up)},
                    {"rms_distance", alignment.floor->rms_distance}};
  }
  if (alignment.centres) {
    json residuals = json::array();
    for (size_t k = 0; k < alignment.centres->residuals.size(); ++k) {
      const std::string name = k < cameras.size() ? cameras[k].name : "camera " + std::to_string(k + 1);
      residuals.push_back({{"name", name}, {"residual_m", alignment.centres->residuals[k]}});
    }
    out["camera_centres"] = {{"rms_m", alignment.centres->rms}, {"residuals", residuals}};
  }
  return out;
}

}  // namespace

std::string FormatSelfCalReport(const SelfCalReport& report) {
  json cameras = json::array();
  for (const SelfCalCameraReport& c : report.cameras) {
    cameras.push_back(
        {{"name", c.name}, {"points", c.points}, {"mean_px", c.mean_px}, {"p95_px", c.p95_px}, {"dropped", c.dropped},
         {"rejected", c.rejected}, {"mean_all_px", c.mean_all_px}});
  }
  const json out = {{"mean_px", report.mean_px},
                    {"points", report.points},
                    {"observations", report.observations},
                    {"cameras", cameras},
                    {"metric", report.alignment.metric},
                    {"world", report.alignment.metric ? "metres" : "up to a similarity"},
                    {"alignment", Alignment(report.alignment, report.cameras)}};
  return out.dump(2) + "\n";
}

}  // namespace chiro::calib
