// The first check of every ChiroTrack JSON file: it parses, and its "format"
// names the kind of file the reader expects.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>

#include "core/util/expected.h"

namespace chiro::util {

// source names the file in error messages; format is the value "format" must have
// (e.g. "chirotrack-skeleton"). The version is the caller's to check.
Expected<nlohmann::json> ParseJsonFile(const std::string& text, const std::string& source, const std::string& format);

}  // namespace chiro::util
