#include "core/util/json_file.h"

#include <nlohmann/json.hpp>

namespace chiro::util {

Expected<nlohmann::json> ParseJsonFile(const std::string& text, const std::string& source, const std::string& format) {
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    return Error{source + ": not valid JSON: " + e.what()};
  }
  if (!root.is_object() || root.value("format", "") != format) {
    return Error::InField(source, "format", "expected \"" + format + "\"");
  }
  return root;
}

}  // namespace chiro::util
