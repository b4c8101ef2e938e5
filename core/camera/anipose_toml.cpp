// Reader for Anipose calibration.toml (aniposelib CameraGroup.dump layout).
#include <toml++/toml.h>

#include <sstream>

#include "core/camera/calibration_formats.h"
#include "core/math/rotation.h"
#include "core/util/natural_sort.h"
#include "core/util/text.h"

namespace chiro::camera {
namespace {

using util::Error;
using util::Expected;

// Reads a numeric array of exactly n entries (integers accepted as floats).
Expected<Eigen::VectorXd> NumberArray(const toml::table& table, const std::string& key, size_t n,
                                      const std::string& path, const std::string& where) {
  const toml::array* array = table[key].as_array();
  if (!array)
    return Error::InField(path, where + "." + key, "missing; expected an array of " + std::to_string(n) + " numbers");
  if (array->size() != n) {
    return Error::InField(path, where + "." + key,
                          "expected " + std::to_string(n) + " numbers, found " + std::to_string(array->size()));
  }
  Eigen::VectorXd values(static_cast<Eigen::Index>(n));
  for (size_t i = 0; i < n; ++i) {
    const auto value = (*array)[i].value<double>();
    if (!value) return Error::InField(path, where + "." + key, "entry " + std::to_string(i + 1) + " is not a number");
    values(static_cast<Eigen::Index>(i)) = *value;
  }
  return values;
}

Expected<Camera> ReadCamera(const toml::table& table, const std::string& key, const std::string& path) {
  if (table["fisheye"].value_or(false)) {
    return Error::InField(path, key + ".fisheye", "fisheye cameras are not supported (expected the pinhole model)");
  }
  const std::string name = table["name"].value_or(key);
  auto size = NumberArray(table, "size", 2, path, key);
  if (!size) return size.error();
  const toml::array* matrix = table["matrix"].as_array();
  if (!matrix || matrix->size() != 3) return Error::InField(path, key + ".matrix", "expected a 3x3 array of arrays");
  Eigen::Matrix3d K;
  for (size_t r = 0; r < 3; ++r) {
    const toml::array* row = (*matrix)[r].as_array();
    if (!row || row->size() != 3)
      return Error::InField(path, key + ".matrix", "row " + std::to_string(r + 1) + " must hold 3 numbers");
    for (size_t c = 0; c < 3; ++c) {
      const auto value = (*row)[c].value<double>();
      if (!value)
        return Error::InField(path, key + ".matrix",
                              "entry (" + std::to_string(r + 1) + "," + std::to_string(c + 1) + ") is not a number");
      K(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = *value;
    }
  }
  if (!(K(0, 0) > 0 && K(1, 1) > 0)) return Error::InField(path, key + ".matrix", "focal lengths must be positive");
  const toml::array* distortion_array = table["distortions"].as_array();
  const size_t distortion_count = distortion_array ? distortion_array->size() : 5;
  if (distortion_count != 4 && distortion_count != 5) {
    return Error::InField(path, key + ".distortions", "expected 4 or 5 numbers (k1 k2 p1 p2 [k3])");
  }
  auto distortion = NumberArray(table, "distortions", distortion_count, path, key);
  if (!distortion) return distortion.error();
  auto rotation = NumberArray(table, "rotation", 3, path, key);
  if (!rotation) return rotation.error();
  auto translation = NumberArray(table, "translation", 3, path, key);
  if (!translation) return translation.error();

  Eigen::Matrix<double, 5, 1> coefficients = Eigen::Matrix<double, 5, 1>::Zero();
  coefficients.head(static_cast<Eigen::Index>(distortion_count)) = *distortion;
  Eigen::Isometry3d cam_from_world = Eigen::Isometry3d::Identity();
  cam_from_world.linear() = math::RotationFromRodrigues(Eigen::Vector3d(*rotation));
  cam_from_world.translation() = Eigen::Vector3d(*translation);
  const ImageSize image_size{static_cast<int>((*size)(0)), static_cast<int>((*size)(1))};
  return Camera::Pinhole(name, K, DistortionCoefficients::FromVector(coefficients), image_size, cam_from_world);
}

}  // namespace

util::Expected<Calibration> ReadAniposeToml(const std::string& path) {
  auto text = util::ReadTextFile(path);
  if (!text) return text.error();
  return ParseAniposeToml(*text, path);
}

util::Expected<Calibration> ParseAniposeToml(const std::string& text, const std::string& path) {
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    std::ostringstream message;
    message << e.description();
    return Error::At(path, static_cast<int>(e.source().begin.line), "TOML syntax error: " + message.str());
  }
  // Cameras in the natural order of their tables (cam_9 before cam_10), which is
  // the order of the 2D data Anipose writes; camera names may sort otherwise.
  std::vector<std::string> keys;
  for (const auto& [key, node] : root) {
    if (key.str() != "metadata" && node.is_table()) keys.emplace_back(key.str());
  }
  util::NaturalSort(keys);
  Calibration calibration;
  for (const std::string& name : keys) {
    auto camera = ReadCamera(*root[name].as_table(), name, path);
    if (!camera) return camera.error();
    if (calibration.IndexOf(camera->name()))
      return Error::InField(path, name + ".name", "camera name '" + camera->name() + "' used twice");
    calibration.cameras.push_back(std::move(*camera));
  }
  if (calibration.cameras.empty()) return Error{path + ": no [cam_N] tables found (expected Anipose calibration.toml)"};
  calibration.up_to_similarity = root["metadata"]["world"].value_or(std::string{}) == kWorldUpToSimilarity;
  return calibration;
}

}  // namespace chiro::camera
