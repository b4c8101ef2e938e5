#include "core/camera/label_provenance.h"

#include <array>

namespace chiro::camera {
namespace {

// In the enum's order; stored in project files, so never renamed.
constexpr std::array<const char*, 7> kProvenanceNames = {"manual",       "accepted",    "snapped", "imported",
                                                         "interpolated", "untrackable", "auto"};

}  // namespace

const char* ProvenanceName(LabelProvenance provenance) { return kProvenanceNames[static_cast<size_t>(provenance)]; }

std::optional<LabelProvenance> ParseProvenance(const std::string& text) {
  for (size_t i = 0; i < kProvenanceNames.size(); ++i)
    if (text == kProvenanceNames[i]) return static_cast<LabelProvenance>(i);
  return std::nullopt;
}

}  // namespace chiro::camera
