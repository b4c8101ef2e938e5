// Reader for OpenCV FileStorage calibration files (YAML or XML), including the
// ROS camera_info layout and files holding several cameras as top-level maps; and
// the writer of the several-cameras layout.
#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <vector>

#include "core/camera/calibration_formats.h"
#include "core/camera/pinhole_export.h"
#include "core/math/rotation.h"
#include "core/util/natural_sort.h"

namespace chiro::camera {
namespace {

using util::Error;
using util::Expected;

cv::FileNode FirstOf(const cv::FileNode& parent, std::initializer_list<const char*> keys, std::string& found) {
  for (const char* key : keys) {
    const cv::FileNode node = parent[key];
    if (!node.empty() && !node.isNone()) {
      found = key;
      return node;
    }
  }
  return {};
}

// A matrix as !!opencv-matrix, as a ROS {rows, cols, data} map, or as a flat sequence.
Expected<Eigen::MatrixXd> ReadMatrix(const cv::FileNode& node, const std::string& path, const std::string& field) {
  int rows = -1, cols = -1;
  cv::FileNode data = node;
  if (node.isMap()) {
    if (node["data"].empty()) return Error::InField(path, field, "expected a matrix with 'data'");
    rows = static_cast<int>(node["rows"]);
    cols = static_cast<int>(node["cols"]);
    if (rows < 0 || cols < 0) return Error::InField(path, field, "rows and cols must not be negative");
    data = node["data"];
  }
  if (!data.isSeq()) return Error::InField(path, field, "expected a matrix or a sequence of numbers");
  std::vector<double> values;
  for (const cv::FileNode& entry : data) {
    if (!entry.isReal() && !entry.isInt()) return Error::InField(path, field, "matrix entries must be numbers");
    values.push_back(static_cast<double>(entry));
  }
  if (rows < 0) {
    rows = static_cast<int>(values.size());
    cols = 1;
  }
  const int64_t count = int64_t{rows} * cols;  // a file's rows x cols may overflow an int
  if (count != static_cast<int64_t>(values.size())) {
    return Error::InField(
        path, field,
        "rows x cols = " + std::to_string(count) + " but data holds " + std::to_string(values.size()) + " numbers");
  }
  Eigen::MatrixXd m(rows, cols);
  size_t next = 0;  // data is row-major
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) m(r, c) = values[next++];
  return m;
}

bool HoldsCamera(const cv::FileNode& node) {
  return node.isMap() && (!node["camera_matrix"].empty() || !node["K"].empty() || !node["cameraMatrix"].empty() ||
                          !node["intrinsic_matrix"].empty());
}

Expected<Camera> ReadCamera(const cv::FileNode& node, const std::string& default_name, const std::string& path,
                            const std::string& prefix, std::vector<std::string>& notes) {
  std::string key;
  const cv::FileNode k_node = FirstOf(node, {"camera_matrix", "cameraMatrix", "K", "intrinsic_matrix"}, key);
  auto K = ReadMatrix(k_node, path, prefix + key);
  if (!K) return K.error();
  if (K->rows() * K->cols() != 9) return Error::InField(path, prefix + key, "expected a 3x3 camera matrix");
  Eigen::Matrix3d K3 = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(K->data());
  if (K->rows() == 3 && K->cols() == 3) K3 = *K;
  if (!(K3(0, 0) > 0 && K3(1, 1) > 0)) return Error::InField(path, prefix + key, "focal lengths must be positive");

  Eigen::Matrix<double, 5, 1> coefficients = Eigen::Matrix<double, 5, 1>::Zero();
  const cv::FileNode d_node = FirstOf(node, {"distortion_coefficients", "dist_coeffs", "distCoeffs", "D", "dist"}, key);
  if (!d_node.empty()) {
    auto d = ReadMatrix(d_node, path, prefix + key);
    if (!d) return d.error();
    const Eigen::VectorXd flat = Eigen::Map<const Eigen::VectorXd>(d->data(), d->size());
    if (flat.size() < 4) return Error::InField(path, prefix + key, "expected 4 or 5 coefficients (k1 k2 p1 p2 [k3])");
    const Eigen::Index used = std::min<Eigen::Index>(5, flat.size());
    if (flat.size() > 5 && flat.tail(flat.size() - 5).cwiseAbs().maxCoeff() > 0) {
      return Error::InField(
          path, prefix + key,
          "the rational / thin-prism distortion terms beyond k3 are not supported (expected 5 coefficients)");
    }
    coefficients.head(used) = flat.head(used);
  }

  ImageSize size;
  if (!node["image_width"].empty()) {
    size.width = static_cast<int>(node["image_width"]);
    size.height = static_cast<int>(node["image_height"]);
  } else {
    const cv::FileNode s_node = FirstOf(node, {"image_size", "imageSize", "size"}, key);
    if (!s_node.empty()) {
      auto s = ReadMatrix(s_node, path, prefix + key);
      if (!s) return s.error();
      if (s->size() != 2) return Error::InField(path, prefix + key, "expected [width, height]");
      size = {static_cast<int>((*s)(0)), static_cast<int>((*s)(1))};
    }
  }

  Eigen::Isometry3d cam_from_world = Eigen::Isometry3d::Identity();
  const cv::FileNode r_node = FirstOf(node, {"R", "rvec", "rotation", "rotation_matrix"}, key);
  if (!r_node.empty()) {
    auto r = ReadMatrix(r_node, path, prefix + key);
    if (!r) return r.error();
    if (r->size() == 3) {
      cam_from_world.linear() = math::RotationFromRodrigues(Eigen::Map<const Eigen::Vector3d>(r->data()));
    } else if (r->rows() == 3 && r->cols() == 3) {
      const Eigen::Matrix3d R = *r;
      if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0) {
        return Error::InField(path, prefix + key, "expected a rotation matrix (orthonormal, determinant +1)");
      }
      cam_from_world.linear() = R;
    } else {
      return Error::InField(path, prefix + key, "expected a 3x3 rotation matrix or a 3-vector Rodrigues rotation");
    }
  }
  const cv::FileNode t_node = FirstOf(node, {"T", "t", "tvec", "translation"}, key);
  if (!t_node.empty()) {
    auto t = ReadMatrix(t_node, path, prefix + key);
    if (!t) return t.error();
    if (t->size() != 3) return Error::InField(path, prefix + key, "expected 3 numbers");
    cam_from_world.translation() = Eigen::Map<const Eigen::Vector3d>(t->data());
  }
  std::string name = default_name;
  if (!node["camera_name"].empty() && node["camera_name"].isString())
    name = static_cast<std::string>(node["camera_name"]);
  if (r_node.empty() && t_node.empty()) {
    notes.push_back(path + ": camera '" + name + "' has no extrinsics (R, T); placed at the world origin");
  }
  return Camera::Pinhole(name, K3, DistortionCoefficients::FromVector(coefficients), size, cam_from_world);
}

template <int Rows, int Cols>
cv::Mat ToMat(const Eigen::Matrix<double, Rows, Cols>& m) {
  cv::Mat mat(Rows, Cols, CV_64F);
  for (int r = 0; r < Rows; ++r)
    for (int c = 0; c < Cols; ++c) mat.at<double>(r, c) = m(r, c);
  return mat;
}

}  // namespace

util::Expected<std::string> FormatOpenCvYaml(const Calibration& calibration, bool xml,
                                             std::vector<std::string>& notes) {
  cv::FileStorage storage(xml ? ".xml" : ".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  if (calibration.up_to_similarity) storage << "world" << kWorldUpToSimilarity;
  for (size_t index = 0; index < calibration.cameras.size(); ++index) {
    const Camera& camera = calibration.cameras[index];
    const auto pinhole = PinholeForExport(camera, notes);
    if (!pinhole) return pinhole.error();
    const Eigen::Matrix<double, 1, 5> distortion = pinhole->distortion.AsVector().transpose();
    const Eigen::Matrix3d R = pinhole->cam_from_world.linear();
    const Eigen::Vector3d T = pinhole->cam_from_world.translation();
    storage << "cam_" + std::to_string(index) << "{";
    storage << "camera_name" << camera.name() << "image_width" << camera.image_size().width << "image_height"
            << camera.image_size().height;
    storage << "camera_matrix" << ToMat(pinhole->K) << "distortion_coefficients" << ToMat(distortion);
    storage << "R" << ToMat(R) << "T" << ToMat(T) << "}";
  }
  return storage.releaseAndGetString();
}

util::Expected<Calibration> ReadOpenCvYaml(const std::string& path) {
  cv::FileStorage storage;
  try {
    if (!storage.open(path, cv::FileStorage::READ)) return Error{path + ": cannot open as an OpenCV FileStorage file"};
  } catch (const cv::Exception& e) {
    return Error{path + ": not a valid OpenCV YAML/XML file: " + e.msg};
  }
  Calibration calibration;
  const cv::FileNode root = storage.root();
  calibration.up_to_similarity =
      root["world"].isString() && static_cast<std::string>(root["world"]) == kWorldUpToSimilarity;
  const std::string stem = std::filesystem::path(path).stem().string();
  if (HoldsCamera(root)) {
    auto camera = ReadCamera(root, stem, path, "", calibration.notes);
    if (!camera) return camera.error();
    calibration.cameras.push_back(std::move(*camera));
    return calibration;
  }
  std::vector<std::string> keys;
  for (const cv::FileNode& child : root)
    if (HoldsCamera(child)) keys.push_back(child.name());
  util::NaturalSort(keys);  // cam_9 before cam_10
  for (const std::string& key : keys) {
    auto camera = ReadCamera(root[key], key, path, key + ".", calibration.notes);
    if (!camera) return camera.error();
    calibration.cameras.push_back(std::move(*camera));
  }
  if (calibration.cameras.empty()) {
    return Error{path + ": no camera found (expected 'camera_matrix' or 'K' at the top level or in a top-level map)"};
  }
  return calibration;
}

}  // namespace chiro::camera
