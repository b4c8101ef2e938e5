#include "core/calib/camera_centres_file.h"

#include <vector>

#include "core/util/text.h"

namespace chiro::calib {

util::Expected<Eigen::Matrix3Xd> ReadCameraCentres(const std::string& path) {
  auto text = util::ReadTextFile(path);
  if (!text) return text.error();
  std::vector<Eigen::Vector3d> centres;
  const auto lines = util::SplitLines(*text);
  for (size_t l = 0; l < lines.size(); ++l) {
    const std::string line = util::Trim(lines[l]);
    if (line.empty() || line.front() == '#') continue;
    const int line_number = static_cast<int>(l + 1);
    const auto fields = util::SplitBlanks(line);
    if (fields.size() != 3) {
      return util::Error::At(path, line_number,
                             "expected a camera centre 'X Y Z', found " + std::to_string(fields.size()) + " fields");
    }
    Eigen::Vector3d centre;
    for (int i = 0; i < 3; ++i) {
      const auto value = util::ParseDouble(fields[static_cast<size_t>(i)]);
      if (!value) return util::Error::At(path, line_number, "'" + fields[static_cast<size_t>(i)] + "' is not a number");
      centre(i) = *value;
    }
    centres.push_back(centre);
  }
  if (centres.empty()) return util::Error{path + ": no camera centres (expected one line 'X Y Z' per camera)"};
  Eigen::Matrix3Xd matrix(3, static_cast<Eigen::Index>(centres.size()));
  for (size_t k = 0; k < centres.size(); ++k) matrix.col(static_cast<Eigen::Index>(k)) = centres[k];
  return matrix;
}

}  // namespace chiro::calib
