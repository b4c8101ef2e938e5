// STUB, in branch i16-scale only (see calib_selfcal_stub.h): deleted at merge.
#include "app/cli/calib_selfcal_stub.h"

namespace chiro::calib {
namespace {

util::Error NotBuiltYet(const std::string& what) {
  return {what + " is not built yet in this branch (issue 16's other parts provide it)"};
}

}  // namespace

util::Expected<McscPoints> ReadMcscPoints(const std::string&, const std::string&, const std::string&,
                                          const std::vector<std::string>&) {
  return NotBuiltYet("reading MultiCamSelfCal's points.dat");
}

util::Expected<LightDetection> DetectLight(const std::vector<std::string>&, const std::vector<int>&,
                                           const LightDetectionOptions&, const util::ProgressCallback&,
                                           const util::CancelToken*) {
  return NotBuiltYet("finding the light in videos");
}

util::Expected<SelfCalResult> SelfCalibrate(const LightPoints&, const SelfCalOptions&, const util::ProgressCallback&,
                                            const util::CancelToken*) {
  return NotBuiltYet("the self-calibration solver");
}

}  // namespace chiro::calib
