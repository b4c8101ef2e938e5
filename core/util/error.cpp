#include "core/util/error.h"

namespace chiro::util {

Error Error::At(const std::string& file, int line, const std::string& what) {
  if (line <= 0) return {file + ": " + what};
  return {file + ":" + std::to_string(line) + ": " + what};
}

Error Error::InField(const std::string& file, const std::string& field, const std::string& what) {
  return {file + ": field '" + field + "': " + what};
}

}  // namespace chiro::util
