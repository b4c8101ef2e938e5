// The skeleton JSON file (format "chirotrack-skeleton", version 1), documented in
// docs/skeleton-format.md, and the built-in bat model from resources/skeletons/.
#pragma once

#include <string>

#include "core/kinematics/skeleton.h"
#include "core/util/expected.h"

namespace chiro::kinematics {

// source names the file in error messages.
util::Expected<Skeleton> ParseSkeletonJson(const std::string& text, const std::string& source);
util::Expected<Skeleton> ReadSkeletonFile(const std::string& path);
// Written in mm and degrees, so a person can read and edit it.
std::string FormatSkeletonJson(const Skeleton& skeleton);

// The built-in bat: 25 links, 51 DOF in groups 7/8/12/12/12, 34 markers,
// Hipposideros pratti proportions. Used whenever no skeleton file is given.
const Skeleton& BuiltinBat();
// The built-in model's JSON text (resources/skeletons/bat.json).
const std::string& BuiltinBatJson();

}  // namespace chiro::kinematics
