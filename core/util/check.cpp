#include "core/util/check.h"

#include <cstdio>
#include <cstdlib>

namespace chiro::util {

void CheckFailed(const char* condition, const char* file, int line, const std::string& message) {
  std::fprintf(stderr, "internal error: check '%s' failed at %s:%d: %s\n", condition, file, line,
               message.c_str());
  std::abort();
}

}  // namespace chiro::util
