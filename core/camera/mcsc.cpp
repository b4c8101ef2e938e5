// Reader and writer of MultiCamSelfCal results: camera%d.Pmat.cal, %d.rad and Res.dat files.
#include <filesystem>
#include <map>
#include <regex>

#include "core/camera/calibration_formats.h"
#include "core/camera/mcsc_rad.h"
#include "core/camera/pinhole_export.h"
#include "core/util/text.h"

namespace chiro::camera {
namespace {

namespace fs = std::filesystem;
using util::Error;
using util::Expected;

Expected<Matrix34d> ReadPmat(const std::string& path) {
  auto text = util::ReadTextFile(path);
  if (!text) return text.error();
  Matrix34d P;
  int row = 0;
  const auto lines = util::SplitLines(*text);
  for (size_t l = 0; l < lines.size(); ++l) {
    const auto fields = util::SplitBlanks(lines[l]);
    if (fields.empty() || IsOctaveComment(lines[l])) continue;
    const int line_number = static_cast<int>(l + 1);
    if (row == 3) return Error::At(path, line_number, "expected 3 rows of a 3x4 projection matrix, found more");
    if (fields.size() != 4)
      return Error::At(path, line_number, "expected 4 numbers, found " + std::to_string(fields.size()));
    for (int c = 0; c < 4; ++c) {
      const auto value = util::ParseDouble(fields[static_cast<size_t>(c)]);
      if (!value) return Error::At(path, line_number, "'" + fields[static_cast<size_t>(c)] + "' is not a number");
      P(row, c) = *value;
    }
    ++row;
  }
  if (row != 3)
    return Error{path + ": expected a 3x4 projection matrix (3 rows of 4 numbers), found " + std::to_string(row) +
                 " rows"};
  return P;
}

// Res.dat: one "width height" line per camera, in camera order.
std::vector<ImageSize> ReadResolutions(const fs::path& folder) {
  std::vector<ImageSize> sizes;
  auto text = util::ReadTextFile((folder / "Res.dat").string());
  if (!text) return sizes;
  for (const std::string& line : util::SplitLines(*text)) {
    const auto fields = util::SplitBlanks(line);
    if (fields.size() < 2 || IsOctaveComment(line)) continue;
    const auto w = util::ParseDouble(fields[0]), h = util::ParseDouble(fields[1]);
    sizes.push_back(w && h ? ImageSize{static_cast<int>(*w), static_cast<int>(*h)} : ImageSize{});
  }
  return sizes;
}

std::string FormatPmat(const Matrix34d& P) {
  std::string text;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) text += (c ? " " : "") + util::FormatDouble(P(r, c));
    text += "\n";
  }
  return text;
}

// K11 .. K33 and kc1 .. kc4 (k1 k2 p1 p2); a k3 the format cannot hold is noted with its pixel effect.
std::string FormatRad(const Camera& camera, std::vector<std::string>& notes) {
  const LensDistortion& lens = *camera.lens();
  const DistortionCoefficients& c = lens.coefficients();
  std::string text;
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < 3; ++col)
      text +=
          "K" + std::to_string(r + 1) + std::to_string(col + 1) + " = " + util::FormatDouble(lens.K()(r, col)) + "\n";
  const double kc[4] = {c.k1, c.k2, c.p1, c.p2};
  for (int i = 0; i < 4; ++i) text += "kc" + std::to_string(i + 1) + " = " + util::FormatDouble(kc[i]) + "\n";
  if (c.k3 != 0) {
    const LensDistortion without_k3(lens.K(), {c.k1, c.k2, c.p1, c.p2, 0});
    const std::string off = camera.image_size().Known()
                                ? ", which moves points by up to " +
                                      util::FormatDouble(LensDifferencePx(lens, without_k3, camera.image_size())) +
                                      " px"
                                : "";
    notes.push_back("camera '" + camera.name() + "': a .rad file has no k3 (" + util::FormatDouble(c.k3) +
                    "); it is left out" + off);
  }
  return text;
}

}  // namespace

util::Expected<std::vector<std::string>> WriteMcsc(const Calibration& calibration, const std::string& folder,
                                                   std::vector<std::string>& notes) {
  std::error_code error;
  fs::create_directories(folder, error);
  if (!fs::is_directory(folder)) return Error{folder + ": cannot create the folder (" + error.message() + ")"};
  std::vector<std::string> written;
  std::string resolutions;
  bool renamed = false;
  for (size_t c = 0; c < calibration.cameras.size(); ++c) {
    const Camera& camera = calibration.cameras[c];
    if (camera.pixel_frame() == PixelFrame::kAsDigitised) {
      return Error{"camera '" + camera.name() +
                   "': the DLT coefficients do not say which image origin they were computed in; pass --origin"};
    }
    const std::string number = std::to_string(c + 1);
    std::vector<std::pair<fs::path, std::string>> files = {
        {fs::path(folder) / ("camera" + number + ".Pmat.cal"), FormatPmat(camera.P())}};
    if (camera.lens()) files.emplace_back(fs::path(folder) / (number + ".rad"), FormatRad(camera, notes));
    for (const auto& [path, text] : files) {
      if (auto status = util::WriteTextFile(path.string(), text); !status) return status.error();
      written.push_back(path.string());
    }
    const ImageSize size = camera.image_size();
    resolutions += std::to_string(size.width) + " " + std::to_string(size.height) + "\n";
    renamed = renamed || camera.name() != "camera" + number;
  }
  const fs::path res = fs::path(folder) / "Res.dat";
  if (auto status = util::WriteTextFile(res.string(), resolutions); !status) return status.error();
  written.push_back(res.string());
  if (renamed)
    notes.push_back("MultiCamSelfCal files hold no camera names: the cameras read back as camera1, camera2, ...");
  return written;
}

util::Expected<Calibration> ReadMcsc(const std::string& path) {
  const fs::path folder = fs::is_directory(path) ? fs::path(path) : fs::path(path).parent_path();
  const std::regex pmat_name(R"(camera(\d+)\.Pmat\.cal)");
  std::map<int, fs::path> pmats;
  if (fs::is_directory(path)) {
    for (const auto& entry : fs::directory_iterator(folder)) {
      std::smatch match;
      const std::string name = entry.path().filename().string();
      if (std::regex_match(name, match, pmat_name)) pmats[std::stoi(match[1])] = entry.path();
    }
  } else {
    std::smatch match;
    const std::string name = fs::path(path).filename().string();
    if (!std::regex_match(name, match, pmat_name)) return Error{path + ": expected a file named camera<N>.Pmat.cal"};
    pmats[std::stoi(match[1])] = path;
  }
  if (pmats.empty()) return Error{path + ": no camera<N>.Pmat.cal files found (expected MultiCamSelfCal output)"};
  const std::vector<ImageSize> sizes = ReadResolutions(folder);
  Calibration calibration;
  size_t order = 0;
  for (const auto& [index, pmat_path] : pmats) {
    auto P = ReadPmat(pmat_path.string());
    if (!P) return P.error();
    std::optional<LensDistortion> lens;
    for (const std::string& rad_name : {std::to_string(index) + ".rad", "camera" + std::to_string(index) + ".rad"}) {
      const fs::path rad_path = folder / rad_name;
      if (!fs::exists(rad_path)) continue;
      auto rad = ReadMcscRad(rad_path.string());
      if (!rad) return rad.error();
      if (!rad->coefficients().IsZero()) lens = *rad;
      break;
    }
    const ImageSize size = order < sizes.size() ? sizes[order] : ImageSize{};
    calibration.cameras.push_back(Camera::Projective("camera" + std::to_string(index), *P, lens, size));
    ++order;
  }
  calibration.notes.push_back(path +
                              ": MultiCamSelfCal pixels are used as top-left pixels without a shift "
                              "(MATLAB numbers pixel centres from 1)");
  return calibration;
}

}  // namespace chiro::camera
