// Where a label's position came from. One enum for the project file, the
// labelling controller and the views; the project file stores it by name
// (ProvenanceName), so the names never change.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace chiro::camera {

enum class LabelProvenance : std::uint8_t {
  kManual,              // a click
  kAcceptedPrediction,  // the guidance's prediction, taken as it stood
  kSnapped,             // a click or an accepted prediction moved to the blob's centroid
  kImported,            // from a points file
  kInterpolated,
  kUntrackable,  // the marker is not visible in that camera: no position
  kAuto,         // a blob's centroid proposed by auto-labelling (auto_label.h) and kept
};

const char* ProvenanceName(LabelProvenance provenance);  // "manual", "accepted", "snapped", ...
std::optional<LabelProvenance> ParseProvenance(const std::string& text);
inline bool HasPixel(LabelProvenance provenance) { return provenance != LabelProvenance::kUntrackable; }

}  // namespace chiro::camera
