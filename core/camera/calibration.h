// A set of calibrated cameras and the calibration file formats users arrive with.
//
// Readers (calibration_formats.h) cover Anipose calibration.toml, OpenCV
// FileStorage YAML/XML, DLT coefficient CSV (+ Argus/easyWand camera profile) and
// MultiCamSelfCal P matrices. Cameras come in natural order (cam_9 before
// cam_10): of the tables or keys of one file (Anipose, OpenCV), the columns of a
// DLT file, the numbers of MultiCamSelfCal files, or the camera names when each
// file holds one camera. Every reader error names the file, the line or field,
// and what was expected.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/camera/camera.h"
#include "core/camera/similarity.h"
#include "core/util/expected.h"

namespace chiro::camera {

enum class PixelOrigin { kTopLeft, kBottomLeft };
std::optional<PixelOrigin> ParsePixelOrigin(const std::string& text);  // "top-left" | "bottom-left"

struct Calibration {
  std::vector<Camera> cameras;
  // Approximations and assumptions made while reading or converting, for the user.
  std::vector<std::string> notes;
  // The world is known only up to a similarity (self-calibration without a known length):
  // coordinates have no unit, so exports refuse metric units (TRC, C3D). Anipose's
  // [metadata] and the OpenCV YAML carry it; the other formats cannot.
  bool up_to_similarity = false;

  void SortNaturally();
  std::optional<size_t> IndexOf(const std::string& camera_name) const;
  // Every camera moved into the world x' = s R x + t (camera.h, WithWorldTransformed).
  void TransformWorld(const Similarity& similarity);
};

enum class CalibrationFormat { kAuto, kAnipose, kOpenCv, kDlt, kMcsc };
std::optional<CalibrationFormat> ParseCalibrationFormat(const std::string& text);

struct CalibrationReadOptions {
  CalibrationFormat format = CalibrationFormat::kAuto;
  std::string profile_path;  // DLT only: Argus/easyWand camera profile
  ImageSize image_size;      // DLT without profile: image size, when known

  util::Status Check() const;  // the image size unknown (0x0) or positive
};

// Reads one or more files of one format (several OpenCV files give one camera each).
util::Expected<Calibration> ReadCalibration(const std::vector<std::string>& paths,
                                            const CalibrationReadOptions& options = {});

// Declares the image origin of as-digitised DLT cameras. Bottom-left cameras are
// turned into top-left ones (needs the image height); with require_height false a
// bottom-left DLT without a known height stays as digitised.
util::Status DeclareDltOrigin(Calibration& calibration, PixelOrigin origin, bool require_height);

// A DLT with a distortion profile needs a declared origin: the profile's lens acts
// on top-left pixels. Fails, naming the camera, when one is still as digitised.
util::Status RequireOriginForProfiles(const Calibration& calibration);

// The format WriteCalibration writes `path` in (to refuse a bad name before long work).
util::Expected<CalibrationFormat> CalibrationOutputFormat(const std::string& path, CalibrationFormat format);

// Writes a calibration in a format ReadCalibration reads: kAuto picks by the name as
// ReadCalibration does (.toml, .yaml/.yml/.xml, .csv/.txt; a name without an
// extension is a MultiCamSelfCal folder). A DLT with lenses gets its camera profile
// beside it as <stem>.profile.txt. Returns the files written; notes get what the
// format approximates or cannot hold.
util::Expected<std::vector<std::string>> WriteCalibration(const Calibration& calibration, const std::string& path,
                                                          CalibrationFormat format, std::vector<std::string>& notes);

// Anipose calibration.toml text. Cameras that are not exactly pinhole + lens in
// one K are approximated; the largest pixel error of the approximation over the
// image goes to notes.
util::Expected<std::string> FormatAniposeToml(const Calibration& calibration, std::vector<std::string>& notes);

}  // namespace chiro::camera
