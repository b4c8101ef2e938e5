// Small text helpers shared by the file readers: whole-file reads, line and
// field splitting, and number parsing that reports what it could not read.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/util/expected.h"

namespace chiro::util {

Expected<std::string> ReadTextFile(const std::string& path);
Status WriteTextFile(const std::string& path, const std::string& text);

// Splits on '\n', dropping a trailing '\r' from each line (files from Windows).
std::vector<std::string> SplitLines(std::string_view text);
// Splits on the separator; fields are trimmed of surrounding blanks.
std::vector<std::string> SplitFields(std::string_view line, char separator);
// Splits on runs of blanks (spaces and tabs).
std::vector<std::string> SplitBlanks(std::string_view line);
std::string Trim(std::string_view s);
bool EndsWith(std::string_view s, std::string_view suffix);
std::string ToLower(std::string_view s);  // ASCII

// Parses a whole field as a double; "NaN", "nan" and an empty field give NaN
// only when allow_nan is set. Returns nullopt when the field is not a number.
std::optional<double> ParseDouble(std::string_view field, bool allow_nan = false);
std::optional<int> ParseInt(std::string_view field);

// "%.*g" with enough digits to read back the same double.
std::string FormatDouble(double value);

}  // namespace chiro::util
