#include "core/camera/calibration.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/camera/calibration_formats.h"
#include "core/camera/pinhole_export.h"
#include "core/math/rotation.h"
#include "core/util/field_check.h"
#include "core/util/natural_sort.h"
#include "core/util/text.h"

namespace chiro::camera {

using util::Error;
using util::Expected;

std::optional<PixelOrigin> ParsePixelOrigin(const std::string& text) {
  if (text == "top-left") return PixelOrigin::kTopLeft;
  if (text == "bottom-left") return PixelOrigin::kBottomLeft;
  return std::nullopt;
}

std::optional<CalibrationFormat> ParseCalibrationFormat(const std::string& text) {
  if (text == "auto") return CalibrationFormat::kAuto;
  if (text == "anipose") return CalibrationFormat::kAnipose;
  if (text == "opencv") return CalibrationFormat::kOpenCv;
  if (text == "dlt") return CalibrationFormat::kDlt;
  if (text == "mcsc") return CalibrationFormat::kMcsc;
  return std::nullopt;
}

void Calibration::SortNaturally() {
  std::stable_sort(cameras.begin(), cameras.end(),
                   [](const Camera& a, const Camera& b) { return util::NaturalLess(a.name(), b.name()); });
}

std::optional<size_t> Calibration::IndexOf(const std::string& camera_name) const {
  for (size_t i = 0; i < cameras.size(); ++i) {
    if (cameras[i].name() == camera_name) return i;
  }
  return std::nullopt;
}

void Calibration::TransformWorld(const Similarity& similarity) {
  for (Camera& camera : cameras) camera = camera.WithWorldTransformed(similarity);
}

namespace {

Expected<CalibrationFormat> DetectFormat(const std::string& path) {
  namespace fs = std::filesystem;
  if (fs::is_directory(path) || util::EndsWith(path, ".Pmat.cal")) return CalibrationFormat::kMcsc;
  std::string extension = fs::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (extension == ".toml") return CalibrationFormat::kAnipose;
  if (extension == ".yaml" || extension == ".yml" || extension == ".xml") return CalibrationFormat::kOpenCv;
  if (extension == ".csv" || extension == ".txt") return CalibrationFormat::kDlt;
  return Error{path + ": cannot tell the calibration format from the name; pass --format anipose|opencv|dlt|mcsc"};
}

Expected<Calibration> ReadOne(const std::string& path, CalibrationFormat format,
                              const CalibrationReadOptions& options) {
  switch (format) {
    case CalibrationFormat::kAnipose: return ReadAniposeToml(path);
    case CalibrationFormat::kOpenCv: return ReadOpenCvYaml(path);
    case CalibrationFormat::kDlt: return ReadDltCsv(path, options.profile_path, options.image_size);
    case CalibrationFormat::kMcsc: return ReadMcsc(path);
    case CalibrationFormat::kAuto: break;
  }
  return Error{path + ": no calibration format chosen"};
}

}  // namespace

util::Status CalibrationReadOptions::Check() const {
  const bool unknown = image_size.width == 0 && image_size.height == 0;
  return util::CheckFields(
      {{"image_size", unknown || image_size.Known(), "must be positive in both dimensions, or 0x0 when unknown"}});
}

Expected<Calibration> ReadCalibration(const std::vector<std::string>& paths, const CalibrationReadOptions& options) {
  if (auto status = options.Check(); !status) return status.error();
  if (paths.empty()) return Error{"no calibration file given"};
  Calibration all;
  for (const std::string& path : paths) {
    if (!std::filesystem::exists(path)) return Error{path + ": no such file or folder"};
    CalibrationFormat format = options.format;
    if (format == CalibrationFormat::kAuto) {
      auto detected = DetectFormat(path);
      if (!detected) return detected.error();
      format = *detected;
    }
    if (!options.profile_path.empty() && format != CalibrationFormat::kDlt) {
      return Error{options.profile_path + ": a camera profile applies to DLT coefficients only, and " + path +
                   " is not a DLT file"};
    }
    auto part = ReadOne(path, format, options);
    if (!part) return part.error();
    for (Camera& camera : part->cameras) {
      if (all.IndexOf(camera.name())) return Error{path + ": camera '" + camera.name() + "' appears twice"};
      all.cameras.push_back(std::move(camera));
    }
    all.notes.insert(all.notes.end(), part->notes.begin(), part->notes.end());
    all.up_to_similarity = all.up_to_similarity || part->up_to_similarity;
  }
  if (all.cameras.empty()) return Error{paths.front() + ": no cameras found"};
  // One camera per file (OpenCV): order by camera name, since shell globs sort
  // as text (cam10.yaml before cam2.yaml). A single file keeps its own order.
  if (paths.size() > 1) all.SortNaturally();
  return all;
}

namespace {

Expected<std::vector<std::string>> WriteDlt(const Calibration& calibration, const std::string& path,
                                            std::vector<std::string>& notes) {
  auto files = FormatDltCsv(calibration, notes);
  if (!files) return files.error();
  if (auto status = util::WriteTextFile(path, files->coefficients); !status) return status.error();
  std::vector<std::string> written = {path};
  if (!files->profile.empty()) {
    const std::filesystem::path profile = std::filesystem::path(path).replace_extension().string() + ".profile.txt";
    if (auto status = util::WriteTextFile(profile.string(), files->profile); !status) return status.error();
    written.push_back(profile.string());
    notes.push_back("the lenses are in the camera profile " + profile.string() + ": read it with --profile");
  }
  return written;
}

Expected<std::vector<std::string>> WriteText(const std::string& path, const Expected<std::string>& text) {
  if (!text) return text.error();
  if (auto status = util::WriteTextFile(path, *text); !status) return status.error();
  return std::vector<std::string>{path};
}

}  // namespace

Expected<CalibrationFormat> CalibrationOutputFormat(const std::string& path, CalibrationFormat format) {
  if (format != CalibrationFormat::kAuto) return format;
  const bool folder = std::filesystem::is_directory(path) || std::filesystem::path(path).extension().empty();
  return folder ? Expected<CalibrationFormat>(CalibrationFormat::kMcsc) : DetectFormat(path);
}

Expected<std::vector<std::string>> WriteCalibration(const Calibration& calibration, const std::string& path,
                                                    CalibrationFormat requested, std::vector<std::string>& notes) {
  if (calibration.cameras.empty()) return Error{path + ": no cameras to write"};
  const auto chosen = CalibrationOutputFormat(path, requested);
  if (!chosen) return chosen.error();
  const CalibrationFormat format = *chosen;
  if (calibration.up_to_similarity && (format == CalibrationFormat::kDlt || format == CalibrationFormat::kMcsc)) {
    notes.push_back(path + ": the world is up to a similarity (no known length), which this format cannot record");
  }
  switch (format) {
    case CalibrationFormat::kAnipose: return WriteText(path, FormatAniposeToml(calibration, notes));
    case CalibrationFormat::kOpenCv:
      return WriteText(path, FormatOpenCvYaml(calibration, util::EndsWith(util::ToLower(path), ".xml"), notes));
    case CalibrationFormat::kDlt: return WriteDlt(calibration, path, notes);
    case CalibrationFormat::kMcsc: return WriteMcsc(calibration, path, notes);
    case CalibrationFormat::kAuto: break;
  }
  return Error{path + ": no calibration format chosen"};
}

util::Status DeclareDltOrigin(Calibration& calibration, PixelOrigin origin, bool require_height) {
  for (Camera& camera : calibration.cameras) {
    if (camera.pixel_frame() != PixelFrame::kAsDigitised) continue;
    if (origin == PixelOrigin::kTopLeft) {
      camera = camera.DeclaredTopLeft();
    } else if (camera.image_size().Known()) {
      camera = camera.FromBottomLeft();
    } else if (require_height || camera.lens()) {
      return Error{"camera '" + camera.name() +
                   "': a bottom-left image origin needs the image height; give a camera profile or --image-size"};
    }
  }
  return util::Ok{};
}

util::Status RequireOriginForProfiles(const Calibration& calibration) {
  for (const Camera& camera : calibration.cameras) {
    if (camera.pixel_frame() == PixelFrame::kAsDigitised && camera.lens()) {
      return Error{"camera '" + camera.name() +
                   "': a DLT with a distortion profile needs the points' image origin; pass --origin top-left "
                   "(DLTdv8) or --origin bottom-left (DLTdv 5-7, Argus)"};
    }
  }
  return util::Ok{};
}

namespace {

// TOML 0.5 (the 'toml' Python package Anipose uses) wants floats spelled as floats.
std::string TomlFloat(double value) {
  if (std::isnan(value)) return "nan";
  std::string text = util::FormatDouble(value);
  if (text.find_first_of(".eE") == std::string::npos) text += ".0";
  return text;
}

template <typename Vector>
std::string TomlArray(const Vector& v) {
  std::string text = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) text += (i ? ", " : "") + TomlFloat(v(i));
  return text + "]";
}

}  // namespace

Expected<std::string> FormatAniposeToml(const Calibration& calibration, std::vector<std::string>& notes) {
  std::ostringstream out;
  for (size_t index = 0; index < calibration.cameras.size(); ++index) {
    const Camera& camera = calibration.cameras[index];
    const auto pinhole = PinholeForExport(camera, notes);
    if (!pinhole) return pinhole.error();
    const Eigen::Matrix3d& K = pinhole->K;
    const DistortionCoefficients& distortion = pinhole->distortion;
    const Eigen::Vector3d rotation = math::RodriguesFromRotation(pinhole->cam_from_world.linear());
    out << "[cam_" << index << "]\n";
    out << "name = \"" << camera.name() << "\"\n";
    out << "size = [" << camera.image_size().width << ", " << camera.image_size().height << "]\n";
    out << "matrix = [" << TomlArray(K.row(0)) << ", " << TomlArray(K.row(1)) << ", " << TomlArray(K.row(2)) << "]\n";
    out << "distortions = " << TomlArray(distortion.AsVector()) << "\n";
    out << "rotation = " << TomlArray(rotation) << "\n";
    out << "translation = " << TomlArray(pinhole->cam_from_world.translation()) << "\n\n";
  }
  out << "[metadata]\nadjusted = false\nsource = \"ChiroTrack\"\n";
  if (calibration.up_to_similarity) out << "world = \"" << kWorldUpToSimilarity << "\"\n";
  return out.str();
}

}  // namespace chiro::camera
