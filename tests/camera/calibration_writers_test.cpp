// Each calibration writer's output read back by ReadCalibration projects like the original.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "core/camera/calibration.h"
#include "core/camera/calibration_formats.h"
#include "core/util/text.h"
#include "tests/support/scene.h"

namespace chiro::camera {
namespace {

// Camera k of `actual` projects like camera k of `expected`, lens included.
void ExpectSameProjections(const std::vector<Camera>& expected, const Calibration& actual, double tolerance_px) {
  ASSERT_EQ(actual.cameras.size(), expected.size());
  for (size_t k = 0; k < expected.size(); ++k) {
    for (const Eigen::Vector3d& x : test::RandomPointsInVolume(10, 23)) {
      EXPECT_LT((actual.cameras[k].Project(x) - expected[k].Project(x)).norm(), tolerance_px) << k;
    }
  }
}

bool AnyNoteHas(const std::vector<std::string>& notes, const std::string& text) {
  return std::any_of(notes.begin(), notes.end(), [&](const std::string& n) { return n.find(text) != n.npos; });
}

// The test rig without k3, which MultiCamSelfCal's .rad files cannot hold.
std::vector<Camera> RigWithoutK3(int count) {
  std::vector<Camera> cameras;
  for (const Camera& c : test::MakeTestRig(count)) {
    DistortionCoefficients d = c.lens()->coefficients();
    d.k3 = 0;
    cameras.push_back(Camera::Pinhole(c.name(), c.Decompose()->K, d, c.image_size(), c.Decompose()->cam_from_world));
  }
  return cameras;
}

util::Expected<Calibration> WriteThenRead(const Calibration& calibration, const std::string& path,
                                          std::vector<std::string>& notes, const CalibrationReadOptions& read = {}) {
  auto written = WriteCalibration(calibration, path, CalibrationFormat::kAuto, notes);
  if (!written) return written.error();
  return ReadCalibration({path}, read);
}

TEST(CalibrationWriters, PinholeFormatsKeepNamesLensesAndTheWorldFlag) {
  Calibration calibration{test::MakeTestRig(5), {}};
  calibration.up_to_similarity = true;
  const std::string dir = test::MakeTempDir();
  for (const std::string name : {"calibration.toml", "cameras.yaml", "cameras.xml"}) {
    std::vector<std::string> notes;
    const auto read = WriteThenRead(calibration, dir + "/" + name, notes);
    ASSERT_TRUE(read.ok()) << name << ": " << read.error().message;
    ExpectSameProjections(calibration.cameras, *read, 1e-9);
    EXPECT_EQ(read->cameras[4].name(), calibration.cameras[4].name()) << name;
    EXPECT_TRUE(read->up_to_similarity) << name;
    calibration.up_to_similarity = false;
    const auto metric = WriteThenRead(calibration, dir + "/" + name, notes);
    ASSERT_TRUE(metric.ok()) << metric.error().message;
    EXPECT_FALSE(metric->up_to_similarity) << name;
    calibration.up_to_similarity = true;
  }
}

TEST(CalibrationWriters, DltCsvWithItsProfile) {
  const Calibration calibration{test::MakeTestRig(4), {}};
  const std::string dir = test::MakeTempDir();
  std::vector<std::string> notes;
  const auto written = WriteCalibration(calibration, dir + "/dlt.csv", CalibrationFormat::kAuto, notes);
  ASSERT_TRUE(written.ok()) << written.error().message;
  ASSERT_EQ(written->size(), 2u) << "the lenses need a camera profile";
  EXPECT_EQ(written->at(1), dir + "/dlt.profile.txt");
  EXPECT_TRUE(AnyNoteHas(notes, "--origin top-left"));
  CalibrationReadOptions options;
  options.profile_path = written->at(1);
  auto read = ReadCalibration({dir + "/dlt.csv"}, options);
  ASSERT_TRUE(read.ok()) << read.error().message;
  ASSERT_TRUE(DeclareDltOrigin(*read, PixelOrigin::kTopLeft, true).ok());
  ExpectSameProjections(calibration.cameras, *read, 1e-9);
  EXPECT_EQ(read->cameras[0].image_size().width, 1280);
}

TEST(CalibrationWriters, DltWithoutLensesHasNoProfile) {
  std::vector<Camera> cameras;
  for (const Camera& c : test::MakeTestRig(2)) cameras.push_back(Camera::Projective(c.name(), c.P(), {}, {}));
  std::vector<std::string> notes;
  const auto written =
      WriteCalibration({cameras, {}}, test::MakeTempDir() + "/dlt.csv", CalibrationFormat::kDlt, notes);
  ASSERT_TRUE(written.ok()) << written.error().message;
  EXPECT_EQ(written->size(), 1u);
}

TEST(CalibrationWriters, McscFolderRoundTripsAndNotesWhatItCannotHold) {
  const std::string dir = test::MakeTempDir() + "/mcsc";
  Calibration calibration{RigWithoutK3(3), {}};
  std::vector<std::string> notes;
  const auto read = WriteThenRead(calibration, dir, notes);
  ASSERT_TRUE(read.ok()) << read.error().message;
  ExpectSameProjections(calibration.cameras, *read, 1e-9);
  EXPECT_EQ(read->cameras[2].name(), "camera3");
  EXPECT_EQ(read->cameras[2].image_size().height, 720);
  EXPECT_TRUE(AnyNoteHas(notes, "hold no camera names"));

  // The rig's own lenses have a k3: written without it, and the note says by how much that moves points.
  calibration = Calibration{test::MakeTestRig(2), {}};
  calibration.up_to_similarity = true;
  notes.clear();
  ASSERT_TRUE(WriteCalibration(calibration, dir, CalibrationFormat::kMcsc, notes).ok());
  EXPECT_TRUE(AnyNoteHas(notes, "a .rad file has no k3")) << notes.front();
  EXPECT_TRUE(AnyNoteHas(notes, "cannot record"));
}

TEST(CalibrationWriters, RefusalsSayWhatIsMissing) {
  const std::string dir = test::MakeTempDir();
  const Calibration rig{test::MakeTestRig(1), {}};
  std::vector<std::string> notes;
  auto unknown = WriteCalibration(rig, dir + "/cameras.json", CalibrationFormat::kAuto, notes);
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("pass --format"), std::string::npos) << unknown.error().message;

  const Camera as_digitised =
      Camera::Dlt("cam1", *rig.cameras[0].ToDlt11(), {}, rig.cameras[0].image_size(), PixelFrame::kAsDigitised);
  for (const std::string name : {"c.toml", "c.yaml", "mcsc"}) {
    auto refused = WriteCalibration({{as_digitised}, {}}, dir + "/" + name, CalibrationFormat::kAuto, notes);
    ASSERT_FALSE(refused.ok()) << name;
    EXPECT_NE(refused.error().message.find("--origin"), std::string::npos) << refused.error().message;
  }
  // A camera whose world origin is in its focal plane has no 11 DLT coefficients.
  Matrix34d P = rig.cameras[0].P();
  P.col(3) = -P.leftCols<3>() * (rig.cameras[0].Centre() + Eigen::Vector3d(1e3, 0, 0)).eval();
  P(2, 3) = 0;
  auto no_dlt =
      WriteCalibration({{Camera::Projective("c", P, {}, {})}, {}}, dir + "/d.csv", CalibrationFormat::kAuto, notes);
  ASSERT_FALSE(no_dlt.ok());
  EXPECT_NE(no_dlt.error().message.find("P(3,4) = 0"), std::string::npos) << no_dlt.error().message;
}

}  // namespace
}  // namespace chiro::camera
