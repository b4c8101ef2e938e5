#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "core/camera/calibration.h"
#include "core/math/rotation.h"
#include "core/util/text.h"
#include "tests/support/scene.h"

namespace chiro::camera {
namespace {

using test::WriteFile;

// Every camera of `actual` projects like the same-named camera of `expected`.
void ExpectSameProjections(const std::vector<Camera>& expected, const Calibration& actual, double tolerance_px) {
  ASSERT_EQ(actual.cameras.size(), expected.size());
  for (const Camera& e : expected) {
    const auto index = actual.IndexOf(e.name());
    ASSERT_TRUE(index) << e.name();
    const Camera& a = actual.cameras[*index];
    for (const Eigen::Vector3d& x : test::RandomPointsInVolume(10, 17)) {
      EXPECT_LT((a.Project(x) - e.Project(x)).norm(), tolerance_px) << e.name();
    }
  }
}

std::string Numbers(const Eigen::MatrixXd& m, const char* separator) {
  std::ostringstream out;
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) out << (c ? separator : "") << util::FormatDouble(m(r, c));
    out << "\n";
  }
  return out.str();
}

TEST(AniposeToml, ExportThenImportRoundTripsAndSortsNaturally) {
  // 12 cameras: table order cam_0..cam_11 and names cam1..cam12 both need natural order.
  const auto cameras = test::MakeTestRig(12);
  std::vector<std::string> notes;
  const auto toml = FormatAniposeToml({cameras, {}}, notes);
  ASSERT_TRUE(toml.ok());
  EXPECT_TRUE(notes.empty());
  const std::string path = test::MakeTempDir() + "/calibration.toml";
  WriteFile(path, *toml);
  const auto read = ReadCalibration({path});
  ASSERT_TRUE(read.ok()) << read.error().message;
  ExpectSameProjections(cameras, *read, 1e-9);
  for (size_t i = 0; i < read->cameras.size(); ++i) EXPECT_EQ(read->cameras[i].name(), "cam" + std::to_string(i + 1));
}

TEST(AniposeToml, TableOrderWinsOverNames) {
  // Anipose's 2D data follow the cam_N tables; names that sort otherwise must not reorder.
  auto cameras = test::MakeTestRig(11);
  for (size_t k = 0; k < cameras.size(); ++k)
    cameras[k] = cameras[k].Renamed(std::string(1, static_cast<char>('z' - k)));
  std::vector<std::string> notes;
  const std::string path = test::MakeTempDir() + "/calibration.toml";
  WriteFile(path, *FormatAniposeToml({cameras, {}}, notes));
  const auto read = ReadCalibration({path});
  ASSERT_TRUE(read.ok()) << read.error().message;
  for (size_t k = 0; k < cameras.size(); ++k) EXPECT_EQ(read->cameras[k].name(), cameras[k].name());
}

TEST(AniposeToml, HandWrittenFileWithIntegers) {
  const std::string path = test::MakeTempDir() + "/calibration.toml";
  WriteFile(path, R"([cam_1]
name = "B"
size = [640, 480]
matrix = [[500, 0, 320], [0, 500, 240], [0, 0, 1]]
distortions = [0.1, 0, 0, 0]
rotation = [0, 0, 0]
translation = [0, 0, 2]

[cam_0]
name = "A"
size = [640, 480]
matrix = [[500.0, 0.0, 320.0], [0.0, 500.0, 240.0], [0.0, 0.0, 1.0]]
distortions = [0.0, 0.0, 0.0, 0.0, 0.0]
rotation = [0.0, 0.0, 0.0]
translation = [0.1, 0.0, 2.0]

[metadata]
adjusted = false
)");
  const auto read = ReadCalibration({path});
  ASSERT_TRUE(read.ok()) << read.error().message;
  ASSERT_EQ(read->cameras.size(), 2u);
  EXPECT_EQ(read->cameras[0].name(), "A");
  EXPECT_LT((read->cameras[0].Project({0, 0, 0}) - Eigen::Vector2d(345, 240)).norm(), 1e-12);
  EXPECT_TRUE(read->cameras[1].lens().has_value());
}

TEST(AniposeToml, MalformedFilesNameTheFieldOrLine) {
  const std::string dir = test::MakeTempDir();
  WriteFile(dir + "/bad_syntax.toml", "[cam_0]\nname = \"A\"\nsize = [640, \n");
  auto read = ReadCalibration({dir + "/bad_syntax.toml"});
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().message.find("bad_syntax.toml:"), std::string::npos) << read.error().message;

  WriteFile(dir + "/bad_matrix.toml",
            "[cam_0]\nname = \"A\"\nsize = [640, 480]\nmatrix = [[1, 0], [0, 1, 0], [0, 0, 1]]\n"
            "distortions = [0, 0, 0, 0, 0]\nrotation = [0, 0, 0]\ntranslation = [0, 0, 1]\n");
  read = ReadCalibration({dir + "/bad_matrix.toml"});
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().message.find("cam_0.matrix"), std::string::npos) << read.error().message;

  WriteFile(dir + "/no_translation.toml",
            "[cam_0]\nname = \"A\"\nsize = [640, 480]\nmatrix = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\n"
            "distortions = [0, 0, 0, 0, 0]\nrotation = [0, 0, 0]\n");
  read = ReadCalibration({dir + "/no_translation.toml"});
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().message.find("cam_0.translation"), std::string::npos) << read.error().message;
  EXPECT_NE(read.error().message.find("expected an array of 3 numbers"), std::string::npos);
}

std::string OpenCvMatrix(const char* name, const Eigen::MatrixXd& m) {
  std::ostringstream out;
  out << name << ": !!opencv-matrix\n   rows: " << m.rows() << "\n   cols: " << m.cols() << "\n   dt: d\n   data: [";
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) out << ((r || c) ? ", " : "") << util::FormatDouble(m(r, c));
  out << "]\n";
  return out.str();
}

std::string OpenCvCameraBody(const Camera& camera, const std::string& indent) {
  const auto pinhole = *camera.Decompose();
  std::string body = OpenCvMatrix("camera_matrix", pinhole.K) +
                     OpenCvMatrix("distortion_coefficients", camera.lens()->coefficients().AsVector().transpose()) +
                     OpenCvMatrix("R", pinhole.cam_from_world.linear()) +
                     OpenCvMatrix("T", pinhole.cam_from_world.translation()) +
                     "image_width: " + std::to_string(camera.image_size().width) +
                     "\nimage_height: " + std::to_string(camera.image_size().height) + "\n";
  std::string indented;
  for (const std::string& line : util::SplitLines(body)) indented += indent + line + "\n";
  return indented;
}

TEST(OpenCvYaml, OneCameraPerFile) {
  const auto cameras = test::MakeTestRig(3);
  const std::string dir = test::MakeTempDir();
  std::vector<std::string> paths;
  for (const Camera& c : cameras) {
    paths.push_back(dir + "/" + c.name() + ".yaml");
    WriteFile(paths.back(), "%YAML:1.0\n---\n" + OpenCvCameraBody(c, ""));
  }
  const auto read = ReadCalibration(paths);
  ASSERT_TRUE(read.ok()) << read.error().message;
  ExpectSameProjections(cameras, *read, 1e-6);
}

TEST(OpenCvYaml, SeveralCamerasInOneFile) {
  const auto cameras = test::MakeTestRig(11);
  std::string text = "%YAML:1.0\n---\n";
  for (const Camera& c : cameras) text += c.name() + ":\n" + OpenCvCameraBody(c, "   ");
  const std::string path = test::MakeTempDir() + "/rig.yml";
  WriteFile(path, text);
  const auto read = ReadCalibration({path});
  ASSERT_TRUE(read.ok()) << read.error().message;
  ExpectSameProjections(cameras, *read, 1e-6);
  EXPECT_EQ(read->cameras[9].name(), "cam10");  // natural order, not text order
}

TEST(OpenCvYaml, RosCameraInfoWithRodrigues) {
  const std::string path = test::MakeTempDir() + "/ros.yaml";
  WriteFile(path, R"(%YAML:1.0
image_width: 640
image_height: 480
camera_name: left
camera_matrix:
  rows: 3
  cols: 3
  data: [500, 0, 320, 0, 500, 240, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [0, 0, 0, 0, 0]
rvec: [0, 0, 0]
tvec: [0, 0, 2]
)");
  const auto read = ReadCalibration({path});
  ASSERT_TRUE(read.ok()) << read.error().message;
  EXPECT_EQ(read->cameras[0].name(), "left");
  EXPECT_LT((read->cameras[0].Project({0.2, 0, 0}) - Eigen::Vector2d(370, 240)).norm(), 1e-9);
}

TEST(OpenCvYaml, MalformedFilesAreReported) {
  const std::string dir = test::MakeTempDir();
  WriteFile(dir + "/short.yaml",
            "%YAML:1.0\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [1, 0, 0]\n");
  auto read = ReadCalibration({dir + "/short.yaml"});
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().message.find("short.yaml: field 'camera_matrix'"), std::string::npos) << read.error().message;
  // A ROS map's sizes as the file gives them: negative ones, and a product beyond an int, are refused, not used.
  WriteFile(dir + "/negative.yaml", "%YAML:1.0\ncamera_matrix:\n  rows: 0\n  cols: -5\n  data: []\n");
  read = ReadCalibration({dir + "/negative.yaml"});
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().message.find("rows and cols must not be negative"), std::string::npos) << read.error().message;
  WriteFile(dir + "/huge.yaml", "%YAML:1.0\ncamera_matrix:\n  rows: 65536\n  cols: 65536\n  data: []\n");
  read = ReadCalibration({dir + "/huge.yaml"});
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().message.find("rows x cols = 4294967296 but data holds 0 numbers"), std::string::npos)
      << read.error().message;
  WriteFile(dir + "/none.yaml", "%YAML:1.0\nfoo: 1\n");
  read = ReadCalibration({dir + "/none.yaml"});
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().message.find("no camera found"), std::string::npos) << read.error().message;
  WriteFile(dir + "/garbage.yaml", "%YAML:1.0\n: : [\n");
  read = ReadCalibration({dir + "/garbage.yaml"});
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().message.find("garbage.yaml"), std::string::npos);
}

TEST(DltCsv, CoefficientsWithAProfile) {
  const auto cameras = test::MakeTestRig(4);
  const std::string dir = test::MakeTempDir();
  WriteFile(dir + "/dlt.csv", test::DltCoefficientsCsv(cameras));
  std::string profile;
  for (size_t k = 0; k < cameras.size(); ++k) {
    const auto& lens = *cameras[k].lens();
    const auto& d = lens.coefficients();
    profile += std::to_string(k + 1) + " " + util::FormatDouble(lens.K()(0, 0)) + " 1280 720 " +
               util::FormatDouble(lens.K()(0, 2)) + " " + util::FormatDouble(lens.K()(1, 2)) + " 1 " +
               util::FormatDouble(d.k1) + " " + util::FormatDouble(d.k2) + " " + util::FormatDouble(d.p1) + " " +
               util::FormatDouble(d.p2) + " " + util::FormatDouble(d.k3) + "\n";
  }
  WriteFile(dir + "/profile.txt", profile);
  CalibrationReadOptions options;
  options.profile_path = dir + "/profile.txt";
  auto read = ReadCalibration({dir + "/dlt.csv"}, options);
  ASSERT_TRUE(read.ok()) << read.error().message;
  EXPECT_EQ(read->cameras[0].pixel_frame(), PixelFrame::kAsDigitised);
  EXPECT_FALSE(RequireOriginForProfiles(*read).ok());
  ASSERT_TRUE(DeclareDltOrigin(*read, PixelOrigin::kTopLeft, true).ok());
  ExpectSameProjections(cameras, *read, 1e-9);
}

TEST(DltCsv, BottomLeftCoefficientsConvertToAnipose) {
  // DLT computed on bottom-left pixels (y up), as DLTdv 5-7 and Argus do.
  const auto cameras = test::MakeTestRig(3);
  std::vector<Camera> bottom_left;
  for (const Camera& c : cameras) {
    Eigen::Matrix3d flip;
    flip << 1, 0, 0, 0, -1, c.image_size().height, 0, 0, 1;
    bottom_left.push_back(Camera::Projective(c.name(), flip * c.P(), std::nullopt, c.image_size()));
  }
  const std::string dir = test::MakeTempDir();
  WriteFile(dir + "/dlt.csv", test::DltCoefficientsCsv(bottom_left));
  CalibrationReadOptions options;
  options.image_size = {1280, 720};
  auto read = ReadCalibration({dir + "/dlt.csv"}, options);
  ASSERT_TRUE(read.ok()) << read.error().message;
  std::vector<std::string> notes;
  EXPECT_FALSE(FormatAniposeToml(*read, notes).ok()) << "an undeclared origin must be refused";
  ASSERT_TRUE(DeclareDltOrigin(*read, PixelOrigin::kBottomLeft, true).ok());
  const auto toml = FormatAniposeToml(*read, notes);
  ASSERT_TRUE(toml.ok()) << toml.error().message;
  WriteFile(dir + "/calibration.toml", *toml);
  const auto anipose = ReadCalibration({dir + "/calibration.toml"});
  ASSERT_TRUE(anipose.ok()) << anipose.error().message;
  for (size_t k = 0; k < cameras.size(); ++k) {
    for (const Eigen::Vector3d& x : test::RandomPointsInVolume(5, 2)) {
      EXPECT_LT((anipose->cameras[k].ProjectLinear(x) - cameras[k].ProjectLinear(x)).norm(), 1e-6);
    }
  }
}

TEST(DltCsv, MalformedFilesNameTheLineAndColumn) {
  const std::string dir = test::MakeTempDir();
  WriteFile(dir + "/ragged.csv", "1,2\n3,4\n5\n");
  auto read = ReadCalibration({dir + "/ragged.csv"});
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().message.find("ragged.csv:3:"), std::string::npos) << read.error().message;
  WriteFile(dir + "/word.csv", "1,2\n3,x\n");
  read = ReadCalibration({dir + "/word.csv"});
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().message.find("word.csv:2: column 2: 'x' is not a number"), std::string::npos)
      << read.error().message;
  WriteFile(dir + "/short.csv", "1,2\n3,4\n");
  read = ReadCalibration({dir + "/short.csv"});
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().message.find("expected 11 rows"), std::string::npos);
  WriteFile(dir + "/ok.csv", test::DltCoefficientsCsv(test::MakeTestRig(2)));
  WriteFile(dir + "/profile.txt", "1 700 1280 720 640 360 1 0 0 0\n");
  CalibrationReadOptions options;
  options.profile_path = dir + "/profile.txt";
  read = ReadCalibration({dir + "/ok.csv"}, options);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().message.find("profile.txt:1: expected 12 numbers"), std::string::npos) << read.error().message;
}

// How the files come out of MultiCamSelfCal: as MATLAB writes them, or as GNU
// Octave does (a "#" header before each matrix, rows led by a space, and
// "K11 = 657.4;" in the .rad files).
enum class McscWriter { kMatlab, kOctave };

void WriteMcscFolder(const std::string& dir, const std::vector<Camera>& cameras, McscWriter writer) {
  const bool octave = writer == McscWriter::kOctave;
  const std::string header = "# Created by Octave 7.3.0, Mon Dec 14 10:22:31 2026 UTC <user@host>\n";
  std::string resolutions = octave ? header + "# name: res\n# type: matrix\n# rows: 3\n# columns: 2\n" : "";
  for (size_t k = 0; k < cameras.size(); ++k) {
    const Camera& c = cameras[k];
    std::string pmat = octave ? header + "# name: Pmat\n# type: matrix\n# rows: 3\n# columns: 4\n" : "";
    for (const std::string& row : util::SplitLines(Numbers(c.P() / c.P().norm(), " ")))
      pmat += (octave ? " " : "") + row + "\n";
    if (octave) pmat += "\n\n";
    WriteFile(dir + "/camera" + std::to_string(k + 1) + ".Pmat.cal", pmat);
    const auto& K = c.lens()->K();
    const auto& d = c.lens()->coefficients();
    const std::string end = octave ? ";\n" : "\n";
    std::string rad;
    for (int r = 0; r < 3; ++r)
      for (int col = 0; col < 3; ++col)
        rad += "K" + std::to_string(r + 1) + std::to_string(col + 1) + " = " + util::FormatDouble(K(r, col)) + end;
    rad += "\nkc1 = " + util::FormatDouble(d.k1) + end + "kc2 = " + util::FormatDouble(d.k2) + end +
           "kc3 = " + util::FormatDouble(d.p1) + end + "kc4 = " + util::FormatDouble(d.p2) + end;
    WriteFile(dir + "/" + std::to_string(k + 1) + ".rad", rad);
    resolutions += octave ? " 1280 720\n" : "1280 720\n";
  }
  WriteFile(dir + "/Res.dat", resolutions);
}

void ExpectMcscFolderRead(McscWriter writer) {
  const auto cameras = test::MakeTestRig(3);
  const std::string dir = test::MakeTempDir();
  WriteMcscFolder(dir, cameras, writer);
  const auto read = ReadCalibration({dir});
  ASSERT_TRUE(read.ok()) << read.error().message;
  ASSERT_EQ(read->cameras.size(), 3u);
  EXPECT_EQ(read->cameras[2].name(), "camera3");
  EXPECT_EQ(read->cameras[2].image_size().height, 720);
  // The Bouguet model in .rad has no k3: compare with the rig's lens minus k3.
  for (size_t k = 0; k < cameras.size(); ++k) {
    DistortionCoefficients d = cameras[k].lens()->coefficients();
    ASSERT_NE(d.k1, 0) << "the lens must be read, not left out";
    d.k3 = 0;
    const LensDistortion lens(cameras[k].lens()->K(), d);
    for (const Eigen::Vector3d& x : test::RandomPointsInVolume(5, 6)) {
      EXPECT_LT((read->cameras[k].Project(x) - lens.Distort(cameras[k].ProjectLinear(x))).norm(), 1e-6);
    }
  }
}

TEST(Mcsc, PmatAndRadFiles) { ExpectMcscFolderRead(McscWriter::kMatlab); }

TEST(Mcsc, OctaveHeadersAndSemicolonsAreRead) { ExpectMcscFolderRead(McscWriter::kOctave); }

TEST(Mcsc, MalformedPmat) {
  const std::string dir = test::MakeTempDir();
  WriteFile(dir + "/camera1.Pmat.cal", "1 0 0 0\n0 1 0\n0 0 1 1\n");
  const auto read = ReadCalibration({dir});
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().message.find("camera1.Pmat.cal:2: expected 4 numbers"), std::string::npos)
      << read.error().message;
}

TEST(ReadCalibration, UnknownExtensionAsksForTheFormat) {
  const std::string path = test::MakeTempDir() + "/cameras.dat";
  WriteFile(path, "x");
  const auto read = ReadCalibration({path});
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().message.find("--format"), std::string::npos);
  EXPECT_FALSE(ReadCalibration({"/nonexistent/calibration.toml"}).ok());
}

}  // namespace
}  // namespace chiro::camera
