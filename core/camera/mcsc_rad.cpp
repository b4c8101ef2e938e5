#include "core/camera/mcsc_rad.h"

#include <map>

#include "core/util/text.h"

namespace chiro::camera {

using util::Error;

bool IsOctaveComment(const std::string& line) {
  const std::string trimmed = util::Trim(line);
  return !trimmed.empty() && trimmed.front() == '#';
}

util::Expected<LensDistortion> ReadMcscRad(const std::string& path) {
  auto text = util::ReadTextFile(path);
  if (!text) return text.error();
  std::map<std::string, double> values;
  const auto lines = util::SplitLines(*text);
  for (size_t l = 0; l < lines.size(); ++l) {
    const std::string line = util::Trim(lines[l]);
    if (line.empty() || IsOctaveComment(line)) continue;
    const size_t equals = line.find('=');
    const int line_number = static_cast<int>(l + 1);
    if (equals == std::string::npos) return Error::At(path, line_number, "expected 'NAME = VALUE'");
    std::string value_text = util::Trim(line.substr(equals + 1));
    if (!value_text.empty() && value_text.back() == ';') value_text.pop_back();
    const auto value = util::ParseDouble(value_text);
    if (!value) return Error::At(path, line_number, "'" + value_text + "' is not a number");
    values[util::Trim(line.substr(0, equals))] = *value;
  }
  Eigen::Matrix3d K;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      const std::string key = "K" + std::to_string(r + 1) + std::to_string(c + 1);
      if (!values.count(key)) return Error::InField(path, key, "missing (expected K11 .. K33 and kc1 .. kc4)");
      K(r, c) = values[key];
    }
  }
  double kc[4];
  for (int i = 0; i < 4; ++i) {
    const std::string key = "kc" + std::to_string(i + 1);
    if (!values.count(key)) return Error::InField(path, key, "missing (expected kc1 .. kc4)");
    kc[i] = values[key];
  }
  return LensDistortion(K, {kc[0], kc[1], kc[2], kc[3], 0.0});
}

util::Expected<std::string> FormatMcscRad(const LensDistortion& lens, const std::string& path) {
  const DistortionCoefficients& d = lens.coefficients();
  if (d.k3 != 0) {
    return Error{path + ": k3 = " + util::FormatDouble(d.k3) +
                 " cannot be written (a .rad file holds k1 k2 p1 p2 only; expected k3 = 0)"};
  }
  std::string text;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      text += "K" + std::to_string(r + 1) + std::to_string(c + 1) + " = " + util::FormatDouble(lens.K()(r, c)) + "\n";
    }
  }
  text += "\n";
  const double kc[4] = {d.k1, d.k2, d.p1, d.p2};
  for (int i = 0; i < 4; ++i) text += "kc" + std::to_string(i + 1) + " = " + util::FormatDouble(kc[i]) + "\n";
  return text;
}

}  // namespace chiro::camera
