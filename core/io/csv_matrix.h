// Plain numeric CSV tables: a header of column names, then one row of numbers
// per line (NaN allowed). Errors name the line and column.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/util/expected.h"

namespace chiro::io {

struct CsvMatrix {
  std::vector<std::string> names;
  Eigen::MatrixXd values;  // rows x names
};

util::Expected<CsvMatrix> ReadCsvMatrix(const std::string& path);
// The same from text in memory; errors name `source` as the file.
util::Expected<CsvMatrix> ParseCsvMatrix(const std::string& text, const std::string& source);
util::Status WriteCsvMatrix(const std::string& path, const CsvMatrix& table);

}  // namespace chiro::io
