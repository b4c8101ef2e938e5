// Error values for I/O and data problems a user can act on.
//
// Convention (docs/conventions.md): programmer errors abort through CHIRO_CHECK;
// bad files and bad data come back as Error inside Expected<T>, naming the file,
// the line or field, and what was expected.
#pragma once

#include <string>

namespace chiro::util {

struct Error {
  std::string message;

  // "file:line: what" (line 0 leaves the line out).
  static Error At(const std::string& file, int line, const std::string& what);
  // "file: field 'name': what".
  static Error InField(const std::string& file, const std::string& field, const std::string& what);
};

}  // namespace chiro::util
