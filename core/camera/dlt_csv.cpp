// Reader and writer of DLT coefficient files (DLTdv, easyWand, Argus) and camera profiles.
#include <cmath>
#include <map>

#include "core/camera/calibration_formats.h"
#include "core/util/text.h"

namespace chiro::camera {
namespace {

using util::Error;
using util::Expected;

std::vector<std::string> SplitNumbers(const std::string& line) {
  return line.find(',') != std::string::npos ? util::SplitFields(line, ',') : util::SplitBlanks(line);
}

struct ProfileEntry {
  ImageSize size;
  LensDistortion lens;
};

// index f width height cx cy aspect k1 k2 t1 t2 k3, one camera a line.
Expected<std::map<int, ProfileEntry>> ReadProfile(const std::string& path) {
  auto text = util::ReadTextFile(path);
  if (!text) return text.error();
  std::map<int, ProfileEntry> entries;
  const auto lines = util::SplitLines(*text);
  for (size_t l = 0; l < lines.size(); ++l) {
    const int line_number = static_cast<int>(l + 1);
    const std::vector<std::string> fields = util::SplitBlanks(lines[l]);
    if (fields.empty()) continue;
    if (fields.size() != 12) {
      return Error::At(path, line_number,
                       "expected 12 numbers (index f width height cx cy aspect k1 k2 t1 t2 k3), found " +
                           std::to_string(fields.size()));
    }
    double v[12];
    for (size_t i = 0; i < 12; ++i) {
      const auto value = util::ParseDouble(fields[i]);
      if (!value)
        return Error::At(path, line_number, "field " + std::to_string(i + 1) + " '" + fields[i] + "' is not a number");
      v[i] = *value;
    }
    const int index = static_cast<int>(v[0]);
    if (index < 1 || v[0] != index) return Error::At(path, line_number, "camera index must be a whole number >= 1");
    if (!(v[1] > 0) || !(v[6] > 0))
      return Error::At(path, line_number, "focal length and aspect ratio must be positive");
    if (!(v[2] > 0) || !(v[3] > 0)) return Error::At(path, line_number, "image width and height must be positive");
    if (entries.count(index)) return Error::At(path, line_number, "camera " + std::to_string(index) + " listed twice");
    const Eigen::Matrix3d K = MakeK(v[1], v[1] * v[6], v[4], v[5]);
    entries.emplace(index, ProfileEntry{{static_cast<int>(v[2]), static_cast<int>(v[3])},
                                        LensDistortion(K, {v[7], v[8], v[9], v[10], v[11]})});
  }
  if (entries.empty()) return Error{path + ": the camera profile is empty"};
  return entries;
}

// One profile line: the lens's own K (fy = f * aspect, no skew) or, without a lens,
// the camera's K and zero coefficients.
Expected<std::string> ProfileLine(const Camera& camera, int index, std::vector<std::string>& notes) {
  const std::string who = "camera '" + camera.name() + "'";
  if (!camera.image_size().Known()) return Error{who + ": the camera profile needs the image size, which is unknown"};
  const auto pinhole = camera.Decompose();
  Eigen::Matrix3d K = camera.lens() ? camera.lens()->K() : pinhole ? pinhole->K : MakeK(1, 1, 0, 0);
  const DistortionCoefficients c = camera.lens() ? camera.lens()->coefficients() : DistortionCoefficients{};
  if (std::abs(K(0, 1)) > 1e-6 * K(0, 0)) {
    notes.push_back(who + ": the camera profile has no skew; the lens's K skew of " + util::FormatDouble(K(0, 1)) +
                    " px is dropped");
  }
  std::string line = std::to_string(index);
  for (double value : {K(0, 0), double(camera.image_size().width), double(camera.image_size().height), K(0, 2), K(1, 2),
                       K(1, 1) / K(0, 0), c.k1, c.k2, c.p1, c.p2, c.k3}) {
    line += " " + util::FormatDouble(value);
  }
  return line + "\n";
}

}  // namespace

util::Expected<DltFiles> FormatDltCsv(const Calibration& calibration, std::vector<std::string>& notes) {
  Eigen::MatrixXd coefficients(11, static_cast<Eigen::Index>(calibration.cameras.size()));
  bool any_lens = false, any_top_left = false;
  for (size_t c = 0; c < calibration.cameras.size(); ++c) {
    const Camera& camera = calibration.cameras[c];
    const auto dlt = camera.ToDlt11();
    if (!dlt) {
      return Error{"camera '" + camera.name() +
                   "': the world origin lies in the camera's focal plane (P(3,4) = 0), which 11 DLT coefficients "
                   "cannot express"};
    }
    for (int r = 0; r < 11; ++r) coefficients(r, static_cast<Eigen::Index>(c)) = (*dlt)[static_cast<size_t>(r)];
    any_lens = any_lens || camera.lens().has_value();
    any_top_left = any_top_left || camera.pixel_frame() == PixelFrame::kTopLeft;
  }
  DltFiles files;
  for (Eigen::Index r = 0; r < 11; ++r) {
    for (Eigen::Index c = 0; c < coefficients.cols(); ++c) {
      files.coefficients += (c ? "," : "") + util::FormatDouble(coefficients(r, c));
    }
    files.coefficients += "\n";
  }
  for (size_t c = 0; any_lens && c < calibration.cameras.size(); ++c) {
    auto line = ProfileLine(calibration.cameras[c], static_cast<int>(c + 1), notes);
    if (!line) return line.error();
    files.profile += *line;
  }
  for (size_t c = 0; c < calibration.cameras.size(); ++c) {
    if (calibration.cameras[c].name() != "cam" + std::to_string(c + 1)) {
      notes.push_back("a DLT file holds no camera names: the cameras read back as cam1, cam2, ... in this order");
      break;
    }
  }
  if (any_top_left) notes.push_back("the DLT coefficients act on top-left pixels: read them with --origin top-left");
  return files;
}

util::Expected<Calibration> ReadDltCsv(const std::string& path, const std::string& profile_path, ImageSize size) {
  auto text = util::ReadTextFile(path);
  if (!text) return text.error();
  std::vector<std::vector<double>> rows;
  size_t cameras = 0;
  const auto lines = util::SplitLines(*text);
  for (size_t l = 0; l < lines.size(); ++l) {
    const int line_number = static_cast<int>(l + 1);
    if (util::Trim(lines[l]).empty()) continue;
    const std::vector<std::string> fields = SplitNumbers(lines[l]);
    if (rows.empty()) cameras = fields.size();
    if (fields.size() != cameras) {
      return Error::At(path, line_number,
                       "expected " + std::to_string(cameras) +
                           " coefficients (one per camera, as on the first row), found " +
                           std::to_string(fields.size()));
    }
    std::vector<double> row;
    for (size_t c = 0; c < fields.size(); ++c) {
      const auto value = util::ParseDouble(fields[c]);
      if (!value) {
        return Error::At(
            path, line_number,
            "column " + std::to_string(c + 1) + ": '" + fields[c] +
                "' is not a number (expected 11 rows of DLT coefficients, one column per camera, no header)");
      }
      row.push_back(*value);
    }
    rows.push_back(std::move(row));
  }
  if (rows.size() != 11) {
    return Error{path + ": expected 11 rows of DLT coefficients (one column per camera), found " +
                 std::to_string(rows.size())};
  }
  std::map<int, ProfileEntry> profile;
  if (!profile_path.empty()) {
    auto read = ReadProfile(profile_path);
    if (!read) return read.error();
    profile = std::move(*read);
    if (profile.size() != cameras || profile.rbegin()->first != static_cast<int>(cameras)) {
      return Error{profile_path + ": the profile lists " + std::to_string(profile.size()) + " cameras numbered up to " +
                   std::to_string(profile.rbegin()->first) + ", but " + path + " has " + std::to_string(cameras)};
    }
  }
  Calibration calibration;
  for (size_t c = 0; c < cameras; ++c) {
    Dlt11 coefficients{};
    for (size_t r = 0; r < 11; ++r) coefficients[r] = rows[r][c];
    const int index = static_cast<int>(c + 1);
    std::optional<LensDistortion> lens;
    ImageSize camera_size = size;
    if (auto it = profile.find(index); it != profile.end()) {
      camera_size = it->second.size;
      if (!it->second.lens.coefficients().IsZero()) lens = it->second.lens;
    }
    calibration.cameras.push_back(
        Camera::Dlt("cam" + std::to_string(index), coefficients, lens, camera_size, PixelFrame::kAsDigitised));
  }
  return calibration;
}

}  // namespace chiro::camera
